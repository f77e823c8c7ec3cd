#include "sweep/flow_builder.hpp"

namespace storesep::sweep {

flow::AirframeFlowOptions FlowOptionsOf(const config::Configuration& configuration) {
  flow::AirframeFlowOptions options;
  options.mach = configuration.flight.mach;
  options.alpha_rad = configuration.flight.alpha_rad;
  if (configuration.release) {
    options.released_store = configuration.release->store;
    options.store_under_fuselage = geometry::IsCarriedUnderFuselage(configuration.airframe, configuration.release->store);
  }
  return options;
}

std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration) {
  return std::make_shared<const flow::AirframeFlow>(flow::AirframeFlow::Build(configuration.airframe, FlowOptionsOf(configuration)));
}

}  // namespace storesep::sweep
