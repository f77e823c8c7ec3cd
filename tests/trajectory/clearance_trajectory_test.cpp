// Clearance along whole trajectories on the reference configuration (store Sc with fins under the
// left wing pylon): a store thrown up into its pylon collides with it at the ballistic time; a
// normal release clears, its minimum distance at the start; the history carries the miss
// distance and the nearest component.

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/common/units.hpp"
#include "engine/geometry/wing_geometry.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/config/json_file.hpp"
#include "tests/trajectory/bundled_configs.hpp"
#include "engine/trajectory/simulate.hpp"
#include "engine/trajectory/trajectory_clearance.hpp"

namespace storesep::trajectory {
namespace {

using assembly::AirframeFlowOptionsFor;
using assembly::MakeStoreCase;
using nlohmann::json;
using testing::kConfigs;
constexpr double kFoot = units::kMetresPerFoot;

using testing::Bundled;
using testing::Parse;

/// Gap between the pylon's tip and the released store's top at carriage (the configs round the
/// store's position to 1e-3 ft; the pylon tip follows from the wing thickness).
double CarriageGapToPylonTip(const config::Configuration& config) {
  const auto& airframe = config.airframe;
  const geometry::PylonOutline pylon = geometry::MakePylonOutline(airframe.pylons.at(0), &*airframe.wing, 0.0);
  const auto& store = airframe.stores.at(0);
  const double radius = geometry::BodyProfile(airframe.shapes.at(airframe.store_types.at(store.type).shape).profile).MaxRadius();
  return (store.placement.p_A_nose_A.z() - radius) - pylon.tip_zeta_m;
}

TrajectoryResult Fly(const config::Configuration& config, StoreCase store_case) {
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, AirframeFlowOptionsFor(config));
  TrajectoryWorkspace workspace;
  return SimulateTrajectory(airframe, store_case, workspace);
}

TEST(ClearanceTrajectory, StoreThrownUpIntoItsPylonCollidesAtTheBallisticTime) {
  // In near vacuum and level flight the store moves ballistically: thrown up at 3 m/s from one
  // radius (0.625 ft) below carriage, its top reaches the pylon tip (flat, at the carriage
  // position of the store's top) when 3 t - g t^2 / 2 = 0.625 ft.
  json document = Bundled("single_sc_finned.json");
  document["flight"]["density"] = 1e-15;
  document["flight"]["alpha_deg"] = 0.0;
  const config::Configuration config = Parse(document);
  StoreCase store_case = MakeStoreCase(config);
  const double up = 3.0;
  store_case.initial_state.v_AO_A = -up * store_case.ejector_direction_A;
  const TrajectoryResult r = Fly(config, store_case);
  ASSERT_EQ(r.status, TrajectoryStatus::kCollision) << r.message;
  ASSERT_TRUE(r.clearance.collision);
  EXPECT_EQ(r.clearance.collision_component, "P1");
  const double g = units::kStandardGravity_mps2, gap = CarriageGapToPylonTip(config) + 0.625 * kFoot;
  const double t_contact = (up - std::sqrt(up * up - 2.0 * g * gap)) / g;
  EXPECT_NEAR(r.clearance.collision_t_s, t_contact, 1e-6);
  EXPECT_NEAR(r.t_end_s, t_contact, 1e-6);
  EXPECT_NE(r.message.find("P1"), std::string::npos);
  EXPECT_FALSE(r.clearance.verdict.safe);
  EXPECT_EQ(r.clearance.verdict.first_failed, "no_collision");
  // The history and the minima stop at the contact: the pylon's minimum is the contact itself.
  EXPECT_LE(r.history.t_s.back(), t_contact);
  EXPECT_EQ(r.clearance.nearest_component, "P1");
  EXPECT_NEAR(r.clearance.min_distance_m, 0.0, 1e-9);
  EXPECT_NEAR(r.clearance.t_min_s, t_contact, 1e-6);
  for (const auto& component : r.clearance.components) EXPECT_LE(component.t_s, r.clearance.collision_t_s) << component.name;
}

TEST(ClearanceTrajectory, NormalReleaseClearsWithItsMinimumAtTheStart) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  const TrajectoryResult r = Fly(config, MakeStoreCase(config));
  ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
  const ClearanceSummary& c = r.clearance;
  ASSERT_TRUE(c.evaluated);
  EXPECT_FALSE(c.collision);
  // At release the upper fin's tip is level with the pylon tip and 0.25 ft aft of its trailing
  // edge (fins end at the store's base, the pylon's trailing edge is 7.0 ft aft of the store's
  // nose): the nearest pair, and the store only moves away from there.
  EXPECT_EQ(c.nearest_component, "P1");
  EXPECT_LT(c.t_min_s, 0.01);
  const double fin_half_thickness = 0.5 * 0.02 * kFoot;
  EXPECT_NEAR(c.min_distance_m, 0.25 * kFoot - fin_half_thickness, 0.01 * kFoot);
  EXPECT_GT(c.min_distance_m, 0.0);
  // Every component of the airframe appears; the fuselage and the image pylon are far.
  ASSERT_EQ(c.components.size(), 4u);  // fuselage, wing, P1, P1_image
  for (const auto& component : c.components) {
    EXPECT_GE(component.min_distance_m, c.min_distance_m) << component.name;
  }
  // History: the miss distance grows from the start and names P1 first.
  const Channel* miss = r.history.Find("miss_distance_m");
  const Channel* nearest = r.history.Find("nearest_component");
  ASSERT_TRUE(miss && nearest);
  EXPECT_NEAR(miss->values.front(), c.min_distance_m, 1e-9);
  EXPECT_GT(miss->values.back(), 1.0);
  EXPECT_EQ(c.components.at(static_cast<std::size_t>(nearest->values.front())).name, "P1");
  // The bundled criteria (1 inch miss, 2 ft below by 0.5 s, attitude and rate limits) hold.
  EXPECT_TRUE(c.verdict.safe) << c.verdict.first_failed;
  EXPECT_EQ(c.verdict.outcomes.size(), 6u);
}

