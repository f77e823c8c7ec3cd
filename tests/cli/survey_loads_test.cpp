#include "tools/storesep/survey_loads_command.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace storesep::cli {
namespace {

const std::string kConfigs = std::string(STORESEP_SOURCE_DIR) + "/configs/";

TEST(SurveyLoads, GridsParseInclusively) {
  EXPECT_EQ(ParseGrid("0:0.5:2"), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(ParseGrid("3.5"), (std::vector<double>{3.5}));
  EXPECT_TRUE(ParseGrid("1:0:2").empty());
  EXPECT_TRUE(ParseGrid("a:b").empty());
}

TEST(SurveyLoads, JsonHasTheContractKeysAndComponentsAddUp) {
  SurveyLoadsRequest request;
  request.config_file = kConfigs + "single_sc_finned.json";
  request.alpha_deg = "0:4:4";
  request.dz_over_d = "0:2:2";
  request.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(RunSurveyLoads(request, out, err), 0) << err.str();
  const auto result = nlohmann::json::parse(out.str());
  ASSERT_EQ(result["cases"].size(), 4u);
  for (const auto& c : result["cases"]) {
    for (const char* key : {"CN", "CY", "Cm", "Cn", "Cl"}) {
      double sum = 0.0;
      for (const char* part : {"buoyancy", "slender_body", "crossflow", "empennage"}) sum += c["components"][part][key].get<double>();
      EXPECT_NEAR(c["total"][key].get<double>(), sum, 1e-12) << key;
    }
    EXPECT_EQ(c["distribution"]["x_over_l"].size(), c["distribution"]["dCN_dx"].size());
    EXPECT_GE(c["distribution"]["x_over_l"].size(), 20u);
  }
  // Raising the angle of attack raises the normal force (report fig 17).
  EXPECT_GT(result["cases"][2]["total"]["CN"].get<double>(), result["cases"][0]["total"]["CN"].get<double>());
  // The finned store's fins carry load at 4 deg.
  EXPECT_GT(std::abs(result["cases"][2]["components"]["empennage"]["CN"].get<double>()), 0.01);
}

TEST(SurveyLoads, BadGridIsInvalidInput) {
  SurveyLoadsRequest request;
  request.config_file = kConfigs + "single_sc_finned.json";
  request.dz_over_d = "0:-1:3";
  std::ostringstream out, err;
  EXPECT_EQ(RunSurveyLoads(request, out, err), 2);
  EXPECT_EQ(err.str(), "--dz-over-d 0:-1:3: must be a number or from:step:to\n");
}

}  // namespace
}  // namespace storesep::cli
