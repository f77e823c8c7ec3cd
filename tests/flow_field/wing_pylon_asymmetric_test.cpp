// Verification of the asymmetric wing-pylon loading (issue 16): sideslip and aircraft rotation.
// The symmetric + antisymmetric solution on the mirrored lattice against one dense solve of the
// explicit full-span lattice built here (both halves as unknowns), the dihedral effect C_l_beta,
// the roll damping C_l_p and the pitch-rate lift C_L_q against lifting-line and thin-airfoil
// results computed independently here, and the default onset reproducing the symmetric flow bit
// for bit.

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "engine/flow/airframe_flow.hpp"
#include "engine/flow/source_strip.hpp"
#include "engine/flow/wing_pylon_loads.hpp"
#include "engine/flow/wing_pylon_solution.hpp"
#include "engine/geometry/wing_geometry.hpp"

namespace storesep::flow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Rectangular-or-tapered wing of root chord 1 m, leading-edge sweep, taper, aspect ratio, one
/// dihedral, no thickness (unless given).
geometry::WingDescription Wing(double aspect_ratio, double sweep_rad, double taper, double dihedral_rad, int chordwise,
                               int spanwise) {
  geometry::WingDescription wing;
  const double root = 1.0, tip = taper * root;
  const double semispan = 0.25 * aspect_ratio * (root + tip);
  wing.stations = {{0.0, 0.0, root, 0.0}, {semispan, semispan * std::tan(sweep_rad), tip, 0.0}};
  wing.dihedral_rad = {dihedral_rad};
  wing.lattice = {chordwise, spanwise, geometry::SpanwiseSpacing::kFullCosine};
  return wing;
}

/// Elliptic planform of aspect ratio ar and semispan s with a straight quarter-chord line: chords
/// c0 sqrt(1 - (y/s)^2) at `stations` stations spaced as cos, the tip station at 1e-3 c0 (a chord
/// must be positive); one dihedral for the whole panel.
geometry::WingDescription EllipticWing(double ar, double semispan, double dihedral_rad, int stations, int chordwise) {
  geometry::WingDescription wing;
  const double c0 = 8.0 * semispan / (std::numbers::pi * ar);
  for (int k = 0; k < stations; ++k) {
    const double y = semispan * std::sin(0.5 * std::numbers::pi * k / (stations - 1));
    const double c = k + 1 == stations ? 1e-3 * c0 : c0 * std::sqrt(1.0 - (y / semispan) * (y / semispan));
    wing.stations.push_back({y, 0.25 * (c0 - c), c, 0.0});
    if (k > 0) wing.dihedral_rad.push_back(dihedral_rad);
  }
  wing.lattice = {chordwise, stations - 1, geometry::SpanwiseSpacing::kUniform};
  return wing;
}

double EllipticChord(double ar, double semispan, double y) {
  const double c0 = 8.0 * semispan / (std::numbers::pi * ar);
  return c0 * std::sqrt(std::max(1.0 - (y / semispan) * (y / semispan), 1e-300));
}

std::shared_ptr<const WingPylonSolution> SolveAlone(const geometry::WingDescription& wing, double mach,
                                                    const std::vector<geometry::PylonDescription>& pylons = {}) {
  return std::make_shared<const WingPylonSolution>(
      WingPylonSolution::Solve(AssembleWingPylonProblem(wing, pylons, nullptr, {}, mach)));
}

LatticeLoads LoadsAt(const std::shared_ptr<const WingPylonSolution>& solution, const geometry::WingDescription& wing,
                     const LatticeOnset& onset) {
  return CalcLatticeLoads(WingPylonField(solution, onset), wing);
}

