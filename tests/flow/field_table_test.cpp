// The tabulated field (field_table.hpp) against fields known in closed form.

#include "engine/flow/field_table.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

// A cubic field: the uniform cubic B-spline with quasi-interpolating coefficients
// c = (1 - delta^2 / 6) f reproduces cubics in each axis (delta^4 f = 0 there; de Boor, A Practical
// Guide to Splines, ch. XII), and so does the tensor product for any polynomial of degree <= 3 in
// each variable. (Catmull-Rom, exact for quadratics only, errs on the cubic terms.)
Vec3 Polynomial(const Vec3& p) {
  return {1.0 + 0.3 * p.x() - 0.2 * p.y() * p.z() + 0.05 * p.x() * p.x() + 0.4 * p.x() * p.x() * p.x(),
          p.y() * p.y() - p.x() * p.z() - 0.3 * p.y() * p.y() * p.y() * p.z() * p.z(),
          0.7 * p.z() * p.z() * p.x() * p.y() + 0.2 * p.z() * p.z() * p.z() * p.x() * p.x() * p.x()};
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

TEST(FieldTable, ReproducesAPolynomialOfDegreeThreePerAxis) {
  const Vec3 lo(-1.0, -0.5, 0.0), hi(1.0, 0.5, 2.0);
  const FieldTable table = FieldTable::Build(OneGrid(lo, hi, 0.25, 1e-9), Field(Polynomial));
  EXPECT_EQ(table.Stats().rejected_cells, 0u);
  const Vec3Batch p = Points(500, lo, hi);
  Vec3Batch u(p.size());
  Eigen::ArrayXi missed(p.size());
  Eigen::ArrayXd direct_weight(p.size());
  ASSERT_EQ(table.Interpolate(p, u, missed, direct_weight), 0);
  for (Eigen::Index i = 0; i < p.size(); ++i) EXPECT_LT((u(i) - Polynomial(p(i))).norm(), 1e-12) << i;
}

TEST(FieldTable, ErrorOfASmoothFieldFallsAsTheFourthPowerOfTheSpacing) {
  // A source 1 m above the box: the field varies on a 1 m scale, as the airframe's does below
  // the carriage. The cubic B-spline quasi-interpolant is fourth order (de Boor, ch. XII): halving
  // h divides the error by about 16 (Catmull-Rom, third order, by about 8).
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
    Eigen::ArrayXd direct_weight(p.size());
    ASSERT_EQ(table.Interpolate(p, u, missed, direct_weight), 0);
    for (Eigen::Index i = 0; i < p.size(); ++i) errors[level] = std::max(errors[level], (u(i) - source(p(i))).cwiseAbs().maxCoeff());
  }
  // |u| is about 0.08 / m^2 * 1 / (4 pi) here; the 10 cm grid gives a few 1e-5.
  EXPECT_LT(errors[0], 1e-4);
  EXPECT_GT(errors[0] / errors[1], 12.0);
  EXPECT_LT(errors[0] / errors[1], 24.0);
}

TEST(FieldTable, LeavesCellsNearASingularityAndOutsideItsGridToTheCaller) {
  // A source inside the box: the cells around it cannot meet the tolerance and are rejected;
  // points there, and points outside the grid, come back as missed with the whole share (1) for
  // direct evaluation and a table part of exactly 0; the rest meet the tolerance.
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
  p.Set(2, Vec3(1.5, 0.0, 0.0));        // outside the grid (the box and its 3-cell margin)
  Vec3Batch u(3);
  u.Set(0, Vec3::Constant(-7.0));
  u.Set(2, Vec3::Constant(-7.0));
  Eigen::ArrayXi missed(3);
  Eigen::ArrayXd direct_weight(3);
  ASSERT_EQ(table.Interpolate(p, u, missed, direct_weight), 2);
  EXPECT_EQ(missed(0), 0);
  EXPECT_EQ(missed(1), 2);
  EXPECT_EQ(direct_weight(0), 1.0);
  EXPECT_EQ(direct_weight(1), 1.0);
  EXPECT_EQ(u(0), Vec3::Zero());
  EXPECT_EQ(u(2), Vec3::Zero());
  EXPECT_LT((u(1) - Source(p(1), c)).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(FieldTable, PrefersTheFirstGridAndFallsBackToTheNext) {
  FieldTableLayout layout;
  layout.grids = {FieldGridLayout{FieldBox{Vec3(0.0, 0.0, 0.0), Vec3(0.5, 0.5, 0.5)}, 0.05},
                  FieldGridLayout{FieldBox{Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 1.0, 1.0)}, 0.5}};
  layout.tolerance = 1.0;
  // A quartic in x (the spline is exact for cubics): the coarse grid errs, the fine one much less.
  const FieldTable table = FieldTable::Build(layout, Field([](const Vec3& p) { return Vec3(std::pow(p.x(), 4), 0.0, 0.0); }));
  Vec3Batch p(2);
  p.Set(0, Vec3(0.33, 0.2, 0.2));  // in both
  p.Set(1, Vec3(0.83, 0.2, 0.2));  // in the coarse one only (the fine grid reaches 0.65)
  Vec3Batch u(2);
  Eigen::ArrayXi missed(2);
  Eigen::ArrayXd direct_weight(2);
  ASSERT_EQ(table.Interpolate(p, u, missed, direct_weight), 0);
  EXPECT_LT(std::abs(u(0).x() - std::pow(0.33, 4)), 1e-4);
  EXPECT_GT(std::abs(u(1).x() - std::pow(0.83, 4)), 1e-3);
}

// The table with the caller's direct share added, along the segment a + s (b - a), s in [0, 1].
std::vector<Vec3> AlongSegment(const FieldTable& table, Vec3 (*f)(const Vec3&), const Vec3& a, const Vec3& b, int n) {
  Vec3Batch p(n + 1);
  for (int i = 0; i <= n; ++i) p.Set(i, a + (b - a) * (static_cast<double>(i) / n));
  Vec3Batch u(p.size());
  Eigen::ArrayXi missed(p.size());
  Eigen::ArrayXd direct_weight(p.size());
  const Eigen::Index count = table.Interpolate(p, u, missed, direct_weight);
  for (Eigen::Index k = 0; k < count; ++k) u.Set(missed(k), u(missed(k)) + direct_weight(k) * f(p(missed(k))));
  std::vector<Vec3> values;
  for (Eigen::Index i = 0; i < u.size(); ++i) values.push_back(u(i));
  return values;
}

// The largest |u(s + d) - 2 u(s) + u(s - d)| / d^2 over the samples (d their spacing in m): bounded
// by max |u''| for a C1 field with bounded second derivative, about |jump| / d^2 at a jump and
// |slope jump| / d at a kink.
double MaxSecondDifference(const std::vector<Vec3>& u, double d) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < u.size(); ++i) worst = std::max(worst, (u[i + 1] - 2.0 * u[i] + u[i - 1]).cwiseAbs().maxCoeff() / (d * d));
  return worst;
}

