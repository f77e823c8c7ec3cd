// Distances between simple shapes against closed forms and independent brute-force references:
// point and store to plane, box, parallel bodies of revolution, NACA-section wing.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "engine/clearance/body_of_revolution_surface.hpp"
#include "engine/clearance/lifting_surface_mesh.hpp"
#include "engine/clearance/store_surface.hpp"
#include "engine/clearance/triangle_mesh_surface.hpp"
#include "tests/clearance/clearance_test_shapes.hpp"

namespace storesep::clearance {
namespace {

using testing::BoxMesh;
using testing::ConeCylinderProfile;
using testing::CruciformFins;
using testing::OgiveCylinderProfile;
using testing::PlaneSheet;
using testing::SphereProfile;

/// A pose with the store's moment center at p and its axis pitched nose-up by theta.
StorePose Pose(const Vec3& p_AO_A, double pitch_rad = 0.0, double yaw_rad = 0.0) {
  StorePose pose;
  pose.p_AO_A = p_AO_A;
  pose.R_AB = (Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Vec3::UnitY())).toRotationMatrix();
  return pose;
}

TEST(BodyOfRevolutionDistance, PointToSphereIsDistanceToCenterMinusRadius) {
  const double R = 0.4;
  const BodyOfRevolutionSurface sphere(SphereProfile(R), Vec3(1.0, 2.0, 3.0), Vec3(-1.0, 0.0, 0.0));
  const Vec3 center(1.0 - R, 2.0, 3.0);
  for (const Vec3& direction : {Vec3(0.3, -0.5, 0.8), Vec3(-1.0, 0.1, 0.0), Vec3(0.0, 0.0, 1.0), Vec3(1.0, 0.0, 0.0)}) {
    for (double range : {0.05, 0.3, 0.41, 1.0, 7.0}) {
      const Vec3 p = center + range * direction.normalized();
      const SurfacePoint hit = sphere.Closest(p);
      const double tolerance = 1e-9;
      EXPECT_NEAR(hit.signed_distance_m, range - R, tolerance) << direction.transpose() << " at " << range;
      EXPECT_NEAR((hit.p_A - center).norm(), R, tolerance);
    }
  }
}

TEST(BodyOfRevolutionDistance, InsideIsNegativeAndBaseDiscCounts) {
  const BodyOfRevolutionSurface body(ConeCylinderProfile(0.2, 0.5, 2.0), Vec3::Zero(), -Vec3::UnitX());
  EXPECT_NEAR(body.Closest(Vec3(-1.0, 0.0, 0.05)).signed_distance_m, -0.15, 1e-12);
  // Behind the open base, on the axis: the base disc is the nearest surface.
  EXPECT_NEAR(body.Closest(Vec3(-2.3, 0.0, 0.05)).signed_distance_m, 0.3, 1e-12);
  // Beside the cone: perpendicular distance to the generator.
  const double half_angle = std::atan2(0.2, 0.5);
  const Vec3 p(-0.25, 0.0, 0.5);  // 0.25 aft of the tip, 0.5 off the axis
  const double expected = (0.5 - 0.25 * std::tan(half_angle)) * std::cos(half_angle);
  EXPECT_NEAR(body.Closest(p).signed_distance_m, expected, 1e-12);
}

TEST(StoreDistance, SphereAndTiltedCylinderToPlane) {
  const TriangleMeshSurface plane(PlaneSheet(0.0, 50.0));
  const double R = 0.3;
  // Sphere store: moment center at its center (0.3 aft of the nose), 1.1 above the plane.
  const StoreSurface sphere(SphereProfile(R), R, std::nullopt, 0.0);
  const StoreSurfaceDistance d = sphere.DistanceTo(plane, Pose(Vec3(0.2, -0.4, -1.1), 0.4, 0.2));
  EXPECT_NEAR(d.signed_distance_m, 1.1 - R, 1e-9);
  EXPECT_NEAR(d.p_A_on_store.z(), -(1.1 - R), 1e-6);
  EXPECT_NEAR(d.p_A_on_surface.z(), 0.0, 1e-12);

  // Cone-cylinder 2 m long, radius 0.2, moment center mid-length, nose up 10 deg: the lowest
  // point is the base rim, 1 m aft of the center along the axis.
  const StoreSurface cylinder(ConeCylinderProfile(0.2, 0.5, 2.0), 1.0, std::nullopt, 0.0);
  const double theta = 10.0 * std::numbers::pi / 180.0, height = 0.8;
  const double expected = height - 1.0 * std::sin(theta) - 0.2 * std::cos(theta);
  EXPECT_NEAR(cylinder.DistanceTo(plane, Pose(Vec3(0.0, 0.0, -height), theta)).signed_distance_m, expected, 1e-9);
  // Level: the whole cylinder is at height - R.
  EXPECT_NEAR(cylinder.DistanceTo(plane, Pose(Vec3(0.0, 0.0, -height))).signed_distance_m, height - 0.2, 1e-9);
}

TEST(StoreDistance, BodyOfRevolutionToBoxFaceAndEdge) {
  const TriangleMeshSurface box(BoxMesh(Vec3(-1.0, -0.5, 0.0), Vec3(1.0, 0.5, 0.6)));
  const StoreSurface store(OgiveCylinderProfile(0.19, 0.76, 2.44), 1.22, std::nullopt, 0.0);
  // Above the top face, level, along x: the cylinder's underside.
  EXPECT_NEAR(store.DistanceTo(box, Pose(Vec3(0.3, 0.1, -0.5))).signed_distance_m, 0.5 - 0.19, 1e-9);
  // Beside the box, above and outboard of its top edge (y = 0.5, z = 0): the axis is 0.3 out and
  // 0.4 up from the edge, so the distance is hypot(0.3, 0.4) - R.
  EXPECT_NEAR(store.DistanceTo(box, Pose(Vec3(0.0, 0.8, -0.4))).signed_distance_m, 0.5 - 0.19, 1e-9);
  // Overlapping: negative.
  EXPECT_LT(store.DistanceTo(box, Pose(Vec3(0.0, 0.0, 0.05))).signed_distance_m, -0.1);
  // Inside test of the box itself.
  EXPECT_NEAR(box.Closest(Vec3(0.0, 0.0, 0.2)).signed_distance_m, -0.2, 1e-12);
  EXPECT_NEAR(box.Closest(Vec3(1.3, 0.9, 0.3)).signed_distance_m, 0.5, 1e-12);
}

/// Independent reference for two bodies with parallel axes: their nearest points lie in the plane
/// of the axes, so the distance is the least distance between the two meridian curves facing each
/// other, found by brute force over both stations.
double ParallelBodiesReference(const geometry::BodyProfile& a, const geometry::BodyProfile& b, double axis_gap,
                               double b_nose_aft_of_a_nose) {
  double best = 1e300;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double sa = a.Length() * i / n;
    const double ra = a.Radius(std::min(sa, a.Length() * (1 - 1e-12)));
    for (int j = 0; j <= n; ++j) {
      const double sb = b.Length() * j / n;
      const double rb = b.Radius(std::min(sb, b.Length() * (1 - 1e-12)));
      best = std::min(best, std::hypot(sa - (sb + b_nose_aft_of_a_nose), axis_gap - ra - rb));
    }
  }
  return best;
}

