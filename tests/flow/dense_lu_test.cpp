// DenseLu (the lattice matrices' LU, OpenBLAS or Eigen; float factors refined in double, or
// double factors in place) against known solutions, exact condition numbers, the double path and
// itself on other threads.

#include "engine/flow/dense_lu.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace storesep::flow {
namespace {

// A nonsymmetric, diagonally weighted matrix that needs row exchanges (a small diagonal in the
// first rows), deterministic.
Eigen::MatrixXd TestMatrix(int n) {
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) a(i, j) = 1.0 / (1.0 + std::abs(i - j) + 0.3 * (i > j)) + 0.01 * ((7 * i + 3 * j) % 11);
  }
  for (int i = 0; i < n / 4; ++i) a(i, i) = 1e-3;
  return a;
}

Eigen::VectorXd KnownSolution(int n) {
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = std::sin(0.1 * i) + 0.5;
  return x;
}

double MaxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(DenseLu, SolvesForAKnownSolutionInDouble) {
  const int n = 300;  // above one 256-column block of Eigen's and OpenBLAS's blocked factorisations
  const Eigen::MatrixXd a = TestMatrix(n);
  const Eigen::VectorXd x = KnownSolution(n);
  const Eigen::VectorXd b = a * x;
  Eigen::MatrixXd factors = a;
  DenseLu lu(factors, {.precision = LuPrecision::kDouble});
  const Eigen::VectorXd solved = lu.Solve(b);
  const double cond_estimate = 1.0 / lu.Rcond();
  EXPECT_LT(MaxAbs(solved - x), 1e-15 * cond_estimate * MaxAbs(x));
  EXPECT_LT(MaxAbs(solved - x), 1e-10);
  // The same system by Eigen's full-pivot LU of its own copy.
  EXPECT_LT(MaxAbs(solved - a.fullPivLu().solve(b)), 1e-12);
  EXPECT_FALSE(factors == a);  // factored in place
  EXPECT_EQ(lu.Precision(), LuPrecision::kDouble);
  EXPECT_EQ(lu.RefinementSteps(), 0);
}

TEST(DenseLu, RefinementReachesTheDoublePrecisionSolution) {
  const int n = 300;
  const Eigen::MatrixXd a = TestMatrix(n);
  // Three right-hand sides at different scales, solved together: the known solution, a multiple
  // and a sign-alternating one.
  Eigen::MatrixXd x(n, 3);
  x.col(0) = KnownSolution(n);
  x.col(1) = 1e3 * KnownSolution(n).reverse();
  for (int i = 0; i < n; ++i) x(i, 2) = (i % 2 ? -1.0 : 1.0) * (1.0 + 0.01 * i);
  const Eigen::MatrixXd b = a * x;
  Eigen::MatrixXd kept = a;
  DenseLu lu(kept);
  const Eigen::MatrixXd solved = lu.SolveColumns(b);
  ASSERT_EQ(lu.Precision(), LuPrecision::kMixed);
  EXPECT_TRUE(kept == a);  // the double matrix is kept for the residuals
  // Float factors alone are good to about cond * 6e-8; the refinement must have worked.
  EXPECT_GE(lu.RefinementSteps(), 1);
  EXPECT_LE(lu.RefinementSteps(), 4);
  Eigen::MatrixXd copy = a;
  const Eigen::MatrixXd double_solution = DenseLu(copy, {.precision = LuPrecision::kDouble}).SolveColumns(b);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(MaxAbs(solved.col(j) - x.col(j)), 1e-12 * MaxAbs(x.col(j))) << j;
    EXPECT_LT(MaxAbs(solved.col(j) - double_solution.col(j)), 1e-12 * MaxAbs(x.col(j))) << j;
  }
  // Without refinement (the float solution) the same test fails: it can.
  Eigen::MatrixXf float_copy = a.cast<float>();
  const Eigen::VectorXd float_only = float_copy.partialPivLu().solve(b.col(0).cast<float>()).cast<double>();
  EXPECT_GT(MaxAbs(float_only - x.col(0)), 1e-12 * MaxAbs(x.col(0)));
}