/// Store Sc without fins in near vacuum, level flight: a ballistic body under its pylon.
json BallisticUnfinned() {
  json document = Bundled("single_sc_unfinned.json");
  document["flight"]["density"] = 1e-15;
  document["flight"]["alpha_deg"] = 0.0;
  return document;
}

TEST(ClearanceTrajectory, MinimumBetweenStepsDoesNotDependOnTheOutputInterval) {
  // Thrown up at 1.5 m/s from one radius below carriage, the store's top stops short of the flat
  // pylon tip at the apex, t = v/g, with the gap 0.625 ft - v^2/(2 g): an interior minimum that
  // no output time needs to hit.
  const double up = 1.5, g = units::kStandardGravity_mps2;
  const double gap = CarriageGapToPylonTip(Parse(BallisticUnfinned())) + 0.625 * kFoot;
  const double t_apex = up / g, d_apex = gap - up * up / (2.0 * g);
  for (double interval : {0.01, 0.037, 0.25}) {
    json document = BallisticUnfinned();
    document["trajectory"]["output_interval_s"] = interval;
    document["trajectory"]["end_time_s"] = 0.5;
    const config::Configuration config = Parse(document);
    StoreCase store_case = MakeStoreCase(config);
    store_case.initial_state.v_AO_A = -up * store_case.ejector_direction_A;
    const TrajectoryResult r = Fly(config, store_case);
    ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
    EXPECT_EQ(r.clearance.nearest_component, "P1");
    EXPECT_NEAR(r.clearance.min_distance_m, d_apex, 1e-6) << "output interval " << interval;
    EXPECT_NEAR(r.clearance.t_min_s, t_apex, 1e-4) << "output interval " << interval;
  }
}

