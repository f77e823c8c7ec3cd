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

/// The AirframeFlowOptions of a configuration: its Mach, alpha and released store (removed from
/// the field), and whether that store is carried under the fuselage.
flow::AirframeFlowOptions FlowOptionsOf(const config::Configuration& configuration);

/// flow::AirframeFlow::Build with FlowOptionsOf(configuration).
std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration);

}  // namespace storesep::sweep
