#include "engine/flow/dense_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/flow/huge_pages.hpp"

#ifdef STORESEP_OPENBLAS
#include <mutex>
#include <vector>
#else
#include <Eigen/LU>
#endif

#ifdef STORESEP_OPENBLAS
// LAPACK's Fortran interface as libopenblas exports it (Debian builds OpenBLAS without LAPACKE).
extern "C" {
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void sgetrf_(const int* m, const int* n, float* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info, std::size_t trans_length);
void sgetrs_(const char* trans, const int* n, const int* nrhs, const float* a, const int* lda, const int* ipiv,
             float* b, const int* ldb, int* info, std::size_t trans_length);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
             double* work, int* iwork, int* info, std::size_t norm_length);
void sgecon_(const char* norm, const int* n, const float* a, const int* lda, const float* anorm, float* rcond,
             float* work, int* iwork, int* info, std::size_t norm_length);
char* openblas_get_config();
char* openblas_get_corename();
}
#endif

namespace storesep::flow {
namespace {

template <typename Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

int LapackSize(Eigen::Index n) {
  if (n > static_cast<Eigen::Index>(std::numeric_limits<int>::max())) throw std::length_error("DenseLu: matrix too large");
  return static_cast<int>(n);
}

#ifdef STORESEP_OPENBLAS
// The serial OpenBLAS is not built with locking: one caller at a time (dense_lu.hpp).
std::mutex& OpenBlasMutex() {
  static std::mutex mutex;
  return mutex;
}

void Getrf(const int* n, double* a, const int* lda, int* ipiv, int* info) { dgetrf_(n, n, a, lda, ipiv, info); }
void Getrf(const int* n, float* a, const int* lda, int* ipiv, int* info) { sgetrf_(n, n, a, lda, ipiv, info); }
void Getrs(const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv, double* b, const int* ldb,
           int* info) {
  dgetrs_("N", n, nrhs, a, lda, ipiv, b, ldb, info, 1);
}
void Getrs(const int* n, const int* nrhs, const float* a, const int* lda, const int* ipiv, float* b, const int* ldb,
           int* info) {
  sgetrs_("N", n, nrhs, a, lda, ipiv, b, ldb, info, 1);
}
void Gecon(const int* n, const double* a, const int* lda, const double* anorm, double* rcond, double* work, int* iwork,
           int* info) {
  dgecon_("1", n, a, lda, anorm, rcond, work, iwork, info, 1);
}
void Gecon(const int* n, const float* a, const int* lda, const float* anorm, float* rcond, float* work, int* iwork,
           int* info) {
  sgecon_("1", n, a, lda, anorm, rcond, work, iwork, info, 1);
}

/// Factors a in place (LAPACK ipiv in pivots) and returns the reciprocal condition estimate.
template <typename Scalar>
double Factor(Eigen::Ref<Matrix<Scalar>> a, Eigen::VectorXi& pivots) {
  const int n = LapackSize(a.rows()), lda = LapackSize(a.outerStride());
  pivots.resize(n);
  // gecon needs the 1-norm of A itself: the largest column sum, before the factors overwrite it.
  Scalar norm1 = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) norm1 = std::max(norm1, a.col(j).cwiseAbs().sum());
  int info = 0;
  std::vector<Scalar> work(4 * static_cast<std::size_t>(n));
  std::vector<int> iwork(static_cast<std::size_t>(n));
  Scalar rcond = 0;
  const std::lock_guard lock(OpenBlasMutex());
  Getrf(&n, a.data(), &lda, pivots.data(), &info);
  if (info < 0) throw std::logic_error("DenseLu: getrf rejected argument " + std::to_string(-info));
  if (info > 0 || !std::isfinite(norm1)) return 0.0;  // an exactly zero pivot: singular
  Gecon(&n, a.data(), &lda, &norm1, &rcond, work.data(), iwork.data(), &info);
  return info == 0 ? static_cast<double>(rcond) : 0.0;
}

/// x <- A^-1 x for all columns, from Factor's factors and pivots.
template <typename Scalar>
void SolveInPlace(const Eigen::Ref<const Matrix<Scalar>>& lu, const Eigen::VectorXi& pivots, Matrix<Scalar>& x) {
  const int n = LapackSize(lu.rows()), lda = LapackSize(lu.outerStride()), nrhs = LapackSize(x.cols());
  const int ldb = LapackSize(x.outerStride());
  int info = 0;
  const std::lock_guard lock(OpenBlasMutex());
  Getrs(&n, &nrhs, lu.data(), &lda, pivots.data(), x.data(), &ldb, &info);
  if (info != 0) throw std::logic_error("DenseLu: getrs failed");
}
#else
template <typename Scalar>
double Factor(Eigen::Ref<Matrix<Scalar>> a, Eigen::VectorXi& pivots) {
  // Eigen's decomposition through Ref factors in place (no copy of the matrix into fresh pages).
  const Eigen::PartialPivLU<Eigen::Ref<Matrix<Scalar>>> lu(a);
  // The factors stay in a; of the decomposition only its row permutation P (P A = L U) is kept.
  pivots = lu.permutationP().indices();
  return static_cast<double>(lu.rcond());
}

template <typename Scalar>
void SolveInPlace(const Eigen::Ref<const Matrix<Scalar>>& lu, const Eigen::VectorXi& pivots, Matrix<Scalar>& x) {
  // P A = L U: x = U^-1 L^-1 P b.
  const Matrix<Scalar> b = x;
  for (Eigen::Index i = 0; i < b.rows(); ++i) x.row(pivots(i)) = b.row(i);
  lu.template triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu.template triangularView<Eigen::Upper>().solveInPlace(x);
}
#endif

/// r = b - A x, reading A once, column by column (r stays in cache; a GEMM would pack A first).
void Residual(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& x,
              Eigen::MatrixXd& r) {
  r = b;
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) r.col(j) -= x(k, j) * a.col(k);
  }
}

}  // namespace

