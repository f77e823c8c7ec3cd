#pragma once
// Frames: as engine/dynamics/state_derivative.hpp (A for positions, velocities; B for rates).
// Test-only helpers: Boost.Odeint dopri5 with dense output over StateArray, and conserved
// quantities computed about the mass center (independently of the moment-center formulation).

#include <functional>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "engine/dynamics/rigid_body.hpp"
#include "engine/dynamics/state_derivative.hpp"

namespace storesep::dynamics::testing {

/// Integrates dx/dt = rhs(x, dxdt, t) with runge_kutta_dopri5 + dense output and returns the state
/// at each of `times` (times[0] is the initial time, x0 the state there).
template <class Rhs>
std::vector<StateArray> IntegrateDense(const Rhs& rhs, const StateArray& x0, const std::vector<double>& times,
                                       double abs_tol, double rel_tol, double first_step = 1e-3) {
  namespace odeint = boost::numeric::odeint;
  std::vector<StateArray> out;
  out.reserve(times.size());
  StateArray x = x0;
  auto stepper = odeint::make_dense_output(abs_tol, rel_tol, odeint::runge_kutta_dopri5<StateArray>());
  odeint::integrate_times(stepper, rhs, x, times.begin(), times.end(), first_step,
                          [&out](const StateArray& xi, double) { out.push_back(xi); });
  return out;
}

inline std::vector<double> Linspace(double t0, double t1, int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = t0 + (t1 - t0) * i / (n - 1);
  return t;
}

/// Position of the mass center C in A.
inline Vec3 MassCenterPosition(const MassProperties& mass, const RigidBodyState& s) {
  return s.p_AO_A + s.q_AB * mass.p_OC_B();
}

/// Velocity of the mass center C in A.
inline Vec3 MassCenterVelocity(const MassProperties& mass, const RigidBodyState& s) {
  return s.v_AO_A + s.q_AB * s.w_AB_B.cross(mass.p_OC_B());
}

/// Kinetic energy, J: (1/2) m |v_C|^2 + (1/2) w' J_C w (König).
inline double KineticEnergy(const MassProperties& mass, const RigidBodyState& s) {
  const Vec3 v_C = MassCenterVelocity(mass, s);
  return 0.5 * mass.mass() * v_C.squaredNorm() + 0.5 * s.w_AB_B.dot(mass.I_C_B() * s.w_AB_B);
}

/// Angular momentum about the origin of A, A axes, kg m^2/s: m p_C x v_C + R_AB J_C w.
inline Vec3 AngularMomentumAboutOriginA(const MassProperties& mass, const RigidBodyState& s) {
  return mass.mass() * MassCenterPosition(mass, s).cross(MassCenterVelocity(mass, s)) +
         s.q_AB * (mass.I_C_B() * s.w_AB_B);
}

/// A rotation used to give a principal-axis inertia products of inertia in B.
inline Mat3 TiltedAxes() {
  return Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
}

}  // namespace storesep::dynamics::testing
