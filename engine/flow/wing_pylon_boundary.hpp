#pragma once
// Incompressible aircraft frame I (frames.md; m, velocities per unit free-stream speed): the flow
// tangency conditions of report eq 6 (wing) and eq 7 (pylon) at the lattice control points.
//
// Where beta enters. The lattice is solved in I (report section 3). There the free stream is
// still V, but every slope of a boundary-condition surface is a slope of the stretched geometry:
// alpha' = beta alpha (eq 3), and likewise the wing incidence, twist and camber, alpha_l' =
// beta alpha_l. The externally induced velocities u_i', v_i', w_i' are those of the stretched
// singularities (body point sources fitted to the stretched bodies, thickness strips whose
// strengths carry beta theta), i.e. already incompressible velocities in I: they enter as they are.
// With n = (0, -sin phi, cos phi) the element normal, eq 6 in I reads
//   sum_n A(v, n) Gamma_n / V = beta (alpha + alpha_l) cos phi - n . u_i' / V - beta alpha_l (u_i' / V) cos phi
// and eq 7 (pylon, n = (0, 1, 0) for "dihedral" -pi/2) reads sum_n A(v, n) Gamma_n / V = -n . u_i' / V,
// with A(v, n) = n_v . (velocity at control point v per unit circulation of horseshoe n and of its
// image) = CalcNormalWashMatrix. The right-hand side is b0 + alpha b1: b1 = beta cos phi on the
// wing and 0 on pylons, b0 is everything else (alpha-independent: no external term depends on alpha,
// since the body sources model the bodies in axial flow and the Beskin cross flow is never part of
// the wing problem, report 5.1).
//
// Thread safety: pure functions.

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/flow/prandtl_glauert.hpp"
#include "engine/flow/wing_pylon_layout.hpp"

namespace storesep::flow {

/// The two parts of the right-hand side of report eq 6-7 (dimensionless, per unit V).
struct BoundaryConditionRhs {
  Eigen::VectorXd alpha_independent;  ///< b0: camber, twist, incidence and external velocities
  Eigen::VectorXd per_unit_alpha;     ///< b1: multiplies the compressible alpha (rad)
  Eigen::VectorXd At(double alpha_rad) const { return alpha_independent + alpha_rad * per_unit_alpha; }
};

/// Right-hand sides of report eq 6-7 for the lattice at this Mach number, given the externally
/// induced incompressible velocities u_i' / V at its control points (frame I, same order as the
/// lattice elements, one per element: std::invalid_argument otherwise; see the header comment
/// for the formula).
BoundaryConditionRhs AssembleBoundaryConditions(const WingPylonLattice& lattice, const MachStretch& stretch,
                                                const Vec3Batch& external_velocity_I);

}  // namespace storesep::flow
