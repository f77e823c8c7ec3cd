#include "sweep/study_estimate.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include <tbb/info.h>

#include "sweep/field_evaluation_policy.hpp"

namespace storesep::sweep {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Flow groups to calibrate on: first, last, then evenly spaced between.
std::vector<std::size_t> CalibrationGroups(std::size_t groups, int wanted) {
  std::set<std::size_t> chosen;
  const std::size_t n = std::min<std::size_t>(groups, static_cast<std::size_t>(std::max(wanted, 0)));
  for (std::size_t i = 0; i < n; ++i) chosen.insert(n == 1 ? 0 : i * (groups - 1) / (n - 1));
  return {chosen.begin(), chosen.end()};
}

}  // namespace

StudyEstimate EstimateStudyDuration(const StudyPlan& plan, const RunFunctionFactory& make_run, const FlowBuilder& build_flow,
                                    int threads, int calibration_runs) {
  StudyEstimate estimate;
  estimate.threads = threads > 0 ? threads : tbb::info::default_concurrency();
  const RunFunction run_function = make_run();
  double build_total = 0.0, trajectory_total = 0.0;
  for (std::size_t group : CalibrationGroups(plan.flows.size(), calibration_runs)) {
    const PlannedRun& run = plan.flows[group].first_run;
    const MaterializedRun materialized = MaterializeRun(plan, run);
    if (!materialized.configuration) continue;
    // As the executor resolves it: a flow "auto" tabulates costs its table and runs faster.
    config::Configuration configuration = *materialized.configuration;
    ResolveFieldEvaluation(configuration, plan.flows[group].runs.size());
    auto start = std::chrono::steady_clock::now();
    const auto flow = build_flow(configuration, nullptr);
    build_total += SecondsSince(start);
    start = std::chrono::steady_clock::now();
    (void)run_function(configuration, *flow);
    trajectory_total += SecondsSince(start);
    estimate.calibration_runs.push_back(run.run_id);
  }
  if (estimate.calibration_runs.empty()) return estimate;
  const double calibrated = static_cast<double>(estimate.calibration_runs.size());
  estimate.flow_build_s = build_total / calibrated;
  estimate.trajectory_s = trajectory_total / calibrated;
  const double valid_runs = static_cast<double>(plan.run_count - plan.invalid_runs);
  estimate.study_s = (static_cast<double>(plan.flows.size()) * estimate.flow_build_s + valid_runs * estimate.trajectory_s) /
                     estimate.threads;
  return estimate;
}

}  // namespace storesep::sweep
