#pragma once
// One released store ready to fly: flight condition, mass properties (body frame B), loads model
// inputs (store loads frame S), ejectors and the initial state in the aircraft frame A. Built
// from a configuration once per run; immutable afterwards.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/clearance/airframe_clearance_model.hpp"
#include "engine/common/vector_types.hpp"
#include "engine/config/configuration.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/geometry/body_profile.hpp"
#include "engine/loads/body_stations.hpp"
#include "engine/loads/empennage_loads.hpp"
#include "engine/loads/load_coefficients.hpp"
#include "engine/loads/source_doublet_selection.hpp"

namespace storesep::trajectory {

/// Aircraft flight condition resolved against the 1976 standard atmosphere (report 6.1: the
/// density stays at its release-altitude value).
struct FlightState {
  double mach = 0.0;
  double speed_mps = 0.0;    ///< V∞
  double density_kg_m3 = 0.0;
  double alpha_rad = 0.0;    ///< α_f
  double flight_path_rad = 0.0;
  Vec3 g_A = Vec3::Zero();   ///< report eq 66
  /// Velocity of the air relative to the aircraft frame, in A (report eq 30 reversed).
  Vec3 AirVelocity_A() const;
};

FlightState ResolveFlight(const config::FlightCondition& flight);

/// One ejector foot acting on the store, positions in B.
struct EjectorFootModel {
  Vec3 p_O_foot_B = Vec3::Zero();  ///< foot point from the moment center
  double stroke_m = 0.0;
  std::optional<double> force_N;
  std::vector<double> table_stroke_m, table_force_N;
  /// Force at a travel of `travel_m` (0 beyond the stroke).
  double ForceAt(double travel_m) const;
};

struct StoreCase {
  std::string store_name;
  FlightState flight;
  dynamics::MassProperties mass;
  geometry::BodyProfile profile;
  /// Slender-body or source-doublet body loads (per store type, `/store_types/*/body_loads`),
  /// with the axial stations they use.
  std::shared_ptr<const loads::SelectedBodyLoads> body_loads;
  loads::ReferenceGeometry reference;
  double axial_force_coefficient = 0.0;
  double crossflow_drag_coefficient = 0.0;
  std::optional<loads::EmpennageLoadModel> empennage;
  std::vector<EjectorFootModel> ejectors;
  /// Direction in A along which foot travel is measured: the store's z axis at carriage.
  Vec3 ejector_direction_A = Vec3::UnitZ();
  dynamics::RigidBodyState carriage_state;  ///< at carriage, at rest
  dynamics::RigidBodyState initial_state;   ///< released: dropped, ejected, pitching
  config::TrajectoryOptions options;
  /// What the store can hit (immutable, shareable between runs of one configuration); null: no
  /// clearance evaluation.
  std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model;
  clearance::ClearanceOptions clearance;
};

/// Builds the case of the configuration's released store. Throws std::invalid_argument with a
/// sentence naming the problem if the configuration has no release or the store cannot fly
/// (e.g. a mass property the dynamics rejects).
/// The clearance model is built from the configuration's airframe; pass one already built for this
/// configuration (e.g. shared by the runs of a sweep) to reuse it.
StoreCase MakeStoreCase(const config::Configuration& config,
                        std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model = nullptr);

/// The clearance model of a configuration's released store.
std::shared_ptr<const clearance::AirframeClearanceModel> MakeClearanceModel(const config::Configuration& config);

/// The AirframeFlow a configuration's release needs (its cache key, with the airframe).
flow::AirframeFlowOptions AirframeFlowOptionsFor(const config::Configuration& config);

}  // namespace storesep::trajectory
