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

// Uniform cubic B-spline weights of coefficients -1, 0, 1, 2 at t in [0, 1] (de Boor, A Practical
// Guide to Splines, ch. IX): C2 across cells; they sum to 1 and are >= 0, so a spline of
// coefficients in [0, 1] stays in [0, 1].
inline std::array<double, 4> CubicBSpline(double t) {
  const double s = 1.0 - t;
  const double t2 = t * t;
  const double t3 = t2 * t;
  constexpr double kSixth = 1.0 / 6.0;
  return {kSixth * s * s * s, kSixth * (3.0 * t3 - 6.0 * t2 + 4.0), kSixth * (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0),
          kSixth * t3};
}

// The quasi-interpolating coefficients of a cubic B-spline along one line of n nodes (stride
// `step` doubles, channels 0..2 of 4): c_j = (-f_{j-1} + 8 f_j - f_{j+1}) / 6, the first two terms
// of (1 + delta^2 / 6)^-1 f, which is exact when delta^4 f = 0: the spline reproduces cubics and
// errs by O(h^4) elsewhere, and each coefficient depends on 3 nodes only (an interpolating spline's
// would depend on every node of the line, spreading a near-singular node's value along it). At the
// ends f_{-1} and f_n are extrapolated cubically, which keeps cubics exact there too.
// `line` is scratch of 4 n doubles.
void QuasiInterpolateLine(double* values, std::size_t n, std::size_t step, std::vector<double>& line) {
  if (n < 4) return;  // a grid has at least 1 + 2 kMarginCells + 3 nodes per axis
  line.resize(4 * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t c = 0; c < 3; ++c) line[4 * j + c] = values[4 * j * step + c];
  constexpr double kSixth = 1.0 / 6.0;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto f = [&](std::size_t j) { return line[4 * j + c]; };
    values[c] = kSixth * (4.0 * f(0) + 5.0 * f(1) - 4.0 * f(2) + f(3));
    for (std::size_t j = 1; j + 1 < n; ++j) values[4 * j * step + c] = kSixth * (8.0 * f(j) - f(j - 1) - f(j + 1));
    values[4 * (n - 1) * step + c] = kSixth * (4.0 * f(n - 1) + 5.0 * f(n - 2) - 4.0 * f(n - 3) + f(n - 4));
  }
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

// Per cell: the weight is 0 over it (refused, or every stencil coefficient ω <= kOmegaEmpty), 1
// over it (every one >= kOmegaFull: the spline is a convex combination of them), or in between.
enum CellKind : std::uint8_t { kEmpty = 0, kPartial = 1, kFull = 2 };

// The weight of a grid from its spline ω: 0 for ω <= kOmegaEmpty, 1 for ω >= kOmegaFull and the
// quintic smoothstep between (zero first and second derivatives at both ends), so that the C2 ω
// gives a C2 weight that is exactly 0 or 1 over whole cells, not 1 - O(1e-6) where a distant
// coefficient of the stencil is below 1 (which would send the point to direct evaluation for a
// share of nothing).
constexpr double kOmegaEmpty = 0.1;
constexpr double kOmegaFull = 0.9;
inline double BlendWeight(double omega) {
  const double c = std::clamp((omega - kOmegaEmpty) / (kOmegaFull - kOmegaEmpty), 0.0, 1.0);
  return c * c * c * (10.0 + c * (6.0 * c - 15.0));
}

