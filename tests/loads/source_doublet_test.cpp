// Source-doublet body loads (report App. III) against exact potential flows about a prolate
// spheroid (Lamb's apparent-mass solution in uniform flow; spheroidal harmonics for a linearly
// varying upwash, integrated around the section by quadrature of the full Bernoulli pressure),
// against slender-body theory where it is exact to leading order, and the report's 7.5/7.6.1
// finding on the nose of an ogive-cylinder at 12-16 deg.

#include "engine/loads/source_doublet_body.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>
#include <gtest/gtest.h>

#include "engine/loads/body_loads.hpp"
#include "engine/loads/source_doublet_selection.hpp"

// Counts heap allocations while armed, to pin the allocation-free evaluation.
namespace {
std::atomic<bool> g_count_mallocs{false};
std::atomic<long> g_mallocs{0};
}  // namespace
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_count_mallocs.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#define STORESEP_COUNTS_MALLOC 1
#endif

namespace storesep::loads {
namespace {

using geometry::BaseKind;
using geometry::BodyProfile;
using geometry::BodyProfileSpec;
using geometry::ProfileSegment;
using Shape = ProfileSegment::Shape;
constexpr double kPi = std::numbers::pi;
constexpr double kFoot = 0.3048;
constexpr double kDeg = kPi / 180.0;

ProfileSegment Segment(Shape shape, double length, double r0, double r1) {
  ProfileSegment seg;
  seg.shape = shape;
  seg.length_m = length * kFoot;
  seg.radius_start_m = r0 * kFoot;
  seg.radius_end_m = r1 * kFoot;
  return seg;
}

/// Store Sc of the report (fig 12c; our configs): ogive nose 2.5 ft, cylinder to an open base.
BodyProfile StoreSc() {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, 2.5, 0.0, 0.625), Segment(Shape::kConical, 5.5, 0.625, 0.625)};
  spec.base = BaseKind::kOpen;
  return BodyProfile(spec);
}

/// A closed ogive-cylinder-ogive body of fineness 11.1.
BodyProfile ClosedBody() {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, 1.5, 0.0, 0.45), Segment(Shape::kConical, 7.0, 0.45, 0.45),
                   Segment(Shape::kTangentOgive, 1.5, 0.45, 0.0)};
  return BodyProfile(spec);
}

ReferenceGeometry ReferenceOf(double a_max, double moment_center_m) {
  return {kPi * a_max * a_max, 2.0 * a_max, moment_center_m};
}

AxialVelocities Uniform(const BodyStations& st, double v, double w) {
  return {Eigen::ArrayXd::Constant(st.size(), v), Eigen::ArrayXd::Constant(st.size(), w)};
}

// ---- Prolate spheroid: semi-axes a (axial) and b, nose at x = 0, centre at x = a. ----

struct Spheroid {
  double a, b;
  double c() const { return std::sqrt(a * a - b * b); }
  double Radius(double x) const {
    const double t = (x - a) / a;
    return t * t < 1.0 ? b * std::sqrt(1.0 - t * t) : 0.0;
  }
  double Slope(double x) const { return -b * (x - a) / (a * a * std::sqrt(1.0 - (x - a) * (x - a) / (a * a))); }
  double Volume() const { return 4.0 / 3.0 * kPi * a * b * b; }
  flow::AxisymmetricShape AsShape() const {
    flow::AxisymmetricShape shape;
    shape.length_m = 2 * a;
    shape.base = BaseKind::kClosed;
    shape.radius_m = [*this](double x) { return Radius(x); };
    shape.slope = [*this](double x) { return Slope(x); };
    return shape;
  }
  /// Lamb's apparent-mass coefficients (Hydrodynamics, art. 373): k1 axial, k2 transverse.
  double K1() const {
    const double e = c() / a, log_term = std::log((1 + e) / (1 - e));
    const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * log_term - e);
    return alpha0 / (2 - alpha0);
  }
  double K2() const {
    const double e = c() / a, log_term = std::log((1 + e) / (1 - e));
    const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * log_term;
    return beta0 / (2 - beta0);
  }
};

