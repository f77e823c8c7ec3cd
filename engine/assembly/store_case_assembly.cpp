#include "engine/assembly/store_case_assembly.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "engine/assembly/flight_resolution.hpp"
#include "engine/assembly/option_conversion.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/loads/fin_lift_slope.hpp"

namespace storesep::assembly {

std::shared_ptr<const clearance::AirframeClearanceModel> MakeClearanceModel(const config::Configuration& config) {
  if (!config.release) throw std::invalid_argument("the configuration has no /release");
  auto model = std::make_shared<const clearance::AirframeClearanceModel>(config.airframe, config.release->store,
                                                                        ClearanceOptionsFrom(config.clearance).model);
  if (model->Components().empty()) return nullptr;
  return model;
}

namespace {

// The airframe as the clearance model sees it: of each store type only the shape, the moment
// center (where the fins and the carriage axis point are placed) and the empennage enter
// AirframeClearanceModel; mass, CG, inertia and the aerodynamic coefficients, which a Monte Carlo
// study disperses run by run, are reset so that they do not change the key.
geometry::AirframeDescription ClearanceGeometryOf(const geometry::AirframeDescription& airframe) {
  geometry::AirframeDescription geometry = airframe;
  for (auto& [name, type] : geometry.store_types) {
    const geometry::StoreType& given = airframe.store_types.at(name);
    type = geometry::StoreType{};
    type.name = given.name;
    type.shape = given.shape;
    type.mass.moment_center_aft_of_nose_m = given.mass.moment_center_aft_of_nose_m;
    type.empennage = given.empennage;
  }
  return geometry;
}

}  // namespace

std::shared_ptr<const clearance::AirframeClearanceModel> ClearanceModelMemo::For(const config::Configuration& config) {
  if (!config.release) throw std::invalid_argument("the configuration has no /release");
  Key key{ClearanceGeometryOf(config.airframe), config.release->store, ClearanceOptionsFrom(config.clearance).model};
  if (key_ && key_->released_store == key.released_store && key_->options == key.options &&
      key_->airframe == key.airframe) {
    return model_;
  }
  // Forgotten first: a build that throws leaves no stale key behind.
  key_.reset();
  model_ = MakeClearanceModel(config);
  ++built_;
  key_ = std::move(key);
  return model_;
}

namespace {

// The case; its clearance model (null: nothing to clear) is asked for last, after the checks of
// the store itself, so that their messages come first.
trajectory::StoreCase MakeStoreCaseWithModel(
    const config::Configuration& config,
    const std::function<std::shared_ptr<const clearance::AirframeClearanceModel>()>& clearance_model) {
  if (!config.release) throw std::invalid_argument("the configuration has no /release");
  const auto& release = *config.release;
  const geometry::StoreInstance* store = config.airframe.FindStore(release.store);
  if (!store) throw std::invalid_argument("released store \"" + release.store + "\" is not in /stores");
  const geometry::StoreType& type = config.airframe.store_types.at(store->type);
  geometry::BodyProfile profile(config.airframe.shapes.at(type.shape).profile);

  const double separation_m =
      type.separation.use_hopkins ? loads::HopkinsSeparationStation(profile) : type.separation.x_over_length * profile.Length();
  auto body_loads = std::make_shared<const loads::SelectedBodyLoads>(
      type.body_loads, profile, loads::MakeBodyStations(profile, separation_m, config.trajectory.body_stations));
  const double a_max = profile.MaxRadius();
  const loads::ReferenceGeometry reference{.area_m2 = std::numbers::pi * a_max * a_max,
                                           .length_m = 2.0 * a_max,
                                           .moment_center_m = type.mass.moment_center_aft_of_nose_m};

  std::optional<loads::EmpennageLoadModel> empennage;
  if (type.empennage) {
    const auto& fins = *type.empennage;
    // The tail-alone slope at the flight Mach number, the one the flow's Prandtl-Glauert stretch
    // uses (AirframeFlowOptionsFor): the store case is built per run from that run's flight.
    loads::FinLiftSlope slope =
        loads::FinLiftSlopeFromPlanform(fins.planform, fins.semispan_m, fins.body_radius_m, config.flight.mach);
    if (fins.lift_curve_slope_per_rad) slope.per_rad = *fins.lift_curve_slope_per_rad;  // as given, at every Mach
    empennage.emplace(fins, reference, slope);
  }

  // Carriage: the moment center on the axis, the attitude from the carriage incidence, yaw and roll.
  dynamics::RigidBodyState carriage;
  carriage.p_AO_A = store->placement.AxisPoint_A(type.mass.moment_center_aft_of_nose_m);
  carriage.q_AB = dynamics::QuaternionFromYawPitchRoll(
      {store->placement.yaw_rad, store->placement.incidence_rad, store->roll_rad});
  const Mat3 R_AB = carriage.q_AB.toRotationMatrix();
  const Vec3 down_normal_A = R_AB.col(2);  // body z: normal to the axis in the vertical plane

  // Report 6.2: ejection velocity normal to the axis in the vertical plane and a pitch rate; the
  // lateral velocity along the carriage body y (right) and the yaw and roll rates beside them.
  dynamics::RigidBodyState initial = carriage;
  initial.p_AO_A += release.initial_drop_m * down_normal_A;
  initial.v_AO_A = release.ejection_velocity_mps * down_normal_A;
  if (release.lateral_velocity_mps != 0.0) initial.v_AO_A += release.lateral_velocity_mps * R_AB.col(1);
  initial.w_AB_B = Vec3(release.roll_rate_radps, release.ejection_pitch_rate_radps, release.yaw_rate_radps);

  std::vector<trajectory::EjectorFootModel> ejectors;
  for (const auto& foot : release.ejectors) {
    // The rack frame is the store's carriage attitude: y right, z down; cant turns z towards y.
    ejectors.push_back({.p_O_foot_B = Vec3(type.mass.moment_center_aft_of_nose_m - foot.x_aft_of_nose_m, foot.lateral_offset_m, 0.0),
                        .direction_B = Vec3(0.0, std::sin(foot.cant_rad), std::cos(foot.cant_rad)),
                        .fixed_in_rack = foot.direction == config::EjectorDirection::kRack,
                        .stroke_m = foot.stroke_m,
                        .delay_s = foot.delay_s,
                        .force_N = foot.force_N,
                        .table_stroke_m = foot.table_stroke_m,
                        .table_force_N = foot.table_force_N,
                        .table_time_s = foot.time_table_s,
                        .table_time_force_N = foot.time_table_force_N});
  }

  return trajectory::StoreCase{
      .store_name = store->name,
      .flight = ResolveFlight(config.flight),
      .mass = dynamics::MassProperties::AboutMomentCenter(type.mass.mass_kg, type.mass.p_O_cg_B, type.mass.inertia_O_B),
      .profile = std::move(profile),
      .body_loads = std::move(body_loads),
      .reference = reference,
      .axial_force_coefficient = type.axial_force_coefficient,
      .crossflow_drag_coefficient = type.crossflow_drag_coefficient,
      .empennage = std::move(empennage),
      .ejectors = std::move(ejectors),
      .ejector_direction_A = down_normal_A,
      .carriage_state = carriage,
      .initial_state = initial,
      .hook_delay_s = release.hook_delay_s,
      .options = TrajectoryOptionsFrom(config.trajectory),
      .integration = IntegrationOptionsFrom(config.trajectory),
      .clearance_model = clearance_model(),
      .clearance = ClearanceOptionsFrom(config.clearance),
  };
}

}  // namespace

trajectory::StoreCase MakeStoreCase(const config::Configuration& config,
                                    std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model) {
  return MakeStoreCaseWithModel(config, [&] { return clearance_model ? std::move(clearance_model) : MakeClearanceModel(config); });
}

trajectory::StoreCase MakeStoreCase(const config::Configuration& config, ClearanceModelMemo& memo) {
  return MakeStoreCaseWithModel(config, [&] { return memo.For(config); });
}

}  // namespace storesep::assembly
