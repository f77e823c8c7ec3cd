// The tabulated field (field_table.hpp) against fields known in closed form.

#include "engine/flow/field_table.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace storesep::flow {
namespace {

FieldTableLayout OneGrid(const Vec3& lo, const Vec3& hi, double spacing, double tolerance) {
  FieldTableLayout layout;
  layout.grids = {FieldGridLayout{FieldBox{lo, hi}, spacing}};
  layout.tolerance = tolerance;
  return layout;
}

Vec3Batch Points(int n, const Vec3& lo, const Vec3& hi) {
  // A deterministic scatter (golden-ratio sequences), away from the nodes.
  Vec3Batch p(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 f(std::fmod(0.5 + i * 0.6180339887, 1.0), std::fmod(0.25 + i * 0.7548776662, 1.0),
                 std::fmod(0.125 + i * 0.5698402910, 1.0));
    p.Set(i, lo + (hi - lo).cwiseProduct(f));
  }
  return p;
}

// A quadratic field: Catmull-Rom interpolation is exact for quadratics in each axis, and so is
// the tensor product for any polynomial of degree <= 2 in each variable.
Vec3 Quadratic(const Vec3& p) {
  return {1.0 + 0.3 * p.x() - 0.2 * p.y() * p.z() + 0.05 * p.x() * p.x(), p.y() * p.y() - p.x() * p.z(),
          0.7 * p.z() * p.z() * p.x() * p.y()};
}

// The velocity of a unit point source at c (incompressible, 1 / (4 pi r^2) radially).
Vec3 Source(const Vec3& p, const Vec3& c) {
  const Vec3 d = p - c;
  return d / (4.0 * M_PI * std::pow(d.norm(), 3));
}

FieldTable::DirectField Field(Vec3 (*f)(const Vec3&)) {
  return [f](const Vec3Batch& p, Vec3Batch& u) {
    for (Eigen::Index i = 0; i < p.size(); ++i) u.Set(i, f(p(i)));
  };
}

TEST(FieldTable, ReproducesAPolynomialOfDegreeTwoPerAxis) {
  const Vec3 lo(-1.0, -0.5, 0.0), hi(1.0, 0.5, 2.0);
  const FieldTable table = FieldTable::Build(OneGrid(lo, hi, 0.25, 1e-9), Field(Quadratic));
  EXPECT_EQ(table.Stats().rejected_cells, 0u);
  const Vec3Batch p = Points(500, lo, hi);
  Vec3Batch u(p.size());
  Eigen::ArrayXi missed(p.size());
  ASSERT_EQ(table.Interpolate(p, u, missed), 0);
  for (Eigen::Index i = 0; i < p.size(); ++i) EXPECT_LT((u(i) - Quadratic(p(i))).norm(), 1e-12) << i;
}

TEST(FieldTable, ErrorOfASmoothFieldFallsAsTheCubeOfTheSpacing) {
  // A source 1 m above the box: the field varies on a 1 m scale, as the airframe's does below
  // the carriage. Catmull-Rom is third order: halving h divides the error by about 8.
  const Vec3 lo(0.0, -0.5, 1.0), hi(1.0, 0.5, 2.0);
  const auto source = [](const Vec3& p) { return Source(p, Vec3::Zero()); };
  const FieldTable::DirectField direct = [&](const Vec3Batch& p, Vec3Batch& u) {
    for (Eigen::Index i = 0; i < p.size(); ++i) u.Set(i, source(p(i)));
  };
  const Vec3Batch p = Points(2000, lo, hi);
  double errors[2] = {0.0, 0.0};
  for (int level = 0; level < 2; ++level) {
    const FieldTable table = FieldTable::Build(OneGrid(lo, hi, level == 0 ? 0.1 : 0.05, 1.0), direct);
    Vec3Batch u(p.size());
    Eigen::ArrayXi missed(p.size());
    ASSERT_EQ(table.Interpolate(p, u, missed), 0);
    for (Eigen::Index i = 0; i < p.size(); ++i) errors[level] = std::max(errors[level], (u(i) - source(p(i))).cwiseAbs().maxCoeff());
  }
  // |u| is about 0.08 / m^2 * 1 / (4 pi) here; the 10 cm grid gives a few 1e-5.
  EXPECT_LT(errors[0], 1e-4);
  EXPECT_GT(errors[0] / errors[1], 5.0);
  EXPECT_LT(errors[0] / errors[1], 12.0);
}

TEST(FieldTable, LeavesCellsNearASingularityAndOutsideItsBoxToTheCaller) {
  // A source inside the box: the cells around it cannot meet the tolerance and are rejected;
  // points there, and points outside the box, come back as missed; the rest meet it.
  const Vec3 lo(-1.0, -1.0, -1.0), hi(1.0, 1.0, 1.0);
  const Vec3 c(0.013, -0.021, 0.007);
  static Vec3 centre;
  centre = c;
  const FieldTable table =
      FieldTable::Build(OneGrid(lo, hi, 0.1, 1e-2), Field([](const Vec3& p) { return Source(p, centre); }));
  EXPECT_GT(table.Stats().rejected_cells, 0u);
  EXPECT_LT(table.Stats().rejected_cells, table.Stats().cells / 10);
  Vec3Batch p(3);
  p.Set(0, c + Vec3(0.01, 0.0, 0.0));  // next to the source
  p.Set(1, Vec3(0.8, 0.7, -0.9));       // far from it
  p.Set(2, Vec3(1.5, 0.0, 0.0));        // outside the box
  Vec3Batch u(3);
  u.Set(0, Vec3::Constant(-7.0));
  u.Set(2, Vec3::Constant(-7.0));
  Eigen::ArrayXi missed(3);
  ASSERT_EQ(table.Interpolate(p, u, missed), 2);
  EXPECT_EQ(missed(0), 0);
  EXPECT_EQ(missed(1), 2);
  EXPECT_EQ(u(0), Vec3::Constant(-7.0));  // left untouched
  EXPECT_LT((u(1) - Source(p(1), c)).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(FieldTable, PrefersTheFirstGridAndFallsBackToTheNext) {
  FieldTableLayout layout;
  layout.grids = {FieldGridLayout{FieldBox{Vec3(0.0, 0.0, 0.0), Vec3(0.5, 0.5, 0.5)}, 0.05},
                  FieldGridLayout{FieldBox{Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 1.0, 1.0)}, 0.5}};
  layout.tolerance = 1.0;
  // A cubic in x: the coarse grid errs, the fine one much less.
  const FieldTable table = FieldTable::Build(layout, Field([](const Vec3& p) { return Vec3(p.x() * p.x() * p.x(), 0.0, 0.0); }));
  Vec3Batch p(2);
  p.Set(0, Vec3(0.33, 0.2, 0.2));  // in both
  p.Set(1, Vec3(0.83, 0.2, 0.2));  // in the coarse one only
  Vec3Batch u(2);
  Eigen::ArrayXi missed(2);
  ASSERT_EQ(table.Interpolate(p, u, missed), 0);
  EXPECT_LT(std::abs(u(0).x() - std::pow(0.33, 3)), 1e-4);
  EXPECT_GT(std::abs(u(1).x() - std::pow(0.83, 3)), 1e-3);
}

TEST(FieldTable, RejectsAnEmptyLayout) {
  EXPECT_THROW(FieldTable::Build(FieldTableLayout{}, Field(Quadratic)), std::invalid_argument);
  EXPECT_THROW(FieldTable::Build(OneGrid(Vec3::Zero(), Vec3::Zero(), 0.1, 1.0), Field(Quadratic)), std::invalid_argument);
  EXPECT_THROW(FieldTable::Build(OneGrid(Vec3::Zero(), Vec3::Ones(), 0.0, 1.0), Field(Quadratic)), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::flow
