#include "engine/dynamics/gravity.hpp"

#include <cmath>

namespace storesep::dynamics {

Vec3 CalcGravityInAircraftFrame(double alpha_f_rad, double gamma_f_rad, double g_mps2) {
  const double theta_f = alpha_f_rad + gamma_f_rad;
  return {-g_mps2 * std::sin(theta_f), 0.0, g_mps2 * std::cos(theta_f)};
}

Vec3 CalcGravityInBodyFrame(const Mat3& R_AB, const Vec3& g_A) { return R_AB.transpose() * g_A; }

BodyLoads CalcGravityLoads(const MassProperties& mass, const Vec3& g_B) {
  const Vec3 weight_B = mass.mass() * g_B;
  return {weight_B, mass.p_OC_B().cross(weight_B)};
}

}  // namespace storesep::dynamics
