#include "engine/clearance/store_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <boost/container/small_vector.hpp>
#include <boost/math/tools/minima.hpp>

#include "engine/clearance/body_of_revolution_surface.hpp"

namespace storesep::clearance {
namespace {

// Station polyline of the store: coarse, it only brackets the axial minimisation.
constexpr double kStationChordTolerance_m = 4e-3;
constexpr int kStationsAlongLength = 16;
constexpr int kBoundingSpheres = 8;
// Brent bits: the distance is quadratic about an interior minimum, so a station found to 2^-18
// of the bracket gives the distance to rounding; a minimum at a bracket end is a sampled station.
constexpr int kBrentBits = 18;
constexpr std::uintmax_t kBrentIterations = 40;
// Fin plates: a minimum on an edge is linear in the coordinate along the other one, so it needs
// more bits; the sweep stops when a pass moves less than this.
constexpr int kFinBrentBits = 24;
constexpr double kFinSweepTolerance = 1e-6;

Vec3 PerpendicularPart(const Vec3& v, const Vec3& axis) { return v - v.dot(axis) * axis; }

}  // namespace

StoreSurface::StoreSurface(const geometry::BodyProfileSpec& profile, double moment_center_aft_of_nose_m,
                           const std::optional<geometry::EmpennageDescription>& fins, double fin_thickness_m)
    : meridian_(profile, kStationChordTolerance_m, 0.0), nose_x_B_(moment_center_aft_of_nose_m) {
  const double length = meridian_.Length();
  // Re-build with a spacing bound now that the length is known.
  meridian_ = Meridian(profile, kStationChordTolerance_m, length / kStationsAlongLength);
  if (fins) {
    const int count = fins->layout == geometry::EmpennageLayout::kCruciform ? 4 : 2;
    const double step = 2.0 * std::numbers::pi / count;
    for (int k = 0; k < count; ++k) {
      const double phi = fins->roll_rad + k * step;
      FinPlate plate;
      plate.root_chord_m = fins->planform.root_chord_m;
      plate.tip_chord_m = fins->planform.tip_chord_m;
      plate.root_leading_edge_s_m = fins->station_aft_of_nose_m - 0.25 * plate.root_chord_m;
      plate.leading_edge_tan_sweep = std::tan(fins->planform.leading_edge_sweep_rad);
      plate.root_radius_m = fins->body_radius_m;
      plate.tip_radius_m = fins->semispan_m;
      plate.span_direction_B = Vec3(0.0, std::cos(phi), std::sin(phi));
      plate.half_thickness_m = 0.5 * fin_thickness_m;
      fins_.push_back(plate);
    }
  }
  // Bounding spheres over equal axial slices: each covers the body slice and any fin part in it.
  for (int k = 0; k < kBoundingSpheres; ++k) {
    const double s0 = length * k / kBoundingSpheres, s1 = length * (k + 1) / kBoundingSpheres;
    double r_max = 0.0;
    const auto& st = meridian_.Stations();
    const auto& sr = meridian_.StationRadii();
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (st[i] >= s0 - 1e-12 && st[i] <= s1 + 1e-12) r_max = std::max(r_max, sr[i]);
    }
    r_max = std::max({r_max, meridian_.Radius(s0), meridian_.Radius(s1)});
    spheres_.push_back({BodyPoint_B(0.5 * (s0 + s1), 0.0, Vec3::UnitY()), std::hypot(0.5 * (s1 - s0), r_max)});
  }
  for (const FinPlate& fin : fins_) {
    // The sphere through the plate's corners about their centroid, grown by the half thickness.
    const Vec3 corners[] = {FinPoint_B(fin, 0, 0), FinPoint_B(fin, 1, 0), FinPoint_B(fin, 0, 1), FinPoint_B(fin, 1, 1)};
    Vec3 center = Vec3::Zero();
    for (const Vec3& c : corners) center += 0.25 * c;
    double radius = 0.0;
    for (const Vec3& c : corners) radius = std::max(radius, (c - center).norm());
    fin_spheres_.push_back({center, radius + fin.half_thickness_m});
  }
}

Vec3 StoreSurface::BodyPoint_B(double s_m, double r_m, const Vec3& radial_B) const {
  return Vec3(nose_x_B_ - s_m, 0.0, 0.0) + r_m * radial_B;
}

