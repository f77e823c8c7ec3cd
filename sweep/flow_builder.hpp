#pragma once
// How the executor obtains the AirframeFlow of a group of runs. Injected so tests can count
// builds; the default builds the engine's AirframeFlow for the run's flight condition.
//
// Thread safety: the executor calls a FlowBuilder concurrently for different groups; the default
// is reentrant.

#include <functional>
#include <memory>

#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"

namespace storesep::sweep {

using FlowBuilder = std::function<std::shared_ptr<const flow::AirframeFlow>(const config::Configuration&)>;

/// flow::AirframeFlow::Build with trajectory::AirframeFlowOptionsFor(configuration).
std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration);

}  // namespace storesep::sweep
