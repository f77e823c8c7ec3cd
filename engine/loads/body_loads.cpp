#include "engine/loads/body_loads.hpp"

#include <cmath>
#include <numbers>

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;

/// Force and moment integrals of one velocity component (W for normal/pitch, V for side/yaw).
struct ComponentIntegrals {
  double buoyancy_force = 0.0, buoyancy_moment = 0.0;
  double slender_force = 0.0, slender_moment = 0.0;
  double crossflow_force = 0.0, crossflow_moment = 0.0;
};

ComponentIntegrals Integrate(const BodyStations& st, const Eigen::ArrayXd& c, const AxialVelocities& velocities,
                             double x_moment) {
  ComponentIntegrals out;
  const Eigen::Index n = st.node_count;
  const auto a = st.radius_m.head(n);
  const auto da = st.slope.head(n);
  const auto x = st.x_m.head(n);
  const auto w = st.weight_m.head(n);
  const auto cn = c.head(n);
  const auto lever = x_moment - x;

  // Report eq 42/44 (buoyancy) by parts over the whole length.
  const double a_base = st.radius_m(st.BaseIndex());
  const double c_base = c(st.BaseIndex());
  out.buoyancy_force = a_base * a_base * c_base - (w * 2.0 * a * da * cn).sum();
  out.buoyancy_moment = (x_moment - st.length_m) * a_base * a_base * c_base -
                        (w * (2.0 * lever * a * da - a * a) * cn).sum();

  // Report eq 46/48 (slender body) up to x_s,0.
  const Eigen::Index ns = st.slender_node_count;
  const double a_sep = st.radius_m(st.SeparationIndex());
  const double c_sep = c(st.SeparationIndex());
  out.slender_force = a_sep * a_sep * c_sep;
  out.slender_moment = (x_moment - st.separation_m) * a_sep * a_sep * c_sep +
                       (w.head(ns) * a.head(ns) * a.head(ns) * cn.head(ns)).sum();

  // Report eq 51-54 (viscous crossflow) from x_s,0 to the base.
  const Eigen::Index nc = n - ns;
  // Eq 55 as a lazy expression: this runs at every integrator stage and must not allocate.
  const auto crossflow_speed =
      (velocities.v_star.head(n).tail(nc).square() + velocities.w_star.head(n).tail(nc).square()).sqrt();
  const auto crossflow = w.tail(nc) * a.tail(nc) * crossflow_speed * cn.tail(nc);
  out.crossflow_force = crossflow.sum();
  out.crossflow_moment = (crossflow * lever.tail(nc)).sum();
  return out;
}

}  // namespace

BodyLoadBreakdown ComputeBodyLoads(const BodyStations& stations, const AxialVelocities& velocities,
                                   const ReferenceGeometry& reference, double crossflow_drag_coefficient) {
  const ComponentIntegrals normal = Integrate(stations, velocities.w_star, velocities, reference.moment_center_m);
  const ComponentIntegrals side = Integrate(stations, velocities.v_star, velocities, reference.moment_center_m);

  const double potential_force = 2.0 * kPi / reference.area_m2;
  const double potential_moment = potential_force / reference.length_m;
  const double viscous_force = 2.0 * crossflow_drag_coefficient / reference.area_m2;
  const double viscous_moment = viscous_force / reference.length_m;
  BodyLoadBreakdown loads;
  loads.buoyancy = {potential_force * normal.buoyancy_force, potential_force * side.buoyancy_force,
                    potential_moment * normal.buoyancy_moment, potential_moment * side.buoyancy_moment, 0.0};
  loads.slender_body = {potential_force * normal.slender_force, potential_force * side.slender_force,
                        potential_moment * normal.slender_moment, potential_moment * side.slender_moment, 0.0};
  loads.crossflow = {viscous_force * normal.crossflow_force, viscous_force * side.crossflow_force,
                     viscous_moment * normal.crossflow_moment, viscous_moment * side.crossflow_moment, 0.0};
  return loads;
}

LoadDistribution ComputeLoadDistribution(const BodyStations& stations, const AxialVelocities& velocities,
                                         const ReferenceGeometry& reference, double crossflow_drag_coefficient) {
  const Eigen::Index n = stations.node_count;
  constexpr int k = BodyStations::kNodesPerPanel;
  LoadDistribution out;
  out.x_m = stations.x_m.head(n);
  out.dCN_dx_per_m.resize(n);
  out.dCY_dx_per_m.resize(n);
  const double potential = 2.0 * kPi / reference.area_m2;
  const double viscous = 2.0 * crossflow_drag_coefficient / reference.area_m2;
  for (Eigen::Index panel = 0; panel < n; panel += k) {
    const auto t = stations.x_m.segment(panel, k);
    for (int i = 0; i < k; ++i) {
      // Derivative of the panel's Lagrange interpolant at node i.
      double dv = 0.0, dw = 0.0;
      for (int j = 0; j < k; ++j) {
        double weight;
        if (i == j) {
          weight = 0.0;
          for (int m = 0; m < k; ++m) {
            if (m != i) weight += 1.0 / (t(i) - t(m));
          }
        } else {
          weight = 1.0 / (t(j) - t(i));
          for (int m = 0; m < k; ++m) {
            if (m != i && m != j) weight *= (t(i) - t(m)) / (t(j) - t(m));
          }
        }
        dv += weight * velocities.v_star(panel + j);
        dw += weight * velocities.w_star(panel + j);
      }
      const Eigen::Index node = panel + i;
      const double a = stations.radius_m(node);
      const double da = stations.slope(node);
      const double v = velocities.v_star(node), w = velocities.w_star(node);
      double dcn = potential * a * a * dw;  // buoyancy, eq 42
      double dcy = potential * a * a * dv;  // eq 43
      if (node < stations.slender_node_count) {
        dcn += potential * (2.0 * a * da * w + a * a * dw);  // eq 46
        dcy += potential * (2.0 * a * da * v + a * a * dv);  // eq 47
      } else {
        const double crossflow_speed = std::hypot(v, w);
        dcn += viscous * a * crossflow_speed * w;  // eq 51
        dcy += viscous * a * crossflow_speed * v;  // eq 52
      }
      out.dCN_dx_per_m(node) = dcn;
      out.dCY_dx_per_m(node) = dcy;
    }
  }
  return out;
}

}  // namespace storesep::loads
