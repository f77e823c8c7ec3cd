#pragma once
// Dense LU solve with partial pivoting for the wing-pylon lattice matrices (wing_pylon_solution.hpp;
// no frame: plain linear algebra). Two back ends, chosen when the build is configured
// (STORESEP_OPENBLAS, cmake/StoresepOpenBlas.cmake): LAPACK s/dgetrf, s/dgetrs, s/dgecon of
// Debian's single-threaded OpenBLAS (libopenblas0-serial), linked by path and not through the
// libblas.so.3 alternative, or Eigen's PartialPivLU. Both are deterministic on one machine: the
// serial OpenBLAS runs on the calling thread only, so a sweep's TBB threads each factor their own
// matrix and the bits do not depend on how many there are.
//
// Mixed precision (the default): a float copy of the matrix is factored (about twice the double
// rate, and half the memory traffic), the caller's double matrix is kept unchanged, and each
// solution is refined in double, x += LU_f^-1 (b - A x), with the residual on the double matrix
// (classical iterative refinement: Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed.,
// ch. 12; LAPACK dsgesv). The stopping rule depends on the data only (never on timing or threads):
// once every column's residual passes dsgesv's backward-error test
// max|r| <= sqrt(n) max|x| ||A||_inf u (u = 2^-53), add one more correction (for the forward
// error) and stop, or give up after DenseLuOptions::max_refinement_steps. Refinement
// converges only while cond(A) u_float is well below 1, so the double factorisation in place (the
// matrix is then overwritten) is used instead when the float factors' reciprocal condition
// estimate is below DenseLuOptions::min_float_rcond, or when the refinement does not converge.
// The float copy costs n^2 * 4 bytes while the DenseLu lives (38 MB at n = 3072); it is factored
// about twice as fast as the double matrix (0.62x the 3,072-vortex build and solve's time).
//
// Thread safety: a DenseLu is used by one thread (Solve may switch it to the double factors).
// Different DenseLu objects may be used from different threads; with OpenBLAS their calls into it
// are serialised by a mutex (Debian's serial variant imports no locking primitives, and OpenBLAS
// built without USE_LOCKING shares its work buffers between callers), which costs nothing while at
// most one lattice is being solved.

#include <string>

#include <Eigen/Core>

namespace storesep::flow {

enum class LuPrecision {
  kMixed,   ///< float factors + refinement in double; falls back to kDouble by itself
  kDouble,  ///< double factors in place
};

struct DenseLuOptions {
  LuPrecision precision = LuPrecision::kMixed;
  /// Refinement converges by a factor of about cond(A) u_float per step (u_float = 2^-24); below
  /// this reciprocal condition estimate of the float factors (cond above 1e6, a factor above 0.06
  /// per step at worst) the double factors are used. The 3,072-vortex lattice has 6.2e-6 (cond
  /// 1.6e5) and passes the test after 2 steps (3 with the final one).
  double min_float_rcond = 1e-6;
  /// Observed: 2 steps to the test at cond 1.6e5 (about 1e-7 per step); 10 leaves room for a
  /// factor of 0.06.
  int max_refinement_steps = 10;
};

class DenseLu {
 public:
  /// Factors `matrix` (square), which must outlive this object. kMixed keeps it unchanged (and it
  /// must stay so) unless the double factors are needed; kDouble, or the fallback, overwrites it
  /// with L and U. Also estimates the reciprocal condition number in the 1-norm.
  explicit DenseLu(Eigen::Ref<Eigen::MatrixXd> matrix, const DenseLuOptions& options = {});
  /// Reciprocal condition number estimate (1-norm) of the factors in use; 0 for an exactly
  /// singular matrix.
  double Rcond() const { return rcond_; }
  /// X with A X = B, all columns together.
  Eigen::MatrixXd SolveColumns(const Eigen::MatrixXd& b);
  /// x with A x = b.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b);

  /// kMixed while the float factors serve the solves, kDouble after a fallback.
  LuPrecision Precision() const { return precision_; }
  /// Refinement steps (corrections added, the final one included) of the last solve in mixed
  /// precision; 0 in double.
  int RefinementSteps() const { return refinement_steps_; }

 private:
  void FactorDoubleInPlace();
  Eigen::MatrixXd SolveDouble(const Eigen::MatrixXd& b) const;
  /// LU_f^-1 r in double, with each column scaled by a power of two into float's range.
  Eigen::MatrixXd SolveFloat(const Eigen::MatrixXd& r) const;

  Eigen::Ref<Eigen::MatrixXd> a_;  ///< A (kMixed) or its double factors (kDouble)
  Eigen::MatrixXf lu_f_;           ///< float factors (kMixed); empty otherwise
  Eigen::VectorXi pivots_;         ///< of the factors in use
  DenseLuOptions options_;
  LuPrecision precision_;
  double rcond_ = 0.0;
  double norm_inf_ = 0.0;  ///< ||A||_inf, for the refinement's stopping rule
  int refinement_steps_ = 0;
};

/// What factors the matrices, for provenance: e.g. "OpenBLAS 0.3.21 SINGLE_THREADED (Haswell
/// kernels), float LU + double refinement" (the kernels OpenBLAS picked for this CPU at run time)
/// or "Eigen 3.4.0 PartialPivLU, float LU + double refinement".
std::string DenseLuBackend();

}  // namespace storesep::flow
