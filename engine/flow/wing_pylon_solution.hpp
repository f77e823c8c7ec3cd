#pragma once
// Incompressible aircraft frame I (frames.md; m, per unit free-stream speed): the wing-pylon
// vortex-lattice problem of report 4.2.2 (eq 6-14) and its solution for any angle of attack by
// superposition. The influence matrix depends on geometry and Mach number only and the
// right-hand side is linear in alpha, so one LU factorisation per Mach number gives the
// alpha-independent circulations Gamma_0 and those per unit alpha Gamma_1; Gamma(alpha) =
// Gamma_0 + alpha Gamma_1.
//
// External velocities in the boundary condition (report section 2 list, 4.2.2-4.2.3): wing
// thickness (both panels), pylon thickness (all pylons and images), and the point sources of the
// fuselage, the racks and EVERY carried store, released or not, in uniform axial flow. The
// released store is deliberately kept here: the wing-pylon solution is then one per (airframe,
// Mach) and shared by every release and every alpha; the primary-interference removal of the
// released store (report section 2) applies only to the field the store sees (AirframeFlow), not
// to the loading of the wing and pylon, which carried the store until release.
//
// Sideslip and aircraft rotation (issue 16; wing_pylon_boundary.hpp). The loading is then no
// longer symmetric. The lattice stays the left half of a mirrored lattice, and the solution is the
// sum of a symmetric part (self + image matrix, as above) and an antisymmetric part (self - image
// matrix: a second factorisation of the same size, not one of twice the size): left horseshoes
// carry Gamma_s + Gamma_a, their images Gamma_s - Gamma_a. Both right-hand sides are linear in the
// onset, so per-unit solutions superpose here as alpha does: symmetric Gamma_0, Gamma_1 and Gamma_q
// (pitch rate); antisymmetric Gamma_beta (sideslip), Gamma_p, Gamma_r (roll, yaw rates). One
// solution still serves every onset at its Mach number.
//
// Thread safety: immutable after construction; share it by const reference or shared_ptr.

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/flow/dense_lu.hpp"
#include "engine/flow/horseshoe_vortex.hpp"
#include "engine/flow/point_sources.hpp"
#include "engine/flow/prandtl_glauert.hpp"
#include "engine/flow/wing_pylon_boundary.hpp"
#include "engine/flow/wing_pylon_layout.hpp"
#include "engine/flow/wing_pylon_thickness.hpp"
#include "engine/geometry/aircraft_description.hpp"
#include "engine/geometry/body_profile.hpp"

namespace storesep::flow {

struct WingPylonOptions {
  /// Vortex-core radius / min(element chord, bound-leg length) in I (horseshoe_vortex.hpp:
  /// Vatistas n = 2 core; 0.05 changes the velocity at any control point by < 5e-5 relative).
  double core_fraction = kDefaultCoreFraction;
  ThicknessStripOptions thickness;
  bool operator==(const WingPylonOptions&) const = default;
};

/// Everything needed to solve eq 6-7 at one Mach number, before the factorisation.
struct WingPylonProblem {
  MachStretch stretch{0.0};
  WingPylonLattice lattice;
  ThicknessStrips strips;
  /// u_i' / V at each control point (bodies + thickness) as it enters eq 6-7: without the
  /// in-plane velocity of strips coplanar with an element it cannot enter
  /// (AddThicknessVelocityEnteringBoundaryConditions).
  Vec3Batch external_velocity_I;
  Eigen::MatrixXd influence;      ///< A(v, n) of report eq 6-7 (1/m), CalcNormalWashMatrix with images
  /// The antisymmetric part's matrix: self minus image (kWithAntisymmetricRightPanelImage); empty
  /// when assembled without the antisymmetric part.
  Eigen::MatrixXd influence_antisymmetric;
  BoundaryConditionRhs rhs;
};

/// The onset a lattice loading is wanted for (compressible, physical angles): free stream at
/// alpha and sideslip (frames.md signs), plus the aircraft's rotation w about r_c (report 4.2.2's
/// boundary condition with the onset normal wash of -w x (r - r_c), wing_pylon_boundary.hpp).
struct LatticeOnset {
  double alpha_rad = 0.0;
  double sideslip_rad = 0.0;                   ///< > 0: wind from the right
  Vec3 w_over_v_A_pm = Vec3::Zero();           ///< aircraft angular velocity / V∞ (1/m), in A
  Vec3 p_rotation_center_A_m = Vec3::Zero();   ///< point the aircraft rotates about, in A (m)
  /// No sideslip, roll or yaw rate: the loading is symmetric.
  bool IsSymmetric() const { return sideslip_rad == 0.0 && w_over_v_A_pm.x() == 0.0 && w_over_v_A_pm.z() == 0.0; }
};

/// Circulations Gamma' / V (m) of the left-panel and left-pylon horseshoes and of their images.
struct LatticeCirculation {
  Eigen::VectorXd symmetric;      ///< Gamma_s
  Eigen::VectorXd antisymmetric;  ///< Gamma_a (zero for a symmetric onset)
  Eigen::VectorXd Left() const { return symmetric + antisymmetric; }
  Eigen::VectorXd Image() const { return symmetric - antisymmetric; }
};

/// Lays out the lattice and strips and assembles matrix and right-hand sides.
/// body_sources: point-source sets in I of the bodies whose velocities enter the boundary
/// condition (the caller passes fuselage, racks and all carried stores; see the header comment).
/// fuselage: profile for fuselage-mounted pylon roots (may be null).
/// with_antisymmetric = false leaves influence_antisymmetric empty (a flow without sideslip, roll
/// or yaw rate needs only the symmetric part: AirframeFlow::Build); the right-hand sides are all
/// assembled either way (they cost O(n)).
WingPylonProblem AssembleWingPylonProblem(const geometry::WingDescription& wing,
                                          const std::vector<geometry::PylonDescription>& pylons,
                                          const geometry::BodyProfile* fuselage,
                                          std::span<const PointSourceSet* const> body_sources, double mach,
                                          const WingPylonOptions& options = {}, bool with_antisymmetric = true);

/// How one lattice matrix was factored (DenseLu), for provenance and benchmarks.
struct LatticeLuInfo {
  LuPrecision precision = LuPrecision::kDouble;  ///< kMixed: float LU refined in double
  int refinement_steps = 0;                      ///< corrections added (kMixed)
  double rcond = 0.0;                            ///< reciprocal condition estimate (1-norm)
};

/// The solved wing-pylon lattice at one Mach number.
class WingPylonSolution {
 public:
  /// Factors problem.influence and problem.influence_antisymmetric once each (DenseLu: a float
  /// LU refined in double, or in place in double when ill-conditioned) and solves for the per-unit
  /// right-hand sides of each together. The matrices are not kept.
  /// Throws InputError if the symmetric matrix is singular; a singular antisymmetric matrix
  /// (a pylon on its own image) only makes asymmetric onsets unavailable (Circulation throws).
  /// with_antisymmetric = false skips the antisymmetric factorisation, as does a problem assembled
  /// without its matrix: HasAntisymmetric() is then false.
  static WingPylonSolution Solve(WingPylonProblem problem, bool with_antisymmetric = true);