TEST(ClearanceTrajectory, CarryingPylonIsExcludedDuringTheEjectorStroke) {
  // Released from carriage itself (no initial drop): the store's top touches its pylon's tip at
  // t = 0. Two ejector feet push it clear over a 0.3 ft stroke; the pylon counts after that.
  json document = BallisticUnfinned();
  document["release"]["initial_drop"] = 0.0;
  document["release"]["ejection_velocity"] = 0.0;
  document["release"]["ejectors"] = json::parse(R"([
      {"x_aft_of_nose": 3.0, "stroke": 0.3, "force": 2000.0},
      {"x_aft_of_nose": 5.0, "stroke": 0.3, "force": 2000.0}])");
  document["trajectory"]["end_time_s"] = 0.3;
  {
    const config::Configuration config = Parse(document);
    const TrajectoryResult r = Fly(config, MakeStoreCase(config));
    ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
    ASSERT_TRUE(r.end_of_stroke.reached);
    const auto& pylon = r.clearance.components.at(2);
    ASSERT_EQ(pylon.name, "P1");
    EXPECT_TRUE(pylon.evaluated);
    // First counted at the end of the stroke, when the top is the stroke below the tip.
    EXPECT_NEAR(pylon.t_s, r.end_of_stroke.t_s, 1e-12);
    EXPECT_NEAR(pylon.min_distance_m, CarriageGapToPylonTip(config) + 0.3 * kFoot, 1e-6);
  }
  {
    // The travel rule: the pylon counts once the store has moved 0.1 ft.
    document["clearance"] = json::parse(R"({"stroke_exclusion": {"rule": "travel", "travel": 0.1}})");
    const config::Configuration config = Parse(document);
    const TrajectoryResult r = Fly(config, MakeStoreCase(config));
    ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
    EXPECT_NEAR(r.clearance.components.at(2).min_distance_m, CarriageGapToPylonTip(config) + 0.1 * kFoot, 1e-6);
    EXPECT_LT(r.clearance.components.at(2).t_s, r.end_of_stroke.t_s);
  }
  {
    // Without the exclusion the store is in contact with its pylon at release.
    document["clearance"] = json::parse(R"({"stroke_exclusion": {"rule": "none"}})");
    const config::Configuration config = Parse(document);
    const TrajectoryResult r = Fly(config, MakeStoreCase(config));
    ASSERT_EQ(r.status, TrajectoryStatus::kCollision);
    EXPECT_EQ(r.clearance.collision_component, "P1");
    EXPECT_EQ(r.clearance.collision_t_s, 0.0);
  }
}

TEST(ClearanceTrajectory, TerNeighboursAreBodiesOfRevolutionAndTheRackCarries) {
  // At carriage the bottom store S1 and the inboard store S2 (same shape, parallel axes, noses at
  // the same station) are two cylinders side by side: their gap is the axis distance less two
  // radii.
  const config::Configuration config = Parse(Bundled("ter_sc.json"));
  const StoreCase store_case = MakeStoreCase(config);
  const auto& model = *store_case.clearance_model;
  const auto& stores = config.airframe.stores;
  const double axis_distance = (stores.at(0).placement.p_A_nose_A - stores.at(1).placement.p_A_nose_A).norm();
  const double radius = 0.625 * kFoot;
  const std::size_t s2 = model.Find("S2");
  ASSERT_LT(s2, model.Components().size());
  const double d = model.Store().DistanceTo(*model.Components()[s2].surface, PoseOf(store_case.carriage_state)).signed_distance_m;
  EXPECT_NEAR(d, axis_distance - 2.0 * radius, 1e-9);
  EXPECT_NEAR(d, 0.0979 * kFoot, 0.0005 * kFoot);  // configs/README.md: 1.348 ft between centres
  // The ejector stroke exclusion applies to the rack and to the pylon it hangs from.
  std::vector<std::string> carrying;
  for (std::size_t c : model.CarryingComponents()) carrying.push_back(model.Components()[c].name);
  EXPECT_EQ(carrying, (std::vector<std::string>{"TER1", "P1"}));
}

}  // namespace
}  // namespace storesep::trajectory
