// The velocity field seen by the store (report 5.1, eq 27-41) against kinematics worked by hand.

#include "engine/loads/store_flow.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/config/config_reader.hpp"
#include "engine/dynamics/attitude.hpp"

namespace storesep::loads {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs";

struct Fixture {
  config::Configuration config;
  geometry::BodyProfile profile;
  BodyStations stations;
  double moment_center_m;
};

Fixture Load(const std::string& name, const std::string& store) {
  auto loaded = config::LoadConfiguration(kConfigs / name);
  const config::Configuration& config = *loaded.configuration;
  const auto& type = config.airframe.store_types.at(config.airframe.FindStore(store)->type);
  geometry::BodyProfile profile(config.airframe.shapes.at(type.shape).profile);
  BodyStations stations = MakeBodyStations(profile, profile.Length(), 20);
  return {config, profile, stations, type.mass.moment_center_aft_of_nose_m};
}

flow::AirframeFlow FlowFor(const config::Configuration& config, const std::string& released) {
  flow::AirframeFlowOptions options;
  options.mach = config.flight.mach;
  options.alpha_rad = config.flight.alpha_rad;
  options.released_store = released;
  return flow::AirframeFlow::Build(config.airframe, options);
}

Vec3 AirVelocity(double speed, double alpha, const Vec3& store_velocity_A) {
  return -(speed * Vec3(std::cos(alpha), 0.0, std::sin(alpha)) + store_velocity_A);  // report eq 33
}

TEST(StoreFlow, AlignedStoreInUniformFlowSeesTheAngleOfAttackAsUpwash) {
  const Fixture f = Load("store_alone.json", "S1");
  const auto airframe = FlowFor(f.config, "S1");
  const StoreFlowSampler sampler(f.stations, f.moment_center_m, {Vec3(7.0, 0.3, 0.0), Vec3(7.0, 0.0, -0.3)});
  StoreKinematics kinematics;
  const double speed = 130.0, alpha = 0.07;
  kinematics.v_air_O_A = AirVelocity(speed, alpha, Vec3::Zero());
  StoreFlowWorkspace workspace;
  StoreVelocities v;
  sampler.Sample(airframe, speed, kinematics, true, workspace, v);
  EXPECT_DOUBLE_EQ(v.free_stream_speed_mps, speed);
  EXPECT_NEAR((v.axis.w_star - std::sin(alpha)).abs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(v.axis.v_star.abs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR((v.axis_u_star - std::cos(alpha)).abs().maxCoeff(), 0.0, 1e-15);  // U_s along +x_s (aft)
  EXPECT_NEAR((v.fin_w_star - std::sin(alpha)).abs().maxCoeff(), 0.0, 1e-15);
}

TEST(StoreFlow, AttitudeDropRateAndPitchRateEnterWithTheReportSigns) {
  const Fixture f = Load("store_alone.json", "S1");
  const auto airframe = FlowFor(f.config, "S1");
  const StoreFlowSampler sampler(f.stations, f.moment_center_m, {});
  StoreFlowWorkspace workspace;
  StoreVelocities v;
  const double speed = 130.0;

  // Nose up by theta in level flight: the store meets the air at +theta (upwash on the store).
  StoreKinematics pitched;
  const double theta = 0.1;
  pitched.R_AB = dynamics::RotationFromYawPitchRoll({0.0, theta, 0.0});
  pitched.v_air_O_A = AirVelocity(speed, 0.0, Vec3::Zero());
  sampler.Sample(airframe, speed, pitched, true, workspace, v);
  EXPECT_NEAR(v.axis.w_star(0), std::sin(theta), 1e-15);

  // Nose right by psi: the air comes from the store's left, so V_s* = +sin psi (towards +y_s).
  StoreKinematics yawed;
  const double psi = 0.05;
  yawed.R_AB = dynamics::RotationFromYawPitchRoll({psi, 0.0, 0.0});
  yawed.v_air_O_A = AirVelocity(speed, 0.0, Vec3::Zero());
  sampler.Sample(airframe, speed, yawed, true, workspace, v);
  EXPECT_NEAR(v.axis.v_star(0), std::sin(psi), 1e-15);

  // Falling at 3 m/s (zeta increasing): the relative wind comes from below, and V_s grows (eq 41).
  StoreKinematics falling;
  falling.v_air_O_A = AirVelocity(speed, 0.0, Vec3(0.0, 0.0, 3.0));
  sampler.Sample(airframe, speed, falling, true, workspace, v);
  EXPECT_NEAR(v.free_stream_speed_mps, std::hypot(speed, 3.0), 1e-12);
  EXPECT_NEAR(v.axis.w_star(0), 3.0 / std::hypot(speed, 3.0), 1e-15);

  // Pitch rate q > 0 (nose rising): points aft of the moment center move down and meet upwash
  // q (x_s - x_s,m) / V (eq 29, 40); off with damping disabled.
  StoreKinematics rotating;
  rotating.v_air_O_A = AirVelocity(speed, 0.0, Vec3::Zero());
  rotating.w_AB_B = Vec3(0.0, 0.4, -0.2);
  sampler.Sample(airframe, speed, rotating, true, workspace, v);
  for (Eigen::Index i = 0; i < f.stations.size(); ++i) {
    const double arm = f.stations.x_m(i) - f.moment_center_m;
    EXPECT_NEAR(v.axis.w_star(i), 0.4 * arm / speed, 1e-15);
    EXPECT_NEAR(v.axis.v_star(i), -0.2 * arm / speed, 1e-15);
  }
  sampler.Sample(airframe, speed, rotating, false, workspace, v);
  EXPECT_NEAR(v.axis.w_star.abs().maxCoeff(), 0.0, 1e-15);
}

TEST(StoreFlow, PerturbationIsTheAirframeFieldResolvedIntoStoreAxes) {
  const Fixture f = Load("ter_sc.json", "S1");
  const auto airframe = FlowFor(f.config, "S1");
  const StoreFlowSampler sampler(f.stations, f.moment_center_m, {Vec3(7.4, 0.5, 0.0)});
  const auto* store = f.config.airframe.FindStore("S1");
  StoreKinematics kinematics;
  kinematics.R_AB = dynamics::RotationFromYawPitchRoll({0.04, -0.08, 0.3});
  kinematics.p_AO_A = store->placement.AxisPoint_A(f.moment_center_m) + Vec3(0.0, 0.0, 0.5);
  const double speed = 136.0;
  kinematics.v_air_O_A = AirVelocity(speed, f.config.flight.alpha_rad, Vec3::Zero());
  StoreFlowWorkspace workspace;
  StoreVelocities with_field, without_field;
  sampler.Sample(airframe, speed, kinematics, true, workspace, with_field);
  const auto empty = FlowFor(Load("store_alone.json", "S1").config, "S1");
  sampler.Sample(empty, speed, kinematics, true, workspace, without_field);
  // Independent path: evaluate the AirframeFlow at the station points and resolve by hand.
  for (Eigen::Index i = 0; i < f.stations.size(); i += 5) {
    const Vec3 p_A = kinematics.p_AO_A + kinematics.R_AB * Vec3(f.moment_center_m - f.stations.x_m(i), 0.0, 0.0);
    Vec3Batch point(1), u(1);
    point.Set(0, p_A);
    flow::AirframeFlow::Workspace flow_workspace;
    airframe.Velocity(point, u, flow_workspace);
    const Vec3 u_B = kinematics.R_AB.transpose() * u(0) * speed;  // eq 37
    EXPECT_NEAR(with_field.axis.v_star(i) - without_field.axis.v_star(i), u_B.y() / speed, 1e-14);   // eq 38
    EXPECT_NEAR(with_field.axis.w_star(i) - without_field.axis.w_star(i), -u_B.z() / speed, 1e-14);  // eq 38
  }
  EXPECT_GT((with_field.axis.w_star - without_field.axis.w_star).abs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace storesep::loads
