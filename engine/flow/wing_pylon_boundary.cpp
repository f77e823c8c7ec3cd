#include "engine/flow/wing_pylon_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "engine/flow/batch_sizes.hpp"

// Where the Prandtl-Glauert stretch axis stays (issue 16). The sideslip and rotation normal washes
// are slopes, so they take the factor beta in I like alpha (prandtl_glauert.hpp, eq 3). The stretch
// axis stays xi, the fuselage axis, not the wind axis: the Goethert rule stretches along the free
// stream, which differs from xi by alpha and beta_s, but the flow model is linear in both angles
// (body sources and strips are fitted in axial flow, the incidences enter only as boundary-condition
// slopes), and stretching along the wind axis instead changes the stretched geometry by
// O(alpha^2, beta_s^2) only (the cosine of the angle): within the linear theory's own error.

namespace storesep::flow {

BoundaryConditionRhs AssembleBoundaryConditions(const WingPylonLattice& lattice, const MachStretch& stretch,
                                                const Vec3Batch& external_velocity_I) {
  RequireEqualSizes("AssembleBoundaryConditions", "external_velocity_I", external_velocity_I.size(), "the lattice",
                    lattice.size());
  const Eigen::Index n = lattice.size();
  const double beta = stretch.Beta();
  BoundaryConditionRhs rhs{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                           Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (Eigen::Index v = 0; v < n; ++v) {
    const LatticeElement& element = lattice.elements[static_cast<std::size_t>(v)];
    const Vec3 u_i = external_velocity_I(v);
    const Vec3 normal = lattice.normals_I(v);
    const double normal_wash = normal.dot(u_i);
    // Onset terms of the header comment, at the physical control point.
    const Vec3 r_A = stretch.ToCompressible(lattice.control_points_I(v));
    rhs.per_unit_pitch_rate(v) = -beta * normal.z() * r_A.x();
    rhs.per_unit_sideslip(v) = beta * normal.y();
    rhs.per_unit_roll_rate(v) = beta * (normal.z() * r_A.y() - normal.y() * r_A.z());
    rhs.per_unit_yaw_rate(v) = beta * normal.y() * r_A.x();
    if (element.surface == LatticeSurface::kWing) {
      const double cos_phi = std::cos(element.dihedral_rad);
      const double alpha_l = beta * element.local_incidence_rad;
      rhs.alpha_independent(v) = alpha_l * cos_phi - normal_wash - alpha_l * u_i.x() * cos_phi;
      rhs.per_unit_alpha(v) = beta * cos_phi;
    } else {
      rhs.alpha_independent(v) = -normal_wash;
    }
  }
  return rhs;
}

namespace {

// Half the relative on-plane tolerance of source_strip.cpp (1e-12 of the strip's largest edge):
// a point this close to the plane is surely evaluated there with the principal value.
constexpr double kCoplanarTolerance = 0.5e-12;
// |n x n_s| below which the element normal is parallel to the strip normal.
constexpr double kParallelTolerance = 1e-14;

struct StripPlane {
  Vec3 normal;
  Vec3 vertex;
  double size = 0.0;
};

// The strip's plane as the kernel takes it: normal from the diagonals, size its longest edge.
StripPlane PlaneOf(const SourceStrip& strip) {
  const auto& q = strip.vertices_I;
  StripPlane plane{(q[2] - q[0]).cross(q[3] - q[1]).normalized(), q[0], 0.0};
  for (int k = 0; k < 4; ++k) plane.size = std::max(plane.size, (q[(k + 1) % 4] - q[k]).norm());
  return plane;
}

}  // namespace

void AddThicknessVelocityEnteringBoundaryConditions(std::span<const SourceStrip> strips, const WingPylonLattice& lattice,
                                                    Vec3Batch& external_velocity_I) {
  RequireEqualSizes("AddThicknessVelocityEnteringBoundaryConditions", "external_velocity_I", external_velocity_I.size(),
                    "the lattice", lattice.size());
  const Eigen::Index n = lattice.size();
  std::vector<Eigen::Index> kept;
  kept.reserve(static_cast<std::size_t>(n));
  for (const SourceStrip& strip : strips) {
    const StripPlane plane = PlaneOf(strip);
    kept.clear();
    for (Eigen::Index v = 0; v < n; ++v) {
      const LatticeElement& element = lattice.elements[static_cast<std::size_t>(v)];
      const bool has_inplane_term = element.surface == LatticeSurface::kWing && element.local_incidence_rad != 0.0;
      const bool coplanar =
          std::abs(plane.normal.dot(lattice.control_points_I(v) - plane.vertex)) <= kCoplanarTolerance * plane.size &&
          plane.normal.cross(lattice.normals_I(v)).norm() <= kParallelTolerance;
      if (has_inplane_term || !coplanar) kept.push_back(v);
    }
    if (kept.empty()) continue;
    // Evaluated at the kept points only, then added: each kept sum takes the same terms in the
    // same (strip) order as AddSourceStripVelocity over all points would.
    const auto m = static_cast<Eigen::Index>(kept.size());
    Vec3Batch points_I(m), velocity_I(m);
    for (Eigen::Index i = 0; i < m; ++i) points_I.Set(i, lattice.control_points_I(kept[static_cast<std::size_t>(i)]));
    AddSourceStripVelocity(std::span<const SourceStrip>(&strip, 1), points_I, velocity_I);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index v = kept[static_cast<std::size_t>(i)];
      external_velocity_I.x(v) += velocity_I.x(i);
      external_velocity_I.y(v) += velocity_I.y(i);
      external_velocity_I.z(v) += velocity_I.z(i);
    }
  }
}

}  // namespace storesep::flow
