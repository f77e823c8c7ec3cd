// The report's trajectory cases (section 7.6) on the reference configurations: signed,
// qualitative checks of what the report describes, and regression against committed baselines
// (tests/regression/baselines; rebaseline with tools/rebaseline_trajectories.sh, a reviewed step).

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/common/units.hpp"
#include "engine/config/config_document.hpp"
#include "engine/config/json_file.hpp"
#include "engine/trajectory/simulate.hpp"

namespace storesep::trajectory {
namespace {

using assembly::AirframeFlowOptionsFor;
using assembly::MakeStoreCase;
using nlohmann::json;
const std::filesystem::path kSource(STORESEP_SOURCE_DIR);

json Bundled(const std::string& name) {
  std::vector<std::string> errors;
  return *config::ReadJsonFile(kSource / "configs" / name, name, errors);
}

TrajectoryResult Fly(const json& document) {
  config::Diagnostics diagnostics;
  const config::Configuration config = config::ParseConfiguration(document, diagnostics);
  EXPECT_TRUE(diagnostics.Empty());
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, AirframeFlowOptionsFor(config));
  TrajectoryWorkspace workspace;
  return SimulateTrajectory(airframe, MakeStoreCase(config), workspace);
}

/// Value of a channel at time t (the output grid is 0.01 s).
double At(const TrajectoryResult& r, const std::string& channel, double t) {
  const auto& values = r.history.Find(channel)->values;
  const std::size_t i = static_cast<std::size_t>(std::lround(t / 0.01));
  return values.at(i);
}

double FreeFallDrop(double t) {
  const double v0 = 10.0 * 0.3048, drop = 0.625 * 0.3048;
  return drop + v0 * t + 0.5 * units::kStandardGravity_mps2 * t * t;
}

TEST(ReportTrajectories, UnfinnedStorePitchesNoseUpYawsOutboardAndDropsAsInFreeFall) {
  // Report 7.6.1: Mach 0.4, 5000 ft, alpha 4 deg, 10 ft/s ejection, one radius below carriage.
  const TrajectoryResult r = Fly(Bundled("single_sc_unfinned.json"));
  ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
  EXPECT_GT(At(r, "dtheta_deg", 0.5), 5.0);                     // strongly nose up
  EXPECT_LT(At(r, "dpsi_deg", 0.5), -1.0);                      // left-wing store: nose outboard is nose left
  EXPECT_LT(At(r, "dxi_m", 0.5), 0.0);                          // slightly aft
  EXPECT_GT(At(r, "dxi_m", 0.5), -0.5);
  EXPECT_LT(std::abs(At(r, "deta_m", 0.5)), 0.05);              // no lateral motion to speak of
  EXPECT_NEAR(At(r, "dzeta_m", 0.5), FreeFallDrop(0.5), 0.1 * FreeFallDrop(0.5));
}

TEST(ReportTrajectories, FinnedStorePitchesNoseDownOscillatesAndRollsLittle) {
  // Report 7.6.2.
  json document = Bundled("single_sc_finned.json");
  const TrajectoryResult damped = Fly(document);
  ASSERT_EQ(damped.status, TrajectoryStatus::kReachedEndTime) << damped.message;
  EXPECT_LT(At(damped, "dtheta_deg", 0.3), -1.0);  // nose down
  // It oscillates: the pitch rate changes sign (nose-down motion reverses).
  const auto& q = damped.history.Find("q_degps")->values;
  bool reversed = false;
  for (std::size_t i = 1; i < q.size(); ++i) reversed = reversed || (q[i - 1] < 0.0 && q[i] > 0.0);
  EXPECT_TRUE(reversed);
  EXPECT_LT(units::RadiansToDegrees(damped.maxima.max_abs_dphi_rad), 3.0);  // a few degrees of roll at most
  // Pitch damping (eq 29 terms) lowers the peak pitch, by about a degree in the report.
  document["trajectory"]["damping"] = false;
  const TrajectoryResult undamped = Fly(document);
  const double peak_damped = units::RadiansToDegrees(damped.maxima.max_abs_dtheta_rad);
  const double peak_undamped = units::RadiansToDegrees(undamped.maxima.max_abs_dtheta_rad);
  EXPECT_GT(peak_undamped - peak_damped, 0.2) << peak_undamped << " vs " << peak_damped;
  EXPECT_LT(peak_undamped - peak_damped, 5.0);
}

TEST(ReportTrajectories, BottomTerStoreDivergesInPitchAndYaw) {
  // Report 7.6.3.
  const TrajectoryResult r = Fly(Bundled("ter_sc.json"));
  ASSERT_EQ(r.status, TrajectoryStatus::kReachedEndTime) << r.message;
  EXPECT_GT(At(r, "dtheta_deg", 0.6), 10.0);
  EXPECT_LT(At(r, "dpsi_deg", 0.6), -2.0);
  // Divergence: the excursions keep growing.
  EXPECT_GT(At(r, "dtheta_deg", 0.7), At(r, "dtheta_deg", 0.5));
  EXPECT_LT(At(r, "dpsi_deg", 0.7), At(r, "dpsi_deg", 0.5));
}

TEST(ReportTrajectories, MatchCommittedBaselines) {
  // Per channel: |value - baseline| <= rtol |baseline| + atol * max|baseline| (OpenFAST style);
  // NaN always fails.
  constexpr double kRelative = 1e-5, kAbsolute = 1e-6;
  for (const char* name : {"single_sc_unfinned", "single_sc_finned", "ter_sc"}) {
    std::ifstream in(kSource / "tests/regression/baselines" / (std::string(name) + ".json"));
    ASSERT_TRUE(in) << name;
    const json baseline = json::parse(in);
    const TrajectoryResult r = Fly(Bundled(baseline["config"].get<std::string>()));
    for (const auto& [channel, values] : baseline["channels"].items()) {
      double scale = 0.0;
      for (const auto& v : values) scale = std::max(scale, std::abs(v.get<double>()));
      const auto& times = baseline["t_s"];
      for (std::size_t i = 0; i < times.size(); ++i) {
        const double expected = values[i].get<double>();
        const double actual = At(r, channel, times[i].get<double>());
        ASSERT_FALSE(std::isnan(actual)) << name << " " << channel;
        EXPECT_NEAR(actual, expected, kRelative * std::abs(expected) + kAbsolute * scale)
            << name << " " << channel << " at t = " << times[i];
      }
    }
  }
}

}  // namespace
}  // namespace storesep::trajectory
