// Body loads (report 5.2) against closed forms and an independent adaptive quadrature of the
// printed (derivative) integrands.

#include "engine/loads/body_loads.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

namespace storesep::loads {
namespace {

using geometry::BaseKind;
using geometry::BodyProfile;
using geometry::BodyProfileSpec;
using geometry::ProfileSegment;
using Shape = ProfileSegment::Shape;
constexpr double kPi = std::numbers::pi;
constexpr double kFoot = 0.3048;

ProfileSegment Segment(Shape shape, double length, double r0, double r1) {
  ProfileSegment seg;
  seg.shape = shape;
  seg.length_m = length * kFoot;
  seg.radius_start_m = r0 * kFoot;
  seg.radius_end_m = r1 * kFoot;
  return seg;
}

/// Store Sc of the reference configs: 8 ft, ogive nose 2.5 ft, cylinder to an open base.
BodyProfile StoreSc() {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, 2.5, 0.0, 0.625), Segment(Shape::kConical, 5.5, 0.625, 0.625)};
  spec.base = BaseKind::kOpen;
  return BodyProfile(spec);
}

/// Store Sb: as Sc with a conical boattail from 6 ft to a 0.4 ft base.
BodyProfile StoreSb() {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, 2.5, 0.0, 0.625), Segment(Shape::kConical, 3.5, 0.625, 0.625),
                   Segment(Shape::kConical, 2.0, 0.625, 0.4)};
  spec.base = BaseKind::kOpen;
  return BodyProfile(spec);
}

/// A closed body: ogive, cylinder, ogive.
BodyProfile ClosedBody() {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, 1.5, 0.0, 0.45), Segment(Shape::kConical, 7.0, 0.45, 0.45),
                   Segment(Shape::kTangentOgive, 1.5, 0.45, 0.0)};
  return BodyProfile(spec);
}

ReferenceGeometry ReferenceOf(const BodyProfile& body, double moment_center_m) {
  const double a_max = body.MaxRadius();
  return {kPi * a_max * a_max, 2.0 * a_max, moment_center_m};
}

AxialVelocities Sample(const BodyStations& st, const std::function<double(double)>& v,
                       const std::function<double(double)>& w) {
  AxialVelocities out{Eigen::ArrayXd(st.size()), Eigen::ArrayXd(st.size())};
  for (Eigen::Index i = 0; i < st.size(); ++i) {
    out.v_star(i) = v(st.x_m(i));
    out.w_star(i) = w(st.x_m(i));
  }
  return out;
}

double Zero(double) { return 0.0; }

double Integral(const std::function<double(double)>& f, double a, double b) {
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, a, b, 15, 1e-13);
}

TEST(BodyLoads, UniformUpwashOnACylindricalAfterbodyGivesTwiceTheBaseArea) {
  const BodyProfile sc = StoreSc();
  const double separation = HopkinsSeparationStation(sc);
  EXPECT_DOUBLE_EQ(separation, sc.Length());  // no decreasing area: report 5.2.2 says use the base
  const BodyStations st = MakeBodyStations(sc, separation, 20);
  const double alpha = 0.05;
  const auto loads = ComputeBodyLoads(st, Sample(st, Zero, [&](double) { return std::sin(alpha); }),
                                      ReferenceOf(sc, 4.0 * kFoot), 1.2);
  // Slender-body theory: C_N = 2 (S_base / S_R) sin(alpha), all of it from eq 46; no buoyancy in
  // a uniform stream, no crossflow ahead of the base.
  EXPECT_NEAR(loads.slender_body.normal, 2.0 * std::sin(alpha), 1e-14);
  // Buoyancy vanishes analytically; the quadrature of 2 a a' over the ogive leaves ~1e-9.
  EXPECT_NEAR(loads.buoyancy.normal, 0.0, 1e-8);
  EXPECT_EQ(loads.crossflow.normal, 0.0);
  EXPECT_EQ(loads.Total().side, 0.0);
}

