// `--units US`: lengths in feet, speeds in ft/s, pressures in lbf/ft², names renamed with their
// unit suffix; angles, times and coefficients untouched.

#include <gtest/gtest.h>

#include "tools/storesep/display_units.hpp"

namespace storesep::cli {
namespace {

TEST(DisplayUnits, ConvertsToFeetAndPoundsByTheSIUnit) {
  EXPECT_DOUBLE_EQ(ToDisplay(0.3048, "m", DisplayUnits::kUS).value, 1.0);
  EXPECT_EQ(ToDisplay(0.3048, "m", DisplayUnits::kUS).unit, "ft");
  EXPECT_DOUBLE_EQ(ToDisplay(3.048, "m/s", DisplayUnits::kUS).value, 10.0);
  // 1 lbf/ft² = 4.4482216152605 N / 0.09290304 m² = 47.880258980336 Pa.
  EXPECT_NEAR(ToDisplay(47.880258980336, "Pa", DisplayUnits::kUS).value, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(ToDisplay(12.5, "deg", DisplayUnits::kUS).value, 12.5);
  EXPECT_DOUBLE_EQ(ToDisplay(0.3048, "m", DisplayUnits::kSI).value, 0.3048);
}

TEST(DisplayUnits, RenamesTheUnitSuffixOnly) {
  EXPECT_EQ(DisplayName("dzeta_m", "m", DisplayUnits::kUS), "dzeta_ft");
  EXPECT_EQ(DisplayName("vzeta_mps", "m/s", DisplayUnits::kUS), "vzeta_fps");
  EXPECT_EQ(DisplayName("q_inf_s_Pa", "Pa", DisplayUnits::kUS), "q_inf_s_psf");
  EXPECT_EQ(DisplayName("dtheta_deg", "deg", DisplayUnits::kUS), "dtheta_deg");
  EXPECT_EQ(DisplayName("CN", "1", DisplayUnits::kUS), "CN");
  EXPECT_EQ(DisplayName("dzeta_m", "m", DisplayUnits::kSI), "dzeta_m");
}

}  // namespace
}  // namespace storesep::cli