TEST(DenseLu, RefinesRightHandSidesBelowFloatRange) {
  // b ~ 1e-36: its residuals (1e-7 of it and less) are below float's smallest normal number
  // (1.2e-38) unless each is scaled into range before its float solve.
  const int n = 120;
  const Eigen::MatrixXd a = TestMatrix(n);
  const Eigen::VectorXd x = 1e-36 * KnownSolution(n);
  Eigen::MatrixXd kept = a;
  DenseLu lu(kept);
  const Eigen::VectorXd solved = lu.Solve(a * x);
  EXPECT_EQ(lu.Precision(), LuPrecision::kMixed);
  EXPECT_LE(lu.RefinementSteps(), 4);
  EXPECT_LT(MaxAbs(solved - x), 1e-12 * MaxAbs(x));
}

TEST(DenseLu, IllConditionedMatrixTakesTheDoubleFactors) {
  // Hilbert matrix of order 8: condition numbers 3.387e10 in the 1-norm and 1.526e10 in the
  // 2-norm (numpy.linalg.cond, independently of this code): refinement from float factors
  // (u_float cond >> 1) cannot converge.
  const int n = 8;
  Eigen::MatrixXd hilbert(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) hilbert(i, j) = 1.0 / (i + j + 1.0);
  }
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd b = hilbert * x;
  Eigen::MatrixXd factors = hilbert;
  DenseLu lu(factors);
  EXPECT_EQ(lu.Precision(), LuPrecision::kDouble);
  EXPECT_FALSE(factors == hilbert);  // the fallback factors in place
  EXPECT_GT(1.0 / lu.Rcond(), 1e10);
  EXPECT_LT(1.0 / lu.Rcond(), 1e11);
  const Eigen::VectorXd solved = lu.Solve(b);
  // Forward error of a backward-stable solve: about u cond = 1.1e-16 * 3.4e10.
  EXPECT_LT(MaxAbs(solved - x), 1e-15 * (1.0 / lu.Rcond()));

  // A scaled well-conditioned matrix whose 1-norm condition is 1e9 by construction: D A with
  // D = diag(1, ..., 1e-9) on a matrix of modest condition.
  const int m = 60;
  Eigen::MatrixXd scaled = TestMatrix(m);
  for (int i = 0; i < m; ++i) scaled.row(i) *= std::pow(10.0, -9.0 * i / (m - 1));
  Eigen::MatrixXd scaled_factors = scaled;
  DenseLu scaled_lu(scaled_factors);
  EXPECT_EQ(scaled_lu.Precision(), LuPrecision::kDouble);
  const Eigen::VectorXd y = KnownSolution(m);
  // Row scaling does not spoil partial pivoting's forward error much: to 1e-12 here.
  EXPECT_LT(MaxAbs(scaled_lu.Solve(scaled * y) - y), 1e-12 * MaxAbs(y));
}

TEST(DenseLu, RefinementThatDoesNotConvergeFallsBackToTheDoubleFactors) {
  // No refinement step allowed: the float solution fails the backward-error test, so the double
  // factors solve, and give the double path's bits.
  const int n = 200;
  const Eigen::MatrixXd a = TestMatrix(n);
  const Eigen::VectorXd b = a * KnownSolution(n);
  Eigen::MatrixXd kept = a;
  DenseLu lu(kept, {.max_refinement_steps = 0});
  EXPECT_EQ(lu.Precision(), LuPrecision::kMixed);
  const Eigen::VectorXd solved = lu.Solve(b);
  EXPECT_EQ(lu.Precision(), LuPrecision::kDouble);
  Eigen::MatrixXd copy = a;
  EXPECT_EQ(solved, DenseLu(copy, {.precision = LuPrecision::kDouble}).Solve(b));
  // Later solves use the double factors too.
  EXPECT_EQ(lu.Solve(2.0 * b), DenseLu(copy = a, {.precision = LuPrecision::kDouble}).Solve(2.0 * b));
}

