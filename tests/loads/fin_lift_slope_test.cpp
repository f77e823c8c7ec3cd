// Planform of the exposed fin-panel pair and its Helmbold/DATCOM lift-curve slope.
#include "engine/loads/fin_lift_slope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ExposedPanelPair, RectangularPanels) {
  const ExposedPanelPair pair = CalcExposedPanelPair({0.3, 0.3, 0.0}, 0.5, 0.2);
  EXPECT_DOUBLE_EQ(pair.span_m, 0.6);
  EXPECT_DOUBLE_EQ(pair.area_m2, 0.18);
  EXPECT_DOUBLE_EQ(pair.aspect_ratio, 2.0);
  EXPECT_DOUBLE_EQ(pair.half_chord_sweep_rad, 0.0);
  EXPECT_DOUBLE_EQ(pair.mean_aerodynamic_chord_m, 0.3);
  EXPECT_DOUBLE_EQ(pair.mac_quarter_chord_aft_of_root_le_m, 0.075);
}

TEST(ExposedPanelPair, SweptTaperedPanelsMatchTheDatcomSweepRelation) {
  // tan Lambda_n = tan Lambda_LE - (4 n / A)(1 - lambda)/(1 + lambda), n = 1/2 (DATCOM 2.2.2).
  const double le_sweep = 0.6;
  const ExposedPanelPair pair = CalcExposedPanelPair({0.4, 0.1, le_sweep}, 0.55, 0.15);
  const double taper = 0.25;
  EXPECT_DOUBLE_EQ(pair.taper_ratio, taper);
  EXPECT_NEAR(std::tan(pair.half_chord_sweep_rad),
              std::tan(le_sweep) - (2.0 / pair.aspect_ratio) * (1.0 - taper) / (1.0 + taper), 1e-15);
  EXPECT_NEAR(pair.aspect_ratio, 4.0 * 0.4 / 0.5, 1e-15);  // (2 * 0.4)^2 / (0.5 * 0.4)
}

TEST(ExposedPanelPair, DeltaPanelMeanAerodynamicChord) {
  // Triangle: MAC = 2/3 c_r at one third of the panel span from the root.
  const double c_r = 0.6, b = 0.3, le_sweep = std::atan(c_r / b);
  const ExposedPanelPair pair = CalcExposedPanelPair({c_r, 0.0, le_sweep}, 0.4, 0.1);
  EXPECT_NEAR(pair.mean_aerodynamic_chord_m, 2.0 / 3.0 * c_r, 1e-15);
  EXPECT_NEAR(pair.mac_quarter_chord_aft_of_root_le_m, b / 3.0 * std::tan(le_sweep) + 0.25 * 2.0 / 3.0 * c_r, 1e-15);
  EXPECT_NEAR(pair.aspect_ratio, 4.0 * b / c_r, 1e-15);
}

TEST(HelmboldLiftSlope, TextbookValuesAndLimits) {
  // Hand evaluations of a = 2 pi A / (2 + sqrt(A^2 (1 + tan^2 Lambda) + 4)):
  // A = 6 unswept: 12 pi / (2 + sqrt 40) = 4.5287 per rad (0.0790 per deg).
  EXPECT_NEAR(HelmboldLiftSlope(6.0, 0.0), 4.5287, 1e-4);
  // A = 4, Lambda_c/2 = 45 deg: sqrt(16 * 2 + 4) = 6, so a = 8 pi / 8 = pi.
  EXPECT_NEAR(HelmboldLiftSlope(4.0, kPi / 4.0), kPi, 1e-14);
  // Slender limit pi A / 2 (ratio 1 - A/4 + ...), and the 2-D limit 2 pi.
  EXPECT_NEAR(HelmboldLiftSlope(1e-3, 0.0) / (kPi * 1e-3 / 2.0), 1.0, 3e-4);
  EXPECT_NEAR(HelmboldLiftSlope(1e6, 0.0), 2.0 * kPi, 2e-5);
  // Sweep lowers the slope.
  EXPECT_LT(HelmboldLiftSlope(3.0, 0.5), HelmboldLiftSlope(3.0, 0.0));
  EXPECT_THROW(HelmboldLiftSlope(0.0, 0.0), std::invalid_argument);
}

TEST(FinLiftSlope, LambdaIsLinearOverSlenderSlopeOfTheTailAlone) {
  const double s = 0.5, a = 0.2;
  const geometry::FinPlanform planform{0.3, 0.3, 0.0};
  const FinLiftSlope slope = FinLiftSlopeFromPlanform(planform, s, a);
  const ExposedPanelPair pair = CalcExposedPanelPair(planform, s, a);
  EXPECT_DOUBLE_EQ(slope.reference_area_m2, pair.area_m2);
  EXPECT_NEAR(SlenderBodyLiftRatio(slope, s, a), slope.per_rad / (kPi * pair.aspect_ratio / 2.0), 1e-15);
  EXPECT_NEAR(SlenderBodyLiftRatio({kPi * pair.aspect_ratio / 2.0, pair.area_m2}, s, a), 1.0, 1e-15);
  EXPECT_THROW(CalcExposedPanelPair(planform, a, s), std::invalid_argument);
  EXPECT_THROW(CalcExposedPanelPair({0.0, 0.1, 0.0}, s, a), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::loads
