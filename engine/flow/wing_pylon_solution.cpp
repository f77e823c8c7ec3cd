#include "engine/flow/wing_pylon_solution.hpp"

#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "engine/common/input_error.hpp"
#include "engine/flow/dense_lu.hpp"

namespace storesep::flow {

WingPylonProblem AssembleWingPylonProblem(const geometry::WingDescription& wing,
                                          const std::vector<geometry::PylonDescription>& pylons,
                                          const geometry::BodyProfile* fuselage,
                                          std::span<const PointSourceSet* const> body_sources, double mach,
                                          const WingPylonOptions& options, bool with_antisymmetric) {
  WingPylonProblem problem;
  problem.stretch = MachStretch(mach);
  problem.lattice = LayOutWingPylonLattice(wing, pylons, problem.stretch, options.core_fraction);
  problem.strips = LayOutThicknessStrips(&wing, pylons, fuselage, problem.stretch, options.thickness);

  const WingPylonLattice& lattice = problem.lattice;
  problem.external_velocity_I = Vec3Batch(lattice.size());
  for (const PointSourceSet* body : body_sources) body->AddInducedVelocity(lattice.control_points_I, problem.external_velocity_I);
  AddThicknessVelocityEnteringBoundaryConditions(problem.strips.wing, lattice, problem.external_velocity_I);
  AddThicknessVelocityEnteringBoundaryConditions(problem.strips.pylon, lattice, problem.external_velocity_I);

  // The image horseshoe's velocity at a control point p is the mirror (eta -> -eta) of the
  // horseshoe's own velocity at the mirrored point p~, so its normal wash there is n~ . v(p~) with
  // the mirrored normal n~. Each pair is evaluated once at p and once at p~ and both matrices are
  // written from those two evaluations (CalcMirroredNormalWashMatrices); without the antisymmetric
  // part its matrix is neither evaluated nor allocated.
  const HorseshoeSet horseshoes(lattice.horseshoes);
  CalcMirroredNormalWashMatrices(horseshoes, lattice.control_points_I, lattice.normals_I, problem.influence,
                                 with_antisymmetric ? &problem.influence_antisymmetric : nullptr);
  problem.rhs = AssembleBoundaryConditions(lattice, problem.stretch, problem.external_velocity_I);
  return problem;
}

WingPylonSolution WingPylonSolution::Solve(WingPylonProblem problem, bool with_antisymmetric) {
  // Factored in place (DenseLu): no copy of the n^2 matrix into fresh pages, which cost about as
  // much as a third of the factorisation itself at n = 3000.
  const DenseLu lu(problem.influence);
  // Partial pivoting does not detect singularity; a vanishing reciprocal condition estimate does.
  const double rcond = lu.Rcond();
  // Only the geometry makes it singular (coincident or degenerate panels, e.g. two pylons at the
  // same span station): an input error, reported on the wing that carries the lattice.
  if (!(rcond > 1e-14)) {
    std::ostringstream message;
    message << "wing-pylon lattice: singular influence matrix (reciprocal condition number " << rcond
            << "): coincident or degenerate panels";
    throw InputError("/wing", message.str());
  }
  WingPylonSolution solution;
  solution.gamma0_ = lu.Solve(problem.rhs.alpha_independent);
  solution.gamma1_ = lu.Solve(problem.rhs.per_unit_alpha);
  solution.gamma_q_ = lu.Solve(problem.rhs.per_unit_pitch_rate);
  if (with_antisymmetric && problem.influence_antisymmetric.size() > 0) {
    const DenseLu lu_a(problem.influence_antisymmetric);
    if (lu_a.Rcond() > 1e-14) {
      solution.gamma_beta_ = lu_a.Solve(problem.rhs.per_unit_sideslip);
      solution.gamma_p_ = lu_a.Solve(problem.rhs.per_unit_roll_rate);
      solution.gamma_r_ = lu_a.Solve(problem.rhs.per_unit_yaw_rate);
    }
  }
  solution.stretch_ = problem.stretch;
  solution.horseshoes_ = HorseshoeSet(problem.lattice.horseshoes);
  solution.lattice_ = std::move(problem.lattice);
  solution.strips_ = std::move(problem.strips);
  solution.rhs_ = std::move(problem.rhs);
  solution.external_velocity_I_ = std::move(problem.external_velocity_I);
  return solution;
}

LatticeCirculation WingPylonSolution::Circulation(const LatticeOnset& onset) const {
  const Vec3& w = onset.w_over_v_A_pm;
  LatticeCirculation gamma;
  // Only nonzero terms are added, so that a plain alpha gives Circulation(alpha) bit for bit.
  double alpha_rad = onset.alpha_rad, sideslip_rad = onset.sideslip_rad;
  if (w != Vec3::Zero()) {
    // The air at r moves at -(w / V) x (r - r_c) per unit V: the uniform part +(w / V) x r_c is
    // an air velocity with zeta component -delta alpha and eta component -delta beta.
    const Vec3 uniform = w.cross(onset.p_rotation_center_A_m);
    alpha_rad -= uniform.z();
    sideslip_rad -= uniform.y();
  }
  gamma.symmetric = Circulation(alpha_rad);
  if (w.y() != 0.0) gamma.symmetric += w.y() * gamma_q_;
  gamma.antisymmetric = Eigen::VectorXd::Zero(gamma0_.size());
  if (sideslip_rad == 0.0 && w.x() == 0.0 && w.z() == 0.0) return gamma;
  if (!HasAntisymmetric()) {
    throw std::invalid_argument(
        "wing-pylon lattice: the antisymmetric part (sideslip, roll or yaw rate) was not solved or its matrix is singular");
  }
  if (sideslip_rad != 0.0) gamma.antisymmetric += sideslip_rad * gamma_beta_;
  if (w.x() != 0.0) gamma.antisymmetric += w.x() * gamma_p_;
  if (w.z() != 0.0) gamma.antisymmetric += w.z() * gamma_r_;
  return gamma;
}

}  // namespace storesep::flow