TEST(BodyLoads, ClosedBodyInUniformFlowCarriesOnlyTheMunkMoment) {
  const BodyProfile body = ClosedBody();
  const ReferenceGeometry ref = ReferenceOf(body, 0.5 * body.Length());
  const double w = 0.03;
  // Munk: M = 2 q Vol alpha, destabilising (nose up for upwash); Vol from the profile's own
  // per-segment 20-point quadrature. 24 stations resolve the ogives to ~3e-5, 200 to 1e-10.
  const double munk = 2.0 * body.Volume() * w / (ref.area_m2 * ref.length_m);
  for (const auto& [nodes, tolerance] : {std::pair{24, 1e-4}, std::pair{200, 1e-10}}) {
    const BodyStations st = MakeBodyStations(body, body.Length(), nodes);
    const auto loads = ComputeBodyLoads(st, Sample(st, Zero, [&](double) { return w; }), ref, 1.2);
    EXPECT_NEAR(loads.Total().normal, 0.0, 1e-15);
    EXPECT_NEAR(loads.Total().pitch, munk, tolerance * munk) << nodes << " stations";
  }
  const BodyStations st = MakeBodyStations(body, body.Length(), 24);
  const auto loads = ComputeBodyLoads(st, Sample(st, Zero, [&](double) { return w; }), ref, 1.2);
  // The same holds for sidewash and yaw, by symmetry of the formulas.
  const auto yawed = ComputeBodyLoads(st, Sample(st, [&](double) { return w; }, Zero), ref, 1.2);
  EXPECT_NEAR(yawed.Total().yaw, loads.Total().pitch, 1e-15);
  EXPECT_NEAR(yawed.Total().side, 0.0, 1e-15);
}

TEST(BodyLoads, ViscousCrossflowBehindSeparationGrowsWithTheSquareOfTheAngle) {
  const BodyProfile sc = StoreSc();
  const double x0 = 0.5 * sc.Length();  // on the cylinder
  const BodyStations st = MakeBodyStations(sc, x0, 20);
  const ReferenceGeometry ref = ReferenceOf(sc, 4.0 * kFoot);
  const double a = 0.625 * kFoot, cdc = 1.2;
  for (double alpha : {0.02, -0.1, 0.3}) {
    const double w = std::sin(alpha);
    const auto loads = ComputeBodyLoads(st, Sample(st, Zero, [&](double) { return w; }), ref, cdc);
    // eq 51 on a cylinder: (2 c_dc / S_R) a |W| W (l - x0), acting at the middle of (x0, l).
    const double expected = 2.0 * cdc * a * std::abs(w) * w * (sc.Length() - x0) / ref.area_m2;
    EXPECT_NEAR(loads.crossflow.normal, expected, 1e-14 * std::abs(expected) + 1e-16);
    EXPECT_NEAR(loads.crossflow.pitch, expected * (ref.moment_center_m - 0.5 * (x0 + sc.Length())) / ref.length_m,
                1e-13 * std::abs(expected));
    EXPECT_NEAR(loads.slender_body.normal, 2.0 * w, 1e-14);  // a(x0) = a_max
  }
}

TEST(BodyLoads, HopkinsSeparationOfTheBoattailedStore) {
  const BodyProfile sb = StoreSb();
  // Area falls fastest where the conical boattail starts (largest radius, constant slope), 6 ft.
  EXPECT_NEAR(HopkinsSeparationStation(sb), (0.378 + 0.527 * 6.0 / 8.0) * sb.Length(), 1e-12);
}

/// A nonuniform field like that under a pylon: upwash with curvature and sidewash.
double TestUpwash(double x) { return 0.04 + 0.03 * std::sin(2.1 * x) - 0.01 * x; }
double TestUpwashSlope(double x) { return 0.063 * std::cos(2.1 * x) - 0.01; }
double TestSidewash(double x) { return -0.02 * std::cos(1.3 * x); }
double TestSidewashSlope(double x) { return 0.026 * std::sin(1.3 * x); }

