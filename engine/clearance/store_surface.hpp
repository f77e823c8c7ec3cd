#pragma once
// The released store's surface in its body frame B (x forward, y right, z down, origin at the
// moment center): its body of revolution and its fins as thin plates of uniform thickness; and
// its distance, posed in the aircraft frame A, to one clearance surface. SI units.
//
// Thread safety: immutable after construction; concurrent queries are safe.

#include <optional>
#include <utility>
#include <vector>

#include "engine/clearance/meridian.hpp"
#include "engine/clearance/surface_point.hpp"
#include "engine/geometry/store_description.hpp"

namespace storesep::clearance {

/// Where the store is and how it moves: moment center position and velocity in A, attitude
/// R_AB, body rates in B.
struct StorePose {
  Vec3 p_AO_A = Vec3::Zero();
  Mat3 R_AB = Mat3::Identity();
  Vec3 v_AO_A = Vec3::Zero();
  Vec3 w_AB_B = Vec3::Zero();
};

/// Nearest points of the store and of one surface, in A.
struct StoreSurfaceDistance {
  double signed_distance_m = 0.0;  ///< negative when they overlap
  Vec3 p_A_on_store = Vec3::Zero();
  Vec3 p_A_on_surface = Vec3::Zero();
  /// d(signed_distance)/dt for the pose's velocities, the surface fixed in A (m/s).
  double rate_mps = 0.0;
};

/// Which parts of the store a distance is measured from.
enum class StoreParts {
  kBodyAndFins,
  kFinsOnly,  ///< the fin plates alone (infinite distance for a store without fins)
};

/// One fin as a flat trapezoid in B (its mid-plane), swept by a ball of half its thickness.
struct FinPlate {
  double root_leading_edge_s_m;  ///< aft of the store nose
  double root_chord_m;
  double tip_chord_m;
  double leading_edge_tan_sweep;
  double root_radius_m;  ///< distance of the root chord from the axis
  double tip_radius_m;   ///< distance of the tip chord from the axis (the semispan)
  Vec3 span_direction_B;  ///< unit, normal to the axis
  double half_thickness_m;
};

class StoreSurface {
 public:
  /// `fin_thickness_m` is the plates' full thickness. The fins' root chord is placed so that
  /// `station_aft_of_nose_m` (where their loads act) is its quarter-chord point.
  StoreSurface(const geometry::BodyProfileSpec& profile, double moment_center_aft_of_nose_m,
               const std::optional<geometry::EmpennageDescription>& fins, double fin_thickness_m);

  /// Signed distance between the posed store and `surface`, the nearest points and its rate:
  /// exact up to the tolerance of a one-dimensional minimisation over the body's axial station
  /// (each station's ring meets the surface at the ring point facing the surface's nearest point
  /// to the ring center) and a two-dimensional one over each fin plate.
  StoreSurfaceDistance DistanceTo(const ClearanceSurface& surface, const StorePose& pose,
                                  StoreParts parts = StoreParts::kBodyAndFins) const;

  /// A lower bound on DistanceTo(surface, pose, parts) from bounding spheres of the store and the
  /// surface's box.
  double LowerBound(const Aabb& box_A, const StorePose& pose, StoreParts parts = StoreParts::kBodyAndFins) const;
  /// An upper bound on the speed of any store point (m/s): |v| + |omega| times the largest
  /// distance of a bounding sphere's far side from the moment center.
  double MaxPointSpeed(const StorePose& pose) const;

  const std::vector<FinPlate>& Fins() const { return fins_; }
  /// Store point at axial station s (aft of the nose), radius r, on the unit radial direction, in B.
  Vec3 BodyPoint_B(double s_m, double r_m, const Vec3& radial_B) const;
  Vec3 FinPoint_B(const FinPlate& fin, double chord_fraction, double span_fraction) const;
  const Meridian& Shape() const { return meridian_; }

 private:
  struct Candidate {
    double distance;
    Vec3 p_A_store;
    Vec3 p_A_surface;
  };
  /// The body of revolution's nearest point: rings in order of a cheap bound, then Brent between
  /// the best ring's neighbours.
  Candidate BodyDistance(const ClearanceSurface& surface, const StorePose& pose) const;
  /// A point whose distance from the surface is known: it bounds the distance of points near
  /// it (distance to a set is 1-Lipschitz), which lets the surface prune its search
  /// (ClearanceSurface::ClosestWithin, the same answer as Closest).
  struct KnownPoint {
    bool valid = false;
    Vec3 p_A = Vec3::Zero();
    double distance_m = 0.0;  ///< unsigned
  };
  /// Closest(p_A), pruned by `known` if valid; then `known` is p_A's.
  static SurfacePoint ClosestNear(const ClearanceSurface& surface, const Vec3& p_A, KnownPoint& known);
  /// Ring center at station s in A.
  Vec3 RingCenter_A(const StorePose& pose, double s_m) const;
  /// `center_hit`: the surface's nearest point to the ring center.
  Candidate RingDistance(const ClearanceSurface& surface, const StorePose& pose, double s_m,
                         const SurfacePoint& center_hit) const;
  /// `known` as in ClosestNear: the fin point's query starts from it and replaces it.
  Candidate FinDistance(const ClearanceSurface& surface, const StorePose& pose, const FinPlate& fin, double u,
                        double v, KnownPoint& known) const;

  struct BoundingSphere {
    Vec3 center_B;
    double radius_m;
  };

  Meridian meridian_;
  double nose_x_B_;
  std::vector<FinPlate> fins_;
  std::vector<BoundingSphere> spheres_;
  std::vector<BoundingSphere> fin_spheres_;
};

}  // namespace storesep::clearance
