#include "engine/flow/dense_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info, std::size_t trans_length);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
             double* work, int* iwork, int* info, std::size_t norm_length);
char* openblas_get_config();
char* openblas_get_corename();
}
#endif

namespace storesep::flow {
namespace {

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
#endif

}  // namespace

DenseLu::DenseLu(Eigen::Ref<Eigen::MatrixXd> matrix) : lu_(matrix) {
  if (lu_.rows() != lu_.cols()) throw std::invalid_argument("DenseLu: the matrix is not square");
  const int n = LapackSize(lu_.rows());
  pivots_.resize(n);
  if (n == 0) return;
#ifdef STORESEP_OPENBLAS
  const int lda = LapackSize(lu_.outerStride());
  // dgecon needs the 1-norm of A itself: the largest column sum, before the factors overwrite it.
  double norm1 = 0.0;
  for (Eigen::Index j = 0; j < lu_.cols(); ++j) norm1 = std::max(norm1, lu_.col(j).cwiseAbs().sum());
  int info = 0;
  std::vector<double> work(4 * static_cast<std::size_t>(n));
  std::vector<int> iwork(static_cast<std::size_t>(n));
  const std::lock_guard lock(OpenBlasMutex());
  dgetrf_(&n, &n, lu_.data(), &lda, pivots_.data(), &info);
  if (info < 0) throw std::logic_error("DenseLu: dgetrf rejected argument " + std::to_string(-info));
  if (info > 0 || !std::isfinite(norm1)) {
    rcond_ = 0.0;  // an exactly zero pivot: singular
    return;
  }
  dgecon_("1", &n, lu_.data(), &lda, &norm1, &rcond_, work.data(), iwork.data(), &info, 1);
  if (info != 0) rcond_ = 0.0;
#else
  // Eigen's decomposition through Ref factors in place (no copy of the matrix into fresh pages).
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(lu_);
  rcond_ = lu.rcond();
  // The factors stay in lu_; of the decomposition only its row permutation P (P A = L U) is kept.
  pivots_ = lu.permutationP().indices();
#endif
}

Eigen::VectorXd DenseLu::Solve(const Eigen::VectorXd& b) const {
  if (b.size() != lu_.rows()) throw std::invalid_argument("DenseLu::Solve: right-hand side of the wrong size");
  Eigen::VectorXd x = b;
  if (x.size() == 0) return x;
#ifdef STORESEP_OPENBLAS
  const int n = LapackSize(lu_.rows()), lda = LapackSize(lu_.outerStride()), nrhs = 1;
  int info = 0;
  const std::lock_guard lock(OpenBlasMutex());
  dgetrs_("N", &n, &nrhs, lu_.data(), &lda, pivots_.data(), x.data(), &n, &info, 1);
  if (info != 0) throw std::logic_error("DenseLu: dgetrs failed");
#else
  // P A = L U: x = U^-1 L^-1 P b.
  for (Eigen::Index i = 0; i < b.size(); ++i) x(pivots_(i)) = b(i);
  lu_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.triangularView<Eigen::Upper>().solveInPlace(x);
#endif
  return x;
}

std::string DenseLuBackend() {
#ifdef STORESEP_OPENBLAS
  return std::string(openblas_get_config()) + " (" + openblas_get_corename() + " kernels)";
#else
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + " PartialPivLU";
#endif
}

}  // namespace storesep::flow