// ω at the nodes, the B-spline coefficients of the weight: 0 within one node (Chebyshev distance)
// of a ghost node or a corner of a refused cell, then rising by 1 / kFieldTableBlendCells per node
// to 1. The spline then vanishes with its gradient and second normal derivative on the faces of
// the box and of the refused cells: there it takes only coefficients within one node of the face.
std::vector<double> NodalWeights(const std::array<int, 3>& nodes, const std::array<int, 3>& cells,
                                 const std::vector<std::uint8_t>& refused) {
  const std::size_t nx = static_cast<std::size_t>(nodes[0]), ny = static_cast<std::size_t>(nodes[1]),
                    nz = static_cast<std::size_t>(nodes[2]);
  const auto index = [&](std::size_t a, std::size_t b, std::size_t c) { return a + nx * (b + ny * c); };
  constexpr int kFar = 1 + kFieldTableBlendCells;  // distances at or beyond this give ω = 1
  std::vector<int> distance(nx * ny * nz, kFar);
  for (std::size_t c = 0; c < nz; ++c) {
    for (std::size_t b = 0; b < ny; ++b) {
      for (std::size_t a = 0; a < nx; ++a) {
        if (a == 0 || b == 0 || c == 0 || a + 1 == nx || b + 1 == ny || c + 1 == nz) distance[index(a, b, c)] = 0;
      }
    }
  }
  const std::size_t cx = static_cast<std::size_t>(cells[0]), cy = static_cast<std::size_t>(cells[1]),
                    cz = static_cast<std::size_t>(cells[2]);
  for (std::size_t k = 0; k < cx * cy * cz; ++k) {
    if (!refused[k]) continue;
    const std::size_t a = k % cx + 1, b = (k / cx) % cy + 1, c = k / (cx * cy) + 1;  // lowest corner node
    for (std::size_t dc = 0; dc < 2; ++dc)
      for (std::size_t db = 0; db < 2; ++db)
        for (std::size_t da = 0; da < 2; ++da) distance[index(a + da, b + db, c + dc)] = 0;
  }
  // Chebyshev distance, capped at kFar, one axis after the other: min over j of max(|j|, d(i + j))
  // (a cube is a product of segments).
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  const std::array<std::size_t, 3> extent{nx, ny, nz};
  std::vector<int> line;
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t n = extent[static_cast<std::size_t>(axis)], step = stride[static_cast<std::size_t>(axis)];
    line.resize(n);
    for (std::size_t start = 0; start < distance.size(); ++start) {
      if ((start / step) % n != 0) continue;  // one pass per line along the axis
      for (std::size_t i = 0; i < n; ++i) line[i] = distance[start + i * step];
      for (std::size_t i = 0; i < n; ++i) {
        int d = line[i];
        for (std::size_t j = 1; j < static_cast<std::size_t>(kFar) && static_cast<int>(j) < d; ++j) {
          if (i >= j) d = std::min(d, std::max(line[i - j], static_cast<int>(j)));
          if (i + j < n) d = std::min(d, std::max(line[i + j], static_cast<int>(j)));
        }
        distance[start + i * step] = d;
      }
    }
  }
  std::vector<double> omega(distance.size());
  for (std::size_t k = 0; k < distance.size(); ++k) {
    omega[k] = std::clamp(static_cast<double>(distance[k] - 1) / kFieldTableBlendCells, 0.0, 1.0);
  }
  return omega;
}

}  // namespace

std::ptrdiff_t FieldTable::Grid::Locate(const Vec3& p_A, std::array<int, 3>& cell, Vec3& t) const {
  for (int axis = 0; axis < 3; ++axis) {
    const double s = (p_A(axis) - origin_A_m(axis)) * inv_spacing_pm;
    // Written so that NaN fails too.
    if (!(s >= 0.0 && s < static_cast<double>(cells[static_cast<std::size_t>(axis)]))) return -1;
    const double i = std::floor(s);
    cell[static_cast<std::size_t>(axis)] = static_cast<int>(i);
    t(axis) = s - i;
  }
  return static_cast<std::ptrdiff_t>(cell[0]) + cells[0] * (static_cast<std::ptrdiff_t>(cell[1]) + cells[1] * static_cast<std::ptrdiff_t>(cell[2]));
}

