#include "engine/assembly/airframe_flow_options.hpp"

#include "engine/assembly/flight_resolution.hpp"

namespace storesep::assembly {

void SetAircraftRotation(flow::AirframeFlowOptions& options, const Vec3& w_aircraft_A_radps,
                         const Vec3& p_rotation_center_A_m, const config::Configuration& config) {
  if (w_aircraft_A_radps == Vec3::Zero()) {
    options.w_aircraft_A_radps = Vec3::Zero();
    options.p_rotation_center_A_m = Vec3::Zero();
    options.speed_mps = 0.0;
    return;
  }
  options.w_aircraft_A_radps = w_aircraft_A_radps;
  options.p_rotation_center_A_m = p_rotation_center_A_m;
  options.speed_mps = ResolveFlight(config.flight).speed_mps;
}

flow::AirframeFlowOptions AirframeFlowOptionsFor(const config::Configuration& config) {
  flow::AirframeFlowOptions options;
  options.mach = config.flight.mach;
  options.alpha_rad = config.flight.alpha_rad;
  options.sideslip_rad = config.flight.sideslip_rad;
  // The aircraft's rotation, as ResolveFlight resolves it (given or steady pull-up rates);
  // SetAircraftRotation keeps a zero rotation out of the flow key.
  const dynamics::AircraftMotion motion = ResolveFlight(config.flight).motion;
  SetAircraftRotation(options, motion.w_EA_A_radps, motion.p_A_center_A_m, config);
  if (config.release) {
    options.released_store = config.release->store;
    options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, config.release->store);
  }
  // A direct flow keeps the default table options, so that its key is what it was before tables.
  switch (config.trajectory.field_evaluation) {
    case config::FieldEvaluationMode::kDirect: break;
    case config::FieldEvaluationMode::kTabulated: options.field_evaluation = flow::FieldEvaluation::kTabulated; break;
    case config::FieldEvaluationMode::kAuto: options.field_evaluation = flow::FieldEvaluation::kAuto; break;
  }
  if (options.field_evaluation != flow::FieldEvaluation::kDirect) options.field_table.reach_time_s = config.trajectory.end_time_s;
  return options;
}

}  // namespace storesep::assembly
