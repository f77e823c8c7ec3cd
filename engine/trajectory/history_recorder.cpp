#include "engine/trajectory/history_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/trajectory/history_channels.hpp"

namespace storesep::trajectory {
HistoryRecorder::HistoryRecorder(const StoreCase& store_case)
    : case_(store_case), records_loads_(store_case.integration.record_loads) {
  const Mat3 R = store_case.carriage_state.q_AB.toRotationMatrix();
  p_A_cg_carriage_ = store_case.carriage_state.p_AO_A + R * store_case.mass.p_OC_B();
  carriage_angles_ = dynamics::YawPitchRollFromRotation(R);
  x_A_carriage_ = R.col(0);
  previous_angles_ = carriage_angles_;
  const auto definitions = HistoryChannelDefinitions();
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    if (definitions[i].needs_loads && !records_loads_) continue;
    recorded_.push_back(i);
    history_.channels.push_back({definitions[i].name, definitions[i].unit, {}});
  }
}

void HistoryRecorder::Record(double t_s, const dynamics::RigidBodyState& state, const AerodynamicLoads* loads,
                             const clearance::ClearanceSample& clearance) {
  const Mat3 R = state.q_AB.toRotationMatrix();
  // Branch-continuous angles (frames.md, "Attitude histories"): a pitch-over reads as θ past 90°,
  // not as a 180° jump of ψ and φ that the yaw and roll criteria would take for an excursion.
  const dynamics::YawPitchRoll angles = dynamics::ContinuousYawPitchRoll(R, previous_angles_);
  previous_angles_ = angles;
  const OutputSample sample{
      .dp_cg_A = state.p_AO_A + R * case_.mass.p_OC_B() - p_A_cg_carriage_,
      .dpsi_rad = angles.yaw - carriage_angles_.yaw,
      .dtheta_rad = angles.pitch - carriage_angles_.pitch,
      .dphi_rad = angles.roll - carriage_angles_.roll,
      .axis_angle_rad = std::atan2(R.col(0).cross(x_A_carriage_).norm(), R.col(0).dot(x_A_carriage_)),
      .v_cg_A = state.v_AO_A + R * state.w_AB_B.cross(case_.mass.p_OC_B()),
      .w_AB_B = state.w_AB_B,
      .loads = loads,
      .clearance = clearance,
  };
  history_.t_s.push_back(t_s);
  const auto definitions = HistoryChannelDefinitions();
  for (std::size_t k = 0; k < recorded_.size(); ++k) {
    history_.channels[k].values.push_back(definitions[recorded_[k]].value(sample));
  }
  maxima_.max_abs_dtheta_rad = std::max(maxima_.max_abs_dtheta_rad, std::abs(sample.dtheta_rad));
  maxima_.max_abs_dpsi_rad = std::max(maxima_.max_abs_dpsi_rad, std::abs(sample.dpsi_rad));
  maxima_.max_abs_dphi_rad = std::max(maxima_.max_abs_dphi_rad, std::abs(sample.dphi_rad));
  maxima_.max_abs_q_radps = std::max(maxima_.max_abs_q_radps, std::abs(state.w_AB_B.y()));
  maxima_.max_abs_r_radps = std::max(maxima_.max_abs_r_radps, std::abs(state.w_AB_B.z()));
}

}  // namespace storesep::trajectory
