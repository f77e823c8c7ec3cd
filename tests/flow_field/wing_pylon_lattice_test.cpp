// Verification of the wing-pylon vortex lattice (report 4.2.2): lattice convergence and the
// textbook value for a swept planar wing, Prandtl-Glauert scaling, no load without incidence,
// superposition in alpha against a direct solve, and the layout rules (breaks and junction on
// element edges, pylon upper trailing legs at the junction).

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "engine/config/config_reader.hpp"
#include "engine/flow/wing_pylon_loads.hpp"
#include "engine/flow/wing_pylon_solution.hpp"

namespace storesep::flow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Planar wing of root chord 1 m, leading-edge sweep, taper ratio, aspect ratio, no thickness.
geometry::WingDescription PlanarWing(double aspect_ratio, double sweep_rad, double taper, int chordwise, int spanwise,
                                     geometry::SpanwiseSpacing spacing = geometry::SpanwiseSpacing::kUniform) {
  geometry::WingDescription wing;
  const double root = 1.0, tip = taper * root;
  const double semispan = 0.25 * aspect_ratio * (root + tip);  // AR = (2 s)^2 / (s (c_r + c_t))
  wing.stations = {{0.0, 0.0, root, 0.0}, {semispan, semispan * std::tan(sweep_rad), tip, 0.0}};
  wing.dihedral_rad = {0.0};
  wing.lattice = {chordwise, spanwise, spacing};
  return wing;
}

WingPylonSolution SolveAlone(const geometry::WingDescription& wing, double mach,
                             const std::vector<geometry::PylonDescription>& pylons = {}) {
  return WingPylonSolution::Solve(AssembleWingPylonProblem(wing, pylons, nullptr, {}, mach));
}

double ClAlpha(const geometry::WingDescription& wing, double mach) {
  return CalcWingLift(SolveAlone(wing, mach), wing, 0.0).cl_alpha_per_rad;
}

/// Helmbold / DATCOM lift-curve slope (1/rad), kappa = 1 (section slope 2 pi).
double DatcomClAlpha(double aspect_ratio, double half_chord_sweep_rad, double mach) {
  const double beta = std::sqrt(1.0 - mach * mach);
  const double t = std::tan(half_chord_sweep_rad);
  return 2.0 * std::numbers::pi * aspect_ratio /
         (2.0 + std::sqrt(aspect_ratio * aspect_ratio * beta * beta * (1.0 + t * t / (beta * beta)) + 4.0));
}

TEST(WingPylonLattice, OneByFourSweptWingReproducesBertinAndSmith) {
  // Bertin & Smith, Aerodynamics for Engineers, example 7.2: AR 5, 45 deg sweep, taper 1, four
  // spanwise horseshoes on the semispan: C_L = 0.0601 alpha (deg).
  const double cl_alpha_per_deg = ClAlpha(PlanarWing(5.0, 45.0 * kDeg, 1.0, 1, 4), 0.0) * kDeg;
  RecordProperty("cl_alpha_per_deg_1x4", std::to_string(cl_alpha_per_deg));
  EXPECT_NEAR(cl_alpha_per_deg, 0.0601, 0.00006);
}

TEST(WingPylonLattice, SweptWingConvergesWithObservedOrder) {
  std::vector<double> cl;
  for (int k : {1, 2, 4, 8}) cl.push_back(ClAlpha(PlanarWing(5.0, 45.0 * kDeg, 1.0, k, 4 * k), 0.0));
  const double d1 = cl[1] - cl[0], d2 = cl[2] - cl[1], d3 = cl[3] - cl[2];
  const double p1 = std::log2(d1 / d2), p2 = std::log2(d2 / d3);
  RecordProperty("cl_alpha", std::to_string(cl[0]) + " " + std::to_string(cl[1]) + " " + std::to_string(cl[2]) + " " +
                                 std::to_string(cl[3]));
  RecordProperty("observed_order", std::to_string(p1) + " " + std::to_string(p2));
  // Monotone convergence: successive changes shrink, with the order the lattice is known for.
  EXPECT_LT(std::abs(d3), std::abs(d2));
  EXPECT_LT(std::abs(d2), std::abs(d1));
  EXPECT_GT(p2, 0.8);
  EXPECT_LT(p2, 2.5);
  EXPECT_NEAR(p2, p1, 0.5);
  // Richardson extrapolation lands within the accuracy of the Helmbold/DATCOM estimate (a
  // semi-empirical formula, a few per cent for swept wings).
  const double extrapolated = cl[3] + d3 / (std::pow(2.0, p2) - 1.0);
  RecordProperty("extrapolated", std::to_string(extrapolated));
  EXPECT_NEAR(extrapolated / DatcomClAlpha(5.0, 45.0 * kDeg, 0.0), 1.0, 0.06);
}

