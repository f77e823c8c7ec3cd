#include "engine/clearance/clearance_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <boost/container/small_vector.hpp>
#include <boost/math/tools/minima.hpp>

namespace storesep::clearance {
namespace {

constexpr int kTimeBrentBits = 30;
constexpr std::uintmax_t kTimeBrentIterations = 60;
constexpr int kContactBisections = 50;
// A carried bound starts from an evaluated distance less this: the evaluation is exact to about
// 1e-7 m (its Brent tolerances), and the slack also covers the pose at a step's start differing
// in rounding from the previous step's end and a near tie between two local minima along the
// store (the distance search refines around one of them), so that a skipped evaluation could
// never have recorded a new minimum.
constexpr double kCarriedBoundSlack_m = 1e-3;

double BoundFromEvaluated(double distance_m) { return distance_m - kCarriedBoundSlack_m - 1e-9 * std::abs(distance_m); }

}  // namespace

ClearanceTracker::ClearanceTracker(const AirframeClearanceModel& model, const ClearanceOptions& options,
                                   const Vec3& p_AO_carriage_A, const Vec3& ejector_direction_A)
    : model_(model),
      options_(options),
      p_AO_carriage_A_(p_AO_carriage_A),
      ejector_direction_A_(ejector_direction_A.normalized()),
      minima_(model.Components().size()),
      last_(model.Components().size()),
      last_fins_(model.Components().size()),
      bounds_(model.Components().size()),
      bounds_fins_(model.Components().size()) {}

bool ClearanceTracker::IsCarrying(std::size_t component) const {
  const auto& carrying = model_.CarryingComponents();
  return std::find(carrying.begin(), carrying.end(), component) != carrying.end();
}

void ClearanceTracker::LatchTravel(std::size_t component, double t_s) {
  if (options_.stroke_exclusion.rule == StrokeExclusion::Rule::kTravel && IsCarrying(component)) {
    travel_reached_s_ = std::min(travel_reached_s_, t_s);
  }
}

bool ClearanceTracker::Counts(std::size_t component, double t_s, const StorePose& pose) const {
  if (!IsCarrying(component)) return true;
  switch (options_.stroke_exclusion.rule) {
    case StrokeExclusion::Rule::kNone: return true;
    case StrokeExclusion::Rule::kUntilEndOfStroke: return t_s >= stroke_end_s_;
    case StrokeExclusion::Rule::kTravel:
      return t_s >= travel_reached_s_ ||
             (pose.p_AO_A - p_AO_carriage_A_).dot(ejector_direction_A_) >= options_.stroke_exclusion.travel_m;
  }
  return true;
}

StoreSurfaceDistance ClearanceTracker::Distance(std::size_t component, const StorePose& pose, StoreParts parts) const {
  ++evaluations_;
  return model_.Store().DistanceTo(*model_.Components()[component].surface, pose, parts);
}

void ClearanceTracker::Offer(std::size_t component, double t_s, const StoreSurfaceDistance& d) {
  ComponentMinimum& m = minima_[component];
  m.evaluated = true;
  if (d.signed_distance_m < m.distance_m) m = {true, d.signed_distance_m, t_s, d.p_A_on_store, d.p_A_on_surface};
}

std::optional<Contact> ClearanceTracker::Start(double t_s, const StorePose& pose) {
  std::optional<Contact> contact;
  for (std::size_t c = 0; c < minima_.size(); ++c) {
    last_[c].valid = false;
    last_fins_[c].valid = false;
    bounds_[c] = {};
    bounds_fins_[c] = {};
    if (!Counts(c, t_s, pose)) {
      if (model_.Store().Fins().empty()) continue;
      const StoreSurfaceDistance fins = Distance(c, pose, StoreParts::kFinsOnly);
      last_fins_[c] = {true, t_s, fins.signed_distance_m, fins.rate_mps};
      const double bound = BoundFromEvaluated(fins.signed_distance_m);
      bounds_fins_[c] = {t_s, t_s, 0.0, bound, bound};
      if (fins.signed_distance_m <= options_.contact_margin_m) {
        Offer(c, t_s, fins);
        if (!contact) contact = Contact{c, t_s, fins.p_A_on_store};
      }
      continue;
    }
    LatchTravel(c, t_s);
    const StoreSurfaceDistance d = Distance(c, pose);
    Offer(c, t_s, d);
    last_[c] = {true, t_s, d.signed_distance_m, d.rate_mps};
    const double bound = BoundFromEvaluated(d.signed_distance_m);
    bounds_[c] = {t_s, t_s, 0.0, bound, bound};
    if (d.signed_distance_m <= options_.contact_margin_m && !contact) contact = Contact{c, t_s, d.p_A_on_store};
  }
  return contact;
}

std::optional<Contact> ClearanceTracker::Step(double t0_s, double t1_s, const PoseAt& pose_at) {
  const StorePose pose0 = pose_at(t0_s), pose1 = pose_at(t1_s);
  // No store point moves farther than this during the step: the faster end's speed bound, with a
  // quarter more for the change of speed inside an accepted step.
  const double travel_bound_m =
      1.25 * std::max(model_.Store().MaxPointSpeed(pose0), model_.Store().MaxPointSpeed(pose1)) * (t1_s - t0_s);
  std::optional<Contact> earliest;
  // Distances found in this step count only up to a contact inside it: held until the step is done.
  FoundInStep found;
  const auto& components = model_.Components();
  const double margin = options_.contact_margin_m;
  for (std::size_t c = 0; c < components.size(); ++c) {
    const bool counts_at_end = Counts(c, t1_s, pose1);
    // Where the component starts to count, if inside the step (the stroke exclusion ending there):
    // the distance at that moment belongs to the trajectory and may be its minimum.
    double t_start = t0_s;
    if (!counts_at_end) {
      t_start = t1_s;
    } else if (!Counts(c, t0_s, pose0)) {
      double lo = t0_s, hi = t1_s;
      for (int i = 0; i < kContactBisections && hi - lo > 1e-14; ++i) {
        const double mid = 0.5 * (lo + hi);
        (Counts(c, mid, pose_at(mid)) ? hi : lo) = mid;
      }
      t_start = hi;
    }
    if (t_start > t0_s) {
      // Excluded for [t0_s, t_start]: only a fin strike counts there, never a minimum of the miss
      // distance unless it is a contact.
      std::optional<Contact> strike;
      if (model_.Store().Fins().empty()) {
        last_fins_[c].valid = false;
        bounds_fins_[c] = {};
      } else {
        strike = ScanInterval(c, t0_s, t_start, pose_at, pose_at(t_start), travel_bound_m, StoreParts::kFinsOnly, margin,
                              last_fins_[c], bounds_fins_[c], nullptr);
      }
      if (strike) {
        found.push_back({c, strike->t_s, Distance(c, pose_at(strike->t_s), StoreParts::kFinsOnly)});
        if (!earliest || strike->t_s < earliest->t_s) earliest = strike;
      }
    }
    if (!counts_at_end) {
      last_[c].valid = false;
      bounds_[c] = {};
      continue;
    }
    LatchTravel(c, t_start);
    // A component that no store point can reach within the step closer than its recorded
    // minimum or the contact margin needs no exact distance this step.
    const std::optional<Contact> contact =
        ScanInterval(c, t_start, t1_s, pose_at, pose1, travel_bound_m, StoreParts::kBodyAndFins,
                     std::max(minima_[c].distance_m, margin), last_[c], bounds_[c], &found);
    if (contact && (!earliest || contact->t_s < earliest->t_s)) earliest = contact;
  }
  const double t_last = earliest ? earliest->t_s : t1_s;
  for (const Found& f : found) {
    if (f.t_s <= t_last) Offer(f.component, f.t_s, f.distance);
  }
  if (earliest) {
    // The trajectory ends at the contact: every counting component's distance there is its last.
    const StorePose pose_contact = pose_at(t_last);
    for (std::size_t c = 0; c < components.size(); ++c) {
      if (Counts(c, t_last, pose_contact)) Offer(c, t_last, Distance(c, pose_contact));
    }
  }
  return earliest;
}

std::optional<Contact> ClearanceTracker::ScanInterval(std::size_t component, double t0_s, double t1_s,
                                                      const PoseAt& pose_at, const StorePose& pose1,
                                                      double travel_bound_m, StoreParts parts, double skip_above_m,
                                                      LastEvaluation& last, CarriedBound& bound, FoundInStep* found) {
  LastEvaluation previous = last;
  last.valid = false;
  const double margin = options_.contact_margin_m;
  const bool same_start = previous.valid && previous.t_s == t0_s;
  const bool closing = same_start && previous.rate_mps < 0.0;
  // Its lower bound at the interval's end from the bounding spheres and the component's box; the
  // carried one at its start.
  const double box_bound = model_.Store().LowerBound(model_.Components()[component].surface->Bounds(), pose1, parts);
  const double carried = bound.t1_s == t0_s ? bound.at_end_m : -std::numeric_limits<double>::infinity();
  bound = {t0_s, t1_s, travel_bound_m, carried, std::max(box_bound, carried - travel_bound_m)};
  if (!closing && box_bound - travel_bound_m > skip_above_m) return std::nullopt;
  // Closing or not, a component the bounds keep above the minimum and the margin throughout the
  // interval cannot record anything in it.
  if (bound.Throughout() > skip_above_m) return std::nullopt;

  const auto record = [&](double t_s, const StoreSurfaceDistance& d) {
    if (found) found->push_back({component, t_s, d});
  };
  const StoreSurfaceDistance d1 = Distance(component, pose1, parts);
  double t_low = t1_s, d_low = d1.signed_distance_m;
  record(t1_s, d1);
  bound.AddAtEnd(BoundFromEvaluated(d1.signed_distance_m));
  if (!same_start) {
    // Not evaluated at the start (skipped, or only counting from there): its rate there tells
    // whether the minimum may be inside.
    const StoreSurfaceDistance d0 = Distance(component, pose_at(t0_s), parts);
    record(t0_s, d0);
    previous = {true, t0_s, d0.signed_distance_m, d0.rate_mps};
    if (d0.signed_distance_m < d_low) {
      t_low = t0_s;
      d_low = d0.signed_distance_m;
    }
  }
  // Closing, then opening inside the interval: the minimum is interior. A fin watch (nothing
  // recorded) needs it only while no contact is known; a counting component's minimum is a result.
  if (previous.rate_mps < 0.0 && d1.rate_mps > 0.0 && t1_s > t0_s && (found || d_low > margin)) {
    // Brent's answer is its lowest trial (the later of equal ones): kept, not evaluated again.
    double t_kept = std::numeric_limits<double>::quiet_NaN();
    StoreSurfaceDistance kept{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero(), 0.0};
    const auto distance_at = [&](double t) {
      const StoreSurfaceDistance d = Distance(component, pose_at(t), parts);
      if (!(d.signed_distance_m > kept.signed_distance_m)) {
        kept = d;
        t_kept = t;
      }
      return d.signed_distance_m;
    };
    std::uintmax_t iterations = kTimeBrentIterations;
    const auto [t_min, d_min] =
        boost::math::tools::brent_find_minima(distance_at, t0_s, t1_s, kTimeBrentBits, iterations);
    if (d_min < d_low) {
      if (found) record(t_min, t_min == t_kept ? kept : Distance(component, pose_at(t_min), parts));
      t_low = t_min;
      d_low = d_min;
    }
  }
  last = {true, t1_s, d1.signed_distance_m, d1.rate_mps};
  if (d_low > margin) return std::nullopt;
  return LocateContact(component, t0_s, t_low, pose_at, parts);
}

std::optional<Contact> ClearanceTracker::LocateContact(std::size_t component, double t0_s, double t_hit_s,
                                                       const PoseAt& pose_at, StoreParts parts) const {
  const double margin = options_.contact_margin_m;
  // Already within the margin where it starts to count: the contact is there.
  const StoreSurfaceDistance d0 = Distance(component, pose_at(t0_s), parts);
  if (d0.signed_distance_m <= margin) return Contact{component, t0_s, d0.p_A_on_store};
  double lo = t0_s, hi = t_hit_s;
  std::optional<StoreSurfaceDistance> at_hi;  // the last trial that moved hi, if any
  for (int i = 0; i < kContactBisections && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    const StoreSurfaceDistance d = Distance(component, pose_at(mid), parts);
    if (d.signed_distance_m > margin) {
      lo = mid;
    } else {
      hi = mid;
      at_hi = d;
    }
  }
  return Contact{component, hi, (at_hi ? *at_hi : Distance(component, pose_at(hi), parts)).p_A_on_store};
}

ClearanceSample ClearanceTracker::Sample(double t_s, const StorePose& pose) {
  const auto& components = model_.Components();
  boost::container::small_vector<std::pair<double, std::size_t>, 16> order;
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (!Counts(c, t_s, pose)) continue;
    double bound = model_.Store().LowerBound(components[c].surface->Bounds(), pose);
    // Inside the last step the carried bound holds too.
    if (bounds_[c].Holds(t_s)) bound = std::max(bound, bounds_[c].Throughout());
    order.push_back({bound, c});
  }
  std::sort(order.begin(), order.end());
  ClearanceSample sample;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [bound, c] : order) {
    if (bound >= best) break;
    const double d = Distance(c, pose).signed_distance_m;
    if (bounds_[c].Holds(t_s)) bounds_[c].AddWithin(BoundFromEvaluated(d));
    if (d < best) {
      best = d;
      sample = {d, static_cast<int>(c)};
    }
  }
  return sample;
}

int ClearanceTracker::OverallMinimum() const {
  int best = -1;
  for (std::size_t c = 0; c < minima_.size(); ++c) {
    if (minima_[c].evaluated && (best < 0 || minima_[c].distance_m < minima_[best].distance_m)) best = static_cast<int>(c);
  }
  return best;
}

}  // namespace storesep::clearance
