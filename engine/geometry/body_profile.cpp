#include "engine/geometry/body_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <boost/math/quadrature/gauss.hpp>

namespace storesep::geometry {
namespace {

using Shape = ProfileSegment::Shape;

double PolynomialValue(const std::vector<double>& c, double t) {
  double value = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) value = value * t + *it;
  return value;
}

double PolynomialDerivative(const std::vector<double>& c, double t) {
  double value = 0.0;
  for (std::size_t i = c.size(); i-- > 1;) value = value * t + static_cast<double>(i) * c[i];
  return value;
}

double SegmentStartRadius(const ProfileSegment& seg) {
  return seg.shape == Shape::kPolynomial ? (seg.coefficients.empty() ? 0.0 : seg.coefficients[0])
                                         : seg.radius_start_m;
}

double SegmentEndRadius(const ProfileSegment& seg) {
  return seg.shape == Shape::kPolynomial ? PolynomialValue(seg.coefficients, seg.length_m)
                                         : seg.radius_end_m;
}


}  // namespace

std::vector<ProfileIssue> CheckBodyProfileSpec(const BodyProfileSpec& spec, double metres_per_display_unit,
                                               const std::string& display_unit) {
  const auto Metres = [&](double value_m) {
    std::ostringstream out;
    out.precision(6);
    out << value_m / metres_per_display_unit << " " << display_unit;
    return out.str();
  };
  std::vector<ProfileIssue> issues;
  double scale = 0.0;
  for (const auto& seg : spec.segments) scale = std::max({scale, std::abs(SegmentStartRadius(seg)), std::abs(SegmentEndRadius(seg))});
  for (double r : spec.table_r_m) scale = std::max(scale, std::abs(r));
  const double tolerance = 1e-6 * std::max(scale, 1e-3);

  if (!spec.segments.empty()) {
    double previous_end = 0.0;
    for (std::size_t i = 0; i < spec.segments.size(); ++i) {
      const auto& seg = spec.segments[i];
      const std::string where = "segments/" + std::to_string(i);
      if (!(seg.length_m > 0.0)) {
        issues.push_back({where + "/length", "must be > 0"});
        continue;
      }
      if (seg.shape == Shape::kPolynomial && seg.coefficients.empty()) {
        issues.push_back({where + "/coefficients", "must have at least one coefficient"});
        continue;
      }
      const double r0 = SegmentStartRadius(seg);
      const double r1 = SegmentEndRadius(seg);
      if (seg.shape != Shape::kPolynomial && (r0 < 0.0 || r1 < 0.0)) {
        issues.push_back({where, "radii must be >= 0"});
        continue;
      }
      if (seg.shape == Shape::kPolynomial) {
        constexpr int kSamples = 64;
        for (int k = 0; k <= kSamples; ++k) {
          const double t = seg.length_m * k / kSamples;
          if (PolynomialValue(seg.coefficients, t) < -tolerance) {
            issues.push_back({where, "radius becomes negative at " + Metres(t) + " from the segment start"});
            break;
          }
        }
      }
      if (seg.shape == Shape::kTangentOgive && std::abs(r1 - r0) > seg.length_m * (1.0 + 1e-12)) {
        issues.push_back({where, "a tangent ogive needs length >= |radius change| (got length " + Metres(seg.length_m) +
                                     ", radius change " + Metres(std::abs(r1 - r0)) + ")"});
      }
      if (std::abs(r0 - previous_end) > tolerance) {
        issues.push_back({where, i == 0 ? "the first segment must start at radius 0 (a pointed nose), not " + Metres(r0)
                                        : "starts at radius " + Metres(r0) + " but the previous segment ends at " +
                                              Metres(previous_end)});
      }
      previous_end = r1;
    }
    if (spec.base == BaseKind::kClosed && std::abs(previous_end) > tolerance) {
      issues.push_back({"base", "a closed body must end at radius 0, but the last segment ends at " + Metres(previous_end)});
    }
    if (spec.base == BaseKind::kOpen && !(previous_end > tolerance)) {
      issues.push_back({"base", "an open base needs a radius > 0 at the tail"});
    }
    return issues;
  }

  const auto& s = spec.table_s_m;
  const auto& r = spec.table_r_m;
  if (s.size() != r.size()) {
    issues.push_back({"table", "s and r must have the same length"});
    return issues;
  }
  if (s.size() < 2) {
    issues.push_back({"table", "needs segments or at least two ordinates"});
    return issues;
  }
  if (s.front() != 0.0) issues.push_back({"table/s/0", "must be 0 (the body nose)"});
  if (std::abs(r.front()) > tolerance) issues.push_back({"table/r/0", "must be 0 (a pointed nose)"});
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!(s[i] > s[i - 1])) issues.push_back({"table/s/" + std::to_string(i), "must be strictly increasing"});
  }
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] < 0.0) issues.push_back({"table/r/" + std::to_string(i), "must be >= 0"});
  }
  if (spec.base == BaseKind::kClosed && std::abs(r.back()) > tolerance) {
    issues.push_back({"base", "a closed body must end at radius 0, but the table ends at " + Metres(r.back())});
  }
  if (spec.base == BaseKind::kOpen && !(r.back() > tolerance)) {
    issues.push_back({"base", "an open base needs a radius > 0 at the tail"});
  }
  return issues;
}

