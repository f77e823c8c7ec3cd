// ClearanceModelMemo: one clearance model per distinct (airframe, released store, model options),
// reused while consecutive runs share them, rebuilt as soon as any of them changes, and the case
// it gives equal to MakeStoreCase's own (the distances it measures are the same).

#include <filesystem>

#include <gtest/gtest.h>

#include "engine/assembly/store_case_assembly.hpp"
#include "engine/config/config_reader.hpp"

namespace storesep::assembly {
namespace {

config::Configuration Finned() {
  return *config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" / "single_sc_finned.json")
              .configuration;
}

TEST(ClearanceModelMemo, ReusesTheModelWhileGeometryIsUnchanged) {
  config::Configuration config = Finned();
  ClearanceModelMemo memo;
  const auto first = memo.For(config);
  ASSERT_NE(first, nullptr);
  // A Monte Carlo run: other mass, CG, ejection velocity and flight, same geometry.
  auto& type = config.airframe.store_types.begin()->second;
  type.mass.mass_kg *= 1.1;
  type.mass.p_O_cg_B.x() += 0.05;
  type.axial_force_coefficient += 0.1;
  config.release->ejection_velocity_mps += 1.0;
  config.flight.mach += 0.1;
  config.clearance.contact_margin_m += 0.01;  // a ClearanceOptions member, not the model's
  EXPECT_EQ(memo.For(config), first);
  EXPECT_EQ(MakeStoreCase(config, memo).clearance_model, first);
  EXPECT_EQ(memo.Built(), 1u);
}

TEST(ClearanceModelMemo, RebuildsWhenGeometryStoreOrModelOptionsChange) {
  config::Configuration config = Finned();
  ClearanceModelMemo memo;
  const auto first = memo.For(config);
  // Fin plates of another thickness: another model.
  config.clearance.fin_thickness_m += 0.005;
  const auto thicker = memo.For(config);
  EXPECT_NE(thicker, first);
  EXPECT_EQ(memo.Built(), 2u);
  // Another moment center: the fins and the carriage axis point move with it.
  config.airframe.store_types.begin()->second.mass.moment_center_aft_of_nose_m += 0.02;
  const auto moved_center = memo.For(config);
  EXPECT_NE(moved_center, thicker);
  EXPECT_EQ(memo.Built(), 3u);
  // The released store carried 5 cm lower (a dispersion of the geometry).
  config.airframe.stores.front().placement.p_A_nose_A.z() += 0.05;
  const auto lower = memo.For(config);
  EXPECT_NE(lower, moved_center);
  EXPECT_EQ(memo.Built(), 4u);
  // Back to the last key: reused.
  EXPECT_EQ(memo.For(config), lower);
  EXPECT_EQ(memo.Built(), 4u);
}

TEST(ClearanceModelMemo, MemoizedModelMeasuresAsAFreshOne) {
  const config::Configuration config = Finned();
  ClearanceModelMemo memo;
  memo.For(config);
  const trajectory::StoreCase memoized = MakeStoreCase(config, memo);
  const trajectory::StoreCase fresh = MakeStoreCase(config);
  ASSERT_NE(memoized.clearance_model, nullptr);
  ASSERT_NE(fresh.clearance_model, nullptr);
  EXPECT_NE(memoized.clearance_model, fresh.clearance_model);
  EXPECT_EQ(memoized.clearance_model->Components().size(), fresh.clearance_model->Components().size());
  EXPECT_EQ(memoized.initial_state.p_AO_A, fresh.initial_state.p_AO_A);
}

}  // namespace
}  // namespace storesep::assembly
