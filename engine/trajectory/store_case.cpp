#include "engine/trajectory/store_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/dynamics/atmosphere.hpp"
#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/gravity.hpp"
#include "engine/loads/fin_lift_slope.hpp"

namespace storesep::trajectory {

Vec3 FlightState::AirVelocity_A() const {
  return -speed_mps * Vec3(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));
}

FlightState ResolveFlight(const config::FlightCondition& flight) {
  const dynamics::AtmosphereState air = dynamics::CalcUsStandardAtmosphere1976(flight.altitude_m);
  FlightState state;
  state.mach = flight.mach;
  state.speed_mps = flight.velocity_mps.value_or(flight.mach * air.speed_of_sound_mps);
  state.density_kg_m3 = flight.density_kg_m3.value_or(air.density_kgpm3);
  state.alpha_rad = flight.alpha_rad;
  state.flight_path_rad = flight.flight_path_rad;
  state.g_A = dynamics::CalcGravityInAircraftFrame(flight.alpha_rad, flight.flight_path_rad);
  return state;
}

double EjectorFootModel::ForceAt(double travel_m) const {
  if (travel_m >= stroke_m) return 0.0;
  if (force_N) return *force_N;
  const auto& s = table_stroke_m;
  const double x = std::max(travel_m, 0.0);
  const auto it = std::upper_bound(s.begin(), s.end(), x);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, s.size() - 1);
  const double w = (x - s[i - 1]) / (s[i] - s[i - 1]);
  return table_force_N[i - 1] + w * (table_force_N[i] - table_force_N[i - 1]);
}

flow::AirframeFlowOptions AirframeFlowOptionsFor(const config::Configuration& config) {
  flow::AirframeFlowOptions options;
  options.mach = config.flight.mach;
  options.alpha_rad = config.flight.alpha_rad;
  if (config.release) {
    options.released_store = config.release->store;
    options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, config.release->store);
  }
  return options;
}

std::shared_ptr<const clearance::AirframeClearanceModel> MakeClearanceModel(const config::Configuration& config) {
  if (!config.release) throw std::invalid_argument("the configuration has no /release");
  return std::make_shared<const clearance::AirframeClearanceModel>(config.airframe, config.release->store,
                                                                   config.clearance.model);
}

StoreCase MakeStoreCase(const config::Configuration& config,
                        std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model) {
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
  const loads::ReferenceGeometry reference{std::numbers::pi * a_max * a_max, 2.0 * a_max,
                                           type.mass.moment_center_aft_of_nose_m};

  std::optional<loads::EmpennageLoadModel> empennage;
  if (type.empennage) {
    const auto& fins = *type.empennage;
    loads::FinLiftSlope slope = loads::FinLiftSlopeFromPlanform(fins.planform, fins.semispan_m, fins.body_radius_m);
    if (fins.lift_curve_slope_per_rad) slope.per_rad = *fins.lift_curve_slope_per_rad;
    empennage.emplace(fins, reference, slope);
  }

  // Carriage: the moment center on the axis, the attitude from the carriage incidence, yaw and roll.
  dynamics::RigidBodyState carriage;
  carriage.p_AO_A = store->placement.AxisPoint_A(type.mass.moment_center_aft_of_nose_m);
  carriage.q_AB = dynamics::QuaternionFromYawPitchRoll(
      {store->placement.yaw_rad, store->placement.incidence_rad, store->roll_rad});
  const Mat3 R_AB = carriage.q_AB.toRotationMatrix();
  const Vec3 down_normal_A = R_AB.col(2);  // body z: normal to the axis in the vertical plane

  // Report 6.2: ejection velocity normal to the axis in the vertical plane and a pitch rate.
  dynamics::RigidBodyState initial = carriage;
  initial.p_AO_A += release.initial_drop_m * down_normal_A;
  initial.v_AO_A = release.ejection_velocity_mps * down_normal_A;
  initial.w_AB_B = Vec3(0.0, release.ejection_pitch_rate_radps, 0.0);

  std::vector<EjectorFootModel> ejectors;
  for (const auto& foot : release.ejectors) {
    EjectorFootModel model;
    model.p_O_foot_B = Vec3(type.mass.moment_center_aft_of_nose_m - foot.x_aft_of_nose_m, 0.0, 0.0);
    model.stroke_m = foot.stroke_m;
    model.force_N = foot.force_N;
    model.table_stroke_m = foot.table_stroke_m;
    model.table_force_N = foot.table_force_N;
    ejectors.push_back(std::move(model));
  }

  StoreCase store_case{store->name,
                   ResolveFlight(config.flight),
                   dynamics::MassProperties::AboutMomentCenter(type.mass.mass_kg, type.mass.p_O_cg_B, type.mass.inertia_O_B),
                   std::move(profile),
                   std::move(body_loads),
                   reference,
                   type.axial_force_coefficient,
                   type.crossflow_drag_coefficient,
                   std::move(empennage),
                   std::move(ejectors),
                   down_normal_A,
                   carriage,
                   initial,
                   config.trajectory,
                   clearance_model ? std::move(clearance_model) : MakeClearanceModel(config),
                   config.clearance};
  return store_case;
}

}  // namespace storesep::trajectory
