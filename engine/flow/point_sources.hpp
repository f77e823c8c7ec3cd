#pragma once
// Axial point sources of one body (report 4.1, eq 4-5; App. III eq III-16). Positions and
// velocities are in whatever Cartesian frame the caller names; in the engine that is the
// incompressible aircraft frame I (frames.md), so results are incompressible perturbations u'.
//
// Thread safety: immutable after construction; concurrent calls on one object are safe.

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

/// Point sources on one body axis, stored as structure-of-arrays for the batched kernel.
///
/// Source k sits at p_k = origin + stations(k) * axis and has strength Q_k (m^3/s per unit
/// free-stream speed, i.e. m^2). It induces, per unit free-stream speed,
///   v(p) = sum_k Q_k (p - p_k) / (4 pi |p - p_k|^3),
/// which is report eq 4-5 with Q*_k = Q_k / (4 pi l_R^2) and resolved into Cartesian components.
class PointSourceSet {
 public:
  /// Distance (m) added in quadrature to |p - p_k| so that a field point exactly on a source gets
  /// a finite (zero) velocity instead of 0/0. The relative change of the velocity at distance d is
  /// 1.5 (eps/d)^2: below 1e-8 at 1 cm, far below any modelling error, and field points of
  /// interest are never closer to a body axis than a fraction of the body radius.
  static constexpr double kDefaultRegularisationLength_m = 1e-6;

  PointSourceSet() = default;

  /// origin: position of station 0 (m); axis: direction of increasing station, normalised here
  /// (throws std::invalid_argument if zero); stations_m and strengths_m2 of equal size.
  PointSourceSet(const Vec3& origin, const Vec3& axis, Eigen::ArrayXd stations_m, Eigen::ArrayXd strengths_m2,
                 double regularisation_length_m = kDefaultRegularisationLength_m);

  /// Adds the induced perturbation velocity per unit free-stream speed (dimensionless) at each of
  /// the field points (m) into velocity. Both batches are in the same frame as origin and axis.
  /// Precondition: velocity.size() == points.size(). Does not allocate.
  void AddInducedVelocity(const Vec3Batch& points, Vec3Batch& velocity) const;

  /// Single-point convenience form of AddInducedVelocity (same units and frame).
  Vec3 InducedVelocity(const Vec3& point) const;

  /// Velocity potential per unit free-stream speed (m), phi = -sum Q_k / (4 pi |p - p_k|); its
  /// gradient is the induced velocity. Used by tests and diagnostics, not in the hot loop.
  double Potential(const Vec3& point) const;

  Eigen::Index size() const { return stations_m_.size(); }
  const Vec3& Origin() const { return origin_; }
  const Vec3& Axis() const { return axis_; }
  const Eigen::ArrayXd& Stations() const { return stations_m_; }
  const Eigen::ArrayXd& Strengths() const { return strengths_m2_; }
  double RegularisationLength() const { return regularisation_length_m_; }
  /// Sum of the strengths (m^2): 0 for a closed body, pi r_base^2 for an open base.
  double TotalStrength() const { return strengths_m2_.sum(); }

 private:
  Vec3 origin_ = Vec3::Zero();
  Vec3 axis_ = Vec3::UnitX();
  Eigen::ArrayXd stations_m_;
  Eigen::ArrayXd strengths_m2_;
  double regularisation_length_m_ = kDefaultRegularisationLength_m;
  // Source positions and Q_k / (4 pi), precomputed for the kernel.
  Eigen::ArrayXd px_, py_, pz_, q_over_4pi_;
};

}  // namespace storesep::flow
