// Wing-pylon lattice: field interactions per second (vortices with images, and thickness strips)
// and build (layout + influence matrix + right-hand sides) and solve times, for the reference
// configuration and for a ~3000-vortex lattice of the same wing. The thickness strips three
// ways: the scalar per-strip sum AddSourceStripVelocity (the path before SourceStripField), the
// batched exact sheets and the batched far-field rules, with the store points at carriage and
// dropped 1 m and 3 m (second argument, in cm).

#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/config/config_reader.hpp"
#include "engine/flow/source_strip_field.hpp"
#include "engine/flow/wing_pylon_field.hpp"
#include "engine/flow/wing_pylon_solution.hpp"

namespace {

using storesep::Vec3;
using storesep::Vec3Batch;
namespace flow = storesep::flow;

storesep::config::Configuration Reference() {
  return *storesep::config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" /
                                              "single_sc_unfinned.json")
              .configuration;
}

Vec3Batch StorePoints(int n, double drop_m = 0.0) {
  Vec3Batch p(n);
  for (int i = 0; i < n; ++i) p.Set(i, Vec3(-8.15 - 2.44 * i / n, -1.78, 0.58 + drop_m + 0.3 * (i % 3)));
  return p;
}

std::shared_ptr<const flow::WingPylonSolution> Solve(const storesep::config::Configuration& c, int chordwise, int spanwise) {
  auto wing = *c.airframe.wing;
  wing.lattice.chordwise = chordwise;
  wing.lattice.spanwise = spanwise;
  return std::make_shared<const flow::WingPylonSolution>(
      flow::WingPylonSolution::Solve(flow::AssembleWingPylonProblem(wing, c.airframe.pylons, nullptr, {}, 0.4)));
}

void BM_VortexField(benchmark::State& state) {
  const auto config = Reference();
  const flow::WingPylonField field(Solve(config, 4, 12), 0.1);
  const Vec3Batch p = StorePoints(static_cast<int>(state.range(0)));
  Vec3Batch u(p.size());
  for (auto _ : state) {
    field.AddVortexVelocity(p, u);
    benchmark::DoNotOptimize(u.x.data());
  }
  // One interaction: one field point and one horseshoe or its image (three legs).
  state.counters["interactions_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * p.size() * 2.0 * field.Solution()->Lattice().size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VortexField)->Arg(64)->Arg(1024);

enum class StripPath { kScalarSum, kBatchedExact, kBatchedFarField };

void ThicknessField(benchmark::State& state, StripPath path) {
  const auto config = Reference();
  auto solution = Solve(config, 4, 12);
  const auto& strips = solution->Strips();
  const flow::SourceStripField wing(strips.wing), pylon(strips.pylon);
  const Vec3Batch p = StorePoints(static_cast<int>(state.range(0)), 0.01 * static_cast<double>(state.range(1)));
  Vec3Batch u(p.size());
  for (auto _ : state) {
    switch (path) {
      case StripPath::kScalarSum:
        flow::AddSourceStripVelocity(strips.wing, p, u);
        flow::AddSourceStripVelocity(strips.pylon, p, u);
        break;
      case StripPath::kBatchedExact:
        wing.AddExactVelocity(p, u);
        pylon.AddExactVelocity(p, u);
        break;
      case StripPath::kBatchedFarField:
        wing.AddVelocity(p, u);
        pylon.AddVelocity(p, u);
        break;
    }
    benchmark::DoNotOptimize(u.x.data());
  }
  state.counters["interactions_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * p.size() * (strips.wing.size() + strips.pylon.size()), benchmark::Counter::kIsRate);
}
void BM_ThicknessFieldScalarSum(benchmark::State& state) { ThicknessField(state, StripPath::kScalarSum); }
void BM_ThicknessFieldBatchedExact(benchmark::State& state) { ThicknessField(state, StripPath::kBatchedExact); }
void BM_ThicknessFieldFarField(benchmark::State& state) { ThicknessField(state, StripPath::kBatchedFarField); }
BENCHMARK(BM_ThicknessFieldScalarSum)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});
BENCHMARK(BM_ThicknessFieldBatchedExact)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});
BENCHMARK(BM_ThicknessFieldFarField)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});

void BM_BuildAndSolve(benchmark::State& state) {
  const auto config = Reference();
  auto wing = *config.airframe.wing;
  wing.lattice.chordwise = static_cast<int>(state.range(0));
  wing.lattice.spanwise = static_cast<int>(state.range(1));
  int n = 0;
  for (auto _ : state) {
    auto problem = flow::AssembleWingPylonProblem(wing, config.airframe.pylons, nullptr, {}, 0.4);
    n = problem.lattice.size();
    benchmark::DoNotOptimize(flow::WingPylonSolution::Solve(std::move(problem)).Circulation(0.1).data());
  }
  state.counters["n_vortices"] = n;
}
BENCHMARK(BM_BuildAndSolve)->Args({4, 12})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildAndSolve)->Args({12, 248})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AssembleOnly(benchmark::State& state) {
  const auto config = Reference();
  auto wing = *config.airframe.wing;
  wing.lattice.chordwise = static_cast<int>(state.range(0));
  wing.lattice.spanwise = static_cast<int>(state.range(1));
  for (auto _ : state) {
    benchmark::DoNotOptimize(flow::AssembleWingPylonProblem(wing, config.airframe.pylons, nullptr, {}, 0.4).influence.data());
  }
}
BENCHMARK(BM_AssembleOnly)->Args({12, 248})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
