// DenseLu (the lattice matrices' in-place LU, OpenBLAS dgetrf or Eigen) against known solutions,
// exact condition numbers and itself on other threads.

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

TEST(DenseLu, SolvesForAKnownSolution) {
  const int n = 300;  // above one 256-column block of Eigen's and OpenBLAS's blocked factorisations
  const Eigen::MatrixXd a = TestMatrix(n);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = std::sin(0.1 * i) + 0.5;
  const Eigen::VectorXd b = a * x;
  Eigen::MatrixXd factors = a;
  const DenseLu lu(factors);
  const Eigen::VectorXd solved = lu.Solve(b);
  const double cond_estimate = 1.0 / lu.Rcond();
  EXPECT_LT((solved - x).cwiseAbs().maxCoeff(), 1e-15 * cond_estimate * x.cwiseAbs().maxCoeff());
  EXPECT_LT((solved - x).cwiseAbs().maxCoeff(), 1e-10);
  // The same system by Eigen's full-pivot LU of its own copy.
  EXPECT_LT((solved - a.fullPivLu().solve(b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(factors == a);  // factored in place
}

TEST(DenseLu, EstimatesTheReciprocalConditionNumber) {
  // Diagonal: ||A||_1 ||A^-1||_1 = 4 / 1e-3 exactly, which both estimators (Hager-Higham) find.
  Eigen::MatrixXd d = Eigen::MatrixXd::Identity(5, 5);
  d(1, 1) = 4.0;
  d(3, 3) = 1e-3;
  EXPECT_NEAR(DenseLu(d).Rcond(), 1e-3 / 4.0, 1e-15);
  Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(4, 4);
  EXPECT_DOUBLE_EQ(DenseLu(identity).Rcond(), 1.0);
  // Two equal rows: singular.
  Eigen::MatrixXd singular = TestMatrix(40);
  singular.row(7) = singular.row(21);
  EXPECT_LT(DenseLu(singular).Rcond(), 1e-14);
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
    return DenseLu(factors).Solve(rhs);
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
  const DenseLu lu(m);
  EXPECT_THROW(lu.Solve(Eigen::VectorXd::Ones(2)), std::invalid_argument);
}

TEST(DenseLu, NamesItsBackEnd) {
  const std::string backend = DenseLuBackend();
  if (backend.rfind("OpenBLAS", 0) == 0) {
    // Only the serial variant runs on the calling thread (dense_lu.hpp).
    EXPECT_NE(backend.find("SINGLE_THREADED"), std::string::npos) << backend;
  } else {
    EXPECT_EQ(backend.rfind("Eigen ", 0), 0u) << backend;
  }
}

}  // namespace
}  // namespace storesep::flow
