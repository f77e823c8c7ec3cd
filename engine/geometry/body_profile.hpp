#pragma once
// Axisymmetric body shapes r(s), s the distance aft of the body's own nose (metres).
// Used for the fuselage, racks and stores (report 4.1, 4.3, 6.2).
//
// Thread safety: immutable after construction; concurrent reads are safe.

#include <string>
#include <vector>

namespace storesep::geometry {

/// How a body ends. An open base continues as the wake of the base (report 4.1: the source fit
/// treats it as a semi-infinite cylinder); a closed base has zero radius at the tail.
enum class BaseKind { kClosed, kOpen };

/// One segment of a segmented body profile (report 6.2: "a series of segmented polynomials").
struct ProfileSegment {
  enum class Shape {
    kPolynomial,    ///< r = sum_i coefficients[i] * t^i, t = distance from the segment start (m)
    kConical,       ///< straight line from radius_start_m to radius_end_m (cylinder if equal)
    kParabolic,     ///< parabolic arc with zero slope at the end of larger radius
    kTangentOgive,  ///< circular arc with zero slope at the end of larger radius
  };
  Shape shape = Shape::kConical;
  double length_m = 0.0;
  double radius_start_m = 0.0;       ///< ignored for kPolynomial (its coefficients[0])
  double radius_end_m = 0.0;         ///< ignored for kPolynomial
  std::vector<double> coefficients;  ///< kPolynomial only, SI: coefficients[i] in m^(1-i)
  bool operator==(const ProfileSegment&) const = default;
};

/// A body profile: either segments (joined end to start) or a table of ordinates
/// (piecewise linear), and the kind of base.
struct BodyProfileSpec {
  std::vector<ProfileSegment> segments;
  std::vector<double> table_s_m;  ///< strictly increasing, starting at 0 (used when segments is empty)
  std::vector<double> table_r_m;  ///< radius at each table_s_m, >= 0
  BaseKind base = BaseKind::kClosed;
  bool operator==(const BodyProfileSpec&) const = default;
};

/// Problems found in a spec, as plain sentences naming the segment or table entry; empty if valid.
/// Each entry has the form {relative JSON-style path, rule}, e.g. {"segments/2", "starts at radius 0.3 m
/// but the previous segment ends at 0.4 m"}.
struct ProfileIssue {
  std::string where;
  std::string rule;
};
/// `metres_per_display_unit` and `display_unit` choose how lengths appear in the rules (a config
/// file's own unit system, so that messages quote numbers as the user wrote them).
std::vector<ProfileIssue> CheckBodyProfileSpec(const BodyProfileSpec& spec, double metres_per_display_unit = 1.0,
                                               const std::string& display_unit = "m");

class BodyProfile {
 public:
  /// Precondition: CheckBodyProfileSpec(spec) is empty (throws std::invalid_argument otherwise).
  explicit BodyProfile(BodyProfileSpec spec);

  double Length() const { return length_m_; }
  BaseKind Base() const { return spec_.base; }
  /// Local radius r(s) (m); 0 outside [0, Length()].
  double Radius(double s_m) const;
  /// dr/ds; one-sided at segment joints (the value of the segment that starts at s).
  double Slope(double s_m) const;
  double MaxRadius() const { return max_radius_m_; }
  /// Station of the maximum radius (the first one if it is attained over an interval).
  double MaxRadiusStation() const { return max_radius_station_m_; }
  double BaseRadius() const { return Radius(length_m_); }
  /// Interior stations where the profile's slope may jump (segment joints or table ordinates),
  /// increasing; quadratures split there.
  std::vector<double> Joints() const;
  /// Enclosed volume (m^3), integrated exactly per segment by Gauss-Legendre quadrature.
  double Volume() const;
  const BodyProfileSpec& Spec() const { return spec_; }

 private:
  struct Piece {
    double s_start_m;
    double s_end_m;
    const ProfileSegment* segment;  // nullptr for a table interval
    double r_start_m;
    double r_end_m;
  };
  const Piece& PieceAt(double s_m) const;
  static double PieceRadius(const Piece& piece, double t_m);
  static double PieceSlope(const Piece& piece, double t_m);

  BodyProfileSpec spec_;
  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
  double max_radius_m_ = 0.0;
  double max_radius_station_m_ = 0.0;
};

}  // namespace storesep::geometry
