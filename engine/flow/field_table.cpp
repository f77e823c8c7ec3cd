#include "engine/flow/field_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/flow/batch_sizes.hpp"

namespace storesep::flow {
namespace {

// Points per direct call while building: large enough for the batched kernels, small enough
// that the scratch stays in cache.
constexpr Eigen::Index kBuildChunk = 2048;

// Catmull-Rom weights of nodes -1, 0, 1, 2 at t in [0, 1]: the cubic Hermite interpolant with
// central-difference slopes, so C1 across cells and exact for quadratics.
inline std::array<double, 4> CatmullRom(double t) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return {0.5 * (-t + 2.0 * t2 - t3), 0.5 * (2.0 - 5.0 * t2 + 3.0 * t3), 0.5 * (t + 4.0 * t2 - 3.0 * t3),
          0.5 * (t3 - t2)};
}

// Evaluates `direct` at points[0 .. n) given by a generator, in chunks; `store(k, u)` receives each.
template <typename PointAt, typename Store>
void EvaluateChunked(std::size_t n, const FieldTable::DirectField& direct, PointAt&& point_at, Store&& store) {
  Vec3Batch p(kBuildChunk), u(kBuildChunk);
  for (std::size_t start = 0; start < n; start += kBuildChunk) {
    const auto count = static_cast<Eigen::Index>(std::min<std::size_t>(kBuildChunk, n - start));
    if (count != p.size()) {
      p = Vec3Batch(count);
      u = Vec3Batch(count);
    }
    for (Eigen::Index k = 0; k < count; ++k) p.Set(k, point_at(start + static_cast<std::size_t>(k)));
    direct(p, u);
    for (Eigen::Index k = 0; k < count; ++k) store(start + static_cast<std::size_t>(k), u(k));
  }
}

}  // namespace

bool FieldTable::Grid::Locate(const Vec3& p_A, std::array<int, 3>& cell, Vec3& t) const {
  for (int axis = 0; axis < 3; ++axis) {
    const double s = (p_A(axis) - origin_A_m(axis)) * inv_spacing_pm;
    // Written so that NaN fails too.
    if (!(s >= 0.0 && s < static_cast<double>(cells[axis]))) return false;
    const double i = std::floor(s);
    cell[axis] = static_cast<int>(i);
    t(axis) = s - i;
  }
  return valid[static_cast<std::size_t>(cell[0] + cells[0] * (cell[1] + cells[1] * cell[2]))] != 0;
}

Vec3 FieldTable::Grid::At(const std::array<int, 3>& cell, const Vec3& t) const {
  const auto wx = CatmullRom(t.x());
  const auto wy = CatmullRom(t.y());
  const auto wz = CatmullRom(t.z());
  const std::size_t nx = static_cast<std::size_t>(nodes[0]);
  const std::size_t nxy = nx * static_cast<std::size_t>(nodes[1]);
  // Cell i's stencil is nodes i .. i+3 of the ghost-padded axis.
  const double* base = values.data() + 3 * (static_cast<std::size_t>(cell[0]) + nx * static_cast<std::size_t>(cell[1]) +
                                            nxy * static_cast<std::size_t>(cell[2]));
  double ux = 0.0, uy = 0.0, uz = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int b = 0; b < 4; ++b) {
      const double wyz = wy[static_cast<std::size_t>(b)] * wz[static_cast<std::size_t>(c)];
      const double* row = base + 3 * (nx * static_cast<std::size_t>(b) + nxy * static_cast<std::size_t>(c));
      double rx = 0.0, ry = 0.0, rz = 0.0;
      for (int a = 0; a < 4; ++a) {
        const double w = wx[static_cast<std::size_t>(a)];
        rx += w * row[3 * a];
        ry += w * row[3 * a + 1];
        rz += w * row[3 * a + 2];
      }
      ux += wyz * rx;
      uy += wyz * ry;
      uz += wyz * rz;
    }
  }
  return {ux, uy, uz};
}

