#include "engine/geometry/airframe_description.hpp"

#include <algorithm>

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

}  // namespace storesep::geometry