Vec3 Mirror(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

/// A swept, tapered, twisted wing with dihedral, thickness and a wing pylon: every term of the
/// boundary condition is present.
geometry::AirframeDescription TestAirframe() {
  geometry::AirframeDescription airframe;
  geometry::WingDescription wing = Wing(4.0, 30.0 * kDeg, 0.5, 6.0 * kDeg, 3, 10);
  wing.incidence_rad = 1.5 * kDeg;
  wing.stations.back().twist_rad = -2.0 * kDeg;
  wing.thickness.naca4_thickness_ratio = 0.06;
  wing.root_leading_edge_xi_m = -3.0;
  wing.root_leading_edge_zeta_m = 0.4;
  airframe.wing = wing;
  geometry::PylonDescription pylon;
  pylon.name = "P";
  pylon.y_m = 0.6;
  pylon.root_chord_m = 0.5;
  pylon.tip_chord_m = 0.4;
  pylon.height_m = 0.2;
  pylon.thickness.naca4_thickness_ratio = 0.08;
  pylon.lattice = {2, 3, geometry::SpanwiseSpacing::kUniform};
  airframe.pylons.push_back(pylon);
  return airframe;
}

TEST(WingPylonAsymmetric, SymmetricPlusAntisymmetricEqualsTheFullSpanDenseSolve) {
  const geometry::AirframeDescription airframe = TestAirframe();
  AirframeFlowOptions options;
  options.mach = 0.6;
  options.alpha_rad = 3.0 * kDeg;
  options.sideslip_rad = 4.0 * kDeg;
  options.w_aircraft_A_radps = Vec3(0.7, 0.3, -0.2);
  options.p_rotation_center_A_m = Vec3(-3.2, 0.1, 0.3);
  options.speed_mps = 200.0;
  const AirframeFlow flow = AirframeFlow::Build(airframe, options);
  const WingPylonField& field = flow.WingPylon();
  ASSERT_TRUE(field.HasVortices());
  ASSERT_FALSE(field.IsSymmetric());
  const WingPylonSolution& solution = *field.Solution();
  const WingPylonLattice& lattice = solution.Lattice();
  const Eigen::Index n = lattice.size();
  const double beta = solution.Stretch().Beta();

  // The explicit full-span lattice: left horseshoes, then their images as separate unknowns;
  // left control points and normals, then their mirror images.
  std::vector<Horseshoe> full = lattice.horseshoes;
  for (const Horseshoe& h : lattice.horseshoes) full.push_back(RightPanelImage(h));
  Vec3Batch points(2 * n), normals(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    points.Set(i, lattice.control_points_I(i));
    normals.Set(i, lattice.normals_I(i));
    points.Set(n + i, Mirror(lattice.control_points_I(i)));
    normals.Set(n + i, Mirror(lattice.normals_I(i)));
  }
  const Eigen::MatrixXd a = CalcNormalWashMatrix(HorseshoeSet(full), points, normals, Symmetry::kNone);
  // Thickness strips (both panels, both pylons) at every control point, evaluated here.
  Vec3Batch external(2 * n);
  AddSourceStripVelocity(solution.Strips().wing, points, external);
  AddSourceStripVelocity(solution.Strips().pylon, points, external);
  // Report eq 6-7 with the whole onset, linearised: air velocity per unit V of
  // -(1, beta_s, alpha) - (w / V) x (r - r_c) at the physical point r; normal wash slopes x beta.
  const Vec3 w = options.w_aircraft_A_radps / options.speed_mps;
  Eigen::VectorXd rhs(2 * n);
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const LatticeElement& element = lattice.elements[static_cast<std::size_t>(i % n)];
    const Vec3 nv = normals(i), u = external(i);
    const Vec3 r_A = solution.Stretch().ToCompressible(points(i));
    const Vec3 onset = -Vec3(0.0, options.sideslip_rad, options.alpha_rad) - w.cross(r_A - options.p_rotation_center_A_m);
    rhs(i) = -beta * nv.dot(onset) - nv.dot(u);
    if (element.surface == LatticeSurface::kWing) {
      const double alpha_l = beta * element.local_incidence_rad, cos_phi = nv.z();
      rhs(i) += alpha_l * cos_phi - alpha_l * u.x() * cos_phi;
    }
  }
  const Eigen::VectorXd gamma = a.partialPivLu().solve(rhs);
  const double scale = gamma.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  const Eigen::VectorXd left = field.Circulation().matrix(), image = field.ImageCirculation().matrix();
  EXPECT_LT((left - gamma.head(n)).cwiseAbs().maxCoeff() / scale, 1e-10);
  EXPECT_LT((image - gamma.tail(n)).cwiseAbs().maxCoeff() / scale, 1e-10);
  // The loading is really asymmetric here (else the check above would not see the antisymmetric part).
  EXPECT_GT((gamma.head(n) - gamma.tail(n)).cwiseAbs().maxCoeff() / scale, 0.05);

  // The field of the two circulations, against the full-span horseshoes summed one by one.
  Vec3Batch p_A(4);
  p_A.Set(0, Vec3(-3.4, -0.7, 0.9));
  p_A.Set(1, Vec3(-3.4, 0.7, 0.9));
  p_A.Set(2, Vec3(-1.0, 0.2, -0.5));
  p_A.Set(3, Vec3(-6.0, 1.5, 0.6));
  Vec3Batch p_I(4), v_field(4), v_direct(4);
  solution.Stretch().ToIncompressible(p_A, p_I);
  field.AddVortexVelocity(p_I, v_field);
  AddHorseshoeVelocity(HorseshoeSet(full), gamma.array(), p_I, Symmetry::kNone, v_direct);
  for (Eigen::Index i = 0; i < 4; ++i) {
    EXPECT_LT((v_field(i) - v_direct(i)).norm(), 1e-10 * std::max(1.0, v_direct(i).norm())) << i;
  }
}