/// Stations of `panels` 4-point Gauss panels over a shape, separation at the tail.
BodyStations SpheroidStations(const Spheroid& s, int panels) {
  using Gauss = boost::math::quadrature::gauss<double, 4>;
  std::vector<double> t, wt;
  for (std::size_t k = 0; k < Gauss::abscissa().size(); ++k) {
    t.push_back(-Gauss::abscissa()[k]);
    wt.push_back(Gauss::weights()[k]);
    t.push_back(Gauss::abscissa()[k]);
    wt.push_back(Gauss::weights()[k]);
  }
  std::vector<int> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return t[i] < t[j]; });
  const double length = 2 * s.a;
  const int n = 4 * panels;
  BodyStations st;
  st.x_m.resize(n + 2);
  st.weight_m.setZero(n + 2);
  st.radius_m.setZero(n + 2);
  st.slope.setZero(n + 2);
  for (int p = 0; p < panels; ++p) {
    const double lo = length * p / panels, hi = length * (p + 1) / panels;
    for (int k = 0; k < 4; ++k) {
      const int i = 4 * p + k;
      st.x_m(i) = 0.5 * (lo + hi) + 0.5 * (hi - lo) * t[order[k]];
      st.weight_m(i) = 0.5 * (hi - lo) * wt[order[k]];
      st.radius_m(i) = s.Radius(st.x_m(i));
      st.slope(i) = s.Slope(st.x_m(i));
    }
  }
  st.x_m(n) = length;
  st.x_m(n + 1) = length;
  st.node_count = n;
  st.slender_node_count = n;
  st.separation_m = length;
  st.length_m = length;
  return st;
}

/// Lamb: on an ellipsoid the surface velocity is the tangential part of ((1+k1) U, 0, (1+k2) W),
/// so C_p = 1 - |G|^2 + (G.n)^2 and (III-30) gives
///   dC_N/dx = 2 pi (1+k1)(1+k2) U W R R' / (S_R (1 + R'^2)).
double LambNormalLoading(const Spheroid& s, double x, double u, double w, double area) {
  const double r = s.Radius(x), dr = s.Slope(x);
  return 2 * kPi * (1 + s.K1()) * (1 + s.K2()) * u * w * r * dr / (area * (1 + dr * dr));
}

/// Exact solution of the App. III model (onset (U, 0, W0 + W1 (x - a)) independent of r and
/// theta, tangency on the surface) in prolate spheroidal coordinates X = c xi eta,
/// r = c sqrt(xi^2-1) sqrt(1-eta^2): phi = A Q1(xi) eta + sin(theta) [B1 Q1^1(xi) P1^1(eta) +
/// B2 Q2^1(xi) P2^1(eta)]. The normal loading is the quadrature of the full Bernoulli pressure
/// around the section (no harmonic reduction).
class SpheroidLinearUpwash {
 public:
  SpheroidLinearUpwash(const Spheroid& s, double u, double w0, double w1) : s_(s), u_(u), w0_(w0), w1_(w1) {
    const double c = s.c(), xi0 = s.a / c;
    const double factor = -c * xi0 / std::sqrt(xi0 * xi0 - 1);
    source_ = -u * c / Q1d(xi0);
    b1_ = factor * w0 / Qh1d(xi0);
    b2_ = factor * w1 * c * xi0 / Qh2d(xi0);
  }

