// The duration estimate of `storesep plan`: calibration runs come from the first and the last
// flow group, their measured costs scale to the whole plan, and invalid runs cost nothing.

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "sweep/study_estimate.hpp"
#include "tests/sweep/free_fall_run.hpp"
#include "tests/sweep/sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// 3 Mach x 2 alpha x 10 samples = 60 runs; Mach 1.2 is refused by the configuration checks, so
// 40 valid runs remain in 4 flow groups.
json StudyDocument() {
  return {{"name", "estimate test"},
          {"base", {{"overrides", {{"/trajectory/end_time_s", 0.05}}}}},
          {"sweep", {{"design", "grid"},
                     {"axes", {{{"parameter", "mach"}, {"values", {0.4, 0.6, 1.2}}},
                               {{"parameter", "alpha_deg"}, {"values", {0.0, 4.0}}}}}}},
          {"monte_carlo", {{"samples", 10}, {"seed", 7},
                           {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}}}}}}};
}

TEST(StudyEstimate, CalibratesOnTheFirstAndLastFlowGroupsAndScalesToTheValidRuns) {
  const auto folder = testing::ScratchFolder("estimate");
  const StudyPlan plan = PlanStudy(testing::SpecOrDie(folder, StudyDocument()));
  ASSERT_EQ(plan.runs.size(), 60u);
  ASSERT_EQ(plan.invalid_runs, 20u) << "Mach 1.2 should be refused";
  ASSERT_EQ(plan.flows.size(), 4u);

  // Known lower bounds on the costs: every trajectory sleeps 5 ms, every flow build 20 ms.
  int trajectories = 0;
  const RunFunctionFactory make_run = [&trajectories] {
    return RunFunction([&trajectories](const config::Configuration& c, const flow::AirframeFlow& f) {
      ++trajectories;
      std::this_thread::sleep_for(5ms);
      return FreeFallTrajectory(c, f);
    });
  };
  const FlowBuilder build_flow = [](const config::Configuration& c, std::shared_ptr<const flow::WingPylonSolution> wing) {
    std::this_thread::sleep_for(20ms);
    return BuildAirframeFlow(c, wing);
  };
  const StudyEstimate estimate = EstimateStudyDuration(plan, make_run, build_flow, 2);

  EXPECT_EQ(trajectories, 2);
  ASSERT_EQ(estimate.calibration_runs.size(), 2u);
  EXPECT_EQ(estimate.calibration_runs[0], plan.flows.front().runs.front());
  EXPECT_EQ(estimate.calibration_runs[1], plan.flows.back().runs.front());
  EXPECT_NE(plan.flows.front().mach, plan.flows.back().mach);
  EXPECT_GE(estimate.trajectory_s, 0.005);
  EXPECT_GE(estimate.flow_build_s, 0.020);
  EXPECT_EQ(estimate.threads, 2);
  // 40 valid runs and 4 builds shared by 2 threads; the 20 invalid runs are never executed.
  EXPECT_DOUBLE_EQ(estimate.study_s, (4 * estimate.flow_build_s + 40 * estimate.trajectory_s) / 2);
  EXPECT_GE(estimate.study_s, (4 * 0.020 + 40 * 0.005) / 2);
}

TEST(StudyEstimate, NoValidRunGivesNoEstimate) {
  const auto folder = testing::ScratchFolder("estimate_invalid");
  json document = StudyDocument();
  document["sweep"]["axes"][0]["values"] = {1.2};
  const StudyPlan plan = PlanStudy(testing::SpecOrDie(folder, document));
  ASSERT_EQ(plan.invalid_runs, plan.runs.size());
  const StudyEstimate estimate =
      EstimateStudyDuration(plan, [] { return RunFunction(FreeFallTrajectory); }, BuildAirframeFlow, 1);
  EXPECT_TRUE(estimate.calibration_runs.empty());
  EXPECT_EQ(estimate.study_s, 0.0);
}

}  // namespace
}  // namespace storesep::sweep
