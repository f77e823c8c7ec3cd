#include "engine/clearance/lifting_surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/geometry/wing_geometry.hpp"

namespace storesep::clearance {

std::vector<std::pair<double, double>> SectionLoop(const geometry::ThicknessDistribution& thickness,
                                                   int chordwise_points) {
  const int n = std::max(chordwise_points, 3);
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = 0.5 * (1.0 - std::cos(std::numbers::pi * i / (n - 1)));
  // The thickness maximum of a NACA envelope sits at 30 % chord: put a point there so the mesh's
  // deepest point is the section's.
  if (thickness.naca4_thickness_ratio) {
    x.push_back(0.3);
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), x.end());
  }
  const auto half = [&](double xc) { return 0.5 * thickness.ThicknessRatioAt(xc); };
  constexpr double kCollapsed = 1e-12;
  std::vector<std::pair<double, double>> loop;
  for (double xc : x) loop.push_back({xc, half(xc)});
  for (std::size_t i = x.size(); i-- > 0;) {
    const double h = half(x[i]);
    const bool end = i == 0 || i + 1 == x.size();
    if (end && h <= kCollapsed) continue;  // the upper point already closes it
    loop.push_back({x[i], -h});
  }
  return loop;
}

TriangleMesh LoftClosedSections(const std::vector<std::vector<Vec3>>& loops_A) {
  TriangleMesh mesh;
  const int m = static_cast<int>(loops_A.front().size());
  for (const auto& loop : loops_A) mesh.vertices_A.insert(mesh.vertices_A.end(), loop.begin(), loop.end());
  const int count = static_cast<int>(loops_A.size());
  for (int j = 0; j + 1 < count; ++j) {
    for (int i = 0; i < m; ++i) {
      const int a = j * m + i, b = j * m + (i + 1) % m, c = (j + 1) * m + (i + 1) % m, d = (j + 1) * m + i;
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }
  for (int end : {0, count - 1}) {
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : loops_A[end]) centroid += p;
    mesh.vertices_A.push_back(centroid / m);
    const int center = static_cast<int>(mesh.vertices_A.size()) - 1;
    for (int i = 0; i < m; ++i) {
      const int a = end * m + i, b = end * m + (i + 1) % m;
      // Opposite windings at the two ends keep the orientation consistent with the bands.
      if (end == 0) {
        mesh.triangles.push_back({center, b, a});
      } else {
        mesh.triangles.push_back({center, a, b});
      }
    }
  }
  OrientOutwards(mesh);
  return mesh;
}

TriangleMesh MakeWingMesh(const geometry::WingDescription& wing, const std::vector<double>& extra_y_m,
                          const LiftingSurfaceMeshing& meshing) {
  const double semispan = geometry::WingSemispan(wing);
  std::vector<double> y;
  for (const auto& station : wing.stations) y.push_back(station.y_m);
  for (double extra : extra_y_m) {
    if (extra > 0.0 && extra < semispan) y.push_back(extra);
  }
  const int intervals = std::max(meshing.spanwise_intervals_per_panel, 1);
  for (int k = 0; k <= intervals; ++k) y.push_back(semispan * k / intervals);
  std::sort(y.begin(), y.end());
  y.erase(std::unique(y.begin(), y.end(), [&](double a, double b) { return std::abs(a - b) < 1e-9 * semispan; }),
          y.end());
  // Tip to tip: eta = -y on the left panel, +y on its image.
  std::vector<double> eta;
  for (std::size_t k = y.size(); k-- > 0;) eta.push_back(-y[k]);
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (y[k] > 0.0) eta.push_back(y[k]);
  }
  const auto loop = SectionLoop(wing.thickness, meshing.chordwise_points);
  std::vector<std::vector<Vec3>> loops;
  for (double eta_m : eta) {
    const geometry::WingSection section = geometry::WingSectionAt(wing, std::abs(eta_m));
    const double slope = std::tan(wing.incidence_rad + section.twist_rad);
    std::vector<Vec3> points;
    for (const auto& [xc, half] : loop) {
      const double x = xc * section.chord_m;
      // Half-thickness is measured up (negative zeta) from the chord line.
      points.emplace_back(section.leading_edge_xi_m - x, eta_m, section.chord_plane_zeta_m + x * slope - half * section.chord_m);
    }
    loops.push_back(std::move(points));
  }
  return LoftClosedSections(loops);
}

TriangleMesh MakePylonMesh(const geometry::PylonOutline& outline, const geometry::ThicknessDistribution& thickness,
                           bool right_image, const LiftingSurfaceMeshing& meshing) {
  const auto loop = SectionLoop(thickness, meshing.chordwise_points);
  const double eta_plane = right_image ? -outline.eta_m : outline.eta_m;
  const int intervals = std::max(meshing.pylon_depth_intervals, 1);
  std::vector<std::vector<Vec3>> loops;
  for (int k = 0; k <= intervals; ++k) {
    const double zeta = outline.root_zeta_m + (outline.tip_zeta_m - outline.root_zeta_m) * k / intervals;
    const double leading_edge = outline.LeadingEdgeXiAt(zeta), chord = outline.ChordAt(zeta);
    std::vector<Vec3> points;
    for (const auto& [xc, half] : loop) points.emplace_back(leading_edge - xc * chord, eta_plane + half * chord, zeta);
    loops.push_back(std::move(points));
  }
  return LoftClosedSections(loops);
}

}  // namespace storesep::clearance
