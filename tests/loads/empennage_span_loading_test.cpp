// Slender-body span loadings of report App. I (eq I-14, I-29, I-38, I-50, I-51) against the
// independent conformal-map solution, the printed closed forms evaluated with Boost.Math's
// ellint_1 / jacobi_zeta, and their limits. Fin frame F, metres.
#include "engine/loads/empennage_span_loading.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <boost/math/special_functions/jacobi_zeta.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/loads/elliptic_near_unit_modulus.hpp"
#include "slender_crossflow_reference.hpp"

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;
using testing::CruciformRollLoadingByConformalMap;
using testing::PlanarRollLoadingByConformalMap;

// Report eq I-38 as printed, with Boost's K(k) and Z(phi, k) at k1 = sin 2 gamma.
double PrintedCruciformLoading(double y, double a, double s) {
  const double r2 = 0.25 * (s * s + std::pow(a, 4) / (s * s));
  const double c2t = (y * y + std::pow(a, 4) / (y * y)) / (4.0 * r2);
  const double c2g = a * a / (2.0 * r2);
  const double s2t = std::sqrt(1.0 - c2t * c2t), s2g = std::sqrt(1.0 - c2g * c2g);
  const double k1 = s2g;
  const double a1 = std::asin(std::min(1.0, s2t / s2g));
  const double k = boost::math::ellint_1(k1);
  const double first = c2t * std::atanh(s2t / s2g) - c2g * std::atanh((s2t / c2t) / (s2g / c2g));
  const double second = k * 2.0 * s2t * c2t - 2.0 * k1 * std::cos(a1) * k * boost::math::jacobi_zeta(k1, a1);
  return 8.0 * r2 / kPi * first + 4.0 * r2 / kPi * second;
}

TEST(SlitGreenFunction, ReproducesUniformAndLinearSlitLoadings) {
  const double b = 1.3;
  for (double x : {-0.9, -0.2, 0.1, 0.7, 1.2}) {
    EXPECT_NEAR(testing::SlitJumpUniform(x, b), 2.0 * std::sqrt(b * b - x * x), 1e-12) << x;
    EXPECT_NEAR(testing::SlitJumpLinear(x, b), x * std::sqrt(b * b - x * x), 1e-12) << x;
  }
}

TEST(SlenderLiftSpanLoading, MatchesFlatPlateInMappedPlane) {
  const double s = 1.0;
  for (double a : {0.0, 0.1, 0.5, 0.9}) {
    for (double f : {0.0, 0.01, 0.3, 0.8, 0.999, 1.0}) {
      const double y = a + f * (s - a);
      if (y == 0.0) continue;
      EXPECT_NEAR(SlenderLiftSpanLoading(y, a, s), testing::SlenderLiftLoadingByConformalMap(y, a, s), 1e-12)
          << "a=" << a << " y=" << y;
    }
  }
}

TEST(PlanarRollSpanLoading, MatchesConformalMapSolution) {
  const double s = 0.8;
  for (double a_over_s : {0.0, 0.05, 0.3, 0.5, 0.8}) {
    const double a = a_over_s * s;
    for (double f : {0.0, 1e-6, 0.02, 0.25, 0.5, 0.75, 0.98}) {
      const double y = a + f * (s - a);
      if (y == 0.0) continue;
      const double reference = PlanarRollLoadingByConformalMap(y, a, s);
      EXPECT_NEAR(PlanarRollSpanLoading(y, a, s), reference, 1e-12 * s * s) << "a/s=" << a_over_s << " y=" << y;
    }
  }
}

TEST(PlanarRollSpanLoading, VanishingBodyIsRollingFlatPlate) {
  const double s = 1.0;
  for (double y : {0.1, 0.5, 0.9}) {
    EXPECT_DOUBLE_EQ(PlanarRollSpanLoading(y, 0.0, s), 2.0 * y * std::sqrt(s * s - y * y));
    // The body's effect is O(a): a/s = 1e-7 changes the loading by about 1e-7.
    EXPECT_NEAR(PlanarRollSpanLoading(y, 1e-7, s), PlanarRollSpanLoading(y, 0.0, s), 1e-6);
  }
}

TEST(CruciformRollSpanLoading, MatchesConformalMapSolution) {
  const double s = 0.8;
  for (double a_over_s : {0.0, 1e-4, 0.05, 0.2, 0.5, 0.8}) {
    const double a = a_over_s * s;
    for (double f : {0.0, 1e-6, 0.02, 0.25, 0.5, 0.75, 0.98}) {
      const double y = a + f * (s - a);
      if (y == 0.0) continue;
      const double reference = CruciformRollLoadingByConformalMap(y, a, s);
      EXPECT_NEAR(CruciformRollSpanLoading(y, a, s), reference, 1e-12 * s * s) << "a/s=" << a_over_s << " y=" << y;
    }
  }
}