TEST(WingPylonAsymmetric, ZeroSideslipAndRatesGiveTheSymmetricFlowBitForBit) {
  const geometry::AirframeDescription airframe = TestAirframe();
  AirframeFlowOptions plain;
  plain.mach = 0.6;
  plain.alpha_rad = 3.0 * kDeg;
  AirframeFlowOptions zero = plain;
  zero.p_rotation_center_A_m = Vec3(-3.0, 0.0, 0.2);  // ignored without a rotation
  zero.speed_mps = 150.0;
  const AirframeFlow a = AirframeFlow::Build(airframe, plain), b = AirframeFlow::Build(airframe, zero);
  ASSERT_TRUE(b.WingPylon().IsSymmetric());
  EXPECT_TRUE((a.WingPylon().Circulation() == b.WingPylon().Circulation()).all());
  EXPECT_TRUE((a.WingPylon().Circulation() == a.WingPylon().Solution()->Circulation(plain.alpha_rad).array()).all());
  Vec3Batch p(3), ua(3), ub(3);
  p.Set(0, Vec3(-3.4, -0.7, 0.9));
  p.Set(1, Vec3(-3.4, 0.7, 0.9));
  p.Set(2, Vec3(-6.0, 1.5, 0.6));
  AirframeFlow::Workspace workspace;
  a.Velocity(p, ua, workspace);
  b.Velocity(p, ub, workspace);
  EXPECT_TRUE((ua.x == ub.x).all() && (ua.y == ub.y).all() && (ua.z == ub.z).all());
}

TEST(WingPylonAsymmetric, OnlyAFlowWithSideslipRollOrYawSolvesTheAntisymmetricPart) {
  const geometry::AirframeDescription airframe = TestAirframe();
  AirframeFlowOptions plain;
  plain.mach = 0.6;
  plain.alpha_rad = 3.0 * kDeg;
  AirframeFlowOptions pitching = plain;
  pitching.w_aircraft_A_radps = Vec3(0.0, 0.2, 0.0);
  pitching.speed_mps = 150.0;
  AirframeFlowOptions yawed = plain;
  yawed.sideslip_rad = 2.0 * kDeg;
  AirframeFlowOptions rolling = pitching;
  rolling.w_aircraft_A_radps = Vec3(0.3, 0.0, 0.0);
  AirframeFlowOptions yawing = pitching;
  yawing.w_aircraft_A_radps = Vec3(0.0, 0.0, 0.1);
  EXPECT_FALSE(NeedsAntisymmetricLattice(plain));
  EXPECT_FALSE(NeedsAntisymmetricLattice(pitching));
  EXPECT_TRUE(NeedsAntisymmetricLattice(yawed));
  EXPECT_TRUE(NeedsAntisymmetricLattice(rolling));
  EXPECT_TRUE(NeedsAntisymmetricLattice(yawing));
  const AirframeFlow a = AirframeFlow::Build(airframe, plain), q = AirframeFlow::Build(airframe, pitching);
  EXPECT_FALSE(a.WingPylon().Solution()->HasAntisymmetric());
  EXPECT_FALSE(q.WingPylon().Solution()->HasAntisymmetric());
  const AirframeFlow b = AirframeFlow::Build(airframe, yawed);
  ASSERT_TRUE(b.WingPylon().Solution()->HasAntisymmetric());
  EXPECT_FALSE(b.WingPylon().IsSymmetric());
  // A symmetric-only solution cannot serve an asymmetric onset: the error, not a silent zero.
  EXPECT_THROW(AirframeFlow::Build(airframe, yawed, a.WingPylon().Solution()), std::invalid_argument);
  EXPECT_THROW(AirframeFlow::Build(airframe, rolling, a.WingPylon().Solution()), std::invalid_argument);
  // A full solution serves a symmetric flow with the symmetric-only flow's circulations bit for bit.
  const AirframeFlow c = AirframeFlow::Build(airframe, plain, b.WingPylon().Solution());
  EXPECT_TRUE((c.WingPylon().Circulation() == a.WingPylon().Circulation()).all());
}