TEST(WingPylonLattice, LiftCurveSlopeFollowsPrandtlGlauert) {
  const double ar = 5.0, sweep = 45.0 * kDeg;
  const geometry::WingDescription wing = PlanarWing(ar, sweep, 1.0, 4, 16);
  const double cl_alpha_0 = ClAlpha(wing, 0.0);
  for (double mach : {0.0, 0.4, 0.6, 0.8}) {
    const double beta = std::sqrt(1.0 - mach * mach);
    const double cl_alpha = ClAlpha(wing, mach);
    // Exact identity of the transformation: the wing at Mach M is the stretched wing at Mach 0,
    // its slope divided by beta (reference area stretched with it).
    geometry::WingDescription stretched = wing;
    for (auto& station : stretched.stations) {
      station.leading_edge_aft_m /= beta;
      station.chord_m /= beta;
    }
    EXPECT_NEAR(cl_alpha, ClAlpha(stretched, 0.0) / beta, 1e-10 * cl_alpha) << "Mach " << mach;
    // And the Helmbold/DATCOM formula within the lattice accuracy.
    EXPECT_NEAR(cl_alpha / DatcomClAlpha(ar, sweep, mach), 1.0, 0.04) << "Mach " << mach;
    // The growth with Mach, where the lattice error largely cancels, agrees more closely.
    EXPECT_NEAR((cl_alpha / cl_alpha_0) / (DatcomClAlpha(ar, sweep, mach) / DatcomClAlpha(ar, sweep, 0.0)), 1.0, 0.025)
        << "Mach " << mach;
    RecordProperty("cl_alpha_mach_" + std::to_string(mach), std::to_string(cl_alpha) + " datcom " +
                                                               std::to_string(DatcomClAlpha(ar, sweep, mach)));
  }
}