TEST(StoreDistance, BetweenTwoParallelBodiesOfRevolution) {
  const auto shape = OgiveCylinderProfile(0.19, 0.76, 2.44);
  const StoreSurface store(shape, 1.22, std::nullopt, 0.0);
  // Side by side: the gap between the cylinders.
  const double gap = 0.45;
  const BodyOfRevolutionSurface other(shape, Vec3(0.0, gap, 0.0), -Vec3::UnitX());
  EXPECT_NEAR(store.DistanceTo(other, Pose(Vec3(-1.22, 0.0, 0.0))).signed_distance_m, gap - 0.38, 1e-9);
  // Staggered: the other body's ogive nose 2.0 m aft of the store's nose, axes 0.40 m apart, so
  // the store's base rim faces the other's ogive.
  const BodyOfRevolutionSurface staggered(shape, Vec3(-2.0, 0.0, 0.40), -Vec3::UnitX());
  const double expected = ParallelBodiesReference(geometry::BodyProfile(shape), geometry::BodyProfile(shape), 0.40, 2.0);
  EXPECT_NEAR(store.DistanceTo(staggered, Pose(Vec3(-1.22, 0.0, 0.0))).signed_distance_m, expected, 2e-6);
}

TEST(StoreDistance, FinPlateWithThickness) {
  // A cruciform finned store level above a plane: the lower fin's tip chord, less half the fin
  // thickness, is the nearest part.
  const geometry::EmpennageDescription fins = CruciformFins();
  const StoreSurface store(OgiveCylinderProfile(0.19, 0.76, 2.44), 1.22, fins, 0.01);
  const TriangleMeshSurface plane(PlaneSheet(0.0, 50.0));
  const StoreSurfaceDistance d = store.DistanceTo(plane, Pose(Vec3(0.0, 0.0, -1.0)));
  EXPECT_NEAR(d.signed_distance_m, 1.0 - 0.38 - 0.005, 1e-9);
  // Rolled 45 deg: the lower fins' tips are 0.38 cos 45 = 0.269 below the axis, still lower than
  // the body (radius 0.19); the plate's tip edge, rounded by half the thickness, is nearest.
  StorePose rolled = Pose(Vec3(0.0, 0.0, -1.0));
  rolled.R_AB = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(store.DistanceTo(plane, rolled).signed_distance_m, 1.0 - 0.38 * std::sqrt(0.5) - 0.005, 1e-9);
}

