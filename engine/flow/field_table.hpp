#pragma once
// Points and velocities in the aircraft frame A (ξ forward, η right, ζ down). A tabulated
// perturbation field: an AirframeFlow's compressible perturbation velocity per unit V∞, sampled on
// nested uniform grids (a fine one near the carriage position, where the pylon, rack and wing are
// close, and a coarse one over the rest of the region the store can reach) and interpolated
// tricubically (Catmull-Rom in each axis: C1, exact for quadratics). The field is not smooth near
// the source-strip and vortex sheets, so every cell is checked at its centre against direct
// evaluation when it is built; a cell that errs by more than the tolerance there is marked and
// its points, like points outside both grids, are left to the caller's direct evaluation.
//
// Thread safety: immutable after Build; Interpolate() may be called concurrently.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

/// An axis-aligned box in A (m).
struct FieldBox {
  Vec3 lo_A_m = Vec3::Zero();
  Vec3 hi_A_m = Vec3::Zero();
  bool operator==(const FieldBox&) const = default;
};

/// One grid: its box (rounded outward to whole cells) and node spacing.
struct FieldGridLayout {
  FieldBox box;
  double spacing_m = 0.0;
  bool operator==(const FieldGridLayout&) const = default;
};

/// Grids from finest to coarsest (a point takes the first grid whose valid cell holds it) and the
/// acceptance test of a cell: the largest component error at its centre, per unit V∞.
struct FieldTableLayout {
  std::vector<FieldGridLayout> grids;
  double tolerance = 0.0;
  bool operator==(const FieldTableLayout&) const = default;
};

/// What a build cost and how much of the region it covers.
struct FieldTableStats {
  std::size_t nodes = 0;          ///< evaluated grid nodes (ghost layer included)
  std::size_t cells = 0;
  std::size_t rejected_cells = 0;  ///< cells left to direct evaluation
  double max_accepted_centre_error = 0.0;  ///< per unit V∞, over accepted cells
};

class FieldTable {
 public:
  /// The direct field: perturbation per unit V∞ at p_A (u_A has p_A's size).
  using DirectField = std::function<void(const Vec3Batch& p_A, Vec3Batch& u_A)>;

  /// Evaluates `direct` at every node and cell centre of every grid. Throws std::invalid_argument
  /// for an empty layout, a non-positive spacing or tolerance, or an empty box.
  static FieldTable Build(const FieldTableLayout& layout, const DirectField& direct);

  /// Interpolates at the points a valid cell holds; writes the indices of the others into
  /// missed[0 .. count) and returns that count, leaving their u_A untouched. Preconditions:
  /// u_A.size() == p_A.size() and missed.size() >= p_A.size(). Allocates nothing.
  Eigen::Index Interpolate(const Vec3Batch& p_A, Vec3Batch& u_A, Eigen::ArrayXi& missed) const;

  const FieldTableLayout& Layout() const { return layout_; }
  const FieldTableStats& Stats() const { return stats_; }

 private:
  struct Grid {
    Vec3 origin_A_m = Vec3::Zero();  // position of cell (0,0,0)'s lowest node
    double spacing_m = 0.0;
    double inv_spacing_pm = 0.0;
    std::array<int, 3> cells{};  // per axis
    std::array<int, 3> nodes{};  // per axis: cells + 3 (one ghost node below, two above)
    std::vector<double> values;  // 3 per node, x fastest then y then z
    std::vector<std::uint8_t> valid;  // per cell
    bool Locate(const Vec3& p_A, std::array<int, 3>& cell, Vec3& t) const;
    Vec3 At(const std::array<int, 3>& cell, const Vec3& t) const;
  };

  FieldTableLayout layout_;
  FieldTableStats stats_;
  std::vector<Grid> grids_;
};

}  // namespace storesep::flow
