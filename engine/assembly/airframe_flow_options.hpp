#pragma once
// The AirframeFlow a configuration's release needs: Mach number, aircraft angle of attack and the
// released store (the flow's cache key, with the airframe). No vectors.

#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"

namespace storesep::assembly {

/// The flight's Mach number and angle of attack; with a release, the released store (removed from
/// the airframe field, report section 2) and whether it hangs under the fuselage (then the Beskin
/// cross flow of report eq 39 enters and the wing is ignored). Other members keep their defaults.
flow::AirframeFlowOptions AirframeFlowOptionsFor(const config::Configuration& config);

}  // namespace storesep::assembly
