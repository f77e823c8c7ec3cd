#include "engine/flow/point_sources.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace storesep::flow {
namespace {

// Field points are processed in tiles of fixed length: GCC's -O2 ("very cheap") vectoriser only
// vectorises loops whose trip count is a known multiple of the vector width, and a tile of
// accumulators stays in L1 while all sources stream past it. The file is compiled with
// -fno-math-errno (engine/flow/CMakeLists.txt) so that sqrt has no errno side effect.
constexpr int kTile = 64;

struct alignas(64) Tile {
  double x[kTile];
  double y[kTile];
  double z[kTile];
  double u[kTile];
  double v[kTile];
  double w[kTile];
};

// The branch-free inner loop: one source against one tile of field points.
inline void AccumulateSource(Tile& t, double sx, double sy, double sz, double q, double eps2) {
  for (int j = 0; j < kTile; ++j) {
    const double dx = t.x[j] - sx;
    const double dy = t.y[j] - sy;
    const double dz = t.z[j] - sz;
    const double r2 = dx * dx + dy * dy + dz * dz + eps2;
    const double weight = q / (r2 * std::sqrt(r2));
    t.u[j] += weight * dx;
    t.v[j] += weight * dy;
    t.w[j] += weight * dz;
  }
}

}  // namespace

PointSourceSet::PointSourceSet(const Vec3& origin, const Vec3& axis, Eigen::ArrayXd stations_m,
                               Eigen::ArrayXd strengths_m2, double regularisation_length_m)
    : origin_(origin),
      stations_m_(std::move(stations_m)),
      strengths_m2_(std::move(strengths_m2)),
      regularisation_length_m_(regularisation_length_m) {
  const double norm = axis.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) throw std::invalid_argument("PointSourceSet: axis must be a nonzero vector");
  if (stations_m_.size() != strengths_m2_.size()) {
    throw std::invalid_argument("PointSourceSet: stations and strengths differ in size");
  }
  if (!(regularisation_length_m_ >= 0.0)) throw std::invalid_argument("PointSourceSet: regularisation length must be >= 0");
  axis_ = axis / norm;
  px_ = origin_.x() + stations_m_ * axis_.x();
  py_ = origin_.y() + stations_m_ * axis_.y();
  pz_ = origin_.z() + stations_m_ * axis_.z();
  q_over_4pi_ = strengths_m2_ / (4.0 * std::numbers::pi);
}

void PointSourceSet::AddInducedVelocity(const Vec3Batch& points, Vec3Batch& velocity) const {
  const Eigen::Index m = points.size();
  const Eigen::Index n = size();
  const double eps2 = regularisation_length_m_ * regularisation_length_m_;
  Tile tile;
  for (Eigen::Index start = 0; start < m; start += kTile) {
    const int count = static_cast<int>(std::min<Eigen::Index>(kTile, m - start));
    // Padding repeats the last valid point; its results are discarded.
    for (int j = 0; j < kTile; ++j) {
      const Eigen::Index i = start + std::min(j, count - 1);
      tile.x[j] = points.x(i);
      tile.y[j] = points.y(i);
      tile.z[j] = points.z(i);
      tile.u[j] = 0.0;
      tile.v[j] = 0.0;
      tile.w[j] = 0.0;
    }
    for (Eigen::Index k = 0; k < n; ++k) AccumulateSource(tile, px_(k), py_(k), pz_(k), q_over_4pi_(k), eps2);
    for (int j = 0; j < count; ++j) {
      velocity.x(start + j) += tile.u[j];
      velocity.y(start + j) += tile.v[j];
      velocity.z(start + j) += tile.w[j];
    }
  }
}

Vec3 PointSourceSet::InducedVelocity(const Vec3& point) const {
  const double eps2 = regularisation_length_m_ * regularisation_length_m_;
  Vec3 sum = Vec3::Zero();
  for (Eigen::Index k = 0; k < size(); ++k) {
    const Vec3 d = point - Vec3(px_(k), py_(k), pz_(k));
    const double r2 = d.squaredNorm() + eps2;
    sum += q_over_4pi_(k) / (r2 * std::sqrt(r2)) * d;
  }
  return sum;
}

double PointSourceSet::Potential(const Vec3& point) const {
  const double eps2 = regularisation_length_m_ * regularisation_length_m_;
  double sum = 0.0;
  for (Eigen::Index k = 0; k < size(); ++k) {
    const Vec3 d = point - Vec3(px_(k), py_(k), pz_(k));
    sum -= q_over_4pi_(k) / std::sqrt(d.squaredNorm() + eps2);
  }
  return sum;
}

}  // namespace storesep::flow
