#include "engine/flow/wing_pylon_solution.hpp"

#include <initializer_list>
#include <sstream>
#include <utility>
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
  // The per-unit right-hand sides of one matrix are solved together (one refinement loop,
  // DenseLu). Mixed precision keeps the double matrix for the residuals, and factors a float
  // copy (n^2 * 4 bytes more while it is solved); a double fallback factors in place.
  const auto solve = [](Eigen::MatrixXd& matrix, std::initializer_list<const Eigen::VectorXd*> rhs) {
    Eigen::MatrixXd b(matrix.rows(), static_cast<Eigen::Index>(rhs.size()));
    Eigen::Index j = 0;
    for (const Eigen::VectorXd* column : rhs) b.col(j++) = *column;
    DenseLu lu(matrix);
    Eigen::MatrixXd x = lu.SolveColumns(b);
    return std::pair{std::move(x), LatticeLuInfo{lu.Precision(), lu.RefinementSteps(), lu.Rcond()}};
  };
  const auto [gamma_s, lu_s] = solve(problem.influence, {&problem.rhs.alpha_independent, &problem.rhs.per_unit_alpha,
                                                          &problem.rhs.per_unit_pitch_rate});
  // Partial pivoting does not detect singularity; a vanishing reciprocal condition estimate does.
  // Only the geometry makes it singular (coincident or degenerate panels, e.g. two pylons at the
  // same span station): an input error, reported on the wing that carries the lattice.
  const double rcond = lu_s.rcond;
  if (!(rcond > 1e-14)) {
    std::ostringstream message;
    message << "wing-pylon lattice: singular influence matrix (reciprocal condition number " << rcond
            << "): coincident or degenerate panels";
    throw InputError("/wing", message.str());
  }
  WingPylonSolution solution;
  solution.symmetric_lu_ = lu_s;
  solution.gamma0_ = gamma_s.col(0);
  solution.gamma1_ = gamma_s.col(1);
  solution.gamma_q_ = gamma_s.col(2);
  if (with_antisymmetric && problem.influence_antisymmetric.size() > 0) {
    const auto [gamma_a, lu_a] = solve(problem.influence_antisymmetric, {&problem.rhs.per_unit_sideslip,
                                                                            &problem.rhs.per_unit_roll_rate,
                                                                            &problem.rhs.per_unit_yaw_rate});
    solution.antisymmetric_lu_ = lu_a;
    if (lu_a.rcond > 1e-14) {
      solution.gamma_beta_ = gamma_a.col(0);
      solution.gamma_p_ = gamma_a.col(1);
      solution.gamma_r_ = gamma_a.col(2);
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
