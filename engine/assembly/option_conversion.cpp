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

}  // namespace storesep::assembly
