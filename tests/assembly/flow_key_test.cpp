// Runs share an AirframeFlow exactly when the typed inputs of its build are equal: the released
// store's mass or fins do not matter, the smallest move of a carried store or another angle of
// attack does; the wing-pylon solution ignores alpha and the released store.

#include "engine/assembly/flow_key.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/config/config_reader.hpp"

namespace storesep::assembly {
namespace {

config::Configuration Bundled(const std::string& name) {
  const auto loaded = config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" / name);
  if (!loaded.configuration) throw std::runtime_error("cannot load " + name);
  return *loaded.configuration;
}

TEST(FlowKey, StoreMassAndFinsDoNotMatterTheAirframeAndFlightDo) {
  const config::Configuration base = Bundled("ter_sc.json");
  const FlowKey key = FlowKeyOf(base);
  EXPECT_EQ(FlowKeyOf(base), key);
  EXPECT_EQ(DigestOf(FlowKeyOf(base)), DigestOf(key));

  config::Configuration heavier = base;
  for (auto& [name, type] : heavier.airframe.store_types) type.mass.mass_kg *= 1.5;
  EXPECT_EQ(FlowKeyOf(heavier), key);

  config::Configuration moved = base;
  moved.airframe.stores.back().placement.p_A_nose_A.x() += 1e-12;  // far below any 64-bit hash's notice
  EXPECT_FALSE(FlowKeyOf(moved) == key);

  config::Configuration other_alpha = base;
  other_alpha.flight.alpha_rad += 0.01;
  EXPECT_FALSE(FlowKeyOf(other_alpha) == key);
  EXPECT_EQ(WingSolutionKeyOf(FlowKeyOf(other_alpha)), WingSolutionKeyOf(key));

  config::Configuration other_mach = base;
  other_mach.flight.mach += 0.01;
  EXPECT_FALSE(WingSolutionKeyOf(FlowKeyOf(other_mach)) == WingSolutionKeyOf(key));
}

TEST(FlowKey, TheReleasedStoreSelectsTheFlowButNotTheWingSolution) {
  config::Configuration base = Bundled("ter_sc.json");
  ASSERT_TRUE(base.release);
  ASSERT_GE(base.airframe.stores.size(), 2u);
  config::Configuration other_store = base;
  for (const auto& store : base.airframe.stores) {
    if (store.name != base.release->store) other_store.release->store = store.name;
  }
  ASSERT_NE(other_store.release->store, base.release->store);
  EXPECT_FALSE(FlowKeyOf(other_store) == FlowKeyOf(base));
  EXPECT_EQ(WingSolutionKeyOf(FlowKeyOf(other_store)), WingSolutionKeyOf(FlowKeyOf(base)));
}

TEST(FlowKey, SideslipAndRotationSelectTheFlowAndOnlyWhetherTheWingSolutionIsAntisymmetric) {
  const config::Configuration base = Bundled("ter_sc.json");
  const FlowKey key = FlowKeyOf(base);
  config::Configuration yawed = base;
  yawed.flight.sideslip_rad = 0.02;
  EXPECT_EQ(AirframeFlowOptionsFor(yawed).sideslip_rad, 0.02);
  EXPECT_FALSE(FlowKeyOf(yawed) == key);
  EXPECT_NE(DigestOf(FlowKeyOf(yawed)), DigestOf(key));
  // A symmetric flow's solution has no antisymmetric part, so it cannot serve a yawed flow; any
  // two yawed flows share one.
  EXPECT_FALSE(key.antisymmetric_lattice);
  EXPECT_FALSE(WingSolutionKeyOf(key).antisymmetric_lattice);
  EXPECT_TRUE(WingSolutionKeyOf(FlowKeyOf(yawed)).antisymmetric_lattice);
  EXPECT_FALSE(WingSolutionKeyOf(FlowKeyOf(yawed)) == WingSolutionKeyOf(key));
  config::Configuration yawed_more = yawed;
  yawed_more.flight.sideslip_rad = -0.05;
  EXPECT_EQ(WingSolutionKeyOf(FlowKeyOf(yawed_more)), WingSolutionKeyOf(FlowKeyOf(yawed)));

  FlowKey rotating = key;
  SetAircraftRotation(rotating.options, Vec3(0.0, 0.1, 0.0), Vec3(-25.0, 0.0, 1.0), base);
  EXPECT_GT(rotating.options.speed_mps, 0.0);
  EXPECT_FALSE(rotating == key);
  EXPECT_NE(DigestOf(rotating), DigestOf(key));
  EXPECT_EQ(WingSolutionKeyOf(rotating), WingSolutionKeyOf(key));  // a pitch rate is symmetric
  FlowKey rolling = key;
  SetAircraftRotation(rolling.options, Vec3(0.1, 0.0, 0.0), Vec3(-25.0, 0.0, 1.0), base);
  EXPECT_EQ(WingSolutionKeyOf(rolling), WingSolutionKeyOf(FlowKeyOf(yawed)));
  FlowKey yawing = key;
  SetAircraftRotation(yawing.options, Vec3(0.0, 0.0, 0.1), Vec3(-25.0, 0.0, 1.0), base);
  EXPECT_EQ(WingSolutionKeyOf(yawing), WingSolutionKeyOf(FlowKeyOf(yawed)));
  // A zero rotation leaves the key as it was, whatever the centre.
  FlowKey still = key;
  SetAircraftRotation(still.options, Vec3::Zero(), Vec3(-25.0, 0.0, 1.0), base);
  EXPECT_EQ(still, key);
}

}  // namespace
}  // namespace storesep::assembly
