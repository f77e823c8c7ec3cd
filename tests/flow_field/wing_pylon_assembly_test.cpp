// The wing-pylon problem as AssembleWingPylonProblem builds it (self and image matrices evaluated
// once each, coplanar thickness-strip terms skipped, in-place LU) against the direct assembly:
// CalcNormalWashMatrix with the image kernels, every strip at every control point, and a
// full-pivot factorisation of its own. Wings with a dihedral break, camber, incidence and a pylon,
// so the strip terms that must be kept are present.

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "engine/common/input_error.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/flow/wing_pylon_solution.hpp"

namespace storesep::flow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

config::Configuration LoadReference() {
  const auto path = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" / "single_sc_unfinned.json";
  auto result = config::LoadConfiguration(path);
  EXPECT_TRUE(result.configuration);
  return *result.configuration;
}

struct DirectAssembly {
  Eigen::MatrixXd symmetric, antisymmetric;
  BoundaryConditionRhs rhs;
};

DirectAssembly AssembleDirectly(const WingPylonProblem& problem) {
  const WingPylonLattice& lattice = problem.lattice;
  Vec3Batch external(lattice.size());
  AddSourceStripVelocity(problem.strips.wing, lattice.control_points_I, external);
  AddSourceStripVelocity(problem.strips.pylon, lattice.control_points_I, external);
  const HorseshoeSet horseshoes(lattice.horseshoes);
  return {CalcNormalWashMatrix(horseshoes, lattice.control_points_I, lattice.normals_I, Symmetry::kWithRightPanelImage),
          CalcNormalWashMatrix(horseshoes, lattice.control_points_I, lattice.normals_I,
                               Symmetry::kWithAntisymmetricRightPanelImage),
          AssembleBoundaryConditions(lattice, problem.stretch, external)};
}

double MaxAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

void ExpectSameProblemAndSolution(const geometry::WingDescription& wing,
                                  const std::vector<geometry::PylonDescription>& pylons, double mach,
                                  const std::string& label) {
  WingPylonProblem problem = AssembleWingPylonProblem(wing, pylons, nullptr, {}, mach);
  const DirectAssembly direct = AssembleDirectly(problem);
  // Matrices: the same sums rounded in another order.
  const double scale = direct.symmetric.cwiseAbs().maxCoeff();
  EXPECT_LT((problem.influence - direct.symmetric).cwiseAbs().maxCoeff(), 1e-14 * scale) << label;
  EXPECT_LT((problem.influence_antisymmetric - direct.antisymmetric).cwiseAbs().maxCoeff(), 1e-14 * scale) << label;
  // Right-hand sides: only terms that are zero to roundoff are left out.
  const double rhs_scale = MaxAbs(direct.rhs.per_unit_alpha);
  EXPECT_LT(MaxAbs(problem.rhs.alpha_independent - direct.rhs.alpha_independent), 1e-15 * rhs_scale) << label;
  EXPECT_EQ(problem.rhs.per_unit_alpha, direct.rhs.per_unit_alpha) << label;
  // Circulations of the solve against a full-pivot factorisation of the direct system.
  const WingPylonSolution solution = WingPylonSolution::Solve(std::move(problem));
  const auto symmetric = direct.symmetric.fullPivLu();
  const auto antisymmetric = direct.antisymmetric.fullPivLu();
  const Eigen::VectorXd gamma0 = symmetric.solve(direct.rhs.alpha_independent);
  const Eigen::VectorXd gamma1 = symmetric.solve(direct.rhs.per_unit_alpha);
  const Eigen::VectorXd gamma_beta = antisymmetric.solve(direct.rhs.per_unit_sideslip);
  // These are comparisons of the mixed-precision path (float LU refined in double; DenseLu).
  EXPECT_EQ(solution.SymmetricLu().precision, LuPrecision::kMixed) << label;
  ASSERT_TRUE(solution.AntisymmetricLu()) << label;
  EXPECT_EQ(solution.AntisymmetricLu()->precision, LuPrecision::kMixed) << label;
  EXPECT_GE(solution.SymmetricLu().refinement_steps, 1) << label;
  EXPECT_LT(MaxAbs(solution.AlphaIndependentCirculation() - gamma0), 1e-12 * MaxAbs(gamma1)) << label;
  EXPECT_LT(MaxAbs(solution.CirculationPerUnitAlpha() - gamma1), 1e-12 * MaxAbs(gamma1)) << label;
  ASSERT_TRUE(solution.HasAntisymmetric()) << label;
  EXPECT_LT(MaxAbs(solution.AntisymmetricCirculationPerUnitSideslip() - gamma_beta), 1e-12 * MaxAbs(gamma_beta)) << label;
}

