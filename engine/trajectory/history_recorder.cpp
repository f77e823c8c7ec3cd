#include "engine/trajectory/history_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/trajectory/history_channels.hpp"

namespace storesep::trajectory {
namespace {

/// Position in E at t (from E's origin, A's origin at release; E axes) of the point of A at p_A:
/// p_c + (p_c,E(t) - p_c,E(0)) + R_EA(t) (p_A - p_c); p_A itself at t = 0.
Vec3 PointPosition_E(const dynamics::AircraftMotion& motion, double t_s, const Mat3& R_EA, const Vec3& p_A) {
  return motion.p_A_center_A_m + motion.CenterDisplacement_E(t_s) + R_EA * (p_A - motion.p_A_center_A_m);
}

}  // namespace

HistoryRecorder::HistoryRecorder(const StoreCase& store_case)
    : case_(store_case), records_loads_(store_case.integration.record_loads) {
  const Mat3 R = store_case.carriage_state.q_AB.toRotationMatrix();
  p_A_cg_carriage_ = store_case.carriage_state.p_AO_A + R * store_case.mass.p_OC_B();
  carriage_angles_ = dynamics::YawPitchRollFromRotation(R);
  x_A_carriage_ = R.col(0);
  previous_angles_ = carriage_angles_;
  previous_angles_E_ = carriage_angles_;  // E is A at release
  motion_ = store_case.flight.motion;
  // An unaccelerated case may leave the motion's velocity unset: the aircraft then moves at the
  // release V through the air, as the loads see it (FlightState::AirVelocityAt_A).
  if (motion_.IsUnaccelerated()) motion_.v_E_center0_A_mps = -store_case.flight.AirVelocity_A();
  const auto definitions = HistoryChannelDefinitions();
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    if (definitions[i].needs_loads && !records_loads_) continue;
    recorded_.push_back(i);
    history_.channels.push_back({definitions[i].name, definitions[i].unit, {}});
  }
}

void HistoryRecorder::Reserve(std::size_t output_count) {
  const std::size_t n = std::min(output_count, kMaxReservedSamples);
  history_.t_s.reserve(n);
  for (Channel& channel : history_.channels) channel.values.reserve(n);
}

void HistoryRecorder::Record(double t_s, const dynamics::RigidBodyState& state, const AerodynamicLoads* loads,
                             const clearance::ClearanceSample& clearance) {
  const Mat3 R = state.q_AB.toRotationMatrix();
  // Branch-continuous angles (frames.md, "Attitude histories"): a pitch-over reads as θ past 90°,
  // not as a 180° jump of ψ and φ that the yaw and roll criteria would take for an excursion.
  const dynamics::YawPitchRoll angles = dynamics::ContinuousYawPitchRoll(R, previous_angles_);
  previous_angles_ = angles;
  const Vec3 p_cg_A = state.p_AO_A + R * case_.mass.p_OC_B();
  const Vec3 v_cg_A = state.v_AO_A + R * state.w_AB_B.cross(case_.mass.p_OC_B());
  // E-frame view (DERIVATION.md, "Histories in the air-mass frame"): the point of A where the CG
  // is, carried by the aircraft's motion, plus the CG's motion relative to A.
  const Mat3 R_EA = motion_.R_EA(t_s);
  const Vec3 v_cg_air_A = motion_.PointVelocity_A(t_s, p_cg_A) + v_cg_A;  // velocity in E, A axes
  const dynamics::YawPitchRoll angles_E = dynamics::ContinuousYawPitchRoll(R_EA * R, previous_angles_E_);
  previous_angles_E_ = angles_E;
  const Vec3 v_cg_air_B = R.transpose() * v_cg_air_A;
  const double crossflow_mps = v_cg_air_B.tail<2>().norm();
  const OutputSample sample{
      .dp_cg_A = p_cg_A - p_A_cg_carriage_,
      .dpsi_rad = angles.yaw - carriage_angles_.yaw,
      .dtheta_rad = angles.pitch - carriage_angles_.pitch,
      .dphi_rad = angles.roll - carriage_angles_.roll,
      .axis_angle_rad = std::atan2(R.col(0).cross(x_A_carriage_).norm(), R.col(0).dot(x_A_carriage_)),
      .v_cg_A = v_cg_A,
      .w_AB_B = state.w_AB_B,
      .dp_cg_E = PointPosition_E(motion_, t_s, R_EA, p_cg_A) - p_A_cg_carriage_,
      .v_cg_E = R_EA * v_cg_air_A,
      .dpsi_E_rad = angles_E.yaw - carriage_angles_.yaw,
      .dtheta_E_rad = angles_E.pitch - carriage_angles_.pitch,
      .dphi_E_rad = angles_E.roll - carriage_angles_.roll,
      .alpha_total_rad = std::atan2(crossflow_mps, v_cg_air_B.x()),
      // Undefined along the axis; atan2(0, -0) would give 180.
      .phi_aero_rad = crossflow_mps > 0.0 ? std::atan2(v_cg_air_B.y(), v_cg_air_B.z()) : 0.0,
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
