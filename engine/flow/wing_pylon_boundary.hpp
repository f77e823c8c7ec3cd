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
// Sideslip and aircraft rotation (issue 16). The lattice is the left half of a mirrored lattice
// whose right half (the images) may carry other circulations: Gamma_left = Gamma_s + Gamma_a,
// Gamma_image = Gamma_s - Gamma_a. The symmetric part Gamma_s solves A_s Gamma_s = b_s with the
// matrix above (self + image); the antisymmetric part solves A_a Gamma_a = b_a with the matrix of
// self - image (CalcNormalWashMatrix, kWithAntisymmetricRightPanelImage). Each onset term is a
// normal wash -n . u_onset, a slope, so it takes the factor beta in I like alpha (eq 3):
//  - sideslip beta_s (> 0: wind from the right, the air moves towards -eta, frames.md): the air
//    velocity (0, -V beta_s, 0) gives b = beta n_eta beta_s: -beta sin phi on the wing (the
//    dihedral effect), beta on a left pylon. Its image sees +V beta_s: antisymmetric.
//  - rotation w of the aircraft about r_c: the air at a point r of the aircraft moves at
//    -w x (r - r_c) relative to it, so b = beta n . ((w / V) x (r - r_c)) at the physical control
//    point r = (beta xi', eta, zeta). Split as (w / V) x r (per unit rate about the origin of A,
//    below) minus the uniform (w / V) x r_c, which the caller adds as a change of alpha (its zeta
//    part) and of sideslip (its eta part); its xi part changes the axial onset speed, second order.
//    Pitch q: b_q = -beta n_zeta xi (symmetric). Roll p: b_p = beta (n_zeta eta - n_eta zeta) and
//    yaw r: b_r = beta n_eta xi (both antisymmetric: the image's normal and position mirror).
// External velocities (bodies, thickness) enter b_s only: the right wing is taken to carry the
// mirror image of the left's pylons, racks and stores (report eq 13-14 images), whose velocities in
// axial flow at the image control points mirror those at the left ones. The body sources and the
// thickness strips keep their strengths at sideslip and under rotation: they are fitted to the
// axial onset, which changes by O(beta_s^2) and, under rotation, by the xi part of w x r only,
// second order in the reduced rates; the lateral onset on a pylon is a lifting, not a thickness,
// effect and is in b_beta.
//
// Thread safety: pure functions.

#include <span>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/flow/prandtl_glauert.hpp"
#include "engine/flow/source_strip.hpp"
#include "engine/flow/wing_pylon_layout.hpp"

namespace storesep::flow {

/// The two parts of the right-hand side of report eq 6-7 (dimensionless, per unit V).
struct BoundaryConditionRhs {
  Eigen::VectorXd alpha_independent;  ///< b0: camber, twist, incidence and external velocities
  Eigen::VectorXd per_unit_alpha;     ///< b1: multiplies the compressible alpha (rad)
  /// Symmetric, per unit reduced pitch rate q / V (1/m) about the origin of A (m).
  Eigen::VectorXd per_unit_pitch_rate;
  /// Antisymmetric parts (left-half values; the images take the opposite): per unit sideslip
  /// (rad) and per unit reduced roll and yaw rates p / V, r / V (1/m) about the origin of A (m).
  Eigen::VectorXd per_unit_sideslip, per_unit_roll_rate, per_unit_yaw_rate;
  Eigen::VectorXd At(double alpha_rad) const { return alpha_independent + alpha_rad * per_unit_alpha; }
};

/// Right-hand sides of report eq 6-7 for the lattice at this Mach number, given the externally
/// induced incompressible velocities u_i' / V at its control points (frame I, same order as the
/// lattice elements, one per element: std::invalid_argument otherwise; see the header comment
/// for the formula).
BoundaryConditionRhs AssembleBoundaryConditions(const WingPylonLattice& lattice, const MachStretch& stretch,
                                                const Vec3Batch& external_velocity_I);

/// Adds to external_velocity_I (per unit V, one per lattice element) the velocity of each
/// thickness strip at each control point where it can enter eq 6-7, i.e. all pairs except a
/// strip coplanar with the element at an element whose right-hand side has no u_i' term. Why
/// those vanish exactly: in the strip's own plane the sheet's velocity is its principal value
/// sigma / (4 pi) sum_k L_k nu_k (source_strip.hpp; the +-sigma / 2 normal jump is the thickness
/// itself, and the boundary condition holds on the mean surface), and every edge normal
/// nu_k = e_k x n_s / |e_k| is orthogonal to the strip normal n_s. So when the element normal n is
/// +-n_s the normal wash n . u of the strip is zero (to roundoff, 1e-16 of |u|), and eq 6's only
/// other external term, beta alpha_l u_i' cos phi, vanishes where alpha_l = 0 (a flat element)
/// and on pylons (eq 7 has none). On a flat wing without dihedral that is every wing strip and
/// its image at every wing control point, and each pylon's own strips at its control points.
/// Kept: strips of another dihedral segment or of the image of a dihedral panel, wing strips at
/// pylon control points and pylon strips at wing ones (their normal wash is not zero), and all
/// strips at cambered, twisted or incident elements (their in-plane u_i' enters through alpha_l).
/// Coplanar means within half the source_strip kernel's on-plane tolerance and with normals
/// parallel to 1e-14, so every skipped term is one the kernel evaluates in the plane.
/// Throws std::invalid_argument unless external_velocity_I has one entry per element.
void AddThicknessVelocityEnteringBoundaryConditions(std::span<const SourceStrip> strips, const WingPylonLattice& lattice,
                                                    Vec3Batch& external_velocity_I);

}  // namespace storesep::flow