/// NACA 00xx upper ordinate y/c at x/c (Abbott & von Doenhoff eq 6.2), independent of the library.
double NacaHalfThickness(double t, double x) {
  return 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1015 * x * x * x * x);
}

TEST(WingMeshDistance, PointToNacaSectionOfAStraightWing) {
  // Unswept, untapered NACA 0012 wing, chord 2 m, semispan 10 m: far from the tips the distance
  // from a point is the 2-D distance to the section.
  geometry::WingDescription wing;
  wing.root_leading_edge_xi_m = 0.0;
  wing.stations = {{0.0, 0.0, 2.0, 0.0}, {10.0, 0.0, 2.0, 0.0}};
  wing.dihedral_rad = {0.0};
  wing.thickness.naca4_thickness_ratio = 0.12;
  const TriangleMeshSurface mesh(MakeWingMesh(wing, {}, {65, 16, 4}));
  const double c = 2.0;
  // Directly below the maximum thickness (x/c = 0.3): h - y_t.
  const double y_max = NacaHalfThickness(0.12, 0.3) * c;
  EXPECT_NEAR(mesh.Closest(Vec3(-0.3 * c, -4.0, 0.5)).signed_distance_m, 0.5 - y_max, 1e-6);
  // A point off the trailing edge and one off the leading edge, against a dense 1-D search.
  for (const Vec3& p : {Vec3(-2.3, -5.0, -0.2), Vec3(0.15, 3.0, 0.1), Vec3(-1.2, -6.0, 0.12)}) {
    double best = 1e300;
    for (int i = 0; i <= 200000; ++i) {
      const double x = static_cast<double>(i) / 200000;
      const double y = NacaHalfThickness(0.12, x) * c;
      for (double side : {-1.0, 1.0}) best = std::min(best, std::hypot(-x * c - p.x(), side * y - p.z()));
    }
    // The blunt trailing edge's base is a face of the section too.
    if (p.x() < -c) best = std::min(best, std::hypot(p.x() + c, std::max(0.0, std::abs(p.z()) - NacaHalfThickness(0.12, 1.0) * c)));
    // The mesh is a polyline of 65 cosine-spaced points per side: chord error below 1e-4 c.
    EXPECT_NEAR(mesh.Closest(p).signed_distance_m, best, 2e-4 * c) << p.transpose();
  }
  // Inside the section: negative.
  EXPECT_LT(mesh.Closest(Vec3(-0.6, -2.0, 0.0)).signed_distance_m, -0.1);
}

TEST(WingMeshDistance, PylonMeshSidesAndTip) {
  geometry::PylonOutline outline{};
  outline.eta_m = -2.0;
  outline.root_leading_edge_xi_m = -5.0;
  outline.root_zeta_m = 0.0;
  outline.tip_zeta_m = 0.3;
  outline.root_chord_m = outline.tip_chord_m = 2.0;
  geometry::ThicknessDistribution thickness;
  thickness.naca4_thickness_ratio = 0.1;
  const TriangleMeshSurface left(MakePylonMesh(outline, thickness, false));
  const TriangleMeshSurface right(MakePylonMesh(outline, thickness, true));
  const double half_max = NacaHalfThickness(0.1, 0.3) * 2.0;
  // Below the tip at 30 % chord; beside the maximum thickness.
  EXPECT_NEAR(left.Closest(Vec3(-5.6, -2.0, 0.5)).signed_distance_m, 0.2, 1e-9);
  EXPECT_NEAR(left.Closest(Vec3(-5.6, -2.5, 0.15)).signed_distance_m, 0.5 - half_max, 1e-6);
  EXPECT_NEAR(right.Closest(Vec3(-5.6, 2.0, 0.5)).signed_distance_m, 0.2, 1e-9);
  EXPECT_LT(right.Closest(Vec3(-5.6, 2.0, 0.1)).signed_distance_m, 0.0);
}

/// Distance from p to triangle abc by a different route than the mesh's region tests: the plane
/// projection if it falls inside (barycentric coordinates), else the nearest of the three edges.
double BruteForceTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - (p - a).dot(n) * n;
  const auto inside = [&](const Vec3& u, const Vec3& v) { return (v - u).cross(q - u).dot(n) >= 0.0; };
  if (inside(a, b) && inside(b, c) && inside(c, a)) return std::abs((p - a).dot(n));
  const auto segment = [&](const Vec3& u, const Vec3& v) {
    const double w = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + w * (v - u))).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

/// Forwards Closest only, so every query is the unpruned search (ClosestWithin's default).
class UnprunedSurface final : public ClearanceSurface {
 public:
  explicit UnprunedSurface(const ClearanceSurface& surface) : surface_(surface) {}
  SurfacePoint Closest(const Vec3& p_A) const override { return surface_.Closest(p_A); }
  const Aabb& Bounds() const override { return surface_.Bounds(); }

