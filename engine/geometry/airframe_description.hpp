#pragma once
// The whole aircraft-stores combination as plain geometric data (aircraft frame A, SI units):
// everything the flow field and the clearance model are built from.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/aircraft_description.hpp"
#include "engine/geometry/store_description.hpp"

namespace storesep::geometry {

/// Every component is optional: a wing alone, a store alone are valid combinations.
struct AirframeDescription {
  std::map<std::string, BodyShape> shapes;
  std::optional<FuselageDescription> fuselage;
  std::optional<WingDescription> wing;
  std::vector<PylonDescription> pylons;
  std::vector<RackDescription> racks;
  std::map<std::string, StoreType> store_types;
  std::vector<StoreInstance> stores;

  const StoreInstance* FindStore(const std::string& name) const;
  const PylonDescription* FindPylon(const std::string& name) const;
  const RackDescription* FindRack(const std::string& name) const;
  bool operator==(const AirframeDescription&) const = default;
};

/// Whether a store hangs under the fuselage rather than the wing (report 5.1 treats the two
/// differently): carried on a fuselage-mounted pylon or on a rack hanging from one; a store
/// carried on nothing counts when its nose lies within the fuselage's maximum radius of the
/// plane of symmetry. False if there is no fuselage or no such store.
bool IsCarriedUnderFuselage(const AirframeDescription& airframe, const std::string& store);

}  // namespace storesep::geometry
