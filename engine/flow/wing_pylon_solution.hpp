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
// Thread safety: immutable after construction; share it by const reference or shared_ptr.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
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
  Vec3Batch external_velocity_I;  ///< u_i' / V at each control point (bodies + thickness)
  Eigen::MatrixXd influence;      ///< A(v, n) of report eq 6-7 (1/m), CalcNormalWashMatrix with images
  BoundaryConditionRhs rhs;
};

/// Lays out the lattice and strips and assembles matrix and right-hand sides.
/// body_sources: point-source sets in I of the bodies whose velocities enter the boundary
/// condition (the caller passes fuselage, racks and all carried stores; see the header comment).
/// fuselage: profile for fuselage-mounted pylon roots (may be null).
WingPylonProblem AssembleWingPylonProblem(const geometry::WingDescription& wing,
                                          const std::vector<geometry::PylonDescription>& pylons,
                                          const geometry::BodyProfile* fuselage,
                                          std::span<const PointSourceSet* const> body_sources, double mach,
                                          const WingPylonOptions& options = {});

/// The solved wing-pylon lattice at one Mach number.
class WingPylonSolution {
 public:
  /// Factors problem.influence once (Eigen dense partial-pivot LU) and solves for b0 and b1.
  /// The matrix is not kept. Throws std::runtime_error if the lattice matrix is singular.
  static WingPylonSolution Solve(WingPylonProblem problem);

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

 private:
  WingPylonSolution() = default;
  MachStretch stretch_{0.0};
  WingPylonLattice lattice_;
  ThicknessStrips strips_;
  HorseshoeSet horseshoes_;
  BoundaryConditionRhs rhs_;
  Vec3Batch external_velocity_I_;
  Eigen::VectorXd gamma0_, gamma1_;
};

}  // namespace storesep::flow