  double NormalLoading(double x, double area) const {
    const double c = s_.c(), xi = s_.a / c, eta = (x - s_.a) / (c * xi);
    const double se = std::sqrt(xi * xi - 1), sn = std::sqrt(1 - eta * eta);
    const double r = c * se * sn;
    // Jacobian of (X, r) with respect to (xi, eta).
    const double x_xi = c * eta, x_eta = c * xi, r_xi = c * xi * sn / se, r_eta = -c * se * eta / sn;
    const auto cartesian = [&](double f_xi, double f_eta, double& f_x, double& f_r) {
      const double det = x_xi * r_eta - x_eta * r_xi;
      f_x = (f_xi * r_eta - f_eta * r_xi) / det;
      f_r = (x_xi * f_eta - x_eta * f_xi) / det;
    };
    double sx, sr, dx, dr;
    cartesian(source_ * Q1d(xi) * eta, source_ * Q1(xi), sx, sr);
    const double f = b1_ * Qh1(xi) * sn + b2_ * Qh2(xi) * eta * sn;
    cartesian(b1_ * Qh1d(xi) * sn + b2_ * Qh2d(xi) * eta * sn,
              b1_ * Qh1(xi) * (-eta / sn) + b2_ * Qh2(xi) * (1 - 2 * eta * eta) / sn, dx, dr);
    const double w = w0_ + w1_ * (x - s_.a);
    constexpr int kTheta = 16;  // the integrand is a trigonometric polynomial of degree 3
    double integral = 0.0;
    for (int k = 0; k < kTheta; ++k) {
      const double theta = 2 * kPi * k / kTheta;
      const double vx = u_ + sx + dx * std::sin(theta);
      const double vr = sr + (w + dr) * std::sin(theta);
      const double vt = (w + f / r) * std::cos(theta);
      integral += (vx * vx + vr * vr + vt * vt) * std::sin(theta) * (2 * kPi / kTheta);
    }
    return r / area * integral;
  }

 private:
  static double L(double xi) { return std::log((xi + 1) / (xi - 1)); }
  static double Q1(double xi) { return 0.5 * xi * L(xi) - 1; }
  static double Q1d(double xi) { return 0.5 * L(xi) - xi / (xi * xi - 1); }
  static double Q1dd(double xi) { return 2 / ((xi * xi - 1) * (xi * xi - 1)); }
  static double Q2d(double xi) { return 1.5 * xi * L(xi) - (3 * xi * xi - 1) / (2 * (xi * xi - 1)) - 1.5; }
  static double Q2dd(double xi) {
    return 1.5 * L(xi) - 3 * xi / (xi * xi - 1) + 2 * xi / ((xi * xi - 1) * (xi * xi - 1));
  }
  // Q_n^1 = sqrt(xi^2 - 1) Q_n' and its derivative.
  static double Qh1(double xi) { return std::sqrt(xi * xi - 1) * Q1d(xi); }
  static double Qh2(double xi) { return std::sqrt(xi * xi - 1) * Q2d(xi); }
  static double Qh1d(double xi) { return xi / std::sqrt(xi * xi - 1) * Q1d(xi) + std::sqrt(xi * xi - 1) * Q1dd(xi); }
  static double Qh2d(double xi) { return xi / std::sqrt(xi * xi - 1) * Q2d(xi) + std::sqrt(xi * xi - 1) * Q2dd(xi); }

  Spheroid s_;
  double u_, w0_, w1_;
  double source_, b1_, b2_;
};

/// Max |model - exact| over the nodes, relative to the max |exact|.
template <class Exact>
double MaxRelativeError(const LoadDistribution& d, const Exact& exact) {
  double err = 0.0, scale = 0.0;
  for (Eigen::Index j = 0; j < d.x_m.size(); ++j) {
    const double e = exact(d.x_m(j));
    err = std::max(err, std::abs(d.dCN_dx_per_m(j) - e));
    scale = std::max(scale, std::abs(e));
  }
  return err / scale;
}

TEST(SourceDoublet, SpheroidReferencesAgreeWithEachOther) {
  // Two independent exact forms: Lamb's closed form (harmonic reduction implicit) and the
  // spheroidal-harmonic potential with the section integrated by quadrature.
  const Spheroid s{1.0, 1.0 / 6.0};
  const double area = kPi * s.b * s.b;
  const SpheroidLinearUpwash harmonic(s, 0.98, 0.2, 0.0);
  for (double x : {0.05, 0.3, 0.9, 1.4, 1.97}) {
    EXPECT_NEAR(harmonic.NormalLoading(x, area), LambNormalLoading(s, x, 0.98, 0.2, area),
                1e-12 * std::abs(LambNormalLoading(s, 0.3, 0.98, 0.2, area)));
  }
}

