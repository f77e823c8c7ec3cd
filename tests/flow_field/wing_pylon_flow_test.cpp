// The wing-pylon field inside AirframeFlow: the qualitative checks of report 7.1.1 on the
// reference configuration (store Sc at 1/3 semispan under the left wing pylon, Mach 0.25,
// alpha 6 deg), report 5.1 (wing ignored for a store under the fuselage), symmetry, and the sum
// of the components.

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/config/config_reader.hpp"
#include "engine/flow/airframe_flow.hpp"

namespace storesep::flow {
namespace {

constexpr double kFt = 0.3048;
constexpr double kDeg = std::numbers::pi / 180.0;

config::Configuration Load(const std::string& name) {
  auto result = config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" / name);
  EXPECT_TRUE(result.configuration) << name;
  return *result.configuration;
}

AirframeFlowOptions OptionsFor(const config::Configuration& config, double mach, double alpha_rad) {
  AirframeFlowOptions options;
  options.mach = mach;
  options.alpha_rad = alpha_rad;
  options.released_store = config.release ? config.release->store : "";
  options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, options.released_store);
  return options;
}

/// The centreline of the attached store S1 (removed from the field), nose to base (report fig 14).
Vec3Batch StoreCenterline(int n) {
  Vec3Batch p(n);
  const double nose_xi = -26.7398 * kFt, length = 8.0 * kFt;
  for (int i = 0; i < n; ++i) p.Set(i, Vec3(nose_xi - length * i / (n - 1), -5.833 * kFt, 1.893 * kFt));
  return p;
}

struct Angles {
  Eigen::ArrayXd upwash_deg, sidewash_deg;
};

/// As `storesep survey flow` defines them: total flow angles relative to the fuselage axis.
Angles FlowAngles(const AirframeFlow& flow, const Vec3Batch& p, double alpha) {
  Vec3Batch u(p.size());
  AirframeFlow::Workspace workspace;
  flow.Velocity(p, u, workspace);
  const Eigen::ArrayXd streamwise = std::cos(alpha) - u.x;
  Angles a{Eigen::ArrayXd(p.size()), Eigen::ArrayXd(p.size())};
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    a.upwash_deg(i) = std::atan2(std::sin(alpha) - u.z(i), streamwise(i)) / kDeg;
    a.sidewash_deg(i) = std::atan2(u.y(i), streamwise(i)) / kDeg;
  }
  return a;
}

TEST(WingPylonFlow, Report711UpwashAndSidewashAlongTheAttachedStore) {
  const config::Configuration config = Load("single_sc_unfinned.json");
  const double alpha = 6.0 * kDeg;
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, OptionsFor(config, 0.25, alpha));
  ASSERT_TRUE(flow.Includes(FlowComponent::kWingVortices));
  ASSERT_TRUE(flow.Includes(FlowComponent::kWingThickness));
  ASSERT_TRUE(flow.Includes(FlowComponent::kPylonThickness));
  const Vec3Batch line = StoreCenterline(41);
  const Angles with = FlowAngles(flow, line, alpha);

  // Without the pylon: the same airframe, lattice and thickness re-solved with no pylon.
  geometry::AirframeDescription no_pylon = config.airframe;
  no_pylon.pylons.clear();
  for (auto& store : no_pylon.stores) store.carried_on.clear();
  const AirframeFlow flow_no_pylon = AirframeFlow::Build(no_pylon, OptionsFor(config, 0.25, alpha));
  EXPECT_FALSE(flow_no_pylon.Includes(FlowComponent::kPylonThickness));
  const Angles without = FlowAngles(flow_no_pylon, line, alpha);

  RecordProperty("upwash_mean_deg", std::to_string(with.upwash_deg.mean()));
  RecordProperty("upwash_min_max_deg", std::to_string(with.upwash_deg.minCoeff()) + " " + std::to_string(with.upwash_deg.maxCoeff()));
  RecordProperty("sidewash_min_max_deg", std::to_string(with.sidewash_deg.minCoeff()) + " " + std::to_string(with.sidewash_deg.maxCoeff()));
  RecordProperty("no_pylon_upwash_mean_deg", std::to_string(without.upwash_deg.mean()));
  RecordProperty("pylon_effect_max_deg", std::to_string((with.upwash_deg - without.upwash_deg).abs().maxCoeff()));

  // Report 7.1.1: the upwash is positive everywhere, a few degrees on average (about 3.5 deg on
  // the report's model), and the sidewash is outboard (-eta under the left wing) everywhere.
  // (The report gives no pylon thickness; configs/README.md explains how this bounds it.)
  EXPECT_GT(without.upwash_deg.minCoeff(), 0.0);
  EXPECT_GT(with.upwash_deg.minCoeff(), 0.0);
  for (const Angles* a : {&with, &without}) {
    EXPECT_GT(a->upwash_deg.mean(), 1.0);
    EXPECT_LT(a->upwash_deg.mean(), 8.0);
    EXPECT_LT(a->sidewash_deg.maxCoeff(), 0.0);
  }
  // Adding the pylon changes the upwash distribution visibly (a degree or more somewhere), and
  // not by a uniform shift: the change itself varies along the store.
  const Eigen::ArrayXd change = with.upwash_deg - without.upwash_deg;
  EXPECT_GT(change.abs().maxCoeff(), 0.5);
  EXPECT_GT(change.maxCoeff() - change.minCoeff(), 0.5);
}

