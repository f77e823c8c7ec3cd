// Whole trajectories released from a manoeuvring aircraft (flight.load_factor, pitch_rate_deg_s,
// roll_rate_deg_s, rotation_center; engine/dynamics/DERIVATION.md "Manoeuvring aircraft"): a store
// without aerodynamics (density 1e-15) falls freely in the air-mass frame E, and its motion
// relative to the aircraft follows from the aircraft's prescribed path, written here independently:
// the circle of a steady pull-up in closed form, a constant acceleration without rotation, and an
// odeint integration in E of the rolling aircraft and the torque-free store.

#include <array>
#include <cmath>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/trajectory/simulate.hpp"
#include "engine/trajectory/store_aerodynamics.hpp"
#include "tests/trajectory/bundled_configs.hpp"
#include "tests/trajectory/simulated_run.hpp"

namespace storesep::trajectory {
namespace {

namespace odeint = boost::numeric::odeint;
using assembly::AirframeFlowOptionsFor;
using assembly::MakeStoreCase;
using nlohmann::json;
using testing::Bundled;
using testing::Parse;
using testing::Channel;
using testing::Simulate;
using testing::SimulatedRun;
constexpr double kG = units::kStandardGravity_mps2;
constexpr double kFt = 0.3048;
constexpr double kAlpha = 4.0 * M_PI / 180.0;  // store_alone.json

/// Store Sc alone (no airframe) in air so thin its loads vanish, with a CG off the moment center
/// (the transport terms then differ between O and C), released without ejection.
json Ballistic() {
  json document = Bundled("store_alone.json");
  document["flight"]["density"] = 1e-15;
  document["store_types"]["Sc"]["cg_offset"] = {{"x", 0.3}, {"y", 0.0}, {"z", 0.05}};
  document["stores"][0]["nose"] = {{"xi", -2.0}, {"eta", 6.0}, {"zeta", 1.0}};
  document["trajectory"]["relative_tolerance"] = 1e-11;
  document["trajectory"]["absolute_tolerance"] = 1e-12;
  document["trajectory"]["end_time_s"] = 1.5;
  document["trajectory"]["output_interval_s"] = 0.05;
  return document;
}


Vec3 CgDisplacement(const TrajectoryResult& r, std::size_t i) {
  return {Channel(r, "dxi_m")[i], Channel(r, "deta_m")[i], Channel(r, "dzeta_m")[i]};
}

Mat3 Attitude(const TrajectoryResult& r, std::size_t i) {
  constexpr double d = M_PI / 180.0;
  return dynamics::RotationFromYawPitchRoll(
      {Channel(r, "dpsi_deg")[i] * d, Channel(r, "dtheta_deg")[i] * d, Channel(r, "dphi_deg")[i] * d});
}

Vec3 CarriageCg(const StoreCase& c) { return c.carriage_state.p_AO_A + c.carriage_state.q_AB * c.mass.p_OC_B(); }

TEST(ManoeuvringRelease, WithoutAManoeuvreTheCaseIsTheUnacceleratedOne) {
  json document = Ballistic();
  const SimulatedRun plain = Simulate(document);
  EXPECT_TRUE(plain.store_case.flight.motion.IsUnaccelerated());
  EXPECT_DOUBLE_EQ(plain.store_case.flight.load_factor, 1.0);  // cos γ, level
  // n = cos γ given explicitly is the same flight (q_a defaults to g (n - cos γ)/V = 0).
  document["flight"]["flight_path_deg"] = 0.0;
  document["flight"]["load_factor"] = 1.0;
  const SimulatedRun explicit_n = Simulate(document);
  EXPECT_TRUE(explicit_n.store_case.flight.motion.IsUnaccelerated());
  ASSERT_EQ(plain.result.history.t_s.size(), explicit_n.result.history.t_s.size());
  for (const std::string name : {"dxi_m", "dzeta_m", "dtheta_deg"}) {
    EXPECT_EQ(Channel(plain.result, name), Channel(explicit_n.result, name)) << name;
  }
}

TEST(ManoeuvringRelease, LoadFactorWithoutPitchRateSeparatesAtHalfNGTSquaredAlongTheLiftAxis) {
  for (const double gamma_deg : {0.0, 20.0}) {
    json document = Ballistic();
    const double n = 2.5;
    document["flight"]["flight_path_deg"] = gamma_deg;
    document["flight"]["load_factor"] = n;
    document["flight"]["pitch_rate_deg_s"] = 0.0;  // given: used as is, no rotation center needed
    const SimulatedRun run = Simulate(document);
    ASSERT_EQ(run.result.status, TrajectoryStatus::kReachedEndTime) << run.result.message;
    const double gamma = gamma_deg * M_PI / 180.0, theta = kAlpha + gamma;
    // Lift axis l (up, normal to the path) and gravity in A; the aircraft accelerates at
    // (n - cos γ) g along l without rotating, so the store's relative acceleration is g_A - a_c.
    const Vec3 l(std::sin(kAlpha), 0.0, -std::cos(kAlpha));
    const Vec3 g_A = kG * Vec3(-std::sin(theta), 0.0, std::cos(theta));
    const Vec3 relative = g_A - (n - std::cos(gamma)) * kG * l;
    if (gamma_deg == 0.0) {
      EXPECT_LT((relative - (-n * kG * l)).norm(), 1e-12);  // ½ n g t² along -l
    }
    const auto& t = run.result.history.t_s;
    ASSERT_EQ(t.size(), 31u);
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_LT((CgDisplacement(run.result, i) - 0.5 * relative * t[i] * t[i]).norm(), 1e-8) << "t = " << t[i];
      EXPECT_LT(Eigen::Quaterniond(Attitude(run.result, i)).angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
    }
    EXPECT_NEAR(Channel(run.result, "dzeta_m").back(), 0.5 * relative.z() * 1.5 * 1.5, 1e-8);
    EXPECT_GT(Channel(run.result, "dzeta_m").back(), 0.5 * 2.0 * kG * std::cos(kAlpha + gamma) * 1.5 * 1.5);
  }
}

TEST(ManoeuvringRelease, SteadyPullUpSeparatesAsTheFreeFallSeenFromTheCircularPath) {
  json document = Ballistic();
  const double n = 3.0;
  document["flight"]["load_factor"] = n;  // q_a defaults to the steady g (n - 1) / V
  document["flight"]["rotation_center"] = {{"xi", -12.0}, {"zeta", -1.5}};
  const SimulatedRun run = Simulate(document);
  ASSERT_EQ(run.result.status, TrajectoryStatus::kReachedEndTime) << run.result.message;
  const StoreCase& c = run.store_case;
  const double V = c.flight.speed_mps;
  const double q = kG * (n - 1.0) / V;
  EXPECT_NEAR(c.flight.motion.w_EA_A_radps.y(), q, 1e-15);
  const Vec3 center = Vec3(-12.0, 0.0, -1.5) * kFt;
  const Vec3 w(0.0, q, 0.0);
  const Vec3 v0 = V * Vec3(std::cos(kAlpha), 0.0, std::sin(kAlpha));
  const Vec3 g_E = kG * Vec3(-std::sin(kAlpha), 0.0, std::cos(kAlpha));
  const Vec3 cg0 = CarriageCg(c);
  const Vec3 v_cg0 = v0 + w.cross(cg0 - center);  // the store moved with the aircraft at release
  const auto& t = run.result.history.t_s;
  double largest_offset = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = std::sin(q * t[i]), k = 1.0 - std::cos(q * t[i]);
    Mat3 circle;  // ∫0^t Ry(q τ) dτ
    circle << s / q, 0.0, k / q, 0.0, t[i], 0.0, -k / q, 0.0, s / q;
    const Vec3 center_E = center + circle * v0;
    const Vec3 cg_E = cg0 + v_cg0 * t[i] + 0.5 * g_E * t[i] * t[i];
    const Mat3 R_EA = Eigen::AngleAxisd(q * t[i], Vec3::UnitY()).toRotationMatrix();
    const Vec3 expected = center + R_EA.transpose() * (cg_E - center_E) - cg0;
    EXPECT_LT((CgDisplacement(run.result, i) - expected).norm(), 1e-7) << "t = " << t[i];
    // The torque-free store keeps turning at q_a about its principal y axis, as the aircraft does.
    EXPECT_LT(Eigen::Quaterniond(Attitude(run.result, i)).angularDistance(Eigen::Quaterniond::Identity()), 1e-8);
    largest_offset = std::max(largest_offset, (expected - 0.5 * -n * kG * Vec3(std::sin(kAlpha), 0.0, -std::cos(kAlpha)) * t[i] * t[i]).norm());
  }
  // The circle is not the straight-line ½ n g t² of the non-rotating case: transport and Coriolis
  // terms move the store by centimetres here.
  EXPECT_GT(largest_offset, 0.01);
}

// Rolling and pulling up: the aircraft (rotation center and attitude) and the store's attitude
// (torque-free Euler equations about its CG) integrated in E; the CG falls on its parabola.
TEST(ManoeuvringRelease, RollingAircraftMatchesAnIntegrationInTheAirMassFrame) {
  json document = Ballistic();
  document["flight"]["load_factor"] = 2.0;
  document["flight"]["roll_rate_deg_s"] = 90.0;
  document["flight"]["rotation_center"] = {{"xi", -10.0}, {"eta", 0.0}, {"zeta", -1.0}};
  document["release"]["ejection_velocity"] = 8.0;  // ft/s, normal to the store axis
  const SimulatedRun run = Simulate(document);
  ASSERT_EQ(run.result.status, TrajectoryStatus::kReachedEndTime) << run.result.message;
  const StoreCase& c = run.store_case;
  const double V = c.flight.speed_mps;
  const Vec3 v0 = V * Vec3(std::cos(kAlpha), 0.0, std::sin(kAlpha));
  // Roll about the flight path (the stability x axis), pitch about η.
  const Vec3 w = 90.0 * M_PI / 180.0 * v0 / V + Vec3(0.0, kG * (2.0 - 1.0) / V, 0.0);
  const Vec3 center = Vec3(-10.0, 0.0, -1.0) * kFt;
  const Vec3 a_c = w.cross(v0);  // steady: the velocity stays fixed in A
  const Vec3 g_E = kG * Vec3(-std::sin(kAlpha), 0.0, std::cos(kAlpha));
  const Mat3 J = c.mass.I_C_B();
  const Vec3 c_B = c.mass.p_OC_B();
  const dynamics::RigidBodyState& s0 = c.initial_state;
  const Mat3 R0 = s0.q_AB.toRotationMatrix();
  const Vec3 w_EB0 = s0.w_AB_B + R0.transpose() * w;
  const Vec3 cg0 = s0.p_AO_A + R0 * c_B;
  const Vec3 v_cg0 = v0 + w.cross(cg0 - center) + s0.v_AO_A + R0 * s0.w_AB_B.cross(c_B);

  // [p_c (3), v_c (3), q_EA (4), q_EB (4), w_EB_B (3)] in E.
  using State = std::array<double, 17>;
  State x{};
  for (int i = 0; i < 3; ++i) x[i] = center(i), x[3 + i] = v0(i), x[14 + i] = w_EB0(i);
  x[6] = 1.0;
  x[10] = s0.q_AB.w(), x[11] = s0.q_AB.x(), x[12] = s0.q_AB.y(), x[13] = s0.q_AB.z();
  const auto quaternion = [](const State& s, int at) {
    return Eigen::Quaterniond(s[at], s[at + 1], s[at + 2], s[at + 3]).normalized();
  };
  const auto rhs = [&](const State& s, State& d, double) {
    const Eigen::Quaterniond q_EA = quaternion(s, 6), q_EB = quaternion(s, 10);
    const Vec3 w_EB(s[14], s[15], s[16]);
    const Vec3 a = q_EA * a_c;
    const Eigen::Quaterniond qa = q_EA * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
    const Eigen::Quaterniond qb = q_EB * Eigen::Quaterniond(0.0, w_EB.x(), w_EB.y(), w_EB.z());
    const Vec3 w_dot = J.ldlt().solve(-w_EB.cross(J * w_EB));
    for (int i = 0; i < 3; ++i) d[i] = s[3 + i], d[3 + i] = a(i), d[14 + i] = w_dot(i);
    d[6] = 0.5 * qa.w(), d[7] = 0.5 * qa.x(), d[8] = 0.5 * qa.y(), d[9] = 0.5 * qa.z();
    d[10] = 0.5 * qb.w(), d[11] = 0.5 * qb.x(), d[12] = 0.5 * qb.y(), d[13] = 0.5 * qb.z();
  };
  const std::vector<double>& t = run.result.history.t_s;
  std::vector<State> states;
  auto stepper = odeint::make_dense_output(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
  odeint::integrate_times(stepper, rhs, x, t.begin(), t.end(), 1e-3, [&](const State& s, double) { states.push_back(s); });
  ASSERT_EQ(states.size(), t.size());
  double largest_turn = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const State& s = states[i];
    const Eigen::Quaterniond q_EA = quaternion(s, 6), q_EB = quaternion(s, 10);
    const Vec3 center_E(s[0], s[1], s[2]);
    const Vec3 cg_E = cg0 + v_cg0 * t[i] + 0.5 * g_E * t[i] * t[i];
    const Vec3 expected = center + q_EA.conjugate() * (cg_E - center_E) - CarriageCg(c);
    EXPECT_LT((CgDisplacement(run.result, i) - expected).norm(), 1e-7) << "t = " << t[i];
    const Eigen::Quaterniond q_AB = q_EA.conjugate() * q_EB;
    EXPECT_LT(Eigen::Quaterniond(Attitude(run.result, i)).angularDistance(q_AB), 1e-7) << "t = " << t[i];
    // The air-mass frame channels: the CG's parabola and the attitude integrated in E directly.
    const Vec3 dp_E(Channel(run.result, "dxi_E_m")[i], Channel(run.result, "deta_E_m")[i], Channel(run.result, "dzeta_E_m")[i]);
    EXPECT_LT((dp_E - (cg_E - CarriageCg(c))).norm(), 1e-7) << "t = " << t[i];
    constexpr double d = M_PI / 180.0;
    const Mat3 R_EB = dynamics::RotationFromYawPitchRoll({Channel(run.result, "dpsi_E_deg")[i] * d,
                                                          Channel(run.result, "dtheta_E_deg")[i] * d,
                                                          Channel(run.result, "dphi_E_deg")[i] * d});
    EXPECT_LT(Eigen::Quaterniond(R_EB).angularDistance(q_EB), 1e-7) << "t = " << t[i];
    largest_turn = std::max(largest_turn, q_AB.angularDistance(s0.q_AB));
  }
  // The store's CG is off its x axis (J_C has an xz product), so rolling with the aircraft it does
  // not stay aligned with the rack: the comparison covers the rotational equations.
  EXPECT_GT(largest_turn, 1e-3);
}

TEST(ManoeuvringRelease, StoreLoadsSeeTheRotatingOnsetFlowAsTheDampingOfAStoreTurningWithIt) {
  // The air at a point P of a store at rest in a rotating aircraft frame is -(v_c + w × (P - c)):
  // the same as the air past a store moving at w × (O - c) and turning at w relative to a
  // non-rotating aircraft, whose loads come through the report's damping terms (eq 29, and the
  // empennage's p l_R / V). A finned store, loads only (no integration).
  json rotating = Bundled("single_sc_finned.json");
  rotating["flight"]["pitch_rate_deg_s"] = 12.0;
  rotating["flight"]["roll_rate_deg_s"] = -40.0;
  rotating["flight"]["rotation_center"] = {{"xi", -20.0}, {"zeta", 0.5}};
  const config::Configuration config_rotating = Parse(rotating);
  json still = Bundled("single_sc_finned.json");
  const config::Configuration config_still = Parse(still);
  // One airframe field for both: this pins the store-side onset term only (the rates' effect on
  // the lattice solution belongs to the AirframeFlow).
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config_still.airframe, AirframeFlowOptionsFor(config_still));
  const StoreCase case_rotating = MakeStoreCase(config_rotating);
  const StoreCase case_still = MakeStoreCase(config_still);
  ASSERT_TRUE(case_rotating.empennage.has_value());
  const Vec3 w = case_rotating.flight.motion.w_EA_A_radps;
  ASSERT_GT(w.norm(), 0.1);
  const Vec3 center = case_rotating.flight.motion.p_A_center_A_m;

