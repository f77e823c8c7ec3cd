#include "engine/trajectory/history_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"

namespace storesep::trajectory {
namespace {

/// Channel order; Record() writes values in exactly this order.
constexpr const char* kChannels[][2] = {
    {"dxi_m", "m"},       {"deta_m", "m"},       {"dzeta_m", "m"},      {"dpsi_deg", "deg"},
    {"dtheta_deg", "deg"}, {"dphi_deg", "deg"},   {"vxi_mps", "m/s"},    {"veta_mps", "m/s"},
    {"vzeta_mps", "m/s"}, {"p_degps", "deg/s"},  {"q_degps", "deg/s"},  {"r_degps", "deg/s"},
    {"alpha_deg", "deg"}, {"beta_deg", "deg"},   {"CN", "1"},           {"CY", "1"},
    {"Cm", "1"},          {"Cn", "1"},           {"Cl", "1"},           {"CN_buoyancy", "1"},
    {"CN_slender_body", "1"}, {"CN_crossflow", "1"}, {"CN_empennage", "1"}, {"Cm_buoyancy", "1"},
    {"Cm_slender_body", "1"}, {"Cm_crossflow", "1"}, {"Cm_empennage", "1"}, {"q_inf_s_Pa", "Pa"},
    // Clearance: distance to the nearest counting component (NaN if none counts) and its index in
    // TrajectoryResult::clearance.components (-1 if none).
    {"miss_distance_m", "m"}, {"nearest_component", "index"},
};

/// Angle difference wrapped to (-pi, pi], so a roll through 180 deg stays continuous in change.
double AngleChange(double angle, double reference) { return std::remainder(angle - reference, 2.0 * std::numbers::pi); }

}  // namespace

HistoryRecorder::HistoryRecorder(const StoreCase& store_case) : case_(store_case) {
  const Mat3 R = store_case.carriage_state.q_AB.toRotationMatrix();
  p_A_cg_carriage_ = store_case.carriage_state.p_AO_A + R * store_case.mass.p_OC_B();
  const auto angles = dynamics::YawPitchRollFromRotation(R);
  carriage_angles_ = Vec3(angles.yaw, angles.pitch, angles.roll);
  for (const auto& channel : kChannels) history_.channels.push_back({channel[0], channel[1], {}});
}

void HistoryRecorder::Record(double t_s, const dynamics::RigidBodyState& state, const AerodynamicLoads& loads,
                             const clearance::ClearanceSample& clearance) {
  using units::RadiansToDegrees;
  const Mat3 R = state.q_AB.toRotationMatrix();
  const Vec3 p_cg = state.p_AO_A + R * case_.mass.p_OC_B();
  const Vec3 v_cg = state.v_AO_A + R * state.w_AB_B.cross(case_.mass.p_OC_B());
  const auto angles = dynamics::YawPitchRollFromRotation(R);
  const double dpsi = AngleChange(angles.yaw, carriage_angles_.x());
  const double dtheta = AngleChange(angles.pitch, carriage_angles_.y());
  const double dphi = AngleChange(angles.roll, carriage_angles_.z());
  const Vec3 d = p_cg - p_A_cg_carriage_;
  const double values[] = {d.x(), d.y(), d.z(), RadiansToDegrees(dpsi), RadiansToDegrees(dtheta),
                           RadiansToDegrees(dphi), v_cg.x(), v_cg.y(), v_cg.z(),
                           RadiansToDegrees(state.w_AB_B.x()), RadiansToDegrees(state.w_AB_B.y()),
                           RadiansToDegrees(state.w_AB_B.z()), RadiansToDegrees(loads.alpha_rad),
                           RadiansToDegrees(loads.beta_rad), loads.total.normal, loads.total.side, loads.total.pitch,
                           loads.total.yaw, loads.total.roll, loads.body.buoyancy.normal, loads.body.slender_body.normal,
                           loads.body.crossflow.normal, loads.empennage.normal, loads.body.buoyancy.pitch,
                           loads.body.slender_body.pitch, loads.body.crossflow.pitch, loads.empennage.pitch,
                           loads.dynamic_pressure_Pa, clearance.miss_distance_m,
                           static_cast<double>(clearance.nearest_component)};
  static_assert(std::size(values) == std::size(kChannels));
  history_.t_s.push_back(t_s);
  for (std::size_t i = 0; i < std::size(values); ++i) history_.channels[i].values.push_back(values[i]);
  maxima_.max_abs_dtheta_rad = std::max(maxima_.max_abs_dtheta_rad, std::abs(dtheta));
  maxima_.max_abs_dpsi_rad = std::max(maxima_.max_abs_dpsi_rad, std::abs(dpsi));
  maxima_.max_abs_dphi_rad = std::max(maxima_.max_abs_dphi_rad, std::abs(dphi));
  maxima_.max_abs_q_radps = std::max(maxima_.max_abs_q_radps, std::abs(state.w_AB_B.y()));
  maxima_.max_abs_r_radps = std::max(maxima_.max_abs_r_radps, std::abs(state.w_AB_B.z()));
}

}  // namespace storesep::trajectory
