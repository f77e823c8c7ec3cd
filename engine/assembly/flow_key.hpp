#pragma once
// Which AirframeFlow, and which wing-pylon solution, a configuration needs: the typed inputs
// their builds read, compared by value. Two runs share a flow exactly when their keys are equal
// (every member of the airframe geometry and the flow options, by the structs' defaulted
// equality, so a member added later takes part without anyone remembering it); the hash only
// speeds up the lookup and names the flow in results files.
//
// Thread safety: plain values.

#include <cstddef>
#include <cstdint>

#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/geometry/airframe_description.hpp"

namespace storesep::assembly {

struct FlowKey {
  /// The airframe as the flow sees it: store types keep only their shape (mass, aerodynamic and
  /// empennage data enter the loads on the released store, not the flow around the airframe).
  geometry::AirframeDescription airframe;
  flow::AirframeFlowOptions options;
  /// Set in a wing-solution key only (WingSolutionKeyOf): whether the solution has the lattice's
  /// antisymmetric part (flow::NeedsAntisymmetricLattice of the flow). A flow key leaves it false:
  /// its options hold the onset itself.
  bool antisymmetric_lattice = false;
  bool operator==(const FlowKey&) const = default;
};

/// The key of the configuration's AirframeFlow (AirframeFlowOptionsFor and its airframe).
FlowKey FlowKeyOf(const config::Configuration& config);

/// The key of the wing-pylon solution behind a flow: the same airframe and Mach number, not the
/// angle of attack (the solution superposes it) nor the released store (every carried store
/// enters the lattice's boundary condition); sideslip and rotation only as whether the flow needs
/// the antisymmetric part (antisymmetric_lattice), which symmetric flows do not pay for.
FlowKey WingSolutionKeyOf(const FlowKey& flow_key);

/// A 64-bit digest of the key's main members, for hash tables and as the key's printed name. Equal
/// keys have equal digests; different keys almost always differ, but only equality decides.
std::uint64_t DigestOf(const FlowKey& key);

struct FlowKeyHash {
  std::size_t operator()(const FlowKey& key) const { return static_cast<std::size_t>(DigestOf(key)); }
};

}  // namespace storesep::assembly
