#pragma once
// Prandtl-Glauert (Goethert) transformation between the aircraft frame A and the incompressible
// (stretched) aircraft frame I (frames.md), report section 3, eq 1-3 and eq 36.
//
// Why these factors. Linearised subsonic flow obeys beta^2 phi_xx + phi_yy + phi_zz = 0. With
// x' = x / beta (eq 1), y' = y, z' = z this becomes Laplace's equation, so phi(x,y,z) =
// C phi'(x/beta, y, z). The body keeps its radii and becomes 1/beta times longer, so its slopes
// become dR/dx' = beta dR/dx; linearised tangency phi_r = V dR/dx then fixes C = 1/beta. Hence
// u = phi_x = u'/beta^2, v = v'/beta, w = w'/beta (eq 2, 36) and, since an incidence is a slope,
// alpha' = beta alpha (eq 3).
//
// Where angles enter:
//  - Fuselage angle of attack in the Beskin cross flow (eq 39) and every slope in the wing-pylon
//    tangency condition (incidence, twist, camber): these are boundary-condition slopes in I, so
//    they take the factor beta (IncompressibleAngle; it is the small-angle form of the exact
//    stretch tan(alpha') = beta tan(alpha), IncompressibleSlopeAngle).
//  - Axes of racks and stores at incidence: their geometry is stretched, so an axis direction d_A
//    maps exactly to StretchDirection(d_A) (tan of the incidence times beta).
//  - The free stream seen by the store (eq 30-34) is NOT transformed: it is added in compressible
//    space after the perturbation has been transformed back with eq 36.
//
// Thread safety: a small immutable value; safe to share.

#include <cmath>
#include <stdexcept>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

/// The stretch of report eq 1 about the fuselage-nose origin of frame A (xi forward).
class MachStretch {
 public:
  /// mach: free-stream Mach number, 0 <= mach < 1 (throws std::invalid_argument otherwise).
  explicit MachStretch(double mach) : mach_(mach) {
    if (!(mach >= 0.0 && mach < 1.0)) throw std::invalid_argument("MachStretch: Mach number must be in [0, 1)");
    beta_ = std::sqrt(1.0 - mach * mach);
  }

  double Mach() const { return mach_; }
  /// beta = sqrt(1 - M^2) (report eq 1).
  double Beta() const { return beta_; }

  /// Report eq 1: p_I = (xi / beta, eta, zeta) for a point p_A in frame A (m).
  Vec3 ToIncompressible(const Vec3& p_A) const { return {p_A.x() / beta_, p_A.y(), p_A.z()}; }
  /// Inverse of ToIncompressible (m).
  Vec3 ToCompressible(const Vec3& p_I) const { return {p_I.x() * beta_, p_I.y(), p_I.z()}; }
  /// Report eq 1 applied to a batch of points (m); p_I is resized if needed.
  void ToIncompressible(const Vec3Batch& p_A, Vec3Batch& p_I) const {
    p_I.x = p_A.x / beta_;
    p_I.y = p_A.y;
    p_I.z = p_A.z;
  }

  /// Report eq 2 / 36: compressible perturbation velocity in A from the incompressible
  /// perturbation velocity in I (any unit, e.g. per unit free-stream speed).
  Vec3 PerturbationToCompressible(const Vec3& v_I) const {
    return {v_I.x() / (beta_ * beta_), v_I.y() / beta_, v_I.z() / beta_};
  }
  /// Report eq 36 applied in place to a batch of perturbation velocities (I in, A out).
  void PerturbationToCompressibleInPlace(Vec3Batch& v) const {
    v.x /= beta_ * beta_;
    v.y /= beta_;
    v.z /= beta_;
  }

  /// Report eq 3: alpha' = beta alpha (rad), the linearised form used by the report.
  double IncompressibleAngle(double alpha_rad) const { return beta_ * alpha_rad; }
  /// The exact stretch of a slope angle, tan(alpha') = beta tan(alpha) (rad), |alpha| < pi/2.
  double IncompressibleSlopeAngle(double alpha_rad) const { return std::atan(beta_ * std::tan(alpha_rad)); }
  /// Direction d_A (any length) mapped through the stretch and normalised: the axis of a
  /// stretched body whose physical axis is d_A. Precondition: d_A nonzero.
  Vec3 StretchDirection(const Vec3& d_A) const { return ToIncompressible(d_A).normalized(); }

 private:
  double mach_ = 0.0;
  double beta_ = 1.0;
};

}  // namespace storesep::flow
