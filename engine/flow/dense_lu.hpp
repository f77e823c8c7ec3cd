#pragma once
// Dense LU factorisation in place, with partial pivoting, for the wing-pylon lattice matrices
// (wing_pylon_solution.hpp; no frame: plain linear algebra). Two back ends, chosen when the
// build is configured (STORESEP_OPENBLAS, cmake/StoresepOpenBlas.cmake): LAPACK dgetrf/dgetrs/
// dgecon of Debian's single-threaded OpenBLAS (libopenblas0-serial), linked by path and not
// through the libblas.so.3 alternative, or Eigen's PartialPivLU on the same storage. Both are
// deterministic on one machine: the serial OpenBLAS runs on the calling thread only, so a sweep's
// TBB threads each factor their own matrix and the bits do not depend on how many there are.
//
// Thread safety: a DenseLu is used by one thread. Different DenseLu objects may be used from
// different threads; with OpenBLAS their calls into it are serialised by a mutex (Debian's serial
// variant imports no locking primitives, and OpenBLAS built without USE_LOCKING shares its work
// buffers between callers), which costs nothing while at most one lattice is being solved.

#include <string>

#include <Eigen/Core>

namespace storesep::flow {

class DenseLu {
 public:
  /// Factors `matrix` (square) in place: afterwards it holds L and U and must outlive this object
  /// and stay unchanged. Also estimates the reciprocal condition number in the 1-norm.
  explicit DenseLu(Eigen::Ref<Eigen::MatrixXd> matrix);
  /// Reciprocal condition number estimate (1-norm); 0 for an exactly singular matrix.
  double Rcond() const { return rcond_; }
  /// x with A x = b.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;

 private:
  Eigen::Ref<Eigen::MatrixXd> lu_;
  Eigen::VectorXi pivots_;
  double rcond_ = 0.0;
};

/// What factors the matrices, for provenance: e.g. "OpenBLAS 0.3.21 SINGLE_THREADED (Haswell kernels)"
/// (the kernels OpenBLAS picked for this CPU at run time) or "Eigen 3.4.0 PartialPivLU".
std::string DenseLuBackend();

}  // namespace storesep::flow
