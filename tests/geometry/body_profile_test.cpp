#include "engine/geometry/body_profile.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace storesep::geometry {
namespace {

using Shape = ProfileSegment::Shape;
constexpr double kPi = std::numbers::pi;

ProfileSegment Segment(Shape shape, double length, double r0, double r1) {
  ProfileSegment seg;
  seg.shape = shape;
  seg.length_m = length;
  seg.radius_start_m = r0;
  seg.radius_end_m = r1;
  return seg;
}

TEST(BodyProfile, ConeCylinderConeVolumeIsAnalytic) {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kConical, 1.0, 0.0, 0.5), Segment(Shape::kConical, 2.0, 0.5, 0.5),
                   Segment(Shape::kConical, 1.0, 0.5, 0.0)};
  const BodyProfile body(spec);
  EXPECT_DOUBLE_EQ(body.Length(), 4.0);
  EXPECT_DOUBLE_EQ(body.MaxRadius(), 0.5);
  EXPECT_DOUBLE_EQ(body.MaxRadiusStation(), 1.0);
  const double cone = kPi * 0.25 * 1.0 / 3.0;
  EXPECT_NEAR(body.Volume(), 2.0 * cone + kPi * 0.25 * 2.0, 1e-13);
  EXPECT_DOUBLE_EQ(body.Radius(0.5), 0.25);
  EXPECT_DOUBLE_EQ(body.Slope(3.5), -0.5);
  EXPECT_EQ(body.Radius(-0.1), 0.0);
  EXPECT_EQ(body.Radius(4.1), 0.0);
}

TEST(BodyProfile, TangentOgiveMatchesCircularArcAndIsTangentToTheCylinder) {
  const double length = 2.5, radius = 0.625;
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kTangentOgive, length, 0.0, radius), Segment(Shape::kConical, 5.5, radius, radius)};
  spec.base = BaseKind::kOpen;
  const BodyProfile body(spec);
  // Independent construction: the arc's centre lies at (length, radius - rho), rho = (R^2 + L^2) / 2R.
  const double rho = (radius * radius + length * length) / (2.0 * radius);
  for (double s : {0.0, 0.3, 1.0, 1.7, 2.4, 2.5}) {
    const double dx = s - length;
    const double expected = (radius - rho) + std::sqrt(rho * rho - dx * dx);
    EXPECT_NEAR(body.Radius(s), expected, 1e-14) << "s = " << s;
  }
  EXPECT_NEAR(body.Slope(length - 1e-12), 0.0, 1e-9);
  // Slope against a central difference of the radius.
  for (double s : {0.2, 1.1, 2.0}) {
    const double h = 1e-6;
    EXPECT_NEAR(body.Slope(s), (body.Radius(s + h) - body.Radius(s - h)) / (2 * h), 1e-8);
  }
}

TEST(BodyProfile, ParabolicArcsAreTangentAtTheLargerRadius) {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kParabolic, 12.5, 0.0, 2.5), Segment(Shape::kConical, 27.5, 2.5, 2.5),
                   Segment(Shape::kParabolic, 10.0, 2.5, 1.7)};
  spec.base = BaseKind::kOpen;
  const BodyProfile body(spec);
  EXPECT_NEAR(body.Slope(12.5 - 1e-9), 0.0, 1e-9);
  EXPECT_NEAR(body.Slope(40.0), 0.0, 1e-12);
  EXPECT_NEAR(body.Slope(0.0), 2.0 * 2.5 / 12.5, 1e-12);
  EXPECT_NEAR(body.BaseRadius(), 1.7, 1e-12);
  // Volume of the nose r = R(2t - t^2), t = s/L: pi R^2 L * 8/15.
  BodyProfileSpec nose;
  nose.segments = {Segment(Shape::kParabolic, 12.5, 0.0, 2.5)};
  nose.base = BaseKind::kOpen;
  EXPECT_NEAR(BodyProfile(nose).Volume(), kPi * 2.5 * 2.5 * 12.5 * 8.0 / 15.0, 1e-10);
}

TEST(BodyProfile, PolynomialSegmentsAndTables) {
  ProfileSegment poly;
  poly.shape = Shape::kPolynomial;
  poly.length_m = 2.0;
  poly.coefficients = {0.0, 1.0, -0.25};  // r = t - t^2/4: closes... at t = 4; here ends at 1.0 with zero slope
  BodyProfileSpec spec;
  spec.segments = {poly, Segment(Shape::kConical, 1.0, 1.0, 0.0)};
  const BodyProfile body(spec);
  EXPECT_DOUBLE_EQ(body.Radius(1.0), 0.75);
  EXPECT_DOUBLE_EQ(body.Slope(1.0), 0.5);
  EXPECT_NEAR(body.MaxRadius(), 1.0, 1e-12);

  BodyProfileSpec table;
  table.table_s_m = {0.0, 1.0, 3.0};
  table.table_r_m = {0.0, 0.5, 0.0};
  const BodyProfile tabulated(table);
  EXPECT_DOUBLE_EQ(tabulated.Radius(2.0), 0.25);
  EXPECT_DOUBLE_EQ(tabulated.Slope(2.0), -0.25);
}

TEST(BodyProfile, IssuesNameTheSegmentAndTheRule) {
  BodyProfileSpec spec;
  spec.segments = {Segment(Shape::kConical, 1.0, 0.0, 0.5), Segment(Shape::kConical, 1.0, 0.4, 0.0)};
  auto issues = CheckBodyProfileSpec(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "segments/1");
  EXPECT_EQ(issues[0].rule, "starts at radius 0.4 m but the previous segment ends at 0.5 m");

  spec.segments = {Segment(Shape::kConical, 1.0, 0.0, 0.5)};
  issues = CheckBodyProfileSpec(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "base");
  EXPECT_EQ(issues[0].rule, "a closed body must end at radius 0, but the last segment ends at 0.5 m");
  EXPECT_THROW(BodyProfile{spec}, std::invalid_argument);

  spec.segments = {Segment(Shape::kTangentOgive, 0.2, 0.0, 0.5)};
  spec.base = BaseKind::kOpen;
  issues = CheckBodyProfileSpec(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].rule, "a tangent ogive needs length >= |radius change| (got length 0.2 m, radius change 0.5 m)");
}

}  // namespace
}  // namespace storesep::geometry
