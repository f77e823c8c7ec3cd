#include "engine/clearance/meridian.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/minima.hpp>

namespace storesep::clearance {
namespace {

struct SegmentHit {
  double distance_squared;
  double s;
  double r;
  double w;  // position along the segment, 0..1
};

SegmentHit ClosestOnSegment(double s0, double r0, double s1, double r1, double s, double rho) {
  const double ds = s1 - s0, dr = r1 - r0;
  const double length_squared = ds * ds + dr * dr;
  double w = length_squared > 0.0 ? ((s - s0) * ds + (rho - r0) * dr) / length_squared : 0.0;
  w = std::clamp(w, 0.0, 1.0);
  const double sc = s0 + w * ds, rc = r0 + w * dr;
  return {(s - sc) * (s - sc) + (rho - rc) * (rho - rc), sc, rc, w};
}

}  // namespace

Meridian::Meridian(const geometry::BodyProfileSpec& spec, double chord_tolerance_m, double max_spacing_m)
    : profile_(std::make_shared<const geometry::BodyProfile>(spec)), chord_tolerance_m_(chord_tolerance_m) {
  const geometry::BodyProfile& profile = *profile_;
  length_m_ = profile.Length();
  max_radius_m_ = profile.MaxRadius();
  std::vector<double> breaks{0.0};
  for (double joint : profile.Joints()) breaks.push_back(joint);
  breaks.push_back(length_m_);

  // Each piece between joints is smooth: bisect until the chord's midpoint and quarter points lie
  // within the tolerance of r(s). Radius() at a joint is the value of the piece starting there, so
  // sample a hair inside each piece.
  const auto radius_in = [&](double s, double lo, double hi) {
    const double inset = 1e-12 * std::max(1.0, length_m_);
    return profile.Radius(std::clamp(s, lo + inset, hi - inset));
  };
  s_.push_back(0.0);
  r_.push_back(profile.Radius(0.0));
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double lo = breaks[k], hi = breaks[k + 1];
    if (hi <= lo) continue;
    struct Interval {
      double a, b;
      int depth;
    };
    std::vector<Interval> stack{{lo, hi, 0}};
    std::vector<std::pair<double, char>> ends;  // interval end station, curved flag
    while (!stack.empty()) {
      const Interval it = stack.back();
      stack.pop_back();
      const double ra = radius_in(it.a, lo, hi), rb = radius_in(it.b, lo, hi);
      double deviation = 0.0;
      for (double w : {0.25, 0.5, 0.75}) {
        const double s = it.a + w * (it.b - it.a);
        deviation = std::max(deviation, std::abs(radius_in(s, lo, hi) - (ra + w * (rb - ra))));
      }
      const bool too_long = max_spacing_m > 0.0 && it.b - it.a > max_spacing_m;
      if ((deviation > chord_tolerance_m || too_long) && it.depth < 20) {
        const double mid = 0.5 * (it.a + it.b);
        stack.push_back({mid, it.b, it.depth + 1});  // popped second: keeps ends increasing
        stack.push_back({it.a, mid, it.depth + 1});
      } else {
        ends.push_back({it.b, static_cast<char>(deviation > 1e-14 * std::max(1.0, max_radius_m_))});
      }
    }
    for (const auto& [s, curved] : ends) {
      s_.push_back(s);
      r_.push_back(radius_in(s, lo, hi));
      curved_.push_back(curved);
    }
    // A radius jump at a joint appears as two stations at the same s (a flat face).
    if (k + 2 < breaks.size()) {
      const double r_next = profile.Radius(hi);
      if (std::abs(r_next - r_.back()) > 1e-12) {
        s_.push_back(hi);
        r_.push_back(r_next);
        curved_.push_back(0);
      }
    }
  }
}

bool Meridian::Contains(double s_m, double rho_m) const {
  if (s_m <= 0.0 || s_m >= length_m_) return false;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s_m);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - s_.begin()), 1, s_.size() - 1);
  const double w = s_[i] > s_[i - 1] ? (s_m - s_[i - 1]) / (s_[i] - s_[i - 1]) : 1.0;
  return rho_m < r_[i - 1] + w * (r_[i] - r_[i - 1]);
}