BodyProfile::BodyProfile(BodyProfileSpec spec) : spec_(std::move(spec)) {
  if (const auto issues = CheckBodyProfileSpec(spec_); !issues.empty()) {
    throw std::invalid_argument("invalid body profile: " + issues.front().where + ": " + issues.front().rule);
  }
  double s = 0.0;
  if (!spec_.segments.empty()) {
    for (const auto& seg : spec_.segments) {
      pieces_.push_back({s, s + seg.length_m, &seg, SegmentStartRadius(seg), SegmentEndRadius(seg)});
      s += seg.length_m;
    }
  } else {
    for (std::size_t i = 1; i < spec_.table_s_m.size(); ++i) {
      pieces_.push_back({spec_.table_s_m[i - 1], spec_.table_s_m[i], nullptr, spec_.table_r_m[i - 1], spec_.table_r_m[i]});
    }
    s = spec_.table_s_m.back();
  }
  length_m_ = s;

  // The maximum of a segment lies at an end except for polynomials; sample those finely.
  for (const auto& piece : pieces_) {
    const bool interior_extrema = piece.segment && piece.segment->shape == Shape::kPolynomial;
    const int samples = interior_extrema ? 512 : 1;
    for (int k = 0; k <= samples; ++k) {
      const double t = (piece.s_end_m - piece.s_start_m) * k / samples;
      const double r = PieceRadius(piece, t);
      if (r > max_radius_m_ * (1.0 + 1e-12)) {
        max_radius_m_ = r;
        max_radius_station_m_ = piece.s_start_m + t;
      }
    }
  }
}

const BodyProfile::Piece& BodyProfile::PieceAt(double s_m) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s_m,
                             [](double s, const Piece& piece) { return s < piece.s_end_m; });
  return it == pieces_.end() ? pieces_.back() : *it;
}

double BodyProfile::PieceRadius(const Piece& piece, double t) {
  const double length = piece.s_end_m - piece.s_start_m;
  if (!piece.segment) return piece.r_start_m + (piece.r_end_m - piece.r_start_m) * t / length;
  const ProfileSegment& seg = *piece.segment;
  const double r0 = piece.r_start_m;
  const double r1 = piece.r_end_m;
  switch (seg.shape) {
    case Shape::kPolynomial:
      return PolynomialValue(seg.coefficients, t);
    case Shape::kConical:
      return r0 + (r1 - r0) * t / length;
    case Shape::kParabolic: {
      // Zero slope at the larger-radius end so the arc joins a cylinder smoothly.
      if (r1 >= r0) return r1 - (r1 - r0) * (1.0 - t / length) * (1.0 - t / length);
      return r0 - (r0 - r1) * (t / length) * (t / length);
    }
    case Shape::kTangentOgive: {
      const double rise = std::abs(r1 - r0);
      if (rise == 0.0) return r0;
      const double arc_radius = (rise * rise + length * length) / (2.0 * rise);
      const double u = r1 >= r0 ? length - t : t;  // distance from the tangent end
      return std::max(r0, r1) - (arc_radius - std::sqrt(std::max(arc_radius * arc_radius - u * u, 0.0)));
    }
  }
  return 0.0;
}

double BodyProfile::PieceSlope(const Piece& piece, double t) {
  const double length = piece.s_end_m - piece.s_start_m;
  if (!piece.segment) return (piece.r_end_m - piece.r_start_m) / length;
  const ProfileSegment& seg = *piece.segment;
  const double r0 = piece.r_start_m;
  const double r1 = piece.r_end_m;
  switch (seg.shape) {
    case Shape::kPolynomial:
      return PolynomialDerivative(seg.coefficients, t);
    case Shape::kConical:
      return (r1 - r0) / length;
    case Shape::kParabolic:
      if (r1 >= r0) return 2.0 * (r1 - r0) * (1.0 - t / length) / length;
      return -2.0 * (r0 - r1) * t / (length * length);
    case Shape::kTangentOgive: {
      const double rise = std::abs(r1 - r0);
      if (rise == 0.0) return 0.0;
      const double arc_radius = (rise * rise + length * length) / (2.0 * rise);
      const double u = r1 >= r0 ? length - t : t;
      const double slope_magnitude = u / std::sqrt(arc_radius * arc_radius - u * u);
      return r1 >= r0 ? slope_magnitude : -slope_magnitude;
    }
  }
  return 0.0;
}

double BodyProfile::Radius(double s_m) const {
  if (s_m < 0.0 || s_m > length_m_) return 0.0;
  const Piece& piece = PieceAt(s_m);
  return std::max(PieceRadius(piece, s_m - piece.s_start_m), 0.0);
}

double BodyProfile::Slope(double s_m) const {
  if (s_m < 0.0 || s_m > length_m_) return 0.0;
  const Piece& piece = PieceAt(s_m);
  return PieceSlope(piece, s_m - piece.s_start_m);
}

std::vector<double> BodyProfile::Joints() const {
  std::vector<double> joints;
  for (std::size_t i = 1; i < pieces_.size(); ++i) joints.push_back(pieces_[i].s_start_m);
  return joints;
}

double BodyProfile::Volume() const {
  double volume = 0.0;
  for (const auto& piece : pieces_) {
    const auto area = [&](double s) {
      const double r = PieceRadius(piece, s - piece.s_start_m);
      return std::numbers::pi * r * r;
    };
    volume += boost::math::quadrature::gauss<double, 20>::integrate(area, piece.s_start_m, piece.s_end_m);
  }
  return volume;
}

}  // namespace storesep::geometry
