#include "engine/assembly/airframe_flow_options.hpp"

namespace storesep::assembly {

flow::AirframeFlowOptions AirframeFlowOptionsFor(const config::Configuration& config) {
  flow::AirframeFlowOptions options;
  options.mach = config.flight.mach;
  options.alpha_rad = config.flight.alpha_rad;
  if (config.release) {
    options.released_store = config.release->store;
    options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, config.release->store);
  }
  return options;
}

}  // namespace storesep::assembly