MeridianPoint Meridian::Closest(double s_m, double rho_m) const {
  const std::size_t n = s_.size();
  SegmentHit best{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  std::size_t best_interval = n;  // n: a disc, not a profile interval
  const auto consider_interval = [&](std::size_t i) {
    const SegmentHit hit = ClosestOnSegment(s_[i], r_[i], s_[i + 1], r_[i + 1], s_m, rho_m);
    if (hit.distance_squared < best.distance_squared) {
      best = hit;
      best_interval = i;
    }
  };
  // Nose and base discs (absent when the radius there is zero): exact, unlike curved chords.
  SegmentHit disc{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  if (r_.front() > 0.0) {
    const SegmentHit hit = ClosestOnSegment(0.0, 0.0, 0.0, r_.front(), s_m, rho_m);
    if (hit.distance_squared < disc.distance_squared) disc = hit;
  }
  if (r_.back() > 0.0) {
    const SegmentHit hit = ClosestOnSegment(length_m_, 0.0, length_m_, r_.back(), s_m, rho_m);
    if (hit.distance_squared < disc.distance_squared) disc = hit;
  }
  best = disc;
  // The profile is a graph over s, so an interval farther than the best in s alone cannot win:
  // start at the interval containing s and walk outwards while that bound allows.
  const auto it = std::upper_bound(s_.begin(), s_.end(), s_m);
  const std::size_t start = std::clamp<std::size_t>(static_cast<std::size_t>(it - s_.begin()), 1, n - 1) - 1;
  consider_interval(start);
  for (std::size_t i = start + 1; i + 1 < n; ++i) {
    const double gap = s_[i] - s_m;
    if (gap > 0.0 && gap * gap >= best.distance_squared) break;
    consider_interval(i);
  }
  for (std::size_t i = start; i-- > 0;) {
    const double gap = s_m - s_[i + 1];
    if (gap > 0.0 && gap * gap >= best.distance_squared) break;
    consider_interval(i);
  }

  double sc = best.s, rc = best.r;
  double distance = std::sqrt(best.distance_squared);
  if (best_interval < n && curved_[best_interval]) {
    // A chord of a curved piece is not on the surface (it cuts inside a convex profile), so the
    // answer comes from the profile itself: Brent's method over every interval whose chord is
    // within twice the chord tolerance of the best (the curve's nearest point lies in one of
    // them); projection steps would diverge once the point is farther than the radius of
    // curvature. The bracket's ends are profile points too, and the discs stay exact.
    const double reach = std::sqrt(best.distance_squared) + 2.0 * chord_tolerance_m_;
    const auto within_reach = [&](std::size_t i) {
      return ClosestOnSegment(s_[i], r_[i], s_[i + 1], r_[i + 1], s_m, rho_m).distance_squared <= reach * reach;
    };
    std::size_t first = best_interval, last = best_interval;
    while (first > 0 && within_reach(first - 1)) --first;
    while (last + 2 < n && within_reach(last + 1)) ++last;
    const double lo = s_[first], hi = s_[last + 1];
    const auto squared_distance_at = [&](double trial) {
      const double dr = profile_->Radius(trial) - rho_m, ds = trial - s_m;
      return ds * ds + dr * dr;
    };
    std::uintmax_t iterations = 60;
    auto [s, f] = boost::math::tools::brent_find_minima(squared_distance_at, lo, hi, 26, iterations);
    for (std::size_t end : {first, last + 1}) {
      if (const double f_end = (s_[end] - s_m) * (s_[end] - s_m) + (r_[end] - rho_m) * (r_[end] - rho_m); f_end < f) {
        s = s_[end];
        f = f_end;
      }
    }
    sc = s;
    rc = profile_->Radius(s);
    distance = std::sqrt(f);
    if (disc.distance_squared < f) {
      sc = disc.s;
      rc = disc.r;
      distance = std::sqrt(disc.distance_squared);
    }
  }
  return {Contains(s_m, rho_m) ? -distance : distance, sc, rc};
}

}  // namespace storesep::clearance