DenseLu::DenseLu(Eigen::Ref<Eigen::MatrixXd> matrix, const DenseLuOptions& options)
    : a_(matrix), options_(options), precision_(options.precision) {
  if (a_.rows() != a_.cols()) throw std::invalid_argument("DenseLu: the matrix is not square");
  LapackSize(a_.rows());
  if (a_.rows() == 0) return;
  if (precision_ == LuPrecision::kMixed) {
    // One pass over A for the float copy and the row sums of ||A||_inf.
    lu_f_.resize(a_.rows(), a_.cols());
    AdviseHugePages(lu_f_);
    Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(a_.rows());
    for (Eigen::Index j = 0; j < a_.cols(); ++j) {
      lu_f_.col(j) = a_.col(j).cast<float>();
      row_sums += a_.col(j).cwiseAbs();
    }
    norm_inf_ = row_sums.maxCoeff();
    rcond_ = Factor<float>(lu_f_, pivots_);
    // A matrix beyond float's range rounds to infinities (rcond 0) or to zeros (a large or
    // singular condition): both take the double factors.
    if (rcond_ >= options_.min_float_rcond && std::isfinite(norm_inf_)) return;
    lu_f_ = Eigen::MatrixXf();
  }
  FactorDoubleInPlace();
}

void DenseLu::FactorDoubleInPlace() {
  precision_ = LuPrecision::kDouble;
  lu_f_ = Eigen::MatrixXf();
  rcond_ = Factor<double>(a_, pivots_);
}

Eigen::MatrixXd DenseLu::SolveDouble(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  SolveInPlace<double>(a_, pivots_, x);
  return x;
}

Eigen::MatrixXd DenseLu::SolveFloat(const Eigen::MatrixXd& r) const {
  // Residuals shrink by about 1e-7 per step: scaled by a power of two (exactly) so that they
  // neither underflow nor lose float's subnormal digits.
  Eigen::VectorXi exponent = Eigen::VectorXi::Zero(r.cols());
  Eigen::MatrixXf x(r.rows(), r.cols());
  for (Eigen::Index j = 0; j < r.cols(); ++j) {
    const double max_abs = r.col(j).cwiseAbs().maxCoeff();
    if (max_abs > 0.0 && std::isfinite(max_abs)) std::frexp(max_abs, &exponent(j));
    x.col(j) = (r.col(j) * std::ldexp(1.0, -exponent(j))).cast<float>();
  }
  SolveInPlace<float>(lu_f_, pivots_, x);
  Eigen::MatrixXd d = x.cast<double>();
  for (Eigen::Index j = 0; j < r.cols(); ++j) d.col(j) *= std::ldexp(1.0, exponent(j));
  return d;
}

Eigen::MatrixXd DenseLu::SolveColumns(const Eigen::MatrixXd& b) {
  if (b.rows() != a_.rows()) throw std::invalid_argument("DenseLu::Solve: right-hand side of the wrong size");
  refinement_steps_ = 0;
  if (b.size() == 0) return b;
  if (precision_ == LuPrecision::kDouble) return SolveDouble(b);
  // LAPACK dsgesv's backward-error test, with the unit roundoff u = 2^-53 of its dlamch('E').
  const double tolerance = std::sqrt(static_cast<double>(a_.rows())) * norm_inf_ * std::ldexp(1.0, -53);
  Eigen::MatrixXd x = SolveFloat(b);
  Eigen::MatrixXd r(b.rows(), b.cols());
  for (int step = 0;; ++step) {
    Residual(a_, b, x, r);
    bool converged = true;
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      converged = converged && r.col(j).allFinite() &&
                  r.col(j).cwiseAbs().maxCoeff() <= tolerance * x.col(j).cwiseAbs().maxCoeff();
    }
    if (converged) {
      // The test bounds the backward error only; one more correction from this residual brings
      // the forward error down to the double LU's (the 3,072-vortex lattice's circulations:
      // 1.0e-13 of their largest from Eigen's LU of the direct assembly at the test, 7.6e-15 after
      // this step, 1.0e-14 with the double LU; wing_pylon_bench BM_DirectAssemblyAndSolve).
      x += SolveFloat(r);
      refinement_steps_ = step + 1;
      return x;
    }
    if (step >= options_.max_refinement_steps) break;
    x += SolveFloat(r);
  }
  // Not converged (a condition the estimate understated): the double factors, today's path.
  FactorDoubleInPlace();
  return SolveDouble(b);
}

Eigen::VectorXd DenseLu::Solve(const Eigen::VectorXd& b) { return SolveColumns(b); }

std::string DenseLuBackend() {
  const std::string mixed = ", float LU + double refinement (double LU when ill-conditioned)";
#ifdef STORESEP_OPENBLAS
  return std::string(openblas_get_config()) + " (" + openblas_get_corename() + " kernels)" + mixed;
#else
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + " PartialPivLU" + mixed;
#endif
}

}  // namespace storesep::flow