Vec3 StoreSurface::FinPoint_B(const FinPlate& fin, double u, double v) const {
  const double radius = fin.root_radius_m + v * (fin.tip_radius_m - fin.root_radius_m);
  const double chord = fin.root_chord_m + v * (fin.tip_chord_m - fin.root_chord_m);
  const double leading_edge = fin.root_leading_edge_s_m + (radius - fin.root_radius_m) * fin.leading_edge_tan_sweep;
  return BodyPoint_B(leading_edge + u * chord, radius, fin.span_direction_B);
}

SurfacePoint StoreSurface::ClosestNear(const ClearanceSurface& surface, const Vec3& p_A, KnownPoint& known) {
  const SurfacePoint hit =
      known.valid ? surface.ClosestWithin(p_A, known.distance_m + (p_A - known.p_A).norm()) : surface.Closest(p_A);
  known = {true, p_A, std::abs(hit.signed_distance_m)};
  return hit;
}

Vec3 StoreSurface::RingCenter_A(const StorePose& pose, double s_m) const {
  return pose.p_AO_A + pose.R_AB * BodyPoint_B(s_m, 0.0, Vec3::UnitY());
}

StoreSurface::Candidate StoreSurface::RingDistance(const ClearanceSurface& surface, const StorePose& pose,
                                                   double s_m, const SurfacePoint& center_hit) const {
  const Vec3 aft_A = -pose.R_AB.col(0);
  const Vec3 center_A = RingCenter_A(pose, s_m);
  const double r = meridian_.Radius(s_m);
  const SurfacePoint& from_center = center_hit;
  if (r <= 0.0) return {from_center.signed_distance_m, center_A, from_center.p_A};
  // The ring point facing the surface's nearest point is the ring's nearest point for a plane, a
  // sphere or a parallel cylinder; re-aiming at the nearest point of that ring point converges
  // for any smooth surface.
  const auto radial_toward = [&](const Vec3& aim_A) {
    const Vec3 toward_A = PerpendicularPart(aim_A - center_A, aft_A);
    const double length = toward_A.norm();
    return length > 1e-300 ? Vec3(toward_A / length) : AnyNormalTo(aft_A);
  };
  Vec3 radial_A = radial_toward(from_center.p_A);
  Candidate best{std::numeric_limits<double>::infinity(), center_A, from_center.p_A};
  KnownPoint known{true, center_A, std::abs(from_center.signed_distance_m)};
  for (int iteration = 0; iteration < 4; ++iteration) {
    const Vec3 ring_A = center_A + r * radial_A;
    const SurfacePoint hit = ClosestNear(surface, ring_A, known);
    if (!(hit.signed_distance_m < best.distance)) break;
    best = {hit.signed_distance_m, ring_A, hit.p_A};
    const Vec3 next_A = radial_toward(hit.p_A);
    // Settled: a turn of e moves the ring point by r e and the distance by O(r e^2).
    if ((next_A - radial_A).norm() < 1e-7) break;
    radial_A = next_A;
  }
  // A ring center inside the surface's solid means the store is deep inside it.
  if (from_center.signed_distance_m < 0.0) best.distance = std::min(best.distance, from_center.signed_distance_m - r);
  return best;
}

StoreSurface::Candidate StoreSurface::FinDistance(const ClearanceSurface& surface, const StorePose& pose,
                                                  const FinPlate& fin, double u, double v, KnownPoint& known) const {
  const Vec3 mid_A = pose.p_AO_A + pose.R_AB * FinPoint_B(fin, u, v);
  const SurfacePoint hit = ClosestNear(surface, mid_A, known);
  const Vec3 offset = hit.p_A - mid_A;
  const double length = offset.norm();
  const Vec3 toward = length > 1e-300 ? Vec3(offset / length) : Vec3::Zero();
  // Outside the surface, the plate's face point toward it; inside, the face point away from it.
  const double sign = hit.signed_distance_m >= 0.0 ? 1.0 : -1.0;
  return {hit.signed_distance_m - fin.half_thickness_m, mid_A + sign * fin.half_thickness_m * toward, hit.p_A};
}