  dynamics::RigidBodyState at_rest = case_rotating.initial_state;
  at_rest.v_AO_A = Vec3::Zero();
  at_rest.w_AB_B = Vec3::Zero();
  at_rest.p_AO_A += Vec3(0.0, 0.0, 1.0);  // below the rack, in the airframe's field
  dynamics::RigidBodyState turning = at_rest;
  turning.v_AO_A = w.cross(at_rest.p_AO_A - center);
  turning.w_AB_B = at_rest.q_AB.conjugate() * w;

  AerodynamicsWorkspace workspace;
  const AerodynamicLoads a = StoreAerodynamics(case_rotating).Evaluate(airframe, at_rest, workspace, 0.0);
  const AerodynamicLoads b = StoreAerodynamics(case_still).Evaluate(airframe, turning, workspace, 0.0);
  const AerodynamicLoads none = StoreAerodynamics(case_still).Evaluate(airframe, at_rest, workspace, 0.0);
  EXPECT_NEAR(a.free_stream_speed_mps, b.free_stream_speed_mps, 1e-9);
  const double scale = b.loads_B.f_B.norm() + b.loads_B.m_O_B.norm();
  EXPECT_LT((a.loads_B.f_B - b.loads_B.f_B).norm(), 1e-9 * scale);
  EXPECT_LT((a.loads_B.m_O_B - b.loads_B.m_O_B).norm(), 1e-9 * scale);
  // And the rotation matters: the same store in the still aircraft carries other loads.
  EXPECT_GT((a.loads_B.m_O_B - none.loads_B.m_O_B).norm(), 1e-3 * scale);
  EXPECT_GT(std::abs(a.total.roll - none.total.roll), 1e-4);
}

}  // namespace
}  // namespace storesep::trajectory