TEST(WingPylonAsymmetric, ARotationNeedsASpeed) {
  AirframeFlowOptions options;
  options.w_aircraft_A_radps = Vec3(0.0, 0.1, 0.0);
  EXPECT_THROW(LatticeOnsetOf(options), std::invalid_argument);
  options.speed_mps = 100.0;
  EXPECT_DOUBLE_EQ(LatticeOnsetOf(options).w_over_v_A_pm.y(), 1e-3);
}

// ---- an independent lifting line: Prandtl's equation by Glauert's sine series --------------
// Gamma / V = 2 b sum A_n sin(n theta), y = -s cos(theta) (theta = 0 at the left tip), collocated
// at N stations; section lift slope a0, chord c(y), incidence alpha(y) (Anderson, Fundamentals of
// Aerodynamics, sec. 5.3.2, eq 5.52 with a0 for 2 pi; Katz & Plotkin, Low-Speed Aerodynamics, 8.1).
struct LiftingLineLoads {
  double cl = 0.0;
  double c_roll = 0.0;  // -(2 / (V S b)) int y Gamma dy: > 0 right wing down (frames.md)
};

template <typename Chord, typename Incidence>
LiftingLineLoads SolveLiftingLine(double semispan, double area, Chord chord, Incidence alpha, double a0 = 2.0 * std::numbers::pi,
                                  int modes = 80) {
  const double b = 2.0 * semispan;
  Eigen::MatrixXd m(modes, modes);
  Eigen::VectorXd rhs(modes);
  for (int k = 0; k < modes; ++k) {
    const double theta = std::numbers::pi * (k + 1) / (modes + 1);
    const double y = -semispan * std::cos(theta);
    for (int j = 0; j < modes; ++j) {
      const int nn = j + 1;
      m(k, j) = std::sin(nn * theta) * (4.0 * b / (a0 * chord(y)) + nn / std::sin(theta));
    }
    rhs(k) = alpha(y);
  }
  const Eigen::VectorXd coefficients = m.partialPivLu().solve(rhs);
  // Loads by the midpoint rule in theta (the integrands are smooth in theta).
  LiftingLineLoads loads;
  const int steps = 4000;
  for (int i = 0; i < steps; ++i) {
    const double theta = std::numbers::pi * (i + 0.5) / steps, d_theta = std::numbers::pi / steps;
    double gamma = 0.0;
    for (int j = 0; j < modes; ++j) gamma += 2.0 * b * coefficients(j) * std::sin((j + 1) * theta);
    const double y = -semispan * std::cos(theta), dy = semispan * std::sin(theta) * d_theta;
    loads.cl += 2.0 * gamma * dy / area;
    loads.c_roll -= 2.0 * y * gamma * dy / (area * b);
  }
  return loads;
}

