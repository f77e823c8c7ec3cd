#include "engine/clearance/triangle_mesh_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace storesep::clearance {
namespace {

constexpr int kLeafSize = 4;

/// Nearest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5) and the
/// feature it lies on: 0 face, 1..3 edge (k-1 -> k), 4..6 vertex k-4.
std::pair<Vec3, int> ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, 4};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, 5};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, 1};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, 6};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, 3};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), 2};
  const double denominator = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denominator) + ac * (vc * denominator), 0};
}

}  // namespace

void OrientOutwards(TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices_A[t[0]].dot(mesh.vertices_A[t[1]].cross(mesh.vertices_A[t[2]]));
  }
  if (six_volume < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

TriangleMeshSurface::TriangleMeshSurface(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  const auto& v = mesh_.vertices_A;
  std::erase_if(mesh_.triangles, [&](const std::array<int, 3>& t) {
    const Vec3 normal = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    return !(normal.norm() > 1e-14 * (v[t[1]] - v[t[0]]).squaredNorm()) || !(normal.norm() > 1e-300);
  });
  const std::size_t n = mesh_.triangles.size();
  if (n == 0) throw std::invalid_argument("a clearance mesh needs at least one non-degenerate triangle");
  face_normals_.resize(n);
  vertex_normals_.assign(v.size(), Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh_.triangles[i];
    const Vec3 normal = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    face_normals_[i] = normal.normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = (v[t[(k + 1) % 3]] - v[t[k]]).normalized();
      const Vec3 e2 = (v[t[(k + 2) % 3]] - v[t[k]]).normalized();
      vertex_normals_[t[k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * face_normals_[i];
    }
  }
  // Edge pseudonormal: the sum of the face normals on either side (one side for an open edge).
  std::map<std::pair<int, int>, Vec3> edge_sum;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh_.triangles[i];
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(t[k], t[(k + 1) % 3]);
      auto [it, inserted] = edge_sum.try_emplace({key.first, key.second}, Vec3::Zero());
      it->second += face_normals_[i];
    }
  }
  edge_normals_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh_.triangles[i];
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(t[k], t[(k + 1) % 3]);
      edge_normals_[i][k] = edge_sum.at({key.first, key.second});
    }
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * n / kLeafSize + 2);
  Build(0, static_cast<int>(n));
}

int TriangleMeshSurface::Build(int begin, int end) {
  const auto& v = mesh_.vertices_A;
  Aabb box, centroids;
  for (int i = begin; i < end; ++i) {
    const auto& t = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.Grow(v[t[k]]);
    centroids.Grow((v[t[0]] + v[t[1]] + v[t[2]]) / 3.0);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({box, begin, end - begin, -1});
  if (end - begin <= kLeafSize) return index;
  // Median split along the longest extent of the centroids.
  int axis = 0;
  (centroids.max_A - centroids.min_A).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
    const auto& ta = mesh_.triangles[a];
    const auto& tb = mesh_.triangles[b];
    return v[ta[0]][axis] + v[ta[1]][axis] + v[ta[2]][axis] < v[tb[0]][axis] + v[tb[1]][axis] + v[tb[2]][axis];
  });
  const int left = Build(begin, mid);
  const int right = Build(mid, end);
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_[index].right = right;
  return index;
}

bool TriangleMeshSurface::Search(const Vec3& p_A, double prune_d2, Nearest& nearest) const {
  const auto& v = mesh_.vertices_A;
  double best_d2 = prune_d2;
  Vec3 best_point = Vec3::Zero();
  int best_triangle = -1, best_feature = 0;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.box.SquaredDistanceTo(p_A) >= best_d2) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const auto& t = mesh_.triangles[order_[i]];
        const auto [q, feature] = ClosestOnTriangle(p_A, v[t[0]], v[t[1]], v[t[2]]);
        const double d2 = (p_A - q).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best_point = q;
          best_triangle = order_[i];
          best_feature = feature;
        }
      }
      continue;
    }
    // Visit the nearer child first so the farther one is more often pruned.
    const int left = node.first, right = node.right;
    const double dl = nodes_[left].box.SquaredDistanceTo(p_A), dr = nodes_[right].box.SquaredDistanceTo(p_A);
    if (dl < dr) {
      if (dr < best_d2) stack[top++] = right;
      stack[top++] = left;
    } else {
      if (dl < best_d2) stack[top++] = left;
      stack[top++] = right;
    }
  }
  if (best_triangle < 0) return false;
  nearest = {best_d2, best_point, best_triangle, best_feature};
  return true;
}

SurfacePoint TriangleMeshSurface::Signed(const Vec3& p_A, const Nearest& nearest) const {
  const auto& t = mesh_.triangles[nearest.triangle];
  const Vec3 pseudonormal = nearest.feature == 0   ? face_normals_[nearest.triangle]
                            : nearest.feature <= 3 ? edge_normals_[nearest.triangle][nearest.feature - 1]
                                                   : vertex_normals_[t[nearest.feature - 4]];
  const double distance = std::sqrt(nearest.d2);
  if (!mesh_.closed) return {distance, nearest.point};
  return {(p_A - nearest.point).dot(pseudonormal) < 0.0 ? -distance : distance, nearest.point};
}

SurfacePoint TriangleMeshSurface::Closest(const Vec3& p_A) const {
  Nearest nearest{};
  Search(p_A, std::numeric_limits<double>::infinity(), nearest);
  return Signed(p_A, nearest);
}

SurfacePoint TriangleMeshSurface::ClosestWithin(const Vec3& p_A, double upper_bound_m) const {
  // Pruning at the bound only drops subtrees and triangles farther than the nearest (the search
  // order is Closest's), so the same triangle wins. The slack covers rounding in the caller's
  // bound and in the squared distances (about 1e-15 m here).
  const double reach_m = upper_bound_m * (1.0 + 1e-9) + 1e-9;
  Nearest nearest{};
  if (std::isfinite(reach_m) && Search(p_A, reach_m * reach_m, nearest)) return Signed(p_A, nearest);
  return Closest(p_A);
}

}  // namespace storesep::clearance