SourceDoubletParams SpheroidParams(const Spheroid& s, double spacing_fraction) {
  SourceDoubletParams params;
  params.first_singularity_fraction = s.b * s.b / (4 * s.a * s.a);  // half the nose radius of curvature
  params.spacing_fraction = spacing_fraction;
  return params;
}

TEST(SourceDoublet, SpheroidInUniformFlowGivesLambsLoadingAndTheExactMunkMoment) {
  const Spheroid s{1.0, 1.0 / 6.0};
  const BodyStations st = SpheroidStations(s, 32);
  const SourceDoubletBody body(s.AsShape(), st, SpheroidParams(s, 0.25));
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(s.b, 0.8);
  const double alpha = 10 * kDeg;
  const AxialVelocities vel = Uniform(st, 0.0, std::sin(alpha));
  const auto exact = [&](double x) { return LambNormalLoading(s, x, std::cos(alpha), std::sin(alpha), ref.area_m2); };
  LoadDistribution d;
  body.ComputeDistribution(vel, Eigen::ArrayXd(), ref, 1.2, ws, d);
  EXPECT_LT(MaxRelativeError(d, exact), 1e-3);  // measured 5.1e-4, at the node nearest a tip; 1e-5 mid-body

  // Munk: with the pressure acting along the normal (lever to x + R R'), the exact loading
  // integrates to 2 (k2 - k1) Vol U W (k2 - k1 = 0.9060 at fineness 6), nose up, and no force.
  double cn_exact = 0.0, cm_exact = 0.0;
  for (Eigen::Index j = 0; j < st.node_count; ++j) {
    const double x = st.x_m(j);
    cn_exact += st.weight_m(j) * exact(x);
    cm_exact += st.weight_m(j) * exact(x) * (ref.moment_center_m - x - s.Radius(x) * s.Slope(x)) / ref.length_m;
  }
  const double munk = 2 * (s.K2() - s.K1()) * s.Volume() * std::sin(alpha) * std::cos(alpha) / (ref.area_m2 * ref.length_m);
  EXPECT_NEAR(cm_exact, munk, 1e-4 * munk);  // quadrature of the tip layer (width b^2/a) on 32 panels
  EXPECT_NEAR(cn_exact, 0.0, 1e-12);
  const BodyLoadBreakdown loads = body.ComputeLoads(vel, ref, 1.2, ws);
  EXPECT_NEAR(loads.Total().normal, 0.0, 2e-5);
  EXPECT_NEAR(loads.Total().pitch, cm_exact, 2e-4 * munk);
  EXPECT_EQ(loads.crossflow.normal, 0.0);
  EXPECT_NEAR(loads.buoyancy.normal, 0.0, 1e-15);
  // Sideslip by symmetry: side force distribution and yawing moment (nose right for V > 0).
  const BodyLoadBreakdown yawed = body.ComputeLoads(Uniform(st, std::sin(alpha), 0.0), ref, 1.2, ws);
  EXPECT_NEAR(yawed.Total().yaw, loads.Total().pitch, 1e-12);
  EXPECT_NEAR(yawed.Total().side, loads.Total().normal, 1e-12);
  EXPECT_NEAR(yawed.Total().normal, 0.0, 1e-12);
}

