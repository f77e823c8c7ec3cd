#pragma once
// Many wing and pylon source strips (source_strip.hpp, report 4.2.3) evaluated in bulk: the exact
// sheet near each strip and its Gauss point-source rule (source_strip_far_field.hpp) beyond an
// acceptance radius chosen from a rigorous error bound. Positions and velocities are in the
// incompressible aircraft frame I (frames.md; metres, m/s or per unit free-stream speed alike).
//
// Thread safety: immutable after construction; AddVelocity is const, allocation-free and safe to
// call concurrently.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/flow/source_strip.hpp"

namespace storesep::flow {

struct SourceStripFieldOptions {
  /// Bound on |v_rule - v| / |v| for each strip and field point where a far-field rule replaces
  /// the exact sheet (FarFieldRuleRelativeErrorBound, rigorous). 0: the exact sheet everywhere.
  /// Summed over strips the error is at most this times sum_k |v_k| (the strips' velocities
  /// without their cancellation); measured errors are 1e-1 of the bound and below
  /// (tests/flow/source_strip_far_field_test.cpp). 1e-5 keeps the finned reference trajectory's
  /// integrator on the same steps as the exact sheets (1e-4 adds ~3 % steps: the field changes
  /// by up to the bound where a point crosses an acceptance radius, which step control at
  /// rtol 1e-8 notices).
  double far_field_relative_tolerance = 1e-5;
  /// Gauss points per direction of the most accurate far-field rule (1 to 8). Rules with
  /// 1 .. n points per direction are all kept; each field point uses, per strip, the cheapest
  /// whose acceptance radius it clears, so its velocity does not depend on the rest of its batch.
  int far_field_points_per_direction = 4;
  bool operator==(const SourceStripFieldOptions&) const = default;
};

class SourceStripField {
 public:
  SourceStripField() = default;
  /// Copies the strips' geometry and strengths into the kernels' layout; builds each strip's rules
  /// and their acceptance radii a_k / t_max (FarFieldAcceptanceRatio of each rule's own bound).
  /// Throws std::invalid_argument for a negative tolerance, fewer than 1 point per direction or
  /// (with a tolerance > 0) a strip that is not a convex quadrilateral.
  explicit SourceStripField(std::span<const SourceStrip> strips, const SourceStripFieldOptions& options = {});

  /// Adds to v_I the velocity of every strip at every point p_I: a far-field rule where
  /// |p - c_k| > AcceptanceRadius(k) (of the rule used), the exact sheet (CalcSourceStripVelocity,
  /// to roundoff) elsewhere. Throws std::invalid_argument unless v_I.size() == p_I.size().
  /// Allocation-free.
  void AddVelocity(const Vec3Batch& p_I, Vec3Batch& v_I) const;
  /// The same (and the same size check) with the exact sheet at every point: the reference the
  /// far-field path is checked against.
  void AddExactVelocity(const Vec3Batch& p_I, Vec3Batch& v_I) const;

  Eigen::Index size() const { return static_cast<Eigen::Index>(kernels_.size()); }
  bool empty() const { return kernels_.empty(); }
  const SourceStripFieldOptions& Options() const { return options_; }
  /// Strip k's rule centre c_k (m) and the distance from it beyond which its most accurate
  /// far-field rule is used (m; +infinity when the tolerance is 0).
  Vec3 Center(Eigen::Index k) const;
  double AcceptanceRadius(Eigen::Index k) const;

 private:
  static constexpr int kMaxLevels = 8;
  // One strip as its kernels need it, all derived once here (none of it depends on the field point).
  struct StripKernel {
    double qx[4], qy[4], qz[4];           // vertices (m)
    double ox[4], oy[4], oz[4];           // in-plane outward unit normals of edges k -> k+1
    double length[4];                     // edge lengths (m)
    double nx, ny, nz;                    // unit normal; the boundary runs counter-clockwise about it
    double n1x, n1y, n1z, n2x, n2y, n2z;  // (q1 - q0) x (q2 - q0) and (q2 - q0) x (q3 - q0)
    double on_plane_height;               // |h| below this is on the sheet (principal value, m)
    double strength_over_4pi;             // sigma / (4 pi)
    double cx, cy, cz;                    // rule centre (m)
    int levels;                           // far-field rules, cheapest first (0: exact everywhere)
    double acceptance_squared[kMaxLevels];  // squared acceptance radius of each (m^2)
    Eigen::Index rule_begin[kMaxLevels], rule_end[kMaxLevels];  // its Gauss points in rule_*_
  };
  template <bool kUseFarField>
  void Add(const Vec3Batch& p_I, Vec3Batch& v_I) const;

  SourceStripFieldOptions options_;
  std::vector<StripKernel> kernels_;
  // Every strip's Gauss points as one structure of arrays; q = sigma w / (4 pi) (m^3/s or m^2).
  Eigen::ArrayXd rule_x_, rule_y_, rule_z_, rule_q_;
};

}  // namespace storesep::flow
