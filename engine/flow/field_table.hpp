#pragma once
// Points and velocities in the aircraft frame A (ξ forward, η right, ζ down). A tabulated
// perturbation field: an AirframeFlow's compressible perturbation velocity per unit V∞, sampled on
// nested uniform grids (a fine one near the carriage position, where the pylon, rack and wing are
// close, and a coarse one over the rest of the region the store can reach) and approximated by a
// tricubic B-spline with local quasi-interpolating coefficients (C2, exact for cubics, O(h^4);
// a C1 Catmull-Rom interpolant cost the 1-s finned trajectory ~10 more rejected steps than direct
// evaluation through its second-derivative jumps at cell faces). The field is not smooth near
// the source-strip and vortex sheets, so every cell is checked at its centre against direct
// evaluation when it is built; a cell that errs by more than the tolerance there is refused.
//
// The grids, and the caller's direct evaluation after the last of them, are joined by a C2
// partition of unity rather than switched between: each grid carries a weight w in [0, 1] that
// is 1 a few cells inside its box and away from its refused cells and falls smoothly to 0 (value
// and first and second derivatives) at its box's faces and at the faces of its refused cells, and
//     u = w_1 u_1 + (1 - w_1) (w_2 u_2 + (1 - w_2) (... + (1 - w_n) u_direct)).
// A jump where one grid hands over to the next, or to direct evaluation, would make the adaptive
// integrator reject every step that straddles it (the 1e-4 V∞ jumps of a switch cost the 1-s
// finned trajectory ~60 % more load evaluations than direct evaluation).
//
// Thread safety: immutable after Build; Interpolate() may be called concurrently.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <cstddef>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

/// An axis-aligned box in A (m).
struct FieldBox {
  Vec3 lo_A_m = Vec3::Zero();
  Vec3 hi_A_m = Vec3::Zero();
  bool operator==(const FieldBox&) const = default;
};

/// One grid: its box and node spacing. The grid reaches kFieldTableBlendCells + 1 cells beyond the
/// box (rounded outward to whole cells), so that its weight is 1 over the whole box except near
/// its refused cells.
struct FieldGridLayout {
  FieldBox box;
  double spacing_m = 0.0;
  bool operator==(const FieldGridLayout&) const = default;
};

/// Cells over which a grid's weight rises from 0 to 1 (beyond the one cell next to the box face or
/// refused cell where it is 0 with its gradient).
inline constexpr int kFieldTableBlendCells = 2;

/// Grids from finest to coarsest (a point takes the first grid whose weight there is 1, and blends
/// into the next where it is less) and the acceptance test of a cell: the largest component error
/// at its centre, per unit V∞.
struct FieldTableLayout {
  std::vector<FieldGridLayout> grids;
  double tolerance = 0.0;
  bool operator==(const FieldTableLayout&) const = default;
};

/// What a build cost and how much of the region it covers.
struct FieldTableStats {
  std::size_t nodes = 0;          ///< evaluated grid nodes (ghost layer included)
  std::size_t cells = 0;
  std::size_t rejected_cells = 0;  ///< cells refused (weight 0: left to the next grid or direct evaluation)
  double max_accepted_centre_error = 0.0;  ///< per unit V∞, over accepted cells
};

class FieldTable {
 public:
  /// The direct field: perturbation per unit V∞ at p_A (u_A has p_A's size).
  using DirectField = std::function<void(const Vec3Batch& p_A, Vec3Batch& u_A)>;

  /// Evaluates `direct` at every node and cell centre of every grid. Throws std::invalid_argument
  /// for an empty layout, a non-positive spacing or tolerance, or an empty box.
  static FieldTable Build(const FieldTableLayout& layout, const DirectField& direct);

  /// The blended table at every point. Where the grids' weights leave a share r > 0 to direct
  /// evaluation, u_A holds the grids' part only, the point's index goes into missed[k] and r into
  /// direct_weight[k] for k in [0, count); the caller adds r times the direct field there (r is 1
  /// and the table's part exactly 0 where no grid reaches). Returns count. Preconditions:
  /// u_A.size() == p_A.size(), missed.size() >= p_A.size(), direct_weight.size() >= p_A.size().
  /// Allocates nothing.
  Eigen::Index Interpolate(const Vec3Batch& p_A, Vec3Batch& u_A, Eigen::ArrayXi& missed,
                           Eigen::ArrayXd& direct_weight) const;

  const FieldTableLayout& Layout() const { return layout_; }
  const FieldTableStats& Stats() const { return stats_; }

 private:
  struct Grid {
    Vec3 origin_A_m = Vec3::Zero();  // position of cell (0,0,0)'s lowest node
    double spacing_m = 0.0;
    double inv_spacing_pm = 0.0;
    std::array<int, 3> cells{};  // per axis
    std::array<int, 3> nodes{};  // per axis: cells + 3 (one ghost node below, two above)
    // 4 per node (u_x, u_y, u_z and the weight's nodal value ω), x fastest then y then z: one
    // SIMD lane per channel, the weight interpolated with the velocity at no extra cost.
    std::vector<double> values;
    std::vector<std::uint8_t> kind;  // per cell: CellKind
    /// The cell's index, or -1 outside the grid; t gets the position in the cell.
    std::ptrdiff_t Locate(const Vec3& p_A, std::array<int, 3>& cell, Vec3& t) const;
    Eigen::Array4d At(const std::array<int, 3>& cell, const Vec3& t) const;
  };

  FieldTableLayout layout_;
  FieldTableStats stats_;
  std::vector<Grid> grids_;
};

}  // namespace storesep::flow
