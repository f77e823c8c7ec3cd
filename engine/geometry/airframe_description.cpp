#include "engine/geometry/airframe_description.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::geometry {
namespace {

template <class T>
const T* FindNamed(const std::vector<T>& items, const std::string& name) {
  const auto it = std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return it == items.end() ? nullptr : &*it;
}

}  // namespace

const StoreInstance* AirframeDescription::FindStore(const std::string& name) const { return FindNamed(stores, name); }
const PylonDescription* AirframeDescription::FindPylon(const std::string& name) const { return FindNamed(pylons, name); }
const RackDescription* AirframeDescription::FindRack(const std::string& name) const { return FindNamed(racks, name); }

bool IsCarriedUnderFuselage(const AirframeDescription& airframe, const std::string& store_name) {
  const StoreInstance* store = airframe.FindStore(store_name);
  if (!airframe.fuselage || !store) return false;
  const auto on_fuselage_pylon = [&](const std::string& pylon_name) {
    const PylonDescription* pylon = airframe.FindPylon(pylon_name);
    return pylon && pylon->mount == PylonMount::kFuselage;
  };
  if (!store->carried_on.empty()) {
    if (const RackDescription* rack = airframe.FindRack(store->carried_on)) return on_fuselage_pylon(rack->pylon);
    return on_fuselage_pylon(store->carried_on);
  }
  const auto shape = airframe.shapes.find(airframe.fuselage->shape);
  if (shape == airframe.shapes.end()) return false;
  return std::abs(store->placement.p_A_nose_A.y()) < BodyProfile(shape->second.profile).MaxRadius();
}

}  // namespace storesep::geometry
