#pragma once
// Store body loads in the store loads frame S (x_s aft from the nose, y_s right, z_s up) from
// the velocity field sampled along the axis (report 5.2): buoyancy (eq 42-45), slender body up
// to the separation station (eq 46-49) and viscous crossflow behind it (eq 51-55).
//
// Thread safety: pure functions; ComputeBodyLoads does not allocate (it runs at every integrator
// stage), ComputeLoadDistribution does.

#include <Eigen/Core>

#include "engine/loads/body_stations.hpp"
#include "engine/loads/load_coefficients.hpp"

namespace storesep::loads {

/// The body's load split as the report does (fig 15 and following, `storesep survey loads`).
struct BodyLoadBreakdown {
  LoadCoefficients buoyancy;
  LoadCoefficients slender_body;
  LoadCoefficients crossflow;
  LoadCoefficients Total() const { return buoyancy + slender_body + crossflow; }
};

/// Velocities seen by the store at the stations, per unit store free-stream speed (report eq 40):
/// v_star = V_s* (positive y_s, right), w_star = W_s* (positive z_s, up: upwash).
struct AxialVelocities {
  Eigen::ArrayXd v_star;
  Eigen::ArrayXd w_star;
};

/// Integrates report eq 42-55. The derivative forms of eq 42-49 are integrated by parts so only
/// the sampled velocities (never their derivatives) enter:
///   ∫0^l a² W' dx = a(l)² W(l) − ∫0^l 2 a a' W dx,
///   ∫0^x0 (a² W)' dx = a(x0)² W(x0)   (a(0) = 0),
/// and likewise for the moments, with the lever arm (x_s,m − x_s).
/// Precondition: velocities sized like stations; a pointed nose (a(0) = 0).
BodyLoadBreakdown ComputeBodyLoads(const BodyStations& stations, const AxialVelocities& velocities,
                                   const ReferenceGeometry& reference, double crossflow_drag_coefficient);

/// Axial load distributions at the quadrature nodes, per metre of x_s: the integrands of
/// eq 42-55 (dC_N/dx_s and dC_Y/dx_s), for comparison with measured loadings. Velocity
/// derivatives come from the 4-point Lagrange interpolant of each Gauss panel.
struct LoadDistribution {
  Eigen::ArrayXd x_m;
  Eigen::ArrayXd dCN_dx_per_m;
  Eigen::ArrayXd dCY_dx_per_m;
};
LoadDistribution ComputeLoadDistribution(const BodyStations& stations, const AxialVelocities& velocities,
                                         const ReferenceGeometry& reference, double crossflow_drag_coefficient);

}  // namespace storesep::loads