TEST(CruciformRollSpanLoading, AgreesWithPrintedFormWhereThatIsWellConditioned) {
  const double s = 1.0;
  for (double a : {0.1, 0.3, 0.6}) {
    for (double f : {0.05, 0.3, 0.6, 0.9}) {
      const double y = a + f * (s - a);
      EXPECT_NEAR(CruciformRollSpanLoading(y, a, s), PrintedCruciformLoading(y, a, s), 1e-12) << a << " " << y;
    }
  }
}

TEST(CruciformRollSpanLoading, JunctionValueIsLimitOfEqI51) {
  const double s = 1.0;
  for (double a : {0.05, 0.3, 0.7}) {
    const double four_r2 = s * s + std::pow(a, 4) / (s * s);
    const double cos_2g = 2.0 * a * a / four_r2;
    const double sin_2g = std::sqrt(1.0 - cos_2g * cos_2g);
    const double sin_4g = 2.0 * sin_2g * cos_2g;
    const double eq_i51 =
        2.0 * four_r2 / kPi * (-cos_2g * std::log(cos_2g) + 0.5 * boost::math::ellint_1(sin_2g) * sin_4g);
    EXPECT_NEAR(CruciformRollSpanLoading(a, a, s), eq_i51, 1e-13) << a;
    // Continuous into the junction: the departure is O((y - a)^2 log(y - a)).
    EXPECT_NEAR(CruciformRollSpanLoading(a * (1.0 + 1e-6), a, s), eq_i51, 1e-9) << a;
  }
}

TEST(CruciformRollSpanLoading, VanishingBodyLimitIsContinuous) {
  // k1 = sin 2 gamma rounds to 1 in double for a/s < 1e-4; the loading must still tend to the
  // a = 0 form (4 y^2 / pi) artanh sqrt(1 - y^4 / s^4) with an O(a) departure at most.
  const double s = 1.0;
  for (double y_over_s : {0.01, 0.3, 0.7, 0.99}) {
    const double y = y_over_s * s;
    // artanh sqrt(1 - u^4) = arcosh(1/u^2), u = y/s; the second form keeps its digits at small u.
    const double limit = 4.0 * y * y / kPi * std::acosh(1.0 / (y_over_s * y_over_s));
    EXPECT_NEAR(CruciformRollSpanLoading(y, 0.0, s), limit, 1e-15);
    for (double a : {1e-3, 1e-5, 1e-7, 1e-9, 1e-12}) {
      const double value = CruciformRollSpanLoading(y, a, s);
      ASSERT_TRUE(std::isfinite(value)) << a;
      EXPECT_NEAR(value, limit, a) << "a=" << a << " y=" << y;
    }
  }
  // And near the junction, where the printed form overflows for a/s = 1e-3.
  for (double a : {1e-3, 1e-5, 1e-8}) {
    EXPECT_NEAR(CruciformRollSpanLoading(a * (1.0 + 1e-3), a, s), CruciformRollLoadingByConformalMap(a * (1.0 + 1e-3), a, s),
                1e-12)
        << a;
  }
}

TEST(EllipticNearUnitModulus, AgreesWithBoostAtModerateModulus) {
  for (double k : {0.1, 0.5, 0.9, 0.99}) {
    const double kp = std::sqrt(1.0 - k * k);
    EXPECT_NEAR(EllipticKFromComplement(kp), boost::math::ellint_1(k), 1e-13 * boost::math::ellint_1(k));
    EXPECT_NEAR(EllipticEFromComplement(kp), boost::math::ellint_2(k), 1e-14);
    for (double phi : {0.2, 0.8, 1.4, 0.5 * kPi}) {
      const double sp = std::sin(phi), cp = std::max(0.0, std::cos(phi));
      EXPECT_NEAR(EllipticFFromComplement(sp, cp, kp), boost::math::ellint_1(k, phi), 1e-13);
      EXPECT_NEAR(EllipticEIncompleteFromComplement(sp, cp, kp), boost::math::ellint_2(k, phi), 1e-13);
      EXPECT_NEAR(KTimesJacobiZetaFromComplement(sp, cp, kp),
                  boost::math::ellint_1(k) * boost::math::jacobi_zeta(k, phi), 1e-12);
    }
  }
}