TEST(DenseLu, EstimatesTheReciprocalConditionNumber) {
  // Diagonal: ||A||_1 ||A^-1||_1 = 4 / 1e-3 exactly, which both estimators (Hager-Higham) find.
  Eigen::MatrixXd d = Eigen::MatrixXd::Identity(5, 5);
  d(1, 1) = 4.0;
  d(3, 3) = 1e-3;
  Eigen::MatrixXd d_copy = d;
  EXPECT_NEAR(DenseLu(d_copy, {.precision = LuPrecision::kDouble}).Rcond(), 1e-3 / 4.0, 1e-15);
  // The float factors' estimate: 1e-3 rounded to float.
  d_copy = d;
  const DenseLu mixed(d_copy);
  EXPECT_EQ(mixed.Precision(), LuPrecision::kMixed);
  EXPECT_NEAR(mixed.Rcond(), 1e-3 / 4.0, 1e-10);
  Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(4, 4);
  EXPECT_DOUBLE_EQ(DenseLu(identity).Rcond(), 1.0);
  // Two equal rows: singular, in either precision.
  Eigen::MatrixXd singular = TestMatrix(40);
  singular.row(7) = singular.row(21);
  Eigen::MatrixXd singular_copy = singular;
  const DenseLu singular_lu(singular_copy);
  EXPECT_LT(singular_lu.Rcond(), 1e-14);
  EXPECT_EQ(singular_lu.Precision(), LuPrecision::kDouble);
  EXPECT_LT(DenseLu(singular, {.precision = LuPrecision::kDouble}).Rcond(), 1e-14);
  Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_EQ(DenseLu(zero).Rcond(), 0.0);
}

TEST(DenseLu, ConcurrentFactorisationsGiveTheSequentialBits) {
  // A sweep's threads each solve their own lattice: the result must not depend on that.
  const int n = 400;
  const Eigen::MatrixXd a = TestMatrix(n), b = TestMatrix(n).transpose();
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const auto solve = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd factors = m;
    DenseLu lu(factors);
    EXPECT_EQ(lu.Precision(), LuPrecision::kMixed);
    return lu.Solve(rhs);
  };
  const Eigen::VectorXd xa = solve(a), xb = solve(b);
  for (int round = 0; round < 3; ++round) {
    Eigen::VectorXd ya, yb;
    std::thread ta([&] { ya = solve(a); }), tb([&] { yb = solve(b); });
    ta.join();
    tb.join();
    EXPECT_EQ(ya, xa);
    EXPECT_EQ(yb, xb);
  }
}

TEST(DenseLu, RejectsANonSquareMatrixAndAWrongRightHandSide) {
  Eigen::MatrixXd rectangular(3, 2);
  rectangular.setOnes();
  EXPECT_THROW(DenseLu{rectangular}, std::invalid_argument);
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 3);
  DenseLu lu(m);
  EXPECT_THROW(lu.Solve(Eigen::VectorXd::Ones(2)), std::invalid_argument);
}

TEST(DenseLu, NamesItsBackEnd) {
  const std::string backend = DenseLuBackend();
  EXPECT_NE(backend.find("float LU + double refinement"), std::string::npos) << backend;
  if (backend.rfind("OpenBLAS", 0) == 0) {
    // Only the serial variant runs on the calling thread (dense_lu.hpp).
    EXPECT_NE(backend.find("SINGLE_THREADED"), std::string::npos) << backend;
  } else {
    EXPECT_EQ(backend.rfind("Eigen ", 0), 0u) << backend;
  }
}

}  // namespace
}  // namespace storesep::flow