TEST(BodyLoads, AgreeWithAdaptiveQuadratureOfTheUnintegratedFormsAndConvergeFast) {
  const BodyProfile sb = StoreSb();
  const double x0 = HopkinsSeparationStation(sb);
  const double l = sb.Length();
  const ReferenceGeometry ref = ReferenceOf(sb, 0.45 * l);
  const double cdc = 1.2;
  const auto a = [&](double x) { return sb.Radius(x); };
  const auto da = [&](double x) { return sb.Slope(x); };
  const auto lever = [&](double x) { return ref.moment_center_m - x; };
  // The printed integrands of eq 42, 44, 46, 48, 51, 53 with the analytic derivative of W.
  const auto by = [&](double x) { return a(x) * a(x) * TestUpwashSlope(x); };
  const auto sbf = [&](double x) { return 2 * a(x) * da(x) * TestUpwash(x) + a(x) * a(x) * TestUpwashSlope(x); };
  const auto vc = [&](double x) { return std::hypot(TestUpwash(x), TestSidewash(x)); };
  const auto split = [&](const std::function<double(double)>& f, double lo, double hi) {
    // Split at the profile joints, where the integrands have kinks.
    double sum = 0.0, start = lo;
    for (double joint : sb.Joints()) {
      if (joint > start && joint < hi) {
        sum += Integral(f, start, joint);
        start = joint;
      }
    }
    return sum + Integral(f, start, hi);
  };
  const double cn_by = 2 * kPi / ref.area_m2 * split(by, 0, l);
  const double cm_by = 2 * kPi / (ref.area_m2 * ref.length_m) * split([&](double x) { return lever(x) * by(x); }, 0, l);
  const double cn_sb = 2 * kPi / ref.area_m2 * split(sbf, 0, x0);
  const double cm_sb = 2 * kPi / (ref.area_m2 * ref.length_m) * split([&](double x) { return lever(x) * sbf(x); }, 0, x0);
  const double cn_cf = 2 * cdc / ref.area_m2 * split([&](double x) { return a(x) * vc(x) * TestUpwash(x); }, x0, l);
  const double cy_cf = 2 * cdc / ref.area_m2 * split([&](double x) { return a(x) * vc(x) * TestSidewash(x); }, x0, l);
  const double cy_by = 2 * kPi / ref.area_m2 * split([&](double x) { return a(x) * a(x) * TestSidewashSlope(x); }, 0, l);

  std::vector<double> errors;
  for (int nodes : {8, 16, 32, 64}) {
    const BodyStations st = MakeBodyStations(sb, x0, nodes);
    const auto loads = ComputeBodyLoads(st, Sample(st, TestSidewash, TestUpwash), ref, cdc);
    errors.push_back(std::abs(loads.buoyancy.normal - cn_by) + std::abs(loads.buoyancy.pitch - cm_by) +
                     std::abs(loads.slender_body.normal - cn_sb) + std::abs(loads.slender_body.pitch - cm_sb) +
                     std::abs(loads.crossflow.normal - cn_cf) + std::abs(loads.crossflow.side - cy_cf) +
                     std::abs(loads.buoyancy.side - cy_by));
  }
  // Report 2 asks for about 20 stations: at 16 the loads (C_N ~ 0.1) agree to ~3e-5 relative.
  EXPECT_LT(errors[1], 1e-5);
  // 4-point Gauss panels are 8th order; the panel count per interval rounds up, so the panels
  // do not halve exactly: measured 5.85 over the factor 8 in stations.
  const double observed_order = std::log(errors[0] / errors[3]) / std::log(8.0);
  EXPECT_GT(observed_order, 5.5) << errors[0] << " -> " << errors[3];
  EXPECT_LT(errors[3], 1e-10);
}

TEST(BodyLoads, DistributionIntegratesToTheTotal) {
  const BodyProfile sb = StoreSb();
  const double x0 = HopkinsSeparationStation(sb);
  const BodyStations st = MakeBodyStations(sb, x0, 40);
  const ReferenceGeometry ref = ReferenceOf(sb, 4.0 * kFoot);
  const AxialVelocities v = Sample(st, TestSidewash, TestUpwash);
  const auto total = ComputeBodyLoads(st, v, ref, 1.2).Total();
  const auto distribution = ComputeLoadDistribution(st, v, ref, 1.2);
  const auto w = st.weight_m.head(st.node_count);
  // The slender-body integrand is an exact derivative whose integral jumps at x0 (eq 46 stops
  // there): the quadrature of its sampled derivative matches to interpolation accuracy.
  EXPECT_NEAR((w * distribution.dCN_dx_per_m).sum(), total.normal, 2e-4 * std::abs(total.normal));
  EXPECT_NEAR((w * distribution.dCY_dx_per_m).sum(), total.side, 2e-4 * std::abs(total.side) + 1e-6);
}

TEST(BodyLoads, UpwashAtTheNosePitchesNoseUpAndAtTheTailNoseDown) {
  // Report 7.1.1: under the wing the upwash is strongest near the nose, and the flow curvature
  // pitches the store nose up.
  const BodyProfile sc = StoreSc();
  const BodyStations st = MakeBodyStations(sc, sc.Length(), 20);
  const ReferenceGeometry ref = ReferenceOf(sc, 0.5 * sc.Length());
  const double l = sc.Length();
  const auto nose = ComputeBodyLoads(st, Sample(st, Zero, [&](double x) { return 0.06 * (1.0 - x / l); }), ref, 1.2);
  const auto tail = ComputeBodyLoads(st, Sample(st, Zero, [&](double x) { return 0.06 * x / l; }), ref, 1.2);
  EXPECT_GT(nose.Total().pitch, 0.0);
  EXPECT_LT(tail.Total().pitch, 0.0);
  // Superposition: the two fields add to a uniform 0.06, whose loads are 2 * 0.06 and the Munk
  // moment of the open body about its middle.
  const auto uniform = ComputeBodyLoads(st, Sample(st, Zero, [&](double) { return 0.06; }), ref, 1.2);
  EXPECT_NEAR(nose.Total().normal + tail.Total().normal, uniform.Total().normal, 1e-14);
  EXPECT_NEAR(uniform.Total().normal, 0.12, 1e-8);
}

}  // namespace
}  // namespace storesep::loads