Vec3 Quartic(const Vec3& p) { return {std::pow(p.x(), 4), 0.0, 0.0}; }

TEST(FieldTable, BlendsFromTheFineGridIntoTheCoarseOneAndIntoDirectEvaluationSmoothly) {
  // The fine and coarse grids of a quartic in x disagree by ~1e-3 (the coarse one errs); a switch
  // at the fine grid's edge (x = 0.65) would jump by that, and one at the coarse grid's edge
  // (x = 2.3, where direct evaluation takes over) by the coarse error. The blended field stays
  // within the coarse error of the quartic and its second differences stay near |u''| = 12 x^2.
  FieldTableLayout layout;
  layout.grids = {FieldGridLayout{FieldBox{Vec3(0.0, 0.0, 0.0), Vec3(0.5, 0.5, 0.5)}, 0.05},
                  FieldGridLayout{FieldBox{Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 1.0, 1.0)}, 0.5}};
  layout.tolerance = 1.0;
  const FieldTable table = FieldTable::Build(layout, Field(Quartic));
  const int n = 40000;
  const Vec3 a(0.2, 0.25, 0.25), b(2.8, 0.25, 0.25);
  const std::vector<Vec3> u = AlongSegment(table, Quartic, a, b, n);
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) worst = std::max(worst, std::abs(u[static_cast<std::size_t>(i)].x() - Quartic(a + (b - a) * (static_cast<double>(i) / n)).x()));
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(MaxSecondDifference(u, (b - a).norm() / n), 12.0 * 2.8 * 2.8 + 20.0);
}

TEST(FieldTable, BlendsIntoDirectEvaluationAroundRefusedCellsSmoothly) {
  // Towards a source inside the box the cells are refused; the table hands over to the caller's
  // direct evaluation over a band of cells without a jump (a switch gives second differences of
  // |jump| / d^2, ~3e4 here): the blended field's stay near the source field's own.
  static Vec3 centre;
  centre = Vec3(0.013, -0.021, 0.007);
  const auto source = [](const Vec3& p) { return Source(p, centre); };
  const FieldTable table = FieldTable::Build(OneGrid(Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.1, 1e-3), Field(source));
  ASSERT_GT(table.Stats().rejected_cells, 0u);
  const int n = 20000;
  const Vec3 a = centre + Vec3(0.9, 0.05, 0.03), b = centre + Vec3(0.15, 0.05, 0.03);
  const std::vector<Vec3> u = AlongSegment(table, source, a, b, n);
  double worst = 0.0, second = 0.0;
  for (int i = 0; i <= n; ++i) {
    const Vec3 exact = source(a + (b - a) * (static_cast<double>(i) / n));
    worst = std::max(worst, (u[static_cast<std::size_t>(i)] - exact).cwiseAbs().maxCoeff());
  }
  // A smooth blend adds about the table's error times the weight's curvature (1e-3 / h^2, h = 0.1 m).
  std::vector<Vec3> exact;
  for (int i = 0; i <= n; ++i) exact.push_back(source(a + (b - a) * (static_cast<double>(i) / n)));
  second = MaxSecondDifference(exact, (b - a).norm() / n);
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(MaxSecondDifference(u, (b - a).norm() / n), 2.0 * second + 5.0);
}

TEST(FieldTable, RejectsAnEmptyLayout) {
  EXPECT_THROW(FieldTable::Build(FieldTableLayout{}, Field(Polynomial)), std::invalid_argument);
  EXPECT_THROW(FieldTable::Build(OneGrid(Vec3::Zero(), Vec3::Zero(), 0.1, 1.0), Field(Polynomial)), std::invalid_argument);
  EXPECT_THROW(FieldTable::Build(OneGrid(Vec3::Zero(), Vec3::Ones(), 0.0, 1.0), Field(Polynomial)), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::flow
