#include "tools/storesep/survey_flow_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace storesep::cli {
namespace {

const std::string kConfigs = std::string(STORESEP_SOURCE_DIR) + "/configs/";

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(SurveyFlow, JsonHasTheContractKeysWithPositionsInMetres) {
  SurveyFlowRequest request;
  request.config_file = kConfigs + "single_sc_unfinned.json";
  request.mach = 0.25;
  request.alpha_deg = 6.0;
  request.points_file = WriteTemp("survey_ft.csv", "# under the pylon\nxi_ft,eta_ft,zeta_ft\n-26.0,-5.833,1.893\n-30.0,-5.833,1.893\n");
  request.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(RunSurveyFlow(request, out, err), 0) << err.str();
  const auto result = nlohmann::json::parse(out.str());
  EXPECT_EQ(result["mach"], 0.25);
  EXPECT_EQ(result["alpha_deg"], 6.0);
  ASSERT_EQ(result["points"].size(), 2u);
  const auto& p = result["points"][0];
  for (const char* key : {"xi_m", "eta_m", "zeta_m", "u_over_v", "v_over_v", "w_over_v", "upwash_deg", "sidewash_deg"}) {
    EXPECT_TRUE(p.contains(key)) << key;
  }
  EXPECT_NEAR(p["xi_m"].get<double>(), -26.0 * 0.3048, 1e-12);
  EXPECT_NEAR(p["zeta_m"].get<double>(), 1.893 * 0.3048, 1e-12);
  // The fuselage and stores displace the flow: a nonzero perturbation.
  EXPECT_GT(std::abs(p["u_over_v"].get<double>()) + std::abs(p["w_over_v"].get<double>()), 1e-4);
}

TEST(SurveyFlow, NoAirframeMeansTheFreeStreamAngle) {
  SurveyFlowRequest request;
  request.config_file = kConfigs + "store_alone.json";
  request.alpha_deg = 5.0;
  request.points_file = WriteTemp("survey_m.csv", "xi_m,eta_m,zeta_m\n0,0,1\n");
  request.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(RunSurveyFlow(request, out, err), 0) << err.str();
  const auto point = nlohmann::json::parse(out.str())["points"][0];
  EXPECT_EQ(point["w_over_v"], 0.0);
  EXPECT_NEAR(point["upwash_deg"].get<double>(), 5.0, 1e-12);
  EXPECT_EQ(point["sidewash_deg"], 0.0);
}

TEST(SurveyFlow, BadPointsAndComponentsAreInvalidInput) {
  SurveyFlowRequest request;
  request.config_file = kConfigs + "store_alone.json";
  request.points_file = WriteTemp("survey_bad.csv", "x,y,z\n1,2,3\n");
  std::ostringstream out, err;
  EXPECT_EQ(RunSurveyFlow(request, out, err), 2);
  EXPECT_EQ(err.str(), request.points_file + ":1: the header must be xi_m,eta_m,zeta_m or xi_ft,eta_ft,zeta_ft\n");

  request.points_file = WriteTemp("survey_bad2.csv", "xi_m,eta_m,zeta_m\n1,2\n1,two,3\n");
  err.str("");
  EXPECT_EQ(RunSurveyFlow(request, out, err), 2);
  EXPECT_EQ(err.str(), request.points_file + ":2: expected 3 values, got 2\n" + request.points_file +
                           ":3: \"two\" is not a number\n");

  request.points_file = WriteTemp("survey_ok.csv", "xi_m,eta_m,zeta_m\n1,2,3\n");
  request.components = {"fuselage", "tail"};
  err.str("");
  EXPECT_EQ(RunSurveyFlow(request, out, err), 2);
  EXPECT_EQ(err.str(), "--components: unknown component \"tail\" (known: fuselage, racks, stores, beskin, wing, wing_thickness, pylon_thickness)\n");
}

}  // namespace
}  // namespace storesep::cli
