// The study-wide cache of body source fits (engine/flow/body_source_fit_cache.hpp): a cached fit
// is bit for bit a fresh FitBodySources of the same key, the key separates Mach numbers and fit
// parameters, and flows built from one cache on two threads equal flows built without it, bit for
// bit (the sweep builds flows on a TBB pool, and `rerun` builds its one flow without a cache).

#include "engine/flow/body_source_fit_cache.hpp"

#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "engine/config/config_reader.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/flow/body_source_count.hpp"

namespace storesep::flow {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs";

config::Configuration Load(const std::string& name) {
  auto result = config::LoadConfiguration(kConfigs / name);
  EXPECT_TRUE(result.configuration) << name;
  return *result.configuration;
}

bool SameBits(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameFit(const BodySourceFit& cached, const BodySourceFit& fresh) {
  EXPECT_TRUE(SameBits(cached.Sources().Stations(), fresh.Sources().Stations()));
  EXPECT_TRUE(SameBits(cached.Sources().Strengths(), fresh.Sources().Strengths()));
  EXPECT_TRUE(SameBits(cached.Mach(), fresh.Mach()));
  EXPECT_EQ(cached.Report().source_count, fresh.Report().source_count);
  EXPECT_TRUE(SameBits(cached.Report().max_relative_surface_error, fresh.Report().max_relative_surface_error));
  EXPECT_TRUE(SameBits(cached.Report().condition_number, fresh.Report().condition_number));
  EXPECT_TRUE(cached.Params() == fresh.Params());
}

// A short cone-cylinder, cheap to fit, for the key and capacity tests.
geometry::BodyProfile SmallBody(double length_m) {
  geometry::BodyProfileSpec spec;
  spec.segments = {{geometry::ProfileSegment::Shape::kConical, 0.3, 0.0, 0.1, {}},
                   {geometry::ProfileSegment::Shape::kConical, length_m, 0.1, 0.1, {}},
                   {geometry::ProfileSegment::Shape::kConical, 0.3, 0.1, 0.0, {}}};
  return geometry::BodyProfile(spec);
}

TEST(BodySourceFitCache, ACachedFitIsBitForBitAFreshOneAndIsComputedOnce) {
  const auto config = Load("single_sc_finned.json");
  BodySourceFitCache cache;
  for (const auto& [name, shape] : config.airframe.shapes) {
    const geometry::BodyProfile profile(shape.profile);
    const SourceFitParams params = FitParamsFor(shape, AirframeFlowOptions{}.source_fit);
    const auto first = cache.Fit(profile, 0.6, params);
    const auto again = cache.Fit(geometry::BodyProfile(shape.profile), 0.6, params);  // another profile object, equal spec
    EXPECT_EQ(first, again) << name;  // served, not refitted
    ExpectSameFit(*first, FitBodySources(profile, 0.6, params));
  }
  EXPECT_EQ(cache.Computed(), config.airframe.shapes.size());
  EXPECT_EQ(cache.Hits(), config.airframe.shapes.size());
}

TEST(BodySourceFitCache, MachNumberAndFitParametersArePartOfTheKey) {
  BodySourceFitCache cache;
  const geometry::BodyProfile body = SmallBody(1.0);
  const auto at_04 = cache.Fit(body, 0.4, {});
  const auto at_06 = cache.Fit(body, 0.6, {});
  SourceFitParams finer;
  finer.spacing_fraction = 0.4;
  const auto finer_06 = cache.Fit(body, 0.6, finer);
  const auto longer_06 = cache.Fit(SmallBody(1.2), 0.6, {});
  EXPECT_EQ(cache.Computed(), 4u);
  EXPECT_EQ(cache.Hits(), 0u);
  ExpectSameFit(*at_04, FitBodySources(body, 0.4, {}));
  ExpectSameFit(*at_06, FitBodySources(body, 0.6, {}));
  ExpectSameFit(*finer_06, FitBodySources(body, 0.6, finer));
  ExpectSameFit(*longer_06, FitBodySources(SmallBody(1.2), 0.6, {}));
  // The stretch lengthens the body at Mach 0.6 (report eq 1): a different fit, not a stale one.
  EXPECT_GT(at_06->Sources().Stations().maxCoeff(), at_04->Sources().Stations().maxCoeff());
}

TEST(BodySourceFitCache, KeepsAtMostItsCapacityForgettingTheOldest) {
  BodySourceFitCache cache;
  const geometry::BodyProfile body = SmallBody(0.5);
  for (std::size_t k = 0; k <= BodySourceFitCache::kMaxEntries; ++k) cache.Fit(body, 0.001 * static_cast<double>(k), {});
  EXPECT_EQ(cache.Size(), BodySourceFitCache::kMaxEntries);
  cache.Fit(body, 0.001 * static_cast<double>(BodySourceFitCache::kMaxEntries), {});  // the newest: kept
  EXPECT_EQ(cache.Hits(), 1u);
  const auto refitted = cache.Fit(body, 0.0, {});  // the oldest: forgotten, fitted again, same bits
  EXPECT_EQ(cache.Hits(), 1u);
  ExpectSameFit(*refitted, FitBodySources(body, 0.0, {}));
}

// Velocity of every component at points around the carriage positions, bit for bit.
void ExpectSameFlow(const AirframeFlow& a, const AirframeFlow& b) {
  Vec3Batch p_A(64);
  for (int i = 0; i < 64; ++i) p_A.Set(i, Vec3(2.0 + 0.15 * i, -3.0 + 0.1 * i, 0.5 + 0.02 * i));
  Vec3Batch u_a(64), u_b(64);
  AirframeFlow::Workspace wa, wb;
  a.Velocity(p_A, u_a, wa);
  b.Velocity(p_A, u_b, wb);
  EXPECT_TRUE(SameBits(u_a.x, u_b.x) && SameBits(u_a.y, u_b.y) && SameBits(u_a.z, u_b.z));
  for (FlowComponent component : kAllFlowComponents) {
    a.ComponentVelocity(component, p_A, u_a, wa);
    b.ComponentVelocity(component, p_A, u_b, wb);
    EXPECT_TRUE(SameBits(u_a.x, u_b.x) && SameBits(u_a.y, u_b.y) && SameBits(u_a.z, u_b.z)) << FlowComponentName(component);
  }
  ASSERT_EQ(a.BodyFits().size(), b.BodyFits().size());
  for (std::size_t i = 0; i < a.BodyFits().size(); ++i) {
    EXPECT_TRUE(SameBits(a.BodyFits()[i].report.rms_normal_velocity, b.BodyFits()[i].report.rms_normal_velocity));
  }
}

TEST(BodySourceFitCache, FlowsBuiltFromOneCacheOnTwoThreadsEqualFlowsBuiltWithout) {
  // A TER under the wing (rack and carried stores sharing one shape) and a MER under the fuselage
  // (the Beskin term keeps the fuselage profile), two Mach numbers and two alphas each.
  for (const char* name : {"ter_sc.json", "mer_fuselage.json"}) {
    const auto config = Load(name);
    std::vector<AirframeFlowOptions> cases;
    for (double mach : {0.4, 0.6}) {
      for (double alpha_rad : {0.0, 0.07}) {
        AirframeFlowOptions options;
        options.mach = mach;
        options.alpha_rad = alpha_rad;
        options.released_store = config.release->store;
        options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, options.released_store);
        cases.push_back(options);
      }
    }
    BodySourceFitCache cache;
    std::vector<std::optional<AirframeFlow>> cached(cases.size());
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 2; ++t) {
      threads.emplace_back([&, t] {
        for (std::size_t i = t; i < cases.size(); i += 2) cached[i].emplace(AirframeFlow::Build(config.airframe, cases[i], nullptr, &cache));
      });
    }
    for (auto& thread : threads) thread.join();
    // The shapes Build fits: the fuselage's, the racks' and every store's (the released one too).
    std::set<std::string> fitted;
    if (config.airframe.fuselage) fitted.insert(config.airframe.fuselage->shape);
    for (const auto& rack : config.airframe.racks) fitted.insert(rack.shape);
    for (const auto& store : config.airframe.stores) fitted.insert(config.airframe.store_types.at(store.type).shape);
    const std::size_t shapes_fitted = fitted.size();
    // One fit per shape and Mach number (a race may compute one twice; only one is kept).
    EXPECT_EQ(cache.Size(), 2 * shapes_fitted) << name;
    EXPECT_EQ(cache.Computed() + cache.Hits(), cases.size() * shapes_fitted) << name;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      SCOPED_TRACE(std::string(name) + " case " + std::to_string(i));
      ExpectSameFlow(*cached[i], AirframeFlow::Build(config.airframe, cases[i]));
    }
  }
}

}  // namespace
}  // namespace storesep::flow
