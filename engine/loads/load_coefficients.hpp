#pragma once
// Store load coefficients in the store loads frame S (report fig 8: x_s aft from the nose, y_s
// right, z_s up), with the report's references S_R = pi a_max^2 and l_R = 2 a_max (eq 70, 72).

namespace storesep::loads {

/// C_N > 0 up, C_Y > 0 right, C_m > 0 nose up, C_n > 0 nose right, C_l > 0 right wing down;
/// moments about the store moment center.
struct LoadCoefficients {
  double normal = 0.0;  ///< C_N
  double side = 0.0;    ///< C_Y
  double pitch = 0.0;   ///< C_m
  double yaw = 0.0;     ///< C_n
  double roll = 0.0;    ///< C_l

  LoadCoefficients& operator+=(const LoadCoefficients& other) {
    normal += other.normal;
    side += other.side;
    pitch += other.pitch;
    yaw += other.yaw;
    roll += other.roll;
    return *this;
  }
  friend LoadCoefficients operator+(LoadCoefficients a, const LoadCoefficients& b) { return a += b; }
};

/// The report's reference quantities for one store.
struct ReferenceGeometry {
  double area_m2 = 0.0;           ///< S_R = pi a_max^2
  double length_m = 0.0;          ///< l_R = 2 a_max
  double moment_center_m = 0.0;   ///< x_s,m: moment center aft of the nose
};

}  // namespace storesep::loads
