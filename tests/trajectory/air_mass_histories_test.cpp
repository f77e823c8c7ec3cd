// History channels in the air-mass frame E (inertial, the undisturbed air at rest in it; origin and
// axes those of the aircraft frame A at release) and the store's free-stream angles (total angle
// of attack, aerodynamic roll). A store without aerodynamics (density 1e-15) falls freely in E
// whatever the aircraft does, which gives closed forms independent of the trajectory's
// aircraft-frame equations; the angles are checked on stores placed by hand.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/assembly/store_case_assembly.hpp"
#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/trajectory/history_recorder.hpp"
#include "engine/trajectory/simulate.hpp"
#include "tests/trajectory/bundled_configs.hpp"
#include "tests/trajectory/simulated_run.hpp"

namespace storesep::trajectory {
namespace {

using nlohmann::json;
using testing::Bundled;
using testing::Channel;
using testing::Parse;
using testing::Simulate;
using testing::SimulatedRun;
constexpr double kG = units::kStandardGravity_mps2;
constexpr double kFt = 0.3048;
constexpr double kDeg = M_PI / 180.0;
constexpr double kAlpha = 4.0 * kDeg;  // store_alone.json

/// Store Sc alone in air so thin its loads vanish, its CG off the moment center (so the CG's and
/// O's motions differ), ejected at 8 ft/s with a nose-down pitch rate.
json Ballistic() {
  json document = Bundled("store_alone.json");
  document["flight"]["density"] = 1e-15;
  document["store_types"]["Sc"]["cg_offset"] = {{"x", 0.3}, {"y", 0.0}, {"z", 0.05}};
  document["stores"][0]["nose"] = {{"xi", -2.0}, {"eta", 6.0}, {"zeta", 1.0}};
  document["release"]["ejection_velocity"] = 8.0;
  document["release"]["ejection_pitch_rate_deg_s"] = -20.0;
  document["trajectory"]["relative_tolerance"] = 1e-11;
  document["trajectory"]["absolute_tolerance"] = 1e-12;
  document["trajectory"]["end_time_s"] = 1.5;
  document["trajectory"]["output_interval_s"] = 0.05;
  return document;
}

Vec3 Triple(const TrajectoryResult& r, const std::string& x, const std::string& y, const std::string& z, std::size_t i) {
  return {Channel(r, x)[i], Channel(r, y)[i], Channel(r, z)[i]};
}

Mat3 Attitude(const TrajectoryResult& r, const char* suffix, std::size_t i) {
  const std::string s(suffix);
  return dynamics::RotationFromYawPitchRoll({Channel(r, "dpsi" + s)[i] * kDeg, Channel(r, "dtheta" + s)[i] * kDeg,
                                             Channel(r, "dphi" + s)[i] * kDeg});
}

/// The CG's position and velocity in E at release (A and E coincide then): where the store is,
/// and the aircraft's velocity at that point plus the store's own (ejection and w × c).
struct CgAtRelease {
  Vec3 p_m, v_mps;
};
CgAtRelease ReleaseCg(const StoreCase& c, const Vec3& v_aircraft_point_A) {
  const dynamics::RigidBodyState& s = c.initial_state;
  const Mat3 R = s.q_AB.toRotationMatrix();
  return {s.p_AO_A + R * c.mass.p_OC_B(), v_aircraft_point_A + s.v_AO_A + R * s.w_AB_B.cross(c.mass.p_OC_B())};
}

Vec3 CarriageCg(const StoreCase& c) { return c.carriage_state.p_AO_A + c.carriage_state.q_AB * c.mass.p_OC_B(); }

TEST(AirMassHistories, LevelFlightFreeFallIsTheParabolaInTheAirMassAndTheAircraftMovesAtV) {
  const SimulatedRun run = Simulate(Ballistic());
  ASSERT_EQ(run.result.status, TrajectoryStatus::kReachedEndTime) << run.result.message;
  const StoreCase& c = run.store_case;
  const double V = c.flight.speed_mps;
  // Level flight at α = 4°: A moves through the air at V (cos α, 0, sin α) without turning, and E
  // has A's release axes, so gravity in E is g (-sin α, 0, cos α) (report eq 66 at γ = 0).
  const Vec3 v_aircraft = V * Vec3(std::cos(kAlpha), 0.0, std::sin(kAlpha));
  const Vec3 g_E = kG * Vec3(-std::sin(kAlpha), 0.0, std::cos(kAlpha));
  const CgAtRelease cg0 = ReleaseCg(c, v_aircraft);
  const Vec3 cg_carriage = CarriageCg(c);
  const auto& t = run.result.history.t_s;
  ASSERT_EQ(t.size(), 31u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3 expected = cg0.p_m + cg0.v_mps * t[i] + 0.5 * g_E * t[i] * t[i] - cg_carriage;
    EXPECT_LT((Triple(run.result, "dxi_E_m", "deta_E_m", "dzeta_E_m", i) - expected).norm(), 1e-8) << "t = " << t[i];
    EXPECT_LT((Triple(run.result, "vxi_E_mps", "veta_E_mps", "vzeta_E_mps", i) - (cg0.v_mps + g_E * t[i])).norm(), 1e-8)
        << "t = " << t[i];
    // The A-frame displacement is the E one less the aircraft's own travel V t.
    EXPECT_LT((Triple(run.result, "dxi_m", "deta_m", "dzeta_m", i) - (expected - v_aircraft * t[i])).norm(), 1e-8);
    // A does not turn: the attitudes agree (the store itself pitches at its ejection rate).
    EXPECT_LT(Eigen::Quaterniond(Attitude(run.result, "_E_deg", i))
                  .angularDistance(Eigen::Quaterniond(Attitude(run.result, "_deg", i))),
              1e-12);
  }
  EXPECT_GT(Channel(run.result, "dxi_E_m").back(), 0.99 * V * 1.5);  // ~200 m: it moves with the aircraft
  EXPECT_GT(std::abs(Channel(run.result, "dtheta_E_deg").back()), 20.0);  // -20 deg/s for 1.5 s, nearly

  // Total angle of attack: the store starts at zero incidence in A, pitching nose down at 20°/s,
  // its CG's path steepening under gravity; at the end the velocity in body axes follows from the
  // closed-form velocity and the recorded attitude.
  const std::size_t last = t.size() - 1;
  const Vec3 v_B = Attitude(run.result, "_E_deg", last).transpose() * (cg0.v_mps + g_E * t[last]);
  EXPECT_NEAR(Channel(run.result, "alpha_total_deg")[last],
              std::atan2(std::hypot(v_B.y(), v_B.z()), v_B.x()) / kDeg, 1e-7);
  // At release: the aircraft's 4° plus the ejection's 8 ft/s down, the store level in A.
  const double alpha0 = std::atan2(cg0.v_mps.z(), cg0.v_mps.x());
  EXPECT_NEAR(Channel(run.result, "alpha_total_deg")[0], alpha0 / kDeg, 1e-10);
  EXPECT_GT(alpha0, kAlpha + 8.0 * kFt / V * 0.99);
  EXPECT_NEAR(Channel(run.result, "phi_aero_deg")[0], 0.0, 1e-9);  // in the plane of symmetry
  // At the end the nose is ~30° below the aircraft's axis and the path ~11° below it: the air
  // comes from above the store.
  EXPECT_GT(Channel(run.result, "alpha_total_deg")[last], 15.0);
  EXPECT_GT(std::abs(Channel(run.result, "phi_aero_deg")[last]), 178.0);
}

// A steady pull-up from a 10° dive at n = 3 about a rotation center: A turns at
// q_a = g (n - cos γ)/V about η, and the rotation center flies a circle of radius V/q_a =
// V² / (g (n - cos γ)) in E. The store still falls on its parabola in E; seen from the turning A,
// that parabola is the A-frame history. Both views are checked, each against closed forms.
TEST(AirMassHistories, SteadyPullUpAirMassHistoryIsTheAircraftFrameOneCarriedAlongTheCircle) {
  json document = Ballistic();
  const double n = 3.0, gamma = -10.0 * kDeg;
  document["flight"]["flight_path_deg"] = -10.0;
  document["flight"]["load_factor"] = n;
  document["flight"]["rotation_center"] = {{"xi", -12.0}, {"zeta", -1.5}};
  const SimulatedRun run = Simulate(document);
  ASSERT_EQ(run.result.status, TrajectoryStatus::kReachedEndTime) << run.result.message;
  const StoreCase& c = run.store_case;
  const double V = c.flight.speed_mps;
  const double q = kG * (n - std::cos(gamma)) / V;
  const Vec3 center = Vec3(-12.0, 0.0, -1.5) * kFt;
  const Vec3 w(0.0, q, 0.0);
  const Vec3 v0 = V * Vec3(std::cos(kAlpha), 0.0, std::sin(kAlpha));  // the center's velocity, fixed in A
  const double theta0 = kAlpha + gamma;  // attitude of A above the horizon at release
  const Vec3 g_E = kG * Vec3(-std::sin(theta0), 0.0, std::cos(theta0));
  const Vec3 cg_carriage = CarriageCg(c);
  // The store moved with the aircraft at release: the velocity of A's point at the CG, plus its own.
  const CgAtRelease cg0 = ReleaseCg(c, v0 + w.cross(ReleaseCg(c, Vec3::Zero()).p_m - center));
  const auto& t = run.result.history.t_s;
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // R_EA(t) = Ry(q t) (nose up about η); the center moves at R_EA v0, so it is displaced by
    // ∫0^t Ry(q τ) dτ v0, a circle: cos and sin integrate to sin(q t)/q and (1 - cos(q t))/q.
    const double s = std::sin(q * t[i]), k = 1.0 - std::cos(q * t[i]);
    Mat3 circle;
    circle << s / q, 0.0, k / q, 0.0, t[i], 0.0, -k / q, 0.0, s / q;
    const Vec3 center_E = center + circle * v0;
    // The circle's centre of curvature is V/q from the center's track, along the lift axis at release.
    const Vec3 curvature_center = center + V / q * Vec3(std::sin(kAlpha), 0.0, -std::cos(kAlpha));
    EXPECT_NEAR((center_E - curvature_center).norm(), V * V / (kG * (n - std::cos(gamma))), 1e-6);
    const Mat3 R_EA = Eigen::AngleAxisd(q * t[i], Vec3::UnitY()).toRotationMatrix();

    const Vec3 dp_E = Triple(run.result, "dxi_E_m", "deta_E_m", "dzeta_E_m", i);
    const Vec3 dp_A = Triple(run.result, "dxi_m", "deta_m", "dzeta_m", i);
    // Free fall in E.
    const Vec3 parabola = cg0.p_m + cg0.v_mps * t[i] + 0.5 * g_E * t[i] * t[i] - cg_carriage;
    EXPECT_LT((dp_E - parabola).norm(), 1e-7) << "t = " << t[i];
    EXPECT_LT((Triple(run.result, "vxi_E_mps", "veta_E_mps", "vzeta_E_mps", i) - (cg0.v_mps + g_E * t[i])).norm(), 1e-7);
    // The A-frame history carried along the circle: the CG at cg_carriage + dp_A in A is at
    // center_E + R_EA (cg_A - center) in E.
    const Vec3 carried = center_E + R_EA * (cg_carriage + dp_A - center) - cg_carriage;
    EXPECT_LT((dp_E - carried).norm(), 1e-7) << "t = " << t[i];
    // Attitude relative to E is the A-frame one turned by the aircraft's pitch q t.
    const Mat3 R_EB = Attitude(run.result, "_E_deg", i);
    EXPECT_LT(Eigen::Quaterniond(R_EB).angularDistance(Eigen::Quaterniond(R_EA * Attitude(run.result, "_deg", i))), 1e-9);
    largest_difference = std::max(largest_difference, (dp_E - dp_A).norm());
  }
  // Agree at release; the aircraft's displacement (~200 m) separates them later.
  EXPECT_LT((Triple(run.result, "dxi_E_m", "deta_E_m", "dzeta_E_m", 0) - Triple(run.result, "dxi_m", "deta_m", "dzeta_m", 0)).norm(), 1e-12);
  EXPECT_EQ(Channel(run.result, "dtheta_E_deg")[0], Channel(run.result, "dtheta_deg")[0]);
  EXPECT_GT(largest_difference, 0.9 * V * 1.5);
  // The ejection pitch rate (-20°/s) and the aircraft's q_a in E: A is pitched up by q_a t.
  EXPECT_NEAR(Channel(run.result, "dtheta_E_deg").back() - Channel(run.result, "dtheta_deg").back(), q * 1.5 / kDeg, 1e-6);
}

struct Angles {
  double alpha_total_deg, phi_aero_deg;
};
/// The recorder alone at one instant: the Ballistic() store at its carriage position with attitude
/// R_AB, at rest relative to the aircraft, which flies at α_f, β_f without manoeuvring.
Angles RecordedAngles(double alpha_f, double beta_f, const Mat3& R_AB) {
  StoreCase c = assembly::MakeStoreCase(Parse(Ballistic()));
  c.flight.alpha_rad = alpha_f;
  c.flight.sideslip_rad = beta_f;
  dynamics::RigidBodyState state = c.carriage_state;
  state.q_AB = Eigen::Quaterniond(R_AB);
  state.v_AO_A = Vec3::Zero();
  state.w_AB_B = Vec3::Zero();
  HistoryRecorder recorder(c);
  const AerodynamicLoads loads;
  recorder.Record(0.0, state, &loads, clearance::ClearanceSample{});
  const TimeHistory history = recorder.Take();
  return {history.Find("alpha_total_deg")->values.at(0), history.Find("phi_aero_deg")->values.at(0)};
}

TEST(AirMassHistories, TotalAngleOfAttackAndAerodynamicRollOfAStorePitchedInASideslip) {
  // Store pitched θ = 10° nose up (R_AB = Ry(θ), ζ down), aircraft at α_f = 0 in sideslip β = 5°:
  // the store moves through the air along V (cos β, sin β, 0) in A. Its body axes in A are
  // x = (cos θ, 0, -sin θ), y = (0, 1, 0), z = (sin θ, 0, cos θ), so the velocity in B is
  // V (cos θ cos β, sin β, sin θ cos β): cos α_t = cos θ cos β and tan φ_a = tan β / sin θ,
  // α_t = 11.168952812°, φ_a = 26.740205356° (spherical triangle of the axis, the wind and the
  // plane of symmetry).
  const Angles pitched = RecordedAngles(0.0, 5.0 * kDeg, Eigen::AngleAxisd(10.0 * kDeg, Vec3::UnitY()).toRotationMatrix());
  EXPECT_NEAR(pitched.alpha_total_deg, 11.168952812, 1e-8);
  EXPECT_NEAR(pitched.phi_aero_deg, 26.740205356, 1e-8);
  // Pure sideslip, the store along the aircraft's axis: α_t = |β|, φ_a = ±90° (air from the right
  // for β > 0).
  const Angles right = RecordedAngles(0.0, 5.0 * kDeg, Mat3::Identity());
  EXPECT_NEAR(right.alpha_total_deg, 5.0, 1e-10);
  EXPECT_NEAR(right.phi_aero_deg, 90.0, 1e-10);
  const Angles left = RecordedAngles(0.0, -5.0 * kDeg, Mat3::Identity());
  EXPECT_NEAR(left.alpha_total_deg, 5.0, 1e-10);
  EXPECT_NEAR(left.phi_aero_deg, -90.0, 1e-10);
  // Pure angle of attack: α_t = α_f, φ_a = 0; rolling the store 30° right wing down turns its
  // body y axis towards the air coming from below: φ_a = +30°, α_t unchanged.
  const Angles level = RecordedAngles(4.0 * kDeg, 0.0, Mat3::Identity());
  EXPECT_NEAR(level.alpha_total_deg, 4.0, 1e-10);
  EXPECT_NEAR(level.phi_aero_deg, 0.0, 1e-10);
  const Angles rolled = RecordedAngles(4.0 * kDeg, 0.0, Eigen::AngleAxisd(30.0 * kDeg, Vec3::UnitX()).toRotationMatrix());
  EXPECT_NEAR(rolled.alpha_total_deg, 4.0, 1e-10);
  EXPECT_NEAR(rolled.phi_aero_deg, 30.0, 1e-10);
  // Aligned with the wind: α_t = 0 and φ_a defined as 0 (not the 180° of atan2(0, -0)).
  const Angles aligned = RecordedAngles(0.0, 0.0, Mat3::Identity());
  EXPECT_EQ(aligned.alpha_total_deg, 0.0);
  EXPECT_EQ(aligned.phi_aero_deg, 0.0);
}

}  // namespace
}  // namespace storesep::trajectory
