// One 1-second trajectory of the finned reference store (configs/single_sc_finned.json), and one
// load evaluation on its own: wall time, load evaluations per trajectory, time per evaluation.
// Argument far_field 0: the wing and pylon strips as exact sheets everywhere; 1: the default far-field
// rules (source_strip_field.hpp). Trajectory argument loads 1: the history records the loads channels
// (one load evaluation per output time, as `storesep run`); 0: it does not (a study keeping only
// position, attitude and clearance channels, as the default channels of a study spec). The load evaluation is at carriage, the hardest point for
// the far-field rules (the strips are closest); the trajectory's per-evaluation time is the mean.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/trajectory/simulate.hpp"

namespace {

using namespace storesep;

const config::Configuration& FinnedStore() {
  static const config::Configuration config =
      *config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs/single_sc_finned.json").configuration;
  return config;
}

flow::AirframeFlowOptions Options(const config::Configuration& config, const benchmark::State& state) {
  flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
  if (state.range(0) == 0) options.thickness_field.far_field_relative_tolerance = 0.0;
  return options;
}

void BM_FinnedStoreTrajectory(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, Options(config, state));
  trajectory::StoreCase store_case = assembly::MakeStoreCase(config);
  store_case.integration.record_loads = state.range(1) != 0;
  trajectory::TrajectoryWorkspace workspace;
  int evaluations = 0;
  for (auto _ : state) {
    const auto result = trajectory::SimulateTrajectory(airframe, store_case, workspace);
    evaluations = result.derivative_evaluations +
                  (store_case.integration.record_loads ? static_cast<int>(result.history.t_s.size()) : 0);
    benchmark::DoNotOptimize(result.t_end_s);
  }
  state.counters["load_evaluations"] = evaluations;
  state.counters["per_evaluation_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FinnedStoreTrajectory)
    ->ArgNames({"far_field", "loads"})
    ->ArgsProduct({{0, 1}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

void BM_FinnedStoreLoadEvaluation(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, Options(config, state));
  const trajectory::StoreCase store_case = assembly::MakeStoreCase(config);
  const trajectory::StoreAerodynamics aerodynamics(store_case);
  trajectory::AerodynamicsWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aerodynamics.Evaluate(airframe, store_case.initial_state, workspace).total.normal);
  }
}
BENCHMARK(BM_FinnedStoreLoadEvaluation)->ArgName("far_field")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_AirframeFlowBuild(benchmark::State& state) {
  const auto& config = FinnedStore();
  for (auto _ : state) {
    benchmark::DoNotOptimize(flow::AirframeFlow::Build(config.airframe, Options(config, state)).BodyFits().size());
  }
}
BENCHMARK(BM_AirframeFlowBuild)->ArgName("far_field")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
