#pragma once
// Vector and batch types used across the engine. Frames are named by the variable (see frames.md).

#include <Eigen/Core>

namespace storesep {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// A batch of points or vectors as structure-of-arrays, one Eigen array per component,
/// so that kernels over many field points vectorise.
struct Vec3Batch {
  Eigen::ArrayXd x;
  Eigen::ArrayXd y;
  Eigen::ArrayXd z;

  Vec3Batch() = default;
  explicit Vec3Batch(Eigen::Index n) : x(Eigen::ArrayXd::Zero(n)), y(Eigen::ArrayXd::Zero(n)), z(Eigen::ArrayXd::Zero(n)) {}
  Eigen::Index size() const { return x.size(); }
  Vec3 operator()(Eigen::Index i) const { return {x(i), y(i), z(i)}; }
  void Set(Eigen::Index i, const Vec3& v) {
    x(i) = v.x();
    y(i) = v.y();
    z(i) = v.z();
  }
};

}  // namespace storesep
