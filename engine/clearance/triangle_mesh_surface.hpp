#pragma once
// A closed, consistently oriented triangle mesh in the aircraft frame A (SI units) with a
// bounding-volume hierarchy (axis-aligned boxes) for nearest-point queries, and the sign of the
// distance from angle-weighted pseudonormals (Baerentzen & Aanaes 2005), so a point inside the
// solid gets a negative distance. An open mesh (e.g. a plane) signs by the side of its faces.
//
// Thread safety: immutable after construction; concurrent queries are safe.

#include <array>
#include <vector>

#include "engine/clearance/surface_point.hpp"

namespace storesep::clearance {

struct TriangleMesh {
  std::vector<Vec3> vertices_A;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  /// A closed mesh bounds a solid (signed distances); an open one (a sheet) gives distances >= 0.
  bool closed = true;
};

/// Flips every triangle if the mesh's signed volume is negative (for closed meshes built from
/// sections whose orientation depends on mirroring).
void OrientOutwards(TriangleMesh& mesh);

class TriangleMeshSurface final : public ClearanceSurface {
 public:
  /// Zero-area triangles (from collapsed section ends) are dropped: they add nothing to the surface.
  explicit TriangleMeshSurface(TriangleMesh mesh);

  SurfacePoint Closest(const Vec3& p_A) const override;
  SurfacePoint ClosestWithin(const Vec3& p_A, double upper_bound_m) const override;
  const Aabb& Bounds() const override { return nodes_.front().box; }
  const TriangleMesh& Mesh() const { return mesh_; }

 private:
  struct Node {
    Aabb box;
    int first;  // leaf: first index into order_; inner: left child (right child is first + 1... see .cpp)
    int count;  // leaf: number of triangles; inner: 0
    int right;  // inner: right child
  };
  int Build(int begin, int end);
  /// The nearest triangle among those closer than sqrt(prune_d2), searched in the order of
  /// Closest (nearer child first), so the winner is the one Closest finds whenever it is closer.
  /// False if none is.
  struct Nearest {
    double d2;
    Vec3 point;
    int triangle;
    int feature;
  };
  bool Search(const Vec3& p_A, double prune_d2, Nearest& nearest) const;
  SurfacePoint Signed(const Vec3& p_A, const Nearest& nearest) const;

  TriangleMesh mesh_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  std::vector<Vec3> face_normals_;
  std::vector<std::array<Vec3, 3>> edge_normals_;  // per triangle, edge k from vertex k to k+1
  std::vector<Vec3> vertex_normals_;
};

}  // namespace storesep::clearance
