#include "engine/assembly/option_conversion.hpp"

namespace storesep::assembly {
namespace {

trajectory::TrajectoryMode ModeFrom(config::TrajectoryMode mode) {
  switch (mode) {
    case config::TrajectoryMode::kCaptive:
      return trajectory::TrajectoryMode::kCaptive;
    case config::TrajectoryMode::kFreeFlight:
      break;
  }
  return trajectory::TrajectoryMode::kFreeFlight;
}

clearance::StrokeExclusion::Rule RuleFrom(config::StrokeExclusionRule rule) {
  using Rule = clearance::StrokeExclusion::Rule;
  switch (rule) {
    case config::StrokeExclusionRule::kNone:
      return Rule::kNone;
    case config::StrokeExclusionRule::kTravel:
      return Rule::kTravel;
    case config::StrokeExclusionRule::kUntilEndOfStroke:
      break;
  }
  return Rule::kUntilEndOfStroke;
}

}  // namespace

trajectory::TrajectoryOptions TrajectoryOptionsFrom(const config::TrajectorySettings& settings) {
  trajectory::TrajectoryOptions options;
  options.mode = ModeFrom(settings.mode);
  options.damping = settings.damping;
  options.rolling_moment = settings.rolling_moment;
  return options;
}

trajectory::IntegrationOptions IntegrationOptionsFrom(const config::TrajectorySettings& settings) {
  trajectory::IntegrationOptions options;
  options.end_time_s = settings.end_time_s;
  options.output_interval_s = settings.output_interval_s;
  options.relative_tolerance = settings.relative_tolerance;
  options.absolute_tolerance = settings.absolute_tolerance;
  return options;
}

clearance::SeparationCriteria SeparationCriteriaFrom(const config::SeparationCriteriaSettings& settings) {
  clearance::SeparationCriteria criteria;
  criteria.min_miss_distance_m = settings.min_miss_distance_m;
  criteria.no_collision = settings.no_collision;
  criteria.min_vertical_displacement_m = settings.min_vertical_displacement_m;
  criteria.vertical_displacement_by_s = settings.vertical_displacement_by_s;
  criteria.max_abs_pitch_rad = settings.max_abs_pitch_rad;
  criteria.max_abs_yaw_rad = settings.max_abs_yaw_rad;
  criteria.max_abs_roll_rad = settings.max_abs_roll_rad;
  criteria.attitude_window_m = settings.attitude_window_m;
  criteria.max_abs_pitch_rate_radps = settings.max_abs_pitch_rate_radps;
  criteria.evaluate_until_s = settings.evaluate_until_s;
  return criteria;
}

clearance::ClearanceOptions ClearanceOptionsFrom(const config::ClearanceSettings& settings) {
  clearance::ClearanceOptions options;
  options.contact_margin_m = settings.contact_margin_m;
  options.stroke_exclusion.rule = RuleFrom(settings.stroke_exclusion);
  options.stroke_exclusion.travel_m = settings.stroke_exclusion_travel_m;
  options.model.fin_thickness_m = settings.fin_thickness_m;
  options.criteria = SeparationCriteriaFrom(settings.criteria);
  return options;
}

}  // namespace storesep::assembly
