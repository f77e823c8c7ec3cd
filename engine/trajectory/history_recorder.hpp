#pragma once
// Samples a trajectory's state and loads into the output channels of its time history
// (aircraft frame A, and the air-mass frame E through the aircraft's prescribed motion; angles
// converted to degrees at this edge, names ending _deg).

#include <cstddef>
#include <vector>

#include "engine/clearance/clearance_tracker.hpp"
#include "engine/dynamics/aircraft_motion.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/trajectory/store_aerodynamics.hpp"
#include "engine/trajectory/store_case.hpp"
#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::trajectory {

class HistoryRecorder {
 public:
  explicit HistoryRecorder(const StoreCase& store_case);
  /// Whether Record needs the loads (IntegrationOptions::record_loads).
  bool RecordsLoads() const { return records_loads_; }
  /// Appends one output time; `clearance` gives the miss distance and nearest component there.
  /// `loads` may be null unless RecordsLoads().
  void Record(double t_s, const dynamics::RigidBodyState& state, const AerodynamicLoads* loads,
              const clearance::ClearanceSample& clearance);
  /// Reserves the history for `output_count` samples (at most kMaxReservedSamples: a long grid
  /// that a collision cuts short should not hold its whole length), so that filling the output
  /// grid does not reallocate every channel as it grows.
  void Reserve(std::size_t output_count);
  static constexpr std::size_t kMaxReservedSamples = 4096;
  /// Hands the history over (the recorder is empty afterwards).
  TimeHistory Take() { return std::move(history_); }
  const TrajectoryMaxima& Maxima() const { return maxima_; }

 private:

  const StoreCase& case_;
  bool records_loads_;
  std::vector<std::size_t> recorded_;  // indices into HistoryChannelDefinitions(), one per channel
  Vec3 p_A_cg_carriage_;
  dynamics::YawPitchRoll carriage_angles_;
  dynamics::YawPitchRoll previous_angles_;  // of the last sample, branch-continuous
  dynamics::YawPitchRoll previous_angles_E_;  // the same relative to E
  // The aircraft's motion through the air mass, also in unaccelerated flight (FlightState::AirVelocityAt_A).
  dynamics::AircraftMotion motion_;
  Vec3 x_A_carriage_;                       // the store axis at carriage
  TimeHistory history_;
  TrajectoryMaxima maxima_;
};

}  // namespace storesep::trajectory