TEST(WingPylonAssembly, ReferenceWingAndPylonMatchDirectAssembly) {
  const config::Configuration config = LoadReference();
  ExpectSameProblemAndSolution(*config.airframe.wing, config.airframe.pylons, 0.6, "reference");
  // A finer lattice (8 x 96 on the wing, about 800 vortices).
  geometry::WingDescription fine = *config.airframe.wing;
  fine.lattice.chordwise = 8;
  fine.lattice.spanwise = 96;
  ExpectSameProblemAndSolution(fine, config.airframe.pylons, 0.6, "8 x 96");
}

TEST(WingPylonAssembly, SingularLatticeIsAnInputError) {
  // The same pylon twice: two identical sets of horseshoes and control points, so the matrix has
  // equal rows and columns. Its float factors are singular too; the double ones decide.
  const config::Configuration config = LoadReference();
  std::vector<geometry::PylonDescription> twice = config.airframe.pylons;
  twice.push_back(twice.front());
  WingPylonProblem problem = AssembleWingPylonProblem(*config.airframe.wing, twice, nullptr, {}, 0.6);
  try {
    WingPylonSolution::Solve(std::move(problem));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("singular influence matrix"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(WingPylonSolution::Solve(
      AssembleWingPylonProblem(*config.airframe.wing, config.airframe.pylons, nullptr, {}, 0.6)));
}

TEST(WingPylonAssembly, DihedralCamberAndIncidenceKeepTheirStripTerms) {
  const config::Configuration config = LoadReference();
  geometry::WingDescription wing = *config.airframe.wing;
  // A 5 deg dihedral break at 60 % semispan: strips of one segment are not coplanar with control
  // points of the other, nor is the image panel with the left one.
  geometry::WingStation mid = wing.stations.back();
  mid.y_m = 0.6 * wing.stations.back().y_m;
  mid.leading_edge_aft_m = 0.6 * wing.stations.back().leading_edge_aft_m;
  mid.chord_m = 0.5 * (wing.stations.front().chord_m + wing.stations.back().chord_m);
  wing.stations.insert(wing.stations.begin() + 1, mid);
  wing.dihedral_rad = {0.0, 5.0 * kDeg};
  ExpectSameProblemAndSolution(wing, config.airframe.pylons, 0.6, "dihedral break");
  // Camber: alpha_l != 0, so the coplanar strips' in-plane u_i' enters eq 6 and is kept.
  geometry::WingDescription cambered = *config.airframe.wing;
  cambered.camber.max_camber = 0.03;
  ExpectSameProblemAndSolution(cambered, config.airframe.pylons, 0.6, "camber");
  // Incidence: the chord plane is pitched, the report normal (0, -sin phi, cos phi) is not.
  geometry::WingDescription incident = *config.airframe.wing;
  incident.incidence_rad = 2.0 * kDeg;
  ExpectSameProblemAndSolution(incident, config.airframe.pylons, 0.6, "incidence");
  // Strips on the lattice's own columns (spanwise_strips 0): many more coplanar strips to skip.
  geometry::WingDescription coarse = *config.airframe.wing;
  coarse.lattice.spanwise = 8;
  WingPylonOptions per_column;
  per_column.thickness.spanwise_strips = 0;
  WingPylonProblem problem = AssembleWingPylonProblem(coarse, config.airframe.pylons, nullptr, {}, 0.6, per_column);
  const DirectAssembly direct = AssembleDirectly(problem);
  EXPECT_LT(MaxAbs(problem.rhs.alpha_independent - direct.rhs.alpha_independent),
            1e-15 * MaxAbs(direct.rhs.per_unit_alpha));
}

TEST(WingPylonAssembly, WithoutTheAntisymmetricPartOnlyItsMatrixAndSolutionsAreMissing) {
  const config::Configuration config = LoadReference();
  geometry::WingDescription wing = *config.airframe.wing;
  wing.dihedral_rad = {4.0 * kDeg};  // so that the antisymmetric right-hand sides are not zero
  WingPylonProblem full = AssembleWingPylonProblem(wing, config.airframe.pylons, nullptr, {}, 0.6);
  WingPylonProblem symmetric_only =
      AssembleWingPylonProblem(wing, config.airframe.pylons, nullptr, {}, 0.6, {}, /*with_antisymmetric=*/false);
  EXPECT_EQ(symmetric_only.influence_antisymmetric.size(), 0);
  ASSERT_EQ(symmetric_only.influence.rows(), full.influence.rows());
  EXPECT_TRUE(symmetric_only.influence == full.influence);
  EXPECT_EQ(symmetric_only.rhs.per_unit_sideslip, full.rhs.per_unit_sideslip);
  const WingPylonSolution a = WingPylonSolution::Solve(std::move(full));
  const WingPylonSolution s = WingPylonSolution::Solve(std::move(symmetric_only));
  ASSERT_TRUE(a.HasAntisymmetric());
  EXPECT_FALSE(s.HasAntisymmetric());
  // The symmetric part does not depend on whether the other was solved: bit for bit.
  EXPECT_EQ(s.AlphaIndependentCirculation(), a.AlphaIndependentCirculation());
  EXPECT_EQ(s.CirculationPerUnitAlpha(), a.CirculationPerUnitAlpha());
  EXPECT_EQ(s.CirculationPerUnitPitchRate(), a.CirculationPerUnitPitchRate());
  LatticeOnset onset;
  onset.alpha_rad = 0.05;
  onset.w_over_v_A_pm = Vec3(0.0, 1e-3, 0.0);  // a pitch rate is symmetric
  EXPECT_EQ(s.Circulation(onset).symmetric, a.Circulation(onset).symmetric);
  onset.sideslip_rad = 0.02;
  EXPECT_THROW(s.Circulation(onset), std::invalid_argument);
  EXPECT_NO_THROW(a.Circulation(onset));
}

TEST(WingPylonAssembly, FlatWingStripsAreLeftOutAtItsOwnControlPoints) {
  // On the flat reference wing (no dihedral, camber, twist or incidence) every wing strip and its
  // image is coplanar with every wing control point: none enters the external velocity there,
  // although the strips do induce an in-plane velocity at those points.
  const config::Configuration config = LoadReference();
  const WingPylonProblem problem = AssembleWingPylonProblem(*config.airframe.wing, {}, nullptr, {}, 0.6);
  ASSERT_GT(problem.strips.wing.size(), 0u);
  Vec3Batch all_strips(problem.lattice.size());
  AddSourceStripVelocity(problem.strips.wing, problem.lattice.control_points_I, all_strips);
  EXPECT_GT(all_strips.x.abs().maxCoeff(), 1e-3);
  EXPECT_EQ(all_strips.z.abs().maxCoeff(), 0.0);
  EXPECT_EQ(problem.external_velocity_I.x.abs().maxCoeff(), 0.0);
  EXPECT_EQ(problem.external_velocity_I.y.abs().maxCoeff(), 0.0);
  // With the pylon, its strips do reach the wing control points (normal wash, kept).
  const WingPylonProblem with_pylon =
      AssembleWingPylonProblem(*config.airframe.wing, config.airframe.pylons, nullptr, {}, 0.6);
  EXPECT_GT(with_pylon.external_velocity_I.z.head(with_pylon.lattice.WingElementCount()).abs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace storesep::flow