 private:
  const ClearanceSurface& surface_;
};

/// A swept, tapered wing with a pylon station, as the airframe's clearance mesh.
TriangleMeshSurface SweptWing() {
  geometry::WingDescription wing;
  wing.root_leading_edge_xi_m = -6.0;
  wing.stations = {{0.0, 0.0, 4.9, 0.0}, {5.3, 5.3, 1.5, 0.0}};
  wing.dihedral_rad = {0.05};
  wing.thickness.naca4_thickness_ratio = 0.06;
  return TriangleMeshSurface(MakeWingMesh(wing, {1.8}));
}

/// Points about the wing from a fixed linear congruential sequence (the same on every platform).
std::vector<Vec3> PointsAbout(const Aabb& box, int count) {
  std::vector<Vec3> points;
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  const Vec3 lo = box.min_A - Vec3::Constant(1.0), hi = box.max_A + Vec3::Constant(1.0);
  for (int i = 0; i < count; ++i) points.emplace_back(lo + Vec3(uniform(), uniform(), uniform()).cwiseProduct(hi - lo));
  return points;
}

TEST(MeshNearestQuery, ClosestIsTheBruteForceNearestAndClosestWithinTheSamePoint) {
  const TriangleMeshSurface wing = SweptWing();
  const TriangleMesh& mesh = wing.Mesh();
  for (const Vec3& p : PointsAbout(wing.Bounds(), 300)) {
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles) {
      brute = std::min(brute, BruteForceTriangleDistance(p, mesh.vertices_A[t[0]], mesh.vertices_A[t[1]], mesh.vertices_A[t[2]]));
    }
    const SurfacePoint exact = wing.Closest(p);
    ASSERT_NEAR(std::abs(exact.signed_distance_m), brute, 1e-12) << p.transpose();
    // A bound that holds, tight or loose, prunes to the same triangle; one that does not (0) only
    // costs the full search.
    for (double upper_bound : {brute, brute + 1e-6, brute + 0.3, 4.0 * brute + 1.0, 0.0}) {
      const SurfacePoint pruned = wing.ClosestWithin(p, upper_bound);
      EXPECT_EQ(pruned.signed_distance_m, exact.signed_distance_m) << p.transpose() << " bound " << upper_bound;
      EXPECT_EQ(pruned.p_A, exact.p_A) << p.transpose() << " bound " << upper_bound;
    }
  }
}

TEST(MeshNearestQuery, StoreDistanceIsBitIdenticalToTheUnprunedSearch) {
  // The finned store below the swept wing at attitudes from level to steep: the queries the store
  // surface prunes by nearby known distances must give exactly the unpruned search's answer.
  const TriangleMeshSurface wing = SweptWing();
  const UnprunedSurface unpruned(wing);
  geometry::EmpennageDescription fins;
  fins.layout = geometry::EmpennageLayout::kCruciform;
  fins.roll_rad = std::numbers::pi / 4.0;
  fins.station_aft_of_nose_m = 2.2;
  fins.body_radius_m = 0.19;
  fins.semispan_m = 0.45;
  fins.planform.root_chord_m = 0.35;
  fins.planform.tip_chord_m = 0.15;
  fins.planform.leading_edge_sweep_rad = 0.6;
  const StoreSurface store(OgiveCylinderProfile(0.19, 0.76, 2.44), 1.2, fins, 0.01);
  int compared = 0;
  for (double depth : {0.35, 0.6, 1.5}) {
    for (double pitch_deg : {-20.0, 0.0, 7.0, 35.0, 80.0}) {
      for (double yaw_deg : {0.0, 30.0}) {
        StorePose pose = Pose(Vec3(-9.0, -1.8, depth), pitch_deg * std::numbers::pi / 180.0, yaw_deg * std::numbers::pi / 180.0);
        pose.v_AO_A = Vec3(0.5, 0.0, 3.0);
        pose.w_AB_B = Vec3(0.1, 0.5, -0.2);
        for (StoreParts parts : {StoreParts::kBodyAndFins, StoreParts::kFinsOnly}) {
          const StoreSurfaceDistance a = store.DistanceTo(wing, pose, parts), b = store.DistanceTo(unpruned, pose, parts);
          EXPECT_EQ(a.signed_distance_m, b.signed_distance_m) << depth << " " << pitch_deg << " " << yaw_deg;
          EXPECT_EQ(a.p_A_on_store, b.p_A_on_store);
          EXPECT_EQ(a.p_A_on_surface, b.p_A_on_surface);
          EXPECT_EQ(a.rate_mps, b.rate_mps);
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 60);
}

}  // namespace
}  // namespace storesep::clearance
