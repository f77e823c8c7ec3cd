#include "engine/loads/elliptic_near_unit_modulus.hpp"

#include <boost/math/special_functions/ellint_rd.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

namespace storesep::loads {
namespace {

double ModulusSquared(double k_prime) { return (1.0 - k_prime) * (1.0 + k_prime); }

}  // namespace

double EllipticKFromComplement(double k_prime) {
  return boost::math::ellint_rf(0.0, k_prime * k_prime, 1.0);
}

double EllipticEFromComplement(double k_prime) {
  if (k_prime == 0.0) return 1.0;  // E(1) = 1; R_D(0, 0, 1) would diverge against k^2 = 1
  const double y = k_prime * k_prime;
  return boost::math::ellint_rf(0.0, y, 1.0) - ModulusSquared(k_prime) / 3.0 * boost::math::ellint_rd(0.0, y, 1.0);
}

double EllipticFFromComplement(double sin_phi, double cos_phi, double k_prime) {
  const double c2 = cos_phi * cos_phi;
  const double delta2 = c2 + k_prime * k_prime * sin_phi * sin_phi;
  return sin_phi * boost::math::ellint_rf(c2, delta2, 1.0);
}

double EllipticEIncompleteFromComplement(double sin_phi, double cos_phi, double k_prime) {
  const double c2 = cos_phi * cos_phi;
  const double delta2 = c2 + k_prime * k_prime * sin_phi * sin_phi;
  return sin_phi * boost::math::ellint_rf(c2, delta2, 1.0) -
         ModulusSquared(k_prime) / 3.0 * sin_phi * sin_phi * sin_phi * boost::math::ellint_rd(c2, delta2, 1.0);
}

double KTimesJacobiZetaFromComplement(double sin_phi, double cos_phi, double k_prime) {
  return EllipticKFromComplement(k_prime) * EllipticEIncompleteFromComplement(sin_phi, cos_phi, k_prime) -
         EllipticEFromComplement(k_prime) * EllipticFFromComplement(sin_phi, cos_phi, k_prime);
}

}  // namespace storesep::loads