// K Z against Boost.Math's ellint_1 / ellint_2 as k -> 1, at moduli k = 1 - 2^-n that are exact in
// double (so Boost's 1 - k^2 loses at most 2^-n of itself): the product keeps growing like ln(4/k').
TEST(EllipticNearUnitModulus, KTimesJacobiZetaAgreesWithBoostAsTheModulusTendsToOne) {
  for (int n : {8, 16, 24, 32, 40}) {
    const double one_minus_k = std::ldexp(1.0, -n);
    const double k = 1.0 - one_minus_k;
    const double kp = std::sqrt(one_minus_k * (2.0 - one_minus_k));
    for (double phi : {0.3, 1.0, 1.4}) {
      const double reference = boost::math::ellint_1(k) * boost::math::ellint_2(k, phi) -
                               boost::math::ellint_2(k) * boost::math::ellint_1(k, phi);
      EXPECT_NEAR(KTimesJacobiZetaFromComplement(std::sin(phi), std::cos(phi), kp), reference, 1e-13 * reference)
          << "k = 1 - 2^-" << n << ", phi " << phi;
    }
  }
}

// K Z is not finite as k -> 1: it follows sin phi ln(4/k') - artanh(sin phi) down to the smallest
// k' the functions accept. The combination eq I-38 relies on, K sin phi - K Z, tends to
// artanh(sin phi) within a few rounding errors of K (the cancellation of two terms of size K),
// also for phi within 1e-9 of pi/2 (given by its cosine), where 1 - k^2 sin^2 phi would round to 0.
TEST(EllipticNearUnitModulus, KTimesJacobiZetaGrowsLikeTheLogarithmAndItsDifferenceFromKSinPhiStaysFinite) {
  struct Angle {
    double sin_phi, cos_phi;
  };
  std::vector<Angle> angles;
  for (double phi : {0.3, 1.0, 1.4, 1.5}) angles.push_back({std::sin(phi), std::cos(phi)});
  const Angle near_right_angle{1.0, 1e-9};  // sin phi = sqrt(1 - 1e-18) rounds to 1
  const double smallest_k_prime = std::sqrt(std::numeric_limits<double>::min());
  for (double kp : {1e-8, 1e-12, 1e-50, 1e-100, smallest_k_prime}) {
    const double l = std::log(4.0 / kp);
    const double k = EllipticKFromComplement(kp);
    const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * k;
    std::vector<Angle> checked = angles;
    // The k = 1 limit holds at this angle only once k' << cos phi.
    if (kp <= 1e-50) checked.push_back(near_right_angle);
    for (const Angle& a : checked) {
      const double artanh_sin_phi = std::log((1.0 + a.sin_phi) / a.cos_phi);  // F(phi, 1)
      const double kz = KTimesJacobiZetaFromComplement(a.sin_phi, a.cos_phi, kp);
      EXPECT_NEAR(kz, a.sin_phi * l - artanh_sin_phi, tolerance) << "k' " << kp << ", cos phi " << a.cos_phi;
      EXPECT_NEAR(k * a.sin_phi - kz, artanh_sin_phi, tolerance) << "k' " << kp << ", cos phi " << a.cos_phi;
    }
  }
  // The values the header quotes, at phi = 1 rad.
  EXPECT_NEAR(KTimesJacobiZetaFromComplement(std::sin(1.0), std::cos(1.0), 1e-2), 3.8154, 1e-4);
  EXPECT_NEAR(KTimesJacobiZetaFromComplement(std::sin(1.0), std::cos(1.0), 1e-8), 15.4408, 1e-4);
}

TEST(EllipticNearUnitModulus, CompleteIntegralsFollowTheLogarithmicAsymptote) {
  // K(k) = L + (k'^2 / 4)(L - 1) + O(k'^4 L), E(k) = 1 + (k'^2 / 2)(L - 1/2) + ..., L = log(4/k').
  for (double kp : {1e-3, 1e-6, 1e-9, 1e-14}) {
    const double l = std::log(4.0 / kp);
    EXPECT_NEAR(EllipticKFromComplement(kp), l + 0.25 * kp * kp * (l - 1.0), 1e-11 * l) << kp;
    EXPECT_NEAR(EllipticEFromComplement(kp), 1.0 + 0.5 * kp * kp * (l - 0.5), 1e-11) << kp;
  }
  EXPECT_DOUBLE_EQ(EllipticEFromComplement(0.0), 1.0);
}

}  // namespace
}  // namespace storesep::loads
