#pragma once
// Aircraft-frame (A) results of distance queries against one clearance surface, SI units, and the
// axis-aligned boxes used to skip far surfaces cheaply.

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>

#include "engine/common/vector_types.hpp"

namespace storesep::clearance {

/// The surface point nearest a query point and the signed distance to it (negative inside the
/// solid the surface bounds).
struct SurfacePoint {
  double signed_distance_m = std::numeric_limits<double>::infinity();
  Vec3 p_A = Vec3::Zero();
};

/// Axis-aligned box in A. Default-constructed boxes are empty (Grow makes them non-empty).
struct Aabb {
  Vec3 min_A = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max_A = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void Grow(const Vec3& p_A) {
    min_A = min_A.cwiseMin(p_A);
    max_A = max_A.cwiseMax(p_A);
  }
  void Grow(const Aabb& box) {
    min_A = min_A.cwiseMin(box.min_A);
    max_A = max_A.cwiseMax(box.max_A);
  }
  /// Squared distance from p_A to the box (0 inside). Always inlined: the BVH search calls it
  /// three times per node, and GCC's out-of-line copy cost about a quarter of a mesh query.
  [[gnu::always_inline]] double SquaredDistanceTo(const Vec3& p_A) const {
    const Vec3 excess = (min_A - p_A).cwiseMax(p_A - max_A).cwiseMax(0.0);
    return excess.squaredNorm();
  }
};

/// Interface of everything the released store can hit. Implementations are immutable after
/// construction; concurrent queries are safe.
class ClearanceSurface {
 public:
  virtual ~ClearanceSurface() = default;
  /// Nearest surface point to p_A and the signed distance (negative inside the solid).
  virtual SurfacePoint Closest(const Vec3& p_A) const = 0;
  /// The same point and distance as Closest(p_A), given that the surface is at most
  /// `upper_bound_m` from p_A (e.g. a nearby query's distance plus the distance between the two
  /// points: distance to a set is 1-Lipschitz). A surface may use it to prune its search; a
  /// bound that does not hold costs time, never a different answer.
  virtual SurfacePoint ClosestWithin(const Vec3& p_A, double upper_bound_m) const {
    static_cast<void>(upper_bound_m);
    return Closest(p_A);
  }
  /// A box containing the whole surface.
  virtual const Aabb& Bounds() const = 0;
};

}  // namespace storesep::clearance
