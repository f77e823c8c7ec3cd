#pragma once
// Frames: gravity in the aircraft frame A (ξ forward along the fuselage axis, η right, ζ down) and
// in the store body frame B; gravity loads about the store moment center O in B.
//
// A is fixed to the aircraft in steady rectilinear flight at fuselage angle of attack α_f and
// flight-path angle γ_f (> 0 climbing), so its pitch attitude above the horizon is θ_f = α_f + γ_f.
// All functions are pure.

#include "engine/common/units.hpp"
#include "engine/common/vector_types.hpp"
#include "engine/dynamics/rigid_body.hpp"

namespace storesep::dynamics {

/// g_A = g (-sin(α_f + γ_f), 0, cos(α_f + γ_f)), m/s^2: report eq 66 (verified: A is the local
/// horizontal frame pitched nose-up by θ_f = α_f + γ_f, so g_A = Ry(θ_f)' (0, 0, g)).
/// @param alpha_f_rad  fuselage angle of attack, rad (> 0 free stream from below)
/// @param gamma_f_rad  flight-path angle, rad (> 0 climbing)
/// @param g_mps2       magnitude of the gravitational acceleration, m/s^2
Vec3 CalcGravityInAircraftFrame(double alpha_f_rad, double gamma_f_rad,
                                double g_mps2 = units::kStandardGravity_mps2);

/// g_B = R_AB' g_A (report eq 67 prints [A], but [A] = R_AB maps body components to aircraft
/// components (eq 27), so its transpose [A]' is the one that resolves g_A in body axes).
Vec3 CalcGravityInBodyFrame(const Mat3& R_AB, const Vec3& g_A);

/// Weight acting at the mass center, reduced to O: force m g_B and moment p_OC_B x m g_B (report
/// eq 65 first terms and eq 71 second terms, verified: m (g_z ȳ - g_y z̄, g_x z̄ - g_z x̄, g_y x̄ - g_x ȳ)).
BodyLoads CalcGravityLoads(const MassProperties& mass, const Vec3& g_B);

}  // namespace storesep::dynamics