  const MachStretch& Stretch() const { return stretch_; }
  const WingPylonLattice& Lattice() const { return lattice_; }
  const ThicknessStrips& Strips() const { return strips_; }
  const HorseshoeSet& Horseshoes() const { return horseshoes_; }
  const BoundaryConditionRhs& Rhs() const { return rhs_; }
  const Vec3Batch& ExternalVelocity_I() const { return external_velocity_I_; }

  /// Circulations Gamma' / V (m) of the left-panel and left-pylon horseshoes in I at the
  /// compressible angle of attack alpha (rad): Gamma_0 + alpha Gamma_1. Images have the same values.
  Eigen::VectorXd Circulation(double alpha_rad) const { return gamma0_ + alpha_rad * gamma1_; }
  const Eigen::VectorXd& AlphaIndependentCirculation() const { return gamma0_; }
  const Eigen::VectorXd& CirculationPerUnitAlpha() const { return gamma1_; }
  /// Symmetric, per unit reduced pitch rate q / V (1/m) about the origin of A: Gamma' / V in m^2.
  const Eigen::VectorXd& CirculationPerUnitPitchRate() const { return gamma_q_; }
  /// Antisymmetric parts (left-half values): per unit sideslip (rad), and per unit reduced roll
  /// and yaw rates about the origin of A (1/m). Empty when HasAntisymmetric() is false.
  const Eigen::VectorXd& AntisymmetricCirculationPerUnitSideslip() const { return gamma_beta_; }
  const Eigen::VectorXd& AntisymmetricCirculationPerUnitRollRate() const { return gamma_p_; }
  const Eigen::VectorXd& AntisymmetricCirculationPerUnitYawRate() const { return gamma_r_; }
  bool HasAntisymmetric() const { return gamma_beta_.size() == gamma0_.size(); }
  /// How the symmetric and (when it was factored) the antisymmetric matrix were solved.
  const LatticeLuInfo& SymmetricLu() const { return symmetric_lu_; }
  const std::optional<LatticeLuInfo>& AntisymmetricLu() const { return antisymmetric_lu_; }

  /// The loading at an onset. A uniform part of the rotation's onset, (w / V) x r_c, acts as a
  /// change of alpha (its zeta component) and of sideslip (its eta component); its xi component
  /// (axial onset speed) is second order and left out. For a symmetric onset without pitch rate
  /// the symmetric part is Circulation(alpha) bit for bit. Throws std::invalid_argument for an
  /// asymmetric onset when HasAntisymmetric() is false.
  LatticeCirculation Circulation(const LatticeOnset& onset) const;

 private:
  WingPylonSolution() = default;
  MachStretch stretch_{0.0};
  WingPylonLattice lattice_;
  ThicknessStrips strips_;
  HorseshoeSet horseshoes_;
  BoundaryConditionRhs rhs_;
  Vec3Batch external_velocity_I_;
  Eigen::VectorXd gamma0_, gamma1_, gamma_q_;
  Eigen::VectorXd gamma_beta_, gamma_p_, gamma_r_;
  LatticeLuInfo symmetric_lu_;
  std::optional<LatticeLuInfo> antisymmetric_lu_;
};

}  // namespace storesep::flow