TEST(SourceDoublet, ConvergesAsTheSingularitiesAreRefined) {
  const Spheroid s{1.0, 1.0 / 6.0};
  const BodyStations st = SpheroidStations(s, 16);
  const ReferenceGeometry ref = ReferenceOf(s.b, 1.0);
  const double w = 0.1, u = std::sqrt(1 - w * w);
  std::vector<double> errors, counts;
  for (double fraction : {0.6, 0.42, 0.3, 0.21, 0.15}) {
    const SourceDoubletBody body(s.AsShape(), st, SpheroidParams(s, fraction));
    SourceDoubletWorkspace ws = body.MakeWorkspace();
    LoadDistribution d;
    body.ComputeDistribution(Uniform(st, 0.0, w), Eigen::ArrayXd(), ref, 1.2, ws, d);
    errors.push_back(MaxRelativeError(d, [&](double x) { return LambNormalLoading(s, x, u, w, ref.area_m2); }));
    counts.push_back(static_cast<double>(body.SingularityStations().size()));
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) EXPECT_LT(errors[i + 1], 0.35 * errors[i]) << i;
  // Measured: 2.7e-2, 2.0e-3, 3.8e-4, 5.9e-5, 9.4e-6 with 29 ... 113 singularities, an
  // algebraic order of about 5.7 in their number (the discrete-singularity ripple itself decays
  // like exp(-2 pi / spacing_fraction); the tips limit it).
  const double order = std::log(errors.front() / errors.back()) / std::log(counts.back() / counts.front());
  EXPECT_GT(order, 5.0) << errors.front() << " -> " << errors.back();
  EXPECT_LT(errors.back(), 2e-5);
}

TEST(SourceDoublet, LinearlyVaryingUpwashOnASpheroidMatchesTheSpheroidalHarmonicSolution) {
  const Spheroid s{1.0, 1.0 / 6.0};
  const BodyStations st = SpheroidStations(s, 32);
  const SourceDoubletBody body(s.AsShape(), st, SpheroidParams(s, 0.25));
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(s.b, 1.0);
  // Upwash 0.02 at the nose rising to 0.22 at the tail (a store pitching in a nonuniform field).
  const double u = 0.985, w0 = 0.12, w1 = 0.1;
  AxialVelocities vel = Uniform(st, 0.0, 0.0);
  for (Eigen::Index i = 0; i < st.size(); ++i) vel.w_star(i) = w0 + w1 * (st.x_m(i) - s.a);
  const SpheroidLinearUpwash exact(s, u, w0, w1);
  LoadDistribution d;
  body.ComputeDistribution(vel, Eigen::ArrayXd::Constant(st.size(), u), ref, 1.2, ws, d);
  // The slope of W also brings buoyancy (eq 42), which App. III leaves out: remove it here.
  const auto exact_with_buoyancy = [&](double x) {
    return exact.NormalLoading(x, ref.area_m2) + 2 * kPi / ref.area_m2 * s.Radius(x) * s.Radius(x) * w1;
  };
  EXPECT_LT(MaxRelativeError(d, exact_with_buoyancy), 1e-3);  // measured 5.8e-4, at the tips
  // Still no net potential force on the closed body; the moment against quadrature of the exact
  // loading (lever to x + R R').
  double cm_exact = 0.0;
  for (Eigen::Index j = 0; j < st.node_count; ++j) {
    const double x = st.x_m(j);
    cm_exact += st.weight_m(j) * exact.NormalLoading(x, ref.area_m2) * (ref.moment_center_m - x - s.Radius(x) * s.Slope(x)) /
                ref.length_m;
  }
  const BodyLoadBreakdown loads = body.ComputeLoads(vel, Eigen::ArrayXd::Constant(st.size(), u), ref, 1.2, ws);
  EXPECT_NEAR(loads.slender_body.pitch, cm_exact, 2e-4 * std::abs(cm_exact));
  EXPECT_NEAR(loads.slender_body.normal, 0.0, 2e-5);
}

