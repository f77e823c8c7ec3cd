#include "engine/assembly/flow_key.hpp"

#include <boost/container_hash/hash.hpp>

#include "engine/assembly/airframe_flow_options.hpp"

namespace storesep::assembly {
namespace {

void Combine(std::size_t& seed, const geometry::BodyPlacement& placement) {
  for (int i = 0; i < 3; ++i) boost::hash_combine(seed, placement.p_A_nose_A(i));
  boost::hash_combine(seed, placement.incidence_rad);
  boost::hash_combine(seed, placement.yaw_rad);
}

}  // namespace

FlowKey FlowKeyOf(const config::Configuration& config) {
  FlowKey key{config.airframe, AirframeFlowOptionsFor(config)};
  for (auto& [name, type] : key.airframe.store_types) {
    geometry::StoreType shape_only;
    shape_only.name = type.name;
    shape_only.shape = type.shape;
    type = std::move(shape_only);
  }
  return key;
}

FlowKey WingSolutionKeyOf(const FlowKey& flow_key) {
  FlowKey key = flow_key;
  key.options.alpha_rad = 0.0;
  // The solution superposes sideslip and rotation as it does alpha (wing_pylon_solution.hpp), but
  // only one solved with its antisymmetric part can serve them. A study mixing symmetric and
  // asymmetric flows at one Mach number factors the symmetric matrix twice; one without sideslip,
  // roll or yaw (the usual case) assembles and factors one matrix instead of two.
  key.antisymmetric_lattice = flow::NeedsAntisymmetricLattice(flow_key.options);
  key.options.sideslip_rad = 0.0;
  key.options.w_aircraft_A_radps = Vec3::Zero();
  key.options.p_rotation_center_A_m = Vec3::Zero();
  key.options.speed_mps = 0.0;
  key.options.released_store.clear();
  key.options.store_under_fuselage = false;
  key.options.field_evaluation = flow::FieldEvaluation::kDirect;  // the lattice is solved the same either way
  key.options.field_table = flow::FieldTableOptions{};
  return key;
}

std::uint64_t DigestOf(const FlowKey& key) {
  std::size_t seed = 0;
  boost::hash_combine(seed, key.options.mach);
  boost::hash_combine(seed, key.options.alpha_rad);
  // Only when present, so that the digests (printed flow names) of flows without them stay as they were.
  if (key.options.sideslip_rad != 0.0) boost::hash_combine(seed, key.options.sideslip_rad);
  if (key.options.w_aircraft_A_radps != Vec3::Zero()) {
    for (int i = 0; i < 3; ++i) boost::hash_combine(seed, key.options.w_aircraft_A_radps(i));
    for (int i = 0; i < 3; ++i) boost::hash_combine(seed, key.options.p_rotation_center_A_m(i));
    boost::hash_combine(seed, key.options.speed_mps);
  }
  boost::hash_combine(seed, key.options.released_store);
  if (key.options.field_evaluation != flow::FieldEvaluation::kDirect) {
    boost::hash_combine(seed, static_cast<int>(key.options.field_evaluation));
    boost::hash_combine(seed, key.options.field_table.reach_time_s);
  }
  for (const auto& store : key.airframe.stores) {
    boost::hash_combine(seed, store.name);
    boost::hash_combine(seed, store.type);
    boost::hash_combine(seed, store.carried_on);
    Combine(seed, store.placement);
  }
  for (const auto& pylon : key.airframe.pylons) {
    boost::hash_combine(seed, pylon.name);
    boost::hash_combine(seed, pylon.y_m);
    boost::hash_combine(seed, pylon.height_m);
  }
  for (const auto& rack : key.airframe.racks) {
    boost::hash_combine(seed, rack.name);
    Combine(seed, rack.placement);
  }
  if (key.airframe.wing) {
    for (const auto& station : key.airframe.wing->stations) {
      boost::hash_combine(seed, station.y_m);
      boost::hash_combine(seed, station.chord_m);
    }
    boost::hash_combine(seed, key.airframe.wing->lattice.chordwise);
    boost::hash_combine(seed, key.airframe.wing->lattice.spanwise);
    boost::hash_combine(seed, static_cast<int>(key.airframe.wing->lattice.spacing));
  }
  for (const auto& [name, shape] : key.airframe.shapes) {
    boost::hash_combine(seed, name);
    for (double r : shape.profile.table_r_m) boost::hash_combine(seed, r);
    boost::hash_combine(seed, shape.profile.segments.size());
  }
  return static_cast<std::uint64_t>(seed);
}

}  // namespace storesep::assembly
