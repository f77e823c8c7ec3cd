// `storesep survey wing`: the JSON contract keys, consistency of CL with CL_alpha and of the span
// load with CL, and invalid input.

#include "tools/storesep/survey_wing_command.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace storesep::cli {
namespace {

const std::string kConfigs = std::string(STORESEP_SOURCE_DIR) + "/configs/";

TEST(SurveyWing, JsonHasTheContractKeysAndConsistentLoads) {
  SurveyWingRequest request;
  request.config_file = kConfigs + "wing_only.json";
  request.mach = 0.4;
  request.alpha_deg = 5.0;
  request.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(RunSurveyWing(request, out, err), 0) << err.str();
  const auto r = nlohmann::json::parse(out.str());
  for (const char* key : {"mach", "alpha_deg", "CL", "CL_alpha_per_rad", "reference_area_m2", "n_vortices", "span_load",
                          "build_s", "solve_s"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["mach"], 0.4);
  EXPECT_EQ(r["alpha_deg"], 5.0);
  EXPECT_EQ(r["n_vortices"], 48);  // 4 x 12 on the left panel
  // A symmetric untwisted wing alone: CL = CL_alpha alpha.
  const double alpha = 5.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(r["CL"].get<double>(), r["CL_alpha_per_rad"].get<double>() * alpha, 1e-12);
  EXPECT_GT(r["CL_alpha_per_rad"].get<double>(), 2.0);
  EXPECT_LT(r["CL_alpha_per_rad"].get<double>(), 2.0 * std::numbers::pi);
  // Reference area of the trapezoid: 2 * 17.5 ft * (16 + 4.8) ft / 2.
  EXPECT_NEAR(r["reference_area_m2"].get<double>(), 17.5 * 20.8 * 0.3048 * 0.3048, 1e-9);
  // CL = (1/S) int c c_l d(eta) over both panels = int_0^1 (c c_l / c_ref) d(eta/s) with c_ref = S / b:
  // the midpoint sum of the uniform columns.
  const auto& span = r["span_load"];
  ASSERT_EQ(span.size(), 12u);
  double sum = 0.0;
  for (const auto& p : span) {
    EXPECT_TRUE(p.contains("eta_over_s") && p.contains("cc_l_over_cref"));
    sum += p["cc_l_over_cref"].get<double>() / 12.0;
  }
  EXPECT_NEAR(sum, r["CL"].get<double>(), 1e-12);
  EXPECT_GE(r["build_s"].get<double>(), 0.0);
}

TEST(SurveyWing, NoWingIsInvalidInput) {
  SurveyWingRequest request;
  request.config_file = kConfigs + "store_alone.json";
  std::ostringstream out, err;
  EXPECT_EQ(RunSurveyWing(request, out, err), 2);
  EXPECT_NE(err.str().find("no wing"), std::string::npos);
  request.config_file = kConfigs + "wing_only.json";
  request.mach = 1.2;
  EXPECT_EQ(RunSurveyWing(request, out, err), 2);
}

}  // namespace
}  // namespace storesep::cli