TEST(SourceDoublet, SmallAngleOnACylindricalAfterbodyGivesTwiceTheBaseAreaAsSlenderBodyTheory) {
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, sc.Length(), 48);
  const SourceDoubletBody body(sc, st);
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(sc.MaxRadius(), 4.0 * kFoot);
  const double alpha = 2 * kDeg;
  const AxialVelocities vel = Uniform(st, 0.0, std::sin(alpha));
  const BodyLoadBreakdown ds = body.ComputeLoads(vel, ref, 1.2, ws);
  const BodyLoadBreakdown sb = ComputeBodyLoads(st, vel, ref, 1.2);
  const double cn_alpha = ds.Total().normal / alpha;
  // Slender-body theory: C_N_alpha = 2 S_base / S_R = 2 (total of a semi-infinite body by
  // momentum, exact to first order in alpha). What remains is the carry-over beyond the base
  // (the loading decays over about a diameter behind the shoulder; the afterbody is 4.4 d)
  // and cos(alpha): expected well under 1 %.
  EXPECT_NEAR(cn_alpha, 2.0, 0.01 * 2.0) << cn_alpha;
  EXPECT_NEAR(sb.Total().normal / alpha, 2.0, 1e-3);
  // The pitching moment differs at O((a / l_nose)^2) = 6 %: the exact loading spreads onto the
  // cylinder (slender-body theory puts it all on the nose), moving the centre of pressure aft.
  EXPECT_LT(ds.Total().pitch, sb.Total().pitch);
  EXPECT_GT(ds.Total().pitch, 0.85 * sb.Total().pitch);
  // The open-base continuation is long enough: doubling it changes nothing on the real body.
  SourceDoubletParams longer;
  longer.base_extension_radii = 16.0;
  const SourceDoubletBody body_long(sc, st, longer);
  SourceDoubletWorkspace ws_long = body_long.MakeWorkspace();
  const BodyLoadBreakdown ds_long = body_long.ComputeLoads(vel, ref, 1.2, ws_long);
  // Measured 3.7e-4 and 2.5e-4: the half body closing the sources ends 8 radii behind the base.
  EXPECT_NEAR(ds_long.Total().normal, ds.Total().normal, 1e-3 * std::abs(ds.Total().normal));
  EXPECT_NEAR(ds_long.Total().pitch, ds.Total().pitch, 1e-3 * std::abs(ds.Total().pitch));
  // Its wake doublet is close to the 2-D cylinder's 2 pi r_base^2 W (the discrete row ahead of
  // it shares the load), and tangency holds closely.
  const Eigen::VectorXd mu = body.DoubletStrengths(vel.w_star.matrix());
  const double two_d = 2 * kPi * sc.BaseRadius() * sc.BaseRadius() * std::sin(alpha);
  EXPECT_NEAR(mu(mu.size() - 1), two_d, 0.1 * two_d);
  EXPECT_LT(body.DoubletResidual(), 1e-3);
}

TEST(SourceDoublet, ClosedBodyAtSmallAngleCarriesTheMunkMomentWithinTheSlenderBodyError) {
  const BodyProfile body_profile = ClosedBody();
  const BodyStations st = MakeBodyStations(body_profile, body_profile.Length(), 64);
  const SourceDoubletBody body(body_profile, st);
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(body_profile.MaxRadius(), 0.5 * body_profile.Length());
  const double w = std::sin(1 * kDeg);
  const BodyLoadBreakdown ds = body.ComputeLoads(Uniform(st, 0.0, w), ref, 1.2, ws);
  const double munk_slender = 2.0 * body_profile.Volume() * w / (ref.area_m2 * ref.length_m);
  // Exact potential flow gives (k2 - k1) times the slender-body Munk moment; for a spheroid of
  // the same fineness (11.1) k2 - k1 = 0.967, and k1 + (1 - k2) = O(ln(2 lambda) / lambda^2).
  const Spheroid equivalent{0.5 * body_profile.Length(), body_profile.MaxRadius()};
  const double slender_error = 1.0 - (equivalent.K2() - equivalent.K1());
  const double ratio = ds.Total().pitch / munk_slender;
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 1.0 - 2.0 * slender_error) << ratio << " vs " << slender_error;
  EXPECT_NEAR(ds.Total().normal, 0.0, 5e-3 * 2 * w);  // against the nose's 2 w
}