TEST(WingPylonFlow, TotalIsTheSumOfAllComponentsIncludingTheWing) {
  const config::Configuration config = Load("single_sc_unfinned.json");
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, OptionsFor(config, 0.6, 4.0 * kDeg));
  Vec3Batch p = StoreCenterline(17);
  p.z += 0.7;  // below the carriage position
  Vec3Batch total(p.size()), sum(p.size()), part(p.size());
  AirframeFlow::Workspace workspace;
  flow.Velocity(p, total, workspace);
  for (FlowComponent component : kAllFlowComponents) {
    flow.ComponentVelocity(component, p, part, workspace);
    sum.x += part.x;
    sum.y += part.y;
    sum.z += part.z;
    EXPECT_EQ(FlowComponentFromName(FlowComponentName(component)), component);
  }
  EXPECT_LT((total.x - sum.x).abs().maxCoeff(), 1e-14);
  EXPECT_LT((total.z - sum.z).abs().maxCoeff(), 1e-14);
  flow.ComponentVelocity(FlowComponent::kWingVortices, p, part, workspace);
  EXPECT_GT(part.z.abs().maxCoeff(), 1e-3);  // the lifting lattice contributes
}

TEST(WingPylonFlow, WingIsIgnoredForAStoreUnderTheFuselage) {
  // Report 5.1: the same aircraft, with the released store treated as carried under the fuselage.
  const config::Configuration config = Load("single_sc_unfinned.json");
  AirframeFlowOptions options = OptionsFor(config, 0.4, 4.0 * kDeg);
  ASSERT_FALSE(options.store_under_fuselage);
  EXPECT_TRUE(AirframeFlow::Build(config.airframe, options).Includes(FlowComponent::kWingVortices));
  options.store_under_fuselage = true;
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, options);
  EXPECT_FALSE(flow.Includes(FlowComponent::kWingVortices));
  EXPECT_FALSE(flow.Includes(FlowComponent::kWingThickness));
  EXPECT_FALSE(flow.Includes(FlowComponent::kPylonThickness));  // its only pylon hangs from the wing
  EXPECT_TRUE(flow.Includes(FlowComponent::kBeskin));
  // The fuselage-mounted pylon of the MER configuration keeps its thickness.
  const config::Configuration mer = Load("mer_fuselage.json");
  const AirframeFlow mer_flow = AirframeFlow::Build(mer.airframe, OptionsFor(mer, 0.4, 4.0 * kDeg));
  EXPECT_TRUE(mer_flow.Includes(FlowComponent::kPylonThickness));
  EXPECT_FALSE(mer_flow.Includes(FlowComponent::kWingVortices));
}

TEST(WingPylonFlow, MirrorPointsSeeMirroredVelocitiesAndASharedSolutionIsReused) {
  const config::Configuration config = Load("single_sc_unfinned.json");
  const AirframeFlowOptions options = OptionsFor(config, 0.5, 5.0 * kDeg);
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, options);
  Vec3Batch left = StoreCenterline(9), right = left;
  left.z += 0.4;
  right.z = left.z;
  right.y = -left.y;
  Vec3Batch u_left(9), u_right(9);
  AirframeFlow::Workspace workspace;
  // Remove the asymmetry of the released store's absence by comparing the wing-pylon parts only.
  for (FlowComponent c : {FlowComponent::kWingVortices, FlowComponent::kWingThickness, FlowComponent::kPylonThickness}) {
    flow.ComponentVelocity(c, left, u_left, workspace);
    flow.ComponentVelocity(c, right, u_right, workspace);
    EXPECT_LT((u_left.x - u_right.x).abs().maxCoeff(), 1e-12);
    EXPECT_LT((u_left.y + u_right.y).abs().maxCoeff(), 1e-12);
    EXPECT_LT((u_left.z - u_right.z).abs().maxCoeff(), 1e-12);
    EXPECT_GT(u_left.x.abs().maxCoeff() + u_left.z.abs().maxCoeff(), 1e-5);
  }
  // A second flow at another alpha reusing the solution gives the same field as a fresh build.
  AirframeFlowOptions other = options;
  other.alpha_rad = 2.0 * kDeg;
  const AirframeFlow reused = AirframeFlow::Build(config.airframe, other, flow.WingPylon().Solution());
  const AirframeFlow fresh = AirframeFlow::Build(config.airframe, other);
  flow.ComponentVelocity(FlowComponent::kWingVortices, left, u_left, workspace);
  reused.Velocity(left, u_left, workspace);
  fresh.Velocity(left, u_right, workspace);
  EXPECT_LT((u_left.z - u_right.z).abs().maxCoeff(), 1e-15);
  other.mach = 0.6;
  EXPECT_THROW(AirframeFlow::Build(config.airframe, other, flow.WingPylon().Solution()), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::flow