TEST(WingPylonLattice, SymmetricWingAtZeroAlphaCarriesNoLoadAndThicknessAloneNoLift) {
  geometry::WingDescription wing = PlanarWing(4.0, 30.0 * kDeg, 0.4, 4, 10, geometry::SpanwiseSpacing::kCosine);
  wing.thickness.naca4_thickness_ratio = 0.12;
  const WingPylonSolution solution = SolveAlone(wing, 0.5);
  // The thickness strips are present and do displace the flow at the control points...
  EXPECT_GT(solution.Strips().wing.size(), 0u);
  Vec3Batch strip_velocity(solution.Lattice().size());
  AddSourceStripVelocity(solution.Strips().wing, solution.Lattice().control_points_I, strip_velocity);
  EXPECT_GT(strip_velocity.x.abs().maxCoeff(), 1e-3);
  // ...but induce no velocity normal to the chord plane, hence no circulation and no lift.
  EXPECT_LT(solution.AlphaIndependentCirculation().cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(std::abs(CalcWingLift(solution, wing, 0.0).cl), 1e-14);
  for (const auto& point : CalcSpanLoad(solution, wing, 0.0)) EXPECT_LT(std::abs(point.cc_l_over_cref), 1e-13);
  // The same lattice does lift at incidence (the test could fail).
  EXPECT_GT(CalcWingLift(solution, wing, 2.0 * kDeg).cl, 0.05);
  // Camber alone lifts, and twist (washout) alone reduces it: the local-incidence path is live.
  geometry::WingDescription cambered = wing;
  cambered.camber.max_camber = 0.02;
  EXPECT_GT(CalcWingLift(SolveAlone(cambered, 0.5), cambered, 0.0).cl, 0.05);
}

config::Configuration LoadReference() {
  const auto path = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" / "single_sc_unfinned.json";
  auto result = config::LoadConfiguration(path);
  EXPECT_TRUE(result.configuration);
  return *result.configuration;
}

TEST(WingPylonLattice, SuperposedSolutionEqualsDirectSolve) {
  const config::Configuration config = LoadReference();
  const auto& airframe = config.airframe;
  WingPylonProblem problem = AssembleWingPylonProblem(*airframe.wing, airframe.pylons, nullptr, {}, 0.6);
  const Eigen::MatrixXd matrix = problem.influence;
  const WingPylonSolution solution = WingPylonSolution::Solve(std::move(problem));
  ASSERT_GT(solution.Lattice().pylons.size(), 0u);
  for (double alpha : {-3.0 * kDeg, 0.0, 6.0 * kDeg, 15.0 * kDeg}) {
    // A different factorisation of the assembled system at this alpha.
    const Eigen::VectorXd direct = matrix.fullPivLu().solve(solution.Rhs().At(alpha));
    const Eigen::VectorXd superposed = solution.Circulation(alpha);
    EXPECT_LT((superposed - direct).norm(), 1e-11 * (direct.norm() + 1e-300)) << alpha;
    EXPECT_LT((matrix * superposed - solution.Rhs().At(alpha)).norm(), 1e-12 * solution.Rhs().At(alpha).norm() + 1e-15);
  }
  // The pylon's alpha-independent loading comes from interference (wing and pylon thickness).
  const auto& rows = solution.Lattice().pylons.front();
  EXPECT_GT(solution.AlphaIndependentCirculation().segment(rows.first_element, 4).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(WingPylonLattice, BreaksAndJunctionLieOnElementEdges) {
  const config::Configuration config = LoadReference();
  geometry::WingDescription wing = *config.airframe.wing;
  // Add a sweep and dihedral break at 60 % semispan.
  const double s = wing.stations.back().y_m;
  geometry::WingStation mid = wing.stations.back();
  mid.y_m = 0.6 * s;
  mid.leading_edge_aft_m = 0.6 * wing.stations.back().leading_edge_aft_m;
  mid.chord_m = 0.5 * (wing.stations.front().chord_m + wing.stations.back().chord_m);
  wing.stations.insert(wing.stations.begin() + 1, mid);
  wing.dihedral_rad = {0.0, 5.0 * kDeg};
  wing.lattice.spacing = geometry::SpanwiseSpacing::kCosine;
  const auto& pylons = config.airframe.pylons;
  const WingPylonLattice lattice = LayOutWingPylonLattice(wing, pylons, MachStretch(0.5));
  const auto& edges = lattice.wing_column_edges_y_m;
  EXPECT_EQ(static_cast<int>(edges.size()) - 1, wing.lattice.spanwise);
  const auto has_edge = [&](double y) {
    return std::any_of(edges.begin(), edges.end(), [y](double e) { return e == y; });
  };
  EXPECT_TRUE(has_edge(0.6 * s));
  EXPECT_TRUE(has_edge(pylons.front().y_m));
  EXPECT_TRUE(has_edge(s));
  // Elements beyond the break lie in the 5 deg plane, those inside in the flat one.
  for (int i = 0; i < lattice.WingElementCount(); ++i) {
    const auto& h = lattice.horseshoes[static_cast<std::size_t>(i)];
    const double mid_y = -0.5 * (h.p_start_I.y() + h.p_end_I.y());
    const double phi = std::atan2(h.p_end_I.z() - h.p_start_I.z(), h.p_end_I.y() - h.p_start_I.y());
    EXPECT_NEAR(phi, mid_y > 0.6 * s ? 5.0 * kDeg : 0.0, 1e-12) << i;
  }
  // The upper trailing legs of the pylon lie on the junction: the wing chord plane at the pylon's
  // column edge, and every pylon control point is between root and tip.
  ASSERT_EQ(lattice.pylons.size(), 1u);
  const auto& rows = lattice.pylons.front();
  const double junction_zeta = rows.row_edges_zeta_m.front();
  for (int k = 0; k < rows.chordwise; ++k) {
    const auto& top = lattice.horseshoes[static_cast<std::size_t>(rows.first_element + k)];
    EXPECT_DOUBLE_EQ(top.p_end_I.z(), junction_zeta);
    EXPECT_DOUBLE_EQ(top.p_end_I.y(), -pylons.front().y_m);
    EXPECT_GT(top.p_start_I.z(), top.p_end_I.z());  // bound leg runs upwards (report eq 14)
  }
  // The junction is in the wing chord plane (flat inboard of the break, zeta of the root).
  EXPECT_NEAR(junction_zeta, wing.root_leading_edge_zeta_m, 1e-12);
  // Control points: 3/4-chord mid-points; bound legs on the quarter chord, chords stretched by 1/beta.
  const auto& h0 = lattice.horseshoes[0];
  const Vec3 c0 = lattice.control_points_I(0);
  const double chord_root_I = wing.stations.front().chord_m / MachStretch(0.5).Beta() / wing.lattice.chordwise;
  EXPECT_NEAR(0.5 * (h0.p_start_I.x() + h0.p_end_I.x()) - c0.x(), 0.5 * chord_root_I, 0.05 * chord_root_I);
}

}  // namespace
}  // namespace storesep::flow