TEST(SourceDoublet, NoseLoadingOfAnOgiveCylinderAt12To16DegreesIsBelowSlenderBodyTheory) {
  // Report 7.5.1 and 7.6.1 (fig 30c): slender-body theory over-predicts the nose loading at
  // 12-16 deg, the source-doublet method does not.
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, sc.Length(), 48);
  const SourceDoubletBody body(sc, st);
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(sc.MaxRadius(), 4.0 * kFoot);
  const double nose = 2.5 * kFoot;
  for (double alpha_deg : {12.0, 16.0}) {
    const double alpha = alpha_deg * kDeg;
    const AxialVelocities vel = Uniform(st, 0.0, std::sin(alpha));
    LoadDistribution ds, sb;
    body.ComputeDistribution(vel, Eigen::ArrayXd(), ref, 1.2, ws, ds);
    sb = ComputeLoadDistribution(st, vel, ref, 1.2);
    double ds_nose = 0.0, sb_nose = 0.0, ds_peak = 0.0, sb_peak = 0.0;
    for (Eigen::Index j = 0; j < st.node_count; ++j) {
      if (st.x_m(j) > nose) continue;
      ds_nose += st.weight_m(j) * ds.dCN_dx_per_m(j);
      sb_nose += st.weight_m(j) * sb.dCN_dx_per_m(j);
      ds_peak = std::max(ds_peak, ds.dCN_dx_per_m(j));
      sb_peak = std::max(sb_peak, sb.dCN_dx_per_m(j));
    }
    EXPECT_LT(ds_nose, 0.93 * sb_nose) << alpha_deg;  // measured 0.887 (12 deg), 0.872 (16 deg)
    EXPECT_GT(ds_nose, 0.75 * sb_nose) << alpha_deg;
    EXPECT_LT(ds_peak, sb_peak) << alpha_deg;
  }
}

/// A nonuniform field like that under a pylon (as in body_loads_test).
double TestUpwash(double x) { return 0.04 + 0.03 * std::sin(2.1 * x) - 0.01 * x; }
double TestSidewash(double x) { return -0.02 * std::cos(1.3 * x); }

TEST(SourceDoublet, BuoyancyAndCrossflowAreThoseOfTheSlenderPathAndTheDistributionIntegrates) {
  const BodyProfile sc = StoreSc();
  const double x0 = 0.6 * sc.Length();
  const BodyStations st = MakeBodyStations(sc, x0, 40);
  const SourceDoubletBody body(sc, st);
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(sc.MaxRadius(), 0.45 * sc.Length());
  AxialVelocities vel = Uniform(st, 0.0, 0.0);
  for (Eigen::Index i = 0; i < st.size(); ++i) {
    vel.v_star(i) = TestSidewash(st.x_m(i));
    vel.w_star(i) = TestUpwash(st.x_m(i));
  }
  const BodyLoadBreakdown ds = body.ComputeLoads(vel, ref, 1.2, ws);
  const BodyLoadBreakdown sb = ComputeBodyLoads(st, vel, ref, 1.2);
  for (const auto& [a, b] : {std::pair{ds.buoyancy, sb.buoyancy}, std::pair{ds.crossflow, sb.crossflow}}) {
    EXPECT_NEAR(a.normal, b.normal, 1e-14);
    EXPECT_NEAR(a.side, b.side, 1e-14);
    EXPECT_NEAR(a.pitch, b.pitch, 1e-14);
    EXPECT_NEAR(a.yaw, b.yaw, 1e-14);
  }
  EXPECT_NE(ds.crossflow.normal, 0.0);
  // Potential part ahead of x_s,0 close to slender-body theory at these small angles.
  EXPECT_NEAR(ds.slender_body.normal, sb.slender_body.normal, 0.1 * std::abs(sb.slender_body.normal));
  EXPECT_NEAR(ds.slender_body.side, sb.slender_body.side, 0.1 * std::abs(sb.slender_body.side));
  LoadDistribution d;
  body.ComputeDistribution(vel, Eigen::ArrayXd(), ref, 1.2, ws, d);
  const double integral_n = (d.dCN_dx_per_m * st.weight_m.head(st.node_count)).sum();
  const double integral_y = (d.dCY_dx_per_m * st.weight_m.head(st.node_count)).sum();
  // Buoyancy by parts vs quadrature of the interpolant's derivative: equal to ~1e-6.
  EXPECT_NEAR(integral_n, ds.Total().normal, 1e-5);
  EXPECT_NEAR(integral_y, ds.Total().side, 1e-5);
}