TEST(WingPylonAsymmetric, LiftingLineReproducesTheEllipticWingRollDamping) {
  // Check of the reference solver itself: for an elliptic wing the series gives the closed form
  // C_l_p = -(pi A / 4) / (A + 4) per unit p b / (2 V) with a0 = 2 pi (the rolling mode sin 2 theta
  // of the monoplane equation: A_2 = lambda / (2 (pi A / a0 + 2)), C_l = pi A A_2 / 4).
  const double ar = 8.0, semispan = 4.0, c0 = 8.0 * semispan / (std::numbers::pi * ar);
  const double area = std::numbers::pi * semispan * c0 / 2.0;
  const auto chord = [&](double y) { return c0 * std::sqrt(std::max(1.0 - y * y / (semispan * semispan), 1e-300)); };
  const LiftingLineLoads roll = SolveLiftingLine(semispan, area, chord, [&](double y) { return y / semispan; });
  EXPECT_NEAR(roll.c_roll, -(std::numbers::pi * ar / 4.0) / (ar + 4.0), 1e-4);
}

TEST(WingPylonAsymmetric, SideslipWithoutDihedralChangesNeitherLiftNorRoll) {
  const geometry::WingDescription wing = Wing(8.0, 0.0, 1.0, 0.0, 4, 24);
  const auto solution = SolveAlone(wing, 0.3);
  const LatticeLoads level = LoadsAt(solution, wing, {4.0 * kDeg});
  const LatticeLoads yawed = LoadsAt(solution, wing, {4.0 * kDeg, 5.0 * kDeg});
  // Linear theory: the sideslip's normal wash -beta sin(phi) vanishes on a flat wing; the lift is
  // that of the symmetric part, which does not see the sideslip at all (first order).
  EXPECT_EQ(yawed.cl, level.cl);
  EXPECT_EQ(yawed.c_roll, 0.0);
  EXPECT_EQ(level.c_roll, 0.0);
}

TEST(WingPylonAsymmetric, DihedralEffectFollowsLiftingLineTheory) {
  // An elliptic wing of aspect ratio 20 with 5 deg dihedral. In sideslip beta_s the left
  // (downwind, tip-up) panel's normal wash changes by -V beta_s sin(phi), the right one's by
  // +V beta_s sin(phi): opposite incidence changes -+beta_s Gamma on the two panels (Etkin & Reid,
  // Dynamics of Flight, 3rd ed., ch. 8, "the derivative C_l_beta", fig 8.7). The reference is that
  // incidence in the lifting line above, the method of ESDU Aero A.06.01.03 ("Contribution of
  // full-span dihedral to rolling moment due to sideslip", curves derived from lifting-line
  // theory); the strip estimate -C_L_alpha Gamma 2 / (3 pi) of an elliptic wing is recorded.
  // Measured: lattice -0.0954, lifting line -0.0969 per rad (1.6 %; the lattice's C_L_alpha is
  // 1 % below the lifting line's at this aspect ratio, as a lifting surface's is).
  const double ar = 20.0, semispan = 10.0, phi = 5.0 * kDeg;
  const geometry::WingDescription wing = EllipticWing(ar, semispan, phi, 30, 4);
  const auto solution = SolveAlone(wing, 0.0);
  const double cl_beta = LoadsAt(solution, wing, {0.0, 1.0}).c_roll;
  const LiftingLineLoads reference = SolveLiftingLine(
      semispan, WingReferenceArea(wing), [&](double y) { return EllipticChord(ar, semispan, y); },
      [&](double y) { return (y > 0.0 ? 1.0 : -1.0) * std::sin(phi); });
  const double cl_alpha = CalcWingLift(*solution, wing, 0.0).cl_alpha_per_rad;
  RecordProperty("cl_beta_lattice", std::to_string(cl_beta));
  RecordProperty("cl_beta_lifting_line", std::to_string(reference.c_roll));
  RecordProperty("cl_beta_strip_estimate", std::to_string(-cl_alpha * phi * 2.0 / (3.0 * std::numbers::pi)));
  EXPECT_LT(cl_beta, 0.0);  // stable dihedral effect: the upwind (right) wing rises
  EXPECT_NEAR(cl_beta / reference.c_roll, 1.0, 0.04);
  // Linear in the dihedral: halving it halves the effect.
  const geometry::WingDescription half = EllipticWing(ar, semispan, 0.5 * phi, 30, 4);
  EXPECT_NEAR(LoadsAt(SolveAlone(half, 0.0), half, {0.0, 1.0}).c_roll / cl_beta, 0.5, 0.01);
}

