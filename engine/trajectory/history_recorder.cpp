#include "engine/trajectory/history_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/trajectory/history_channels.hpp"

namespace storesep::trajectory {
namespace {

/// Angle difference wrapped to (-pi, pi], so a roll through 180 deg stays continuous in change.
double AngleChange(double angle, double reference) { return std::remainder(angle - reference, 2.0 * std::numbers::pi); }

}  // namespace

HistoryRecorder::HistoryRecorder(const StoreCase& store_case) : case_(store_case) {
  const Mat3 R = store_case.carriage_state.q_AB.toRotationMatrix();
  p_A_cg_carriage_ = store_case.carriage_state.p_AO_A + R * store_case.mass.p_OC_B();
  const auto angles = dynamics::YawPitchRollFromRotation(R);
  carriage_angles_ = Vec3(angles.yaw, angles.pitch, angles.roll);
  for (const auto& channel : HistoryChannelDefinitions()) history_.channels.push_back({channel.name, channel.unit, {}});
}

void HistoryRecorder::Record(double t_s, const dynamics::RigidBodyState& state, const AerodynamicLoads& loads,
                             const clearance::ClearanceSample& clearance) {
  const Mat3 R = state.q_AB.toRotationMatrix();
  const auto angles = dynamics::YawPitchRollFromRotation(R);
  const OutputSample sample{
      .dp_cg_A = state.p_AO_A + R * case_.mass.p_OC_B() - p_A_cg_carriage_,
      .dpsi_rad = AngleChange(angles.yaw, carriage_angles_.x()),
      .dtheta_rad = AngleChange(angles.pitch, carriage_angles_.y()),
      .dphi_rad = AngleChange(angles.roll, carriage_angles_.z()),
      .v_cg_A = state.v_AO_A + R * state.w_AB_B.cross(case_.mass.p_OC_B()),
      .w_AB_B = state.w_AB_B,
      .loads = &loads,
      .clearance = clearance,
  };
  history_.t_s.push_back(t_s);
  const auto definitions = HistoryChannelDefinitions();
  for (std::size_t i = 0; i < definitions.size(); ++i) history_.channels[i].values.push_back(definitions[i].value(sample));
  maxima_.max_abs_dtheta_rad = std::max(maxima_.max_abs_dtheta_rad, std::abs(sample.dtheta_rad));
  maxima_.max_abs_dpsi_rad = std::max(maxima_.max_abs_dpsi_rad, std::abs(sample.dpsi_rad));
  maxima_.max_abs_dphi_rad = std::max(maxima_.max_abs_dphi_rad, std::abs(sample.dphi_rad));
  maxima_.max_abs_q_radps = std::max(maxima_.max_abs_q_radps, std::abs(state.w_AB_B.y()));
  maxima_.max_abs_r_radps = std::max(maxima_.max_abs_r_radps, std::abs(state.w_AB_B.z()));
}

}  // namespace storesep::trajectory
