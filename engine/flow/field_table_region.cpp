#include "engine/flow/field_table_region.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/common/units.hpp"
#include "engine/geometry/body_profile.hpp"

namespace storesep::flow {
namespace {

constexpr double kReachAccelerationOverG = 1.25;  // weight plus a download of a quarter of it
constexpr double kReachEjectionSpeed_mps = 10.0;
constexpr double kAftReachOverDrop = 0.25;
constexpr double kSideReachOverDrop = 0.1;
constexpr double kCrossSectionOverRadius = 2.5;
// The pylon-free table reaches this far below the store's axis (in radii): past the cells the
// whole-field table refuses below a pylon (~0.24 m under its trailing legs for the 0.19 m radius
// store of configs/single_sc_finned.json).
constexpr double kPylonFreeDepthOverRadius = 2.0;

FieldBox Around(const Vec3& a_A, const Vec3& b_A) { return {a_A.cwiseMin(b_A), a_A.cwiseMax(b_A)}; }

// The released store's axis at carriage, its length and largest radius.
struct StoreExtent {
  FieldBox axis;
  double length_m = 0.0;
  double radius_m = 0.0;
};

StoreExtent ExtentOf(const geometry::AirframeDescription& airframe, const std::string& released_store) {
  const auto store = std::find_if(airframe.stores.begin(), airframe.stores.end(),
                                  [&](const geometry::StoreInstance& s) { return s.name == released_store; });
  if (store == airframe.stores.end()) {
    throw std::invalid_argument("field table: no released store \"" + released_store + "\" to lay the table out around");
  }
  const auto type = airframe.store_types.find(store->type);
  if (type == airframe.store_types.end()) throw std::invalid_argument("field table: no store type \"" + store->type + "\"");
  const auto shape = airframe.shapes.find(type->second.shape);
  if (shape == airframe.shapes.end()) throw std::invalid_argument("field table: no shape \"" + type->second.shape + "\"");
  const geometry::BodyProfile profile(shape->second.profile);
  const double length_m = profile.Length();
  const double radius_m = profile.MaxRadius();
  if (!(length_m > 0.0) || !(radius_m > 0.0)) throw std::invalid_argument("field table: the released store has no size");
  return {Around(store->placement.AxisPoint_A(0.0), store->placement.AxisPoint_A(length_m)), length_m, radius_m};
}

FieldGridLayout FineGrid(const StoreExtent& store, const FieldTableOptions& options) {
  const double half_width_m = kCrossSectionOverRadius * store.radius_m;
  FieldGridLayout fine;
  fine.spacing_m = options.fine_spacing_over_radius * store.radius_m;
  fine.box.lo_A_m = store.axis.lo_A_m - Vec3::Constant(half_width_m);
  fine.box.hi_A_m = store.axis.hi_A_m + Vec3(half_width_m, half_width_m, half_width_m + 0.25 * store.length_m);
  return fine;
}

}  // namespace

FieldTableLayout FieldTableLayoutFor(const geometry::AirframeDescription& airframe, const std::string& released_store,
                                     const FieldTableOptions& options) {
  const StoreExtent store = ExtentOf(airframe, released_store);
  const FieldBox& axis = store.axis;
  const double length_m = store.length_m;
  const double radius_m = store.radius_m;
  const double half_width_m = kCrossSectionOverRadius * radius_m;
  const double t_s = options.reach_time_s;
  const double drop_m = 0.5 * kReachAccelerationOverG * units::kStandardGravity_mps2 * t_s * t_s + kReachEjectionSpeed_mps * t_s;

  const FieldGridLayout fine = FineGrid(store, options);

  FieldGridLayout coarse;
  coarse.spacing_m = options.coarse_spacing_over_radius * radius_m;
  const double reach_m = half_width_m + 0.5 * length_m;
  coarse.box.lo_A_m = axis.lo_A_m - Vec3(reach_m + kAftReachOverDrop * drop_m, reach_m + kSideReachOverDrop * drop_m, reach_m);
  coarse.box.hi_A_m = axis.hi_A_m + Vec3(reach_m, reach_m + kSideReachOverDrop * drop_m, reach_m + drop_m);

  FieldTableLayout layout;
  layout.grids = {fine, coarse};
  layout.tolerance = options.tolerance;
  return layout;
}

FieldTableLayout PylonFreeLayoutFor(const geometry::AirframeDescription& airframe, const std::string& released_store,
                                    const FieldTableOptions& options) {
  const StoreExtent store = ExtentOf(airframe, released_store);
  FieldGridLayout grid = FineGrid(store, options);
  grid.box.hi_A_m.z() = store.axis.hi_A_m.z() + kPylonFreeDepthOverRadius * store.radius_m;
  FieldTableLayout layout;
  layout.grids = {grid};
  layout.tolerance = options.tolerance;
  return layout;
}

}  // namespace storesep::flow