FieldTable FieldTable::Build(const FieldTableLayout& layout, const DirectField& direct) {
  if (layout.grids.empty()) throw std::invalid_argument("FieldTable: no grid");
  if (!(layout.tolerance > 0.0)) throw std::invalid_argument("FieldTable: the tolerance must be > 0");
  FieldTable table;
  table.layout_ = layout;
  for (const FieldGridLayout& spec : layout.grids) {
    if (!(spec.spacing_m > 0.0) || !std::isfinite(spec.spacing_m)) {
      throw std::invalid_argument("FieldTable: a grid spacing must be a positive finite length");
    }
    Grid grid;
    grid.spacing_m = spec.spacing_m;
    grid.inv_spacing_pm = 1.0 / spec.spacing_m;
    grid.origin_A_m = spec.box.lo_A_m;
    std::size_t node_count = 1, cell_count = 1;
    for (int axis = 0; axis < 3; ++axis) {
      const double extent = spec.box.hi_A_m(axis) - spec.box.lo_A_m(axis);
      if (!(extent > 0.0) || !std::isfinite(extent)) throw std::invalid_argument("FieldTable: a grid box is empty");
      grid.cells[static_cast<std::size_t>(axis)] = static_cast<int>(std::ceil(extent / spec.spacing_m - 1e-9));
      grid.nodes[static_cast<std::size_t>(axis)] = grid.cells[static_cast<std::size_t>(axis)] + 3;
      node_count *= static_cast<std::size_t>(grid.nodes[static_cast<std::size_t>(axis)]);
      cell_count *= static_cast<std::size_t>(grid.cells[static_cast<std::size_t>(axis)]);
    }
    const std::size_t nx = static_cast<std::size_t>(grid.nodes[0]), ny = static_cast<std::size_t>(grid.nodes[1]);
    grid.values.resize(3 * node_count);
    EvaluateChunked(
        node_count, direct,
        [&](std::size_t k) {
          const double a = static_cast<double>(k % nx), b = static_cast<double>((k / nx) % ny),
                       c = static_cast<double>(k / (nx * ny));
          return Vec3(grid.origin_A_m + grid.spacing_m * Vec3(a - 1.0, b - 1.0, c - 1.0));
        },
        [&](std::size_t k, const Vec3& u) {
          for (int i = 0; i < 3; ++i) grid.values[3 * k + static_cast<std::size_t>(i)] = u(i);
        });

    // Each cell is accepted when its centre, where the interpolant strays furthest from smooth
    // data, agrees with the direct field to the tolerance and every node of its stencil is finite.
    grid.valid.assign(cell_count, 1);
    const std::size_t cx = static_cast<std::size_t>(grid.cells[0]), cy = static_cast<std::size_t>(grid.cells[1]);
    const auto cell_of = [&](std::size_t k) {
      return std::array<int, 3>{static_cast<int>(k % cx), static_cast<int>((k / cx) % cy), static_cast<int>(k / (cx * cy))};
    };
    EvaluateChunked(
        cell_count, direct,
        [&](std::size_t k) {
          const auto cell = cell_of(k);
          return Vec3(grid.origin_A_m + grid.spacing_m * Vec3(cell[0] + 0.5, cell[1] + 0.5, cell[2] + 0.5));
        },
        [&](std::size_t k, const Vec3& u) {
          const Vec3 interpolated = grid.At(cell_of(k), Vec3::Constant(0.5));
          const double error = (interpolated - u).cwiseAbs().maxCoeff();
          if (!(error <= layout.tolerance)) {  // NaN from a non-finite node fails too
            grid.valid[k] = 0;
            ++table.stats_.rejected_cells;
          } else {
            table.stats_.max_accepted_centre_error = std::max(table.stats_.max_accepted_centre_error, error);
          }
        });
    table.stats_.nodes += node_count;
    table.stats_.cells += cell_count;
    table.grids_.push_back(std::move(grid));
  }
  return table;
}

Eigen::Index FieldTable::Interpolate(const Vec3Batch& p_A, Vec3Batch& u_A, Eigen::ArrayXi& missed) const {
  RequireEqualSizes("FieldTable::Interpolate", "p_A", p_A.size(), "u_A", u_A.size());
  Eigen::Index missed_count = 0;
  std::array<int, 3> cell{};
  Vec3 t;
  for (Eigen::Index i = 0; i < p_A.size(); ++i) {
    const Vec3 p = p_A(i);
    bool found = false;
    for (const Grid& grid : grids_) {
      if (grid.Locate(p, cell, t)) {
        u_A.Set(i, grid.At(cell, t));
        found = true;
        break;
      }
    }
    if (!found) missed(missed_count++) = static_cast<int>(i);
  }
  return missed_count;
}

}  // namespace storesep::flow