StoreSurface::Candidate StoreSurface::BodyDistance(const ClearanceSurface& surface, const StorePose& pose) const {
  const auto& stations = meridian_.Stations();
  const std::size_t n = stations.size();
  const Vec3 aft_A = -pose.R_AB.col(0);

  // Cheap bound first: a ring's distance is at least its center's distance minus its radius, so
  // rings are evaluated in order of that bound until it exceeds the best found.
  struct StationBound {
    double bound;
    std::size_t index;
    SurfacePoint center_hit;
  };
  // On the stack for the usual station counts: no allocation per integrator step.
  boost::container::small_vector<StationBound, 48> order(n);
  KnownPoint known;  // the previous station's center
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 center_A = pose.p_AO_A + stations[i] * aft_A + nose_x_B_ * pose.R_AB.col(0);
    const SurfacePoint hit = ClosestNear(surface, center_A, known);
    order[i] = {hit.signed_distance_m - meridian_.StationRadii()[i], i, hit};
  }
  std::sort(order.begin(), order.end(), [](const StationBound& a, const StationBound& b) { return a.bound < b.bound; });
  Candidate best{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
  std::size_t best_station = 0;
  for (const StationBound& station : order) {
    if (station.bound >= best.distance) break;
    const Candidate c = RingDistance(surface, pose, stations[station.index], station.center_hit);
    if (c.distance < best.distance) {
      best = c;
      best_station = station.index;
    }
  }
  // Refine between the neighbouring stations.
  {
    const double lo = stations[best_station > 0 ? best_station - 1 : 0];
    const double hi = stations[std::min(best_station + 1, n - 1)];
    if (hi > lo) {
      // Each trial's ring center starts its query from the previous trial's. The trial Brent
      // returns is kept, not evaluated again.
      known = {};
      double s_kept = std::numeric_limits<double>::quiet_NaN();
      Candidate kept{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
      const auto ring_at = [&](double s_m) {
        const SurfacePoint center_hit = ClosestNear(surface, RingCenter_A(pose, s_m), known);
        const Candidate c = RingDistance(surface, pose, s_m, center_hit);
        if (!(c.distance > kept.distance)) {  // Boost's Brent keeps the later of equal trials
          s_kept = s_m;
          kept = c;
        }
        return c.distance;
      };
      std::uintmax_t iterations = kBrentIterations;
      const auto [s, d] =
          boost::math::tools::brent_find_minima(ring_at, lo, hi, kBrentBits, iterations);
      if (d < best.distance) {
        if (s == s_kept) {
          best = kept;
        } else {
          KnownPoint fresh;
          best = RingDistance(surface, pose, s, ClosestNear(surface, RingCenter_A(pose, s), fresh));
        }
      }
    }
  }
  return best;
}

StoreSurfaceDistance StoreSurface::DistanceTo(const ClearanceSurface& surface, const StorePose& pose,
                                              StoreParts parts) const {
  Candidate best{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
  if (parts == StoreParts::kBodyAndFins) best = BodyDistance(surface, pose);

  // Fins: corners and center of each plate whose bounding sphere could beat the body, then a
  // coordinate-wise refinement of the best plate.
  const FinPlate* best_fin = nullptr;
  double best_u = 0.0, best_v = 0.0;
  KnownPoint known;  // every fin query starts from the previous one's point
  for (std::size_t k = 0; k < fins_.size(); ++k) {
    const Vec3 sphere_center_A = pose.p_AO_A + pose.R_AB * fin_spheres_[k].center_B;
    // Outside the surface's box the center's distance is at least the box's: when that already
    // rules the plate out, so would the exact bound below (the slack covers rounding).
    const double box_d2 = surface.Bounds().SquaredDistanceTo(sphere_center_A);
    if (box_d2 > 0.0 && std::sqrt(box_d2) - fin_spheres_[k].radius_m - 1e-9 >= best.distance) continue;
    const double bound = ClosestNear(surface, sphere_center_A, known).signed_distance_m - fin_spheres_[k].radius_m;
    if (bound >= best.distance) continue;
    for (const auto& [u, v] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {0.5, 0.5}}) {
      const Candidate c = FinDistance(surface, pose, fins_[k], u, v, known);
      if (c.distance < best.distance) {
        best = c;
        best_fin = &fins_[k];
        best_u = u;
        best_v = v;
      }
    }
  }
  if (best_fin) {
    // The last trial of the lowest distance, kept so that Brent's answer is not evaluated again
    // (Boost's Brent keeps the later of equal trials too).
    double u_kept = std::numeric_limits<double>::quiet_NaN(), v_kept = u_kept;
    Candidate kept{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
    const auto fin_distance = [&](double u, double v) {
      const Candidate c = FinDistance(surface, pose, *best_fin, u, v, known);
      if (!(c.distance > kept.distance)) {
        kept = c;
        u_kept = u;
        v_kept = v;
      }
      return c.distance;
    };
    const bool at_corner = best_u != 0.5;
    // A corner beats the points just inside both of its edges: it is the plate's minimum unless the
    // distance falls along an edge, where a one-dimensional search finds it. Otherwise (the plate
    // about parallel to the surface) search both coordinates in turn.
    const double step = 1e-4;
    const double du = best_u == 0.0 ? step : -step, dv = best_v == 0.0 ? step : -step;
    const bool falls_along_u = !at_corner || fin_distance(best_u + du, best_v) < best.distance;
    const bool falls_along_v = !at_corner || fin_distance(best_u, best_v + dv) < best.distance;
    for (int sweep = 0; sweep < 3 && (falls_along_u || falls_along_v); ++sweep) {
      const double u_before = best_u, v_before = best_v;
      for (int coordinate = 0; coordinate < 2; ++coordinate) {
        if (coordinate == 0 ? !falls_along_u : !falls_along_v) continue;
        double& x = coordinate == 0 ? best_u : best_v;
        kept.distance = std::numeric_limits<double>::infinity();
        std::uintmax_t iterations = kBrentIterations;
        const auto [x_min, d] = boost::math::tools::brent_find_minima(
            [&](double trial) { return coordinate == 0 ? fin_distance(trial, best_v) : fin_distance(best_u, trial); }, 0.0,
            1.0, kFinBrentBits, iterations);
        if (d < best.distance) {
          const double u_min = coordinate == 0 ? x_min : best_u, v_min = coordinate == 0 ? best_v : x_min;
          if (u_min == u_kept && v_min == v_kept) {
            best = kept;
          } else {
            KnownPoint fresh;
            best = FinDistance(surface, pose, *best_fin, u_min, v_min, fresh);
          }
          x = x_min;
        }
      }
      if (std::abs(best_u - u_before) + std::abs(best_v - v_before) < kFinSweepTolerance) break;
    }
  }

  StoreSurfaceDistance result{best.distance, best.p_A_store, best.p_A_surface, 0.0};
  const Vec3 gap_A = best.p_A_store - best.p_A_surface;
  const double gap = gap_A.norm();
  if (gap > 1e-300) {
    const Vec3 r_B = pose.R_AB.transpose() * (best.p_A_store - pose.p_AO_A);
    const Vec3 v_point_A = pose.v_AO_A + pose.R_AB * pose.w_AB_B.cross(r_B);
    result.rate_mps = (best.distance >= 0.0 ? 1.0 : -1.0) * gap_A.dot(v_point_A) / gap;
  }
  return result;
}

double StoreSurface::LowerBound(const Aabb& box_A, const StorePose& pose, StoreParts parts) const {
  double bound = std::numeric_limits<double>::infinity();
  for (const auto* spheres : {&spheres_, &fin_spheres_}) {
    // The slice spheres cover the body and the fin parts in each slice; the fins alone need theirs.
    if (parts == StoreParts::kFinsOnly && spheres == &spheres_) continue;
    for (const BoundingSphere& sphere : *spheres) {
      const Vec3 center_A = pose.p_AO_A + pose.R_AB * sphere.center_B;
      bound = std::min(bound, std::sqrt(box_A.SquaredDistanceTo(center_A)) - sphere.radius_m);
    }
  }
  return bound;
}

double StoreSurface::MaxPointSpeed(const StorePose& pose) const {
  double reach = 0.0;
  for (const auto* spheres : {&spheres_, &fin_spheres_}) {
    for (const BoundingSphere& sphere : *spheres) reach = std::max(reach, sphere.center_B.norm() + sphere.radius_m);
  }
  return pose.v_AO_A.norm() + pose.w_AB_B.norm() * reach;
}

}  // namespace storesep::clearance
