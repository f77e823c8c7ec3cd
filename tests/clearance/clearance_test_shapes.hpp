#pragma once
// Simple shapes with known distances for the clearance tests (SI units, aircraft frame A).

#include <cmath>

#include "engine/clearance/triangle_mesh_surface.hpp"
#include "engine/geometry/body_profile.hpp"
#include "engine/geometry/store_description.hpp"

namespace storesep::clearance::testing {

/// A sphere of radius R as a body of revolution: two tangent ogives of length R (circular arcs).
inline geometry::BodyProfileSpec SphereProfile(double radius) {
  using S = geometry::ProfileSegment::Shape;
  geometry::BodyProfileSpec spec;
  spec.segments = {{S::kTangentOgive, radius, 0.0, radius, {}}, {S::kTangentOgive, radius, radius, 0.0, {}}};
  return spec;
}

/// Conical nose of length nose, then a cylinder of radius R to length total; open base (a disc).
inline geometry::BodyProfileSpec ConeCylinderProfile(double radius, double nose, double total) {
  using S = geometry::ProfileSegment::Shape;
  geometry::BodyProfileSpec spec;
  spec.segments = {{S::kConical, nose, 0.0, radius, {}}, {S::kConical, total - nose, radius, radius, {}}};
  spec.base = geometry::BaseKind::kOpen;
  return spec;
}

/// Tangent-ogive nose and cylinder (store Sc's shape, scaled).
inline geometry::BodyProfileSpec OgiveCylinderProfile(double radius, double nose, double total) {
  using S = geometry::ProfileSegment::Shape;
  geometry::BodyProfileSpec spec;
  spec.segments = {{S::kTangentOgive, nose, 0.0, radius, {}}, {S::kConical, total - nose, radius, radius, {}}};
  spec.base = geometry::BaseKind::kOpen;
  return spec;
}

/// Cruciform fins for OgiveCylinderProfile(0.19, 0.76, 2.44): semispan 0.38 m from the axis,
/// root chord 0.23 m, tip chord 0.15 m, leading edge 2.2 m aft of the nose, swept 0.5 rad.
inline geometry::EmpennageDescription CruciformFins() {
  geometry::EmpennageDescription fins;
  fins.layout = geometry::EmpennageLayout::kCruciform;
  fins.semispan_m = 0.38;
  fins.body_radius_m = 0.19;
  fins.station_aft_of_nose_m = 2.2;
  fins.planform = {0.23, 0.15, 0.5};
  return fins;
}

/// The plane ζ = zeta_m as an open square sheet of half-width `half` about the origin.
inline TriangleMesh PlaneSheet(double zeta_m, double half) {
  TriangleMesh mesh;
  mesh.vertices_A = {{-half, -half, zeta_m}, {half, -half, zeta_m}, {half, half, zeta_m}, {-half, half, zeta_m}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.closed = false;
  return mesh;
}

/// Closed axis-aligned box.
inline TriangleMesh BoxMesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices_A.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  }
  // Faces as quads (outward winding fixed by OrientOutwards).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  OrientOutwards(mesh);
  return mesh;
}

}  // namespace storesep::clearance::testing