TEST(WingPylonAsymmetric, RollDampingFollowsLiftingLineTheory) {
  // Elliptic wing of aspect ratio 20 rolling at p about the xi axis (incidence p eta / V):
  // lifting-line theory gives C_l_p = -(pi A / 4) / (A + 4) per unit p b / (2 V) (the closed form
  // checked against the series above); strip theory, without the induced flow, -a0 / 8 = -pi / 4,
  // is recorded. Measured: lattice -0.639 against -0.6545 (2.4 %; the
  // difference shrinks with aspect ratio: 5.2 % at A = 12, the lattice being a lifting surface).
  const double ar = 20.0, semispan = 10.0;
  const geometry::WingDescription wing = EllipticWing(ar, semispan, 0.0, 30, 4);
  const auto solution = SolveAlone(wing, 0.0);
  // p b / (2 V) = 1: w / V = 1 / s about the origin (the root quarter chord's station, on the xi axis).
  const double cl_p = LoadsAt(solution, wing, {0.0, 0.0, Vec3(1.0 / semispan, 0.0, 0.0)}).c_roll;
  const double closed_form = -(std::numbers::pi * ar / 4.0) / (ar + 4.0);
  RecordProperty("cl_p_lattice", std::to_string(cl_p));
  RecordProperty("cl_p_lifting_line", std::to_string(closed_form));
  RecordProperty("cl_p_strip", std::to_string(-std::numbers::pi / 4.0));
  EXPECT_LT(cl_p, 0.0);
  EXPECT_NEAR(cl_p / closed_form, 1.0, 0.04);
  // A roll rate about a centre below the wing adds the uniform sidewash p z_c (a sideslip):
  // nothing on a flat wing without pylons.
  const double cl_p_low = LoadsAt(solution, wing, {0.0, 0.0, Vec3(1.0 / semispan, 0.0, 0.0), Vec3(0.0, 0.0, 2.0)}).c_roll;
  EXPECT_NEAR(cl_p_low, cl_p, 1e-12);
}

TEST(WingPylonAsymmetric, PitchRateLiftFollowsTheEquivalentCamber) {
  // Thin-airfoil theory: a section pitching at q about the chord point h c meets the normal wash
  // q (x - h c), a parabolic camber whose lift is that of the angle at the 3/4-chord point
  // (Pistolesi's 3/4-chord theorem; from thin-airfoil theory, c_l = 2 pi (A_0 + A_1 / 2) with
  // the camber slope -q (x - h c) / V, Katz & Plotkin, Low-Speed Aerodynamics, ch. 5): an
  // incidence (q c / V)(3/4 - h), uniform along a rectangular span, so the lifting-line lift is
  // C_L_alpha times it: C_L_q = 2 C_L_alpha (3/4 - h) per unit q c / (2 V).
  const double ar = 12.0;
  const geometry::WingDescription wing = Wing(ar, 0.0, 1.0, 0.0, 8, 40);
  const auto solution = SolveAlone(wing, 0.0);
  const double c = 1.0, cl_alpha = CalcWingLift(*solution, wing, 0.0).cl_alpha_per_rad;
  const double base = LoadsAt(solution, wing, {0.0}).cl;
  for (double h : {0.0, 0.25, 0.5}) {
    // q c / (2 V) = 1; the root leading edge is at the origin of A, the chord runs aft (-xi).
    const LatticeOnset onset{0.0, 0.0, Vec3(0.0, 2.0 / c, 0.0), Vec3(-h * c, 0.0, 0.0)};
    const double cl_q = LoadsAt(solution, wing, onset).cl - base;
    RecordProperty("cl_q_h" + std::to_string(h), std::to_string(cl_q));
    EXPECT_NEAR(cl_q / (2.0 * cl_alpha * (0.75 - h)), 1.0, 0.03) << "h = " << h;
  }
  // The same through the symmetric path only: no rolling moment.
  EXPECT_EQ(LoadsAt(solution, wing, {0.0, 0.0, Vec3(0.0, 2.0, 0.0)}).c_roll, 0.0);
}

}  // namespace
}  // namespace storesep::flow