Eigen::Array4d FieldTable::Grid::At(const std::array<int, 3>& cell, const Vec3& t) const {
  const auto wx = CubicBSpline(t.x());
  const auto wy = CubicBSpline(t.y());
  const auto wz = CubicBSpline(t.z());
  const std::size_t nx = static_cast<std::size_t>(nodes[0]);
  const std::size_t nxy = nx * static_cast<std::size_t>(nodes[1]);
  // Cell i's stencil is nodes i .. i+3 of the ghost-padded axis; 4 channels per node.
  const double* base = values.data() + 4 * (static_cast<std::size_t>(cell[0]) + nx * static_cast<std::size_t>(cell[1]) +
                                            nxy * static_cast<std::size_t>(cell[2]));
  Eigen::Array4d sum = Eigen::Array4d::Zero();
  for (std::size_t c = 0; c < 4; ++c) {
    for (std::size_t b = 0; b < 4; ++b) {
      const double* row = base + 4 * (nx * b + nxy * c);
      const Eigen::Array4d along_x = wx[0] * Eigen::Map<const Eigen::Array4d>(row) + wx[1] * Eigen::Map<const Eigen::Array4d>(row + 4) +
                                     wx[2] * Eigen::Map<const Eigen::Array4d>(row + 8) + wx[3] * Eigen::Map<const Eigen::Array4d>(row + 12);
      sum += (wy[b] * wz[c]) * along_x;
    }
  }
  return sum;
}

FieldTable FieldTable::Build(const FieldTableLayout& layout, const DirectField& direct) {
  if (layout.grids.empty()) throw std::invalid_argument("FieldTable: no grid");
  if (!(layout.tolerance > 0.0)) throw std::invalid_argument("FieldTable: the tolerance must be > 0");
  FieldTable table;
  table.layout_ = layout;
  constexpr int kMarginCells = 1 + kFieldTableBlendCells;  // beyond the box: where the weight rises
  for (const FieldGridLayout& spec : layout.grids) {
    if (!(spec.spacing_m > 0.0) || !std::isfinite(spec.spacing_m)) {
      throw std::invalid_argument("FieldTable: a grid spacing must be a positive finite length");
    }
    Grid grid;
    grid.spacing_m = spec.spacing_m;
    grid.inv_spacing_pm = 1.0 / spec.spacing_m;
    grid.origin_A_m = spec.box.lo_A_m - Vec3::Constant(kMarginCells * spec.spacing_m);
    std::size_t node_count = 1, cell_count = 1;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const double extent = spec.box.hi_A_m(static_cast<Eigen::Index>(axis)) - spec.box.lo_A_m(static_cast<Eigen::Index>(axis));
      if (!(extent > 0.0) || !std::isfinite(extent)) throw std::invalid_argument("FieldTable: a grid box is empty");
      grid.cells[axis] = static_cast<int>(std::ceil(extent / spec.spacing_m - 1e-9)) + 2 * kMarginCells;
      grid.nodes[axis] = grid.cells[axis] + 3;
      node_count *= static_cast<std::size_t>(grid.nodes[axis]);
      cell_count *= static_cast<std::size_t>(grid.cells[axis]);
    }
    const std::size_t nx = static_cast<std::size_t>(grid.nodes[0]), ny = static_cast<std::size_t>(grid.nodes[1]);
    grid.values.assign(4 * node_count, 0.0);
    EvaluateChunked(
        node_count, direct,
        [&](std::size_t k) {
          const double a = static_cast<double>(k % nx), b = static_cast<double>((k / nx) % ny),
                       c = static_cast<double>(k / (nx * ny));
          return Vec3(grid.origin_A_m + grid.spacing_m * Vec3(a - 1.0, b - 1.0, c - 1.0));
        },
        [&](std::size_t k, const Vec3& u) {
          for (std::size_t i = 0; i < 3; ++i) grid.values[4 * k + i] = u(static_cast<Eigen::Index>(i));
        });
    // Nodal values to spline coefficients, one axis after the other (the prefilter is a tensor
    // product). A non-finite node makes its neighbours' coefficients NaN, and the check below
    // refuses every cell whose stencil holds one.
    {
      const std::size_t nz = static_cast<std::size_t>(grid.nodes[2]);
      const std::array<std::size_t, 3> extent{nx, ny, nz};
      const std::array<std::size_t, 3> stride{1, nx, nx * ny};
      std::vector<double> line;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        for (std::size_t start = 0; start < node_count; ++start) {
          if ((start / stride[axis]) % extent[axis] != 0) continue;  // one pass per line along the axis
          QuasiInterpolateLine(grid.values.data() + 4 * start, extent[axis], stride[axis], line);
        }
      }
    }

    // Each cell is accepted when its centre, where the spline's error on smooth data peaks (it is
    // smaller at the nodes), agrees with the direct field to the tolerance and every coefficient
    // of its stencil is finite.
    std::vector<std::uint8_t> refused(cell_count, 0);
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
          const Vec3 interpolated = grid.At(cell_of(k), Vec3::Constant(0.5)).head<3>().matrix();
          const double error = (interpolated - u).cwiseAbs().maxCoeff();
          if (!(error <= layout.tolerance)) {  // NaN from a non-finite node fails too
            refused[k] = 1;
            ++table.stats_.rejected_cells;
          } else {
            table.stats_.max_accepted_centre_error = std::max(table.stats_.max_accepted_centre_error, error);
          }
        });

    const std::vector<double> omega = NodalWeights(grid.nodes, grid.cells, refused);
    for (std::size_t k = 0; k < node_count; ++k) grid.values[4 * k + 3] = omega[k];
    grid.kind.assign(cell_count, kEmpty);
    for (std::size_t k = 0; k < cell_count; ++k) {
      if (refused[k]) continue;
      const auto cell = cell_of(k);
      bool all_zero = true, all_one = true;
      for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t b = 0; b < 4; ++b)
          for (std::size_t a = 0; a < 4; ++a) {
            const double w = omega[static_cast<std::size_t>(cell[0]) + a +
                                   nx * (static_cast<std::size_t>(cell[1]) + b + ny * (static_cast<std::size_t>(cell[2]) + c))];
            all_zero = all_zero && w <= kOmegaEmpty;
            all_one = all_one && w >= kOmegaFull;
          }
      grid.kind[k] = all_one ? kFull : all_zero ? kEmpty : kPartial;
    }
    table.stats_.nodes += node_count;
    table.stats_.cells += cell_count;
    table.grids_.push_back(std::move(grid));
  }
  return table;
}

