#include "sweep/flow_builder.hpp"

#include "engine/trajectory/store_case.hpp"

namespace storesep::sweep {

std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration) {
  return std::make_shared<const flow::AirframeFlow>(
      flow::AirframeFlow::Build(configuration.airframe, trajectory::AirframeFlowOptionsFor(configuration)));
}

}  // namespace storesep::sweep
