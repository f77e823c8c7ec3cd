#pragma once
// Everything a released store can hit, built from the same AirframeDescription as the flow model
// (aircraft frame A, SI units): fuselage, wing (both panels), pylons and their right-wing images,
// racks and the other carried stores (bodies and fins); and the released store's own surface.
//
// Thread safety: immutable after construction; concurrent queries are safe. Build it once per
// configuration and share it between trajectories.
//
// No FCL: Debian's libfcl-dev pulls in libccd and liboctomap and would need the bodies of
// revolution tessellated; distance to a body of revolution is exact and cheap in its meridian
// half-plane, and the lifting surfaces need only a small box tree over their lofted meshes.

#include <memory>
#include <string>
#include <vector>

#include "engine/clearance/clearance_options.hpp"
#include "engine/clearance/store_surface.hpp"
#include "engine/clearance/surface_point.hpp"
#include "engine/geometry/airframe_description.hpp"

namespace storesep::clearance {

enum class ComponentKind { kFuselage, kWing, kPylon, kRack, kStore, kFin };

/// "fuselage", "wing", "pylon", "rack", "store", "fin".
const char* ComponentKindName(ComponentKind kind);

struct ClearanceComponent {
  /// The description's name: "fuselage", "wing", a pylon's name ("P1", its right-wing image
  /// "P1_image"), a rack's or store's name, a carried store's fin "S2_fin1".
  std::string name;
  ComponentKind kind;
  /// The pylon, rack or store it belongs to (a store's fins belong to the store; an image pylon
  /// to its pylon); equals `name` otherwise.
  std::string owner;
  std::unique_ptr<const ClearanceSurface> surface;
};

class AirframeClearanceModel {
 public:
  /// Precondition: `released_store` names a store of `airframe` whose type and shape exist (the
  /// config checks guarantee it). Throws std::invalid_argument otherwise.
  AirframeClearanceModel(const geometry::AirframeDescription& airframe, const std::string& released_store,
                         const ClearanceModelOptions& options = {});

  /// Explicit components and store, for shapes that are not an airframe (tests, special studies).
  AirframeClearanceModel(std::vector<ClearanceComponent> components, std::unique_ptr<const StoreSurface> store,
                         std::vector<std::size_t> carrying)
      : components_(std::move(components)), store_(std::move(store)), carrying_(std::move(carrying)) {}

  const std::vector<ClearanceComponent>& Components() const { return components_; }
  const StoreSurface& Store() const { return *store_; }
  /// Indices of the components the released store hangs on at carriage (its pylon or rack, and
  /// that rack's pylon): the ones an ejector stroke exclusion applies to.
  const std::vector<std::size_t>& CarryingComponents() const { return carrying_; }
  /// Index of a component by name, or Components().size().
  std::size_t Find(const std::string& name) const;

 private:
  std::vector<ClearanceComponent> components_;
  std::unique_ptr<const StoreSurface> store_;
  std::vector<std::size_t> carrying_;
};

}  // namespace storesep::clearance
