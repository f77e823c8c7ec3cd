#pragma once
// Elliptic integrals parameterised by the complementary modulus k' = sqrt(1 - k^2), for the
// cruciform rolling loading of report App. I (eq I-43..I-49), whose modulus k1 = sin 2 gamma
// tends to 1 as the body vanishes. No vectors.
//
// Why not boost::math::ellint_1(k) directly: k1 = sqrt(1 - k'^2) rounds to exactly 1 once
// k' < 1.5e-8 (a/s < 1e-4), where K diverges, and 1 - k^2 sin^2 phi loses all digits near
// phi = pi/2 well before that. Carlson's symmetric forms (Boost.Math ellint_rf, ellint_rd) take
// 1 - k^2 sin^2 phi = cos^2 phi + k'^2 sin^2 phi, which is exact in floating point.
//
// Thread safety: pure functions.

namespace storesep::loads {

/// Complete integral of the first kind K(k), eq I-43, ~ ln(4/k') as k' -> 0. Requires
/// sqrt(DBL_MIN) ~ 1.5e-154 <= k' <= 1: below it k'^2 is subnormal and loses digits, and once it
/// underflows to 0 Boost's R_F throws std::domain_error (CruciformRollSpanLoading takes its k = 1
/// limit there instead).
double EllipticKFromComplement(double k_prime);

/// Complete integral of the second kind E(k) = E(pi/2, k), eq I-48. Requires 0 <= k' <= 1.
double EllipticEFromComplement(double k_prime);

/// Incomplete integral of the first kind F(phi, k), eq I-47, for 0 <= phi <= pi/2 given as its
/// sine and cosine (so that phi near pi/2 keeps its digits). Requires cos phi > 0 or k' > 0.
double EllipticFFromComplement(double sin_phi, double cos_phi, double k_prime);

/// Incomplete integral of the second kind E(phi, k), eq I-49, arguments as above.
double EllipticEIncompleteFromComplement(double sin_phi, double cos_phi, double k_prime);

/// K(k) Z(phi, k) = K(k) E(phi, k) - E(k) F(phi, k) (Jacobi zeta times K, eq I-46). As k -> 1,
/// Z(phi, k) -> sin phi stays finite but K does not, so the product grows without bound:
///   K Z = sin phi ln(4/k') - artanh(sin phi) + o(1)  (k' -> 0 at fixed phi < pi/2)
/// (3.8 at phi = 1 rad, k' = 1e-2; 15.4 at k' = 1e-8; 298 at k' = 1.5e-154). What stays finite
/// is K sin phi - K Z -> artanh(sin phi), the difference the second term of eq I-38 tends to in
/// CruciformRollSpanLoading (forming it costs about log10(K) digits). Same range of k' as
/// EllipticKFromComplement.
double KTimesJacobiZetaFromComplement(double sin_phi, double cos_phi, double k_prime);

}  // namespace storesep::loads