TEST(SourceDoublet, SelectionFollowsTheStoreConfiguration) {
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, sc.Length(), 24);
  const ReferenceGeometry ref = ReferenceOf(sc.MaxRadius(), 4.0 * kFoot);
  const AxialVelocities vel = Uniform(st, 0.03, 0.2);
  const SelectedBodyLoads slender(geometry::BodyLoadsMethod::kSlenderBody, sc, st);
  const SelectedBodyLoads refined(geometry::BodyLoadsMethod::kSourceDoublet, sc, st);
  EXPECT_EQ(slender.SourceDoublet(), nullptr);
  ASSERT_NE(refined.SourceDoublet(), nullptr);
  SourceDoubletWorkspace ws_slender = slender.MakeWorkspace(), ws = refined.MakeWorkspace();
  EXPECT_EQ(slender.Compute(vel, {}, ref, 1.2, ws_slender).Total().normal, ComputeBodyLoads(st, vel, ref, 1.2).Total().normal);
  const SourceDoubletBody direct(sc, st);
  SourceDoubletWorkspace ws_direct = direct.MakeWorkspace();
  EXPECT_EQ(refined.Compute(vel, {}, ref, 1.2, ws).Total().pitch, direct.ComputeLoads(vel, ref, 1.2, ws_direct).Total().pitch);
}

const void* volatile probe_address = nullptr;

TEST(SourceDoublet, EvaluationDoesNotAllocate) {
#ifdef STORESEP_COUNTS_MALLOC
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, 0.7 * sc.Length(), 24);
  const SourceDoubletBody body(sc, st);
  SourceDoubletWorkspace ws = body.MakeWorkspace();
  const ReferenceGeometry ref = ReferenceOf(sc.MaxRadius(), 4.0 * kFoot);
  const AxialVelocities vel = Uniform(st, 0.03, 0.2);
  const Eigen::ArrayXd u = Eigen::ArrayXd::Constant(st.size(), 0.97);
  LoadDistribution d;
  body.ComputeDistribution(vel, u, ref, 1.2, ws, d);  // sizes `d`
  // The counter sees heap allocations (Eigen's included).
  g_mallocs = 0;
  g_count_mallocs = true;
  {
    Eigen::VectorXd probe(st.size());
    probe_address = probe.data();
  }
  g_count_mallocs = false;
  ASSERT_GT(g_mallocs.load(), 0);
  g_mallocs = 0;
  g_count_mallocs = true;
  const BodyLoadBreakdown a = body.ComputeLoads(vel, ref, 1.2, ws);
  const BodyLoadBreakdown b = body.ComputeLoads(vel, u, ref, 1.2, ws);
  body.ComputeDistribution(vel, u, ref, 1.2, ws, d);
  g_count_mallocs = false;
  EXPECT_EQ(g_mallocs.load(), 0);
  EXPECT_NE(a.Total().normal, b.Total().normal);  // U matters (0.97 vs sqrt(1 - 0.03^2 - 0.2^2))
#else
  GTEST_SKIP() << "malloc counting is off under sanitizers";
#endif
}

TEST(SourceDoublet, InvalidParametersAndStationsAreRejected) {
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, sc.Length(), 24);
  SourceDoubletParams bad;
  bad.spacing_fraction = 0.0;
  EXPECT_THROW(SourceDoubletBody(sc, st, bad), std::invalid_argument);
  const BodyStations other = MakeBodyStations(ClosedBody(), ClosedBody().Length(), 24);
  EXPECT_THROW(SourceDoubletBody(sc, other), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::loads