Eigen::Index FieldTable::Interpolate(const Vec3Batch& p_A, Vec3Batch& u_A, Eigen::ArrayXi& missed,
                                     Eigen::ArrayXd& direct_weight) const {
  RequireEqualSizes("FieldTable::Interpolate", "p_A", p_A.size(), "u_A", u_A.size());
  Eigen::Index missed_count = 0;
  std::array<int, 3> cell{};
  Vec3 t;
  for (Eigen::Index i = 0; i < p_A.size(); ++i) {
    const Vec3 p = p_A(i);
    Eigen::Array3d sum = Eigen::Array3d::Zero();
    double remaining = 1.0;  // the share not yet taken by a grid
    for (const Grid& grid : grids_) {
      const std::ptrdiff_t k = grid.Locate(p, cell, t);
      if (k < 0) continue;
      const std::uint8_t kind = grid.kind[static_cast<std::size_t>(k)];
      if (kind == kEmpty) continue;
      const Eigen::Array4d v = grid.At(cell, t);
      if (kind == kFull) {
        sum += remaining * v.head<3>();
        remaining = 0.0;
        break;
      }
      const double w = BlendWeight(v(3));
      sum += (remaining * w) * v.head<3>();
      remaining *= 1.0 - w;
      if (remaining == 0.0) break;
    }
    u_A.x(i) = sum(0);
    u_A.y(i) = sum(1);
    u_A.z(i) = sum(2);
    if (remaining > 0.0) {
      missed(missed_count) = static_cast<int>(i);
      direct_weight(missed_count) = remaining;
      ++missed_count;
    }
  }
  return missed_count;
}

}  // namespace storesep::flow
