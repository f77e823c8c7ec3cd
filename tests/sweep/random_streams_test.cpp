// Fixed values of the random streams: every Monte Carlo study's draws follow from the Philox
// generator, the stream key of a parameter name, the (master seed, run id, index) layout of key
// and counter, the uniform mapping and the inverse CDFs. A change to any of them would silently
// change the inputs of every study (and break `storesep rerun` of existing results files), so the
// values below, captured from the code as it stood when they were written, must match exactly.
// If such a change is intended, it is a format change: say so, and update these values with it.

#include <cstdint>
#include <string>

#include <Random123/philox.h>
#include <gtest/gtest.h>

#include "sweep/monte_carlo.hpp"
#include "sweep/random_streams.hpp"

namespace storesep::sweep {
namespace {

// The generator itself (Random123 Philox4x64-10). The all-zero case is Random123's published
// known answer.
TEST(RandomStreamsFixedValues, PhiloxOutputsAreThePinnedWords) {
  r123::Philox4x64 philox;
  using Counter = r123::Philox4x64::ctr_type;
  using Key = r123::Philox4x64::key_type;
  const Counter zero = philox(Counter{{0, 0, 0, 0}}, Key{{0, 0}});
  EXPECT_EQ(zero[0], 0x16554d9eca36314cull);
  EXPECT_EQ(zero[1], 0xdb20fe9d672d0fdcull);
  EXPECT_EQ(zero[2], 0xd7e772cee186176bull);
  EXPECT_EQ(zero[3], 0x7e68b68aec7ba23bull);
  const Counter pi = philox(Counter{{0x243f6a8885a308d3ull, 0x13198a2e03707344ull, 0xa4093822299f31d0ull, 0x082efa98ec4e6c89ull}},
                            Key{{0x452821e638d01377ull, 0xbe5466cf34e90c6cull}});
  EXPECT_EQ(pi[0], 0xa528f45403e61d95ull);
  EXPECT_EQ(pi[1], 0x38c72dbd566e9788ull);
  EXPECT_EQ(pi[2], 0xa5a1610e72fd18b5ull);
  EXPECT_EQ(pi[3], 0x57bd43b5e52b7fe6ull);
}

// The key word of a parameter's stream (FNV-1a of its length, then its bytes).
TEST(RandomStreamsFixedValues, StreamKeysOfParameterNamesArePinned) {
  EXPECT_EQ(StreamKeyOf(""), 0xa8c7f832281a39c5ull);
  EXPECT_EQ(StreamKeyOf("ejection_velocity"), 0x5fafac7c214220adull);
  EXPECT_EQ(StreamKeyOf("mass"), 0x529641a906c3dbf5ull);
  EXPECT_EQ(StreamKeyOf("cg_x"), 0xe041f4558c72d0d4ull);
  EXPECT_EQ(StreamKeyOf("latin_hypercube.permutation"), 0x0e6abc43a17898d2ull);
}

// Each run's uniform draw from (master seed, run id, parameter name, index).
TEST(RandomStreamsFixedValues, UniformDrawsArePinned) {
  EXPECT_EQ(UniformDraw(0, 0, ""), 0x1.67ecbb2b40f74p-1);
  EXPECT_EQ(UniformDraw(20240611, 0, "ejection_velocity"), 0x1.35fc3f64fcf62p-3);
  EXPECT_EQ(UniformDraw(20240611, 1, "ejection_velocity"), 0x1.19e554757fd9cp-1);
  EXPECT_EQ(UniformDraw(20240611, 31, "mass"), 0x1.6caeba321286ep-3);
  EXPECT_EQ(UniformDraw(20240611, 12345, "cg_x"), 0x1.bcb3c8ba50ec4p-1);
  EXPECT_EQ(UniformDraw(2024, 7, "latin_hypercube.jitter", 3), 0x1.1c23d6ff5f364p-1);
  EXPECT_EQ(UniformDraw(~std::uint64_t{0}, std::uint64_t{1} << 40, "mass", 5), 0x1.a578fa1ae0d56p-1);
}

// The mapped values a study records: the smoke study's normal and truncated-normal dispersions
// (configs/studies/smoke_study.json) drawn for three runs.
TEST(RandomStreamsFixedValues, NormalAndTruncatedNormalDispersionsArePinned) {
  MonteCarloSpec mc;
  mc.seed = 20240611;
  DispersionSpec ejection;
  ejection.target = {"ejection_velocity", "ejection_velocity", ""};
  ejection.dispersion.kind = DispersionKind::kNormal;
  ejection.dispersion.mean = 10.0;
  ejection.dispersion.stddev = 0.5;
  mc.dispersions.push_back(ejection);
  DispersionSpec cg;
  cg.target = {"cg_x", "cg_x", ""};
  cg.dispersion.kind = DispersionKind::kTruncatedNormal;
  cg.dispersion.mean = 0.0;
  cg.dispersion.stddev = 0.05;
  cg.dispersion.min = -0.1;
  cg.dispersion.max = 0.1;
  mc.dispersions.push_back(cg);

  struct Expected {
    std::uint64_t run_id;
    double ejection_velocity;
    double cg_x;
  };
  for (const Expected& expected : {Expected{0, 0x1.2f8296dac9158p+3, -0x1.7b76cf72a8d6ep-5},
                                   Expected{1, 0x1.4208b043d1a9bp+3, -0x1.a2a2c6a54d852p-7},
                                   Expected{31, 0x1.409df410065fp+3, 0x1.1aebf7ff7607fp-5}}) {
    const auto values = DrawDispersions(mc, expected.run_id);
    ASSERT_EQ(values.size(), 2u);
    EXPECT_EQ(values[0].get<double>(), expected.ejection_velocity) << "run " << expected.run_id;
    EXPECT_EQ(values[1].get<double>(), expected.cg_x) << "run " << expected.run_id;
  }
  // The standard normal quantile under the first: Φ⁻¹ of run 0's ejection-velocity draw.
  EXPECT_EQ(StandardNormalQuantile(UniformDraw(20240611, 0, "ejection_velocity")), -0x1.07d692536ea84p+0);
}

}  // namespace
}  // namespace storesep::sweep
