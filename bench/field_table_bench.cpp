// The tabulated AirframeFlow (engine/flow/field_table.hpp) on the reference 1-s finned trajectory
// of configs/single_sc_finned.json: the trajectory with the direct field (argument 0) and with
// the table (1), both with clearance tracking and without the flow, table and clearance-model
// builds, which are measured on their own (BM_FieldTableBuild: the table alone, on a built flow).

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

flow::AirframeFlowOptions Options(bool tabulated) {
  const auto& config = FinnedStore();
  flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
  if (tabulated) {
    options.field_evaluation = flow::FieldEvaluation::kTabulated;
    options.field_table.reach_time_s = config.trajectory.end_time_s;
  }
  return options;
}

void BM_FinnedTrajectoryByFieldEvaluation(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, Options(state.range(0) == 1));
  const trajectory::StoreCase store_case = assembly::MakeStoreCase(config);
  trajectory::TrajectoryWorkspace workspace;
  int evaluations = 0;
  for (auto _ : state) {
    const auto result = trajectory::SimulateTrajectory(airframe, store_case, workspace);
    evaluations = result.derivative_evaluations + static_cast<int>(result.history.t_s.size());
    benchmark::DoNotOptimize(result.t_end_s);
  }
  state.counters["load_evaluations"] = evaluations;
  state.counters["per_evaluation_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FinnedTrajectoryByFieldEvaluation)->ArgName("tabulated")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FieldTableBuild(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlowOptions options = Options(true);
  const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, Options(false));
  std::size_t nodes = 0;
  for (auto _ : state) {
    const flow::AirframeFlow tabulated = flow::AirframeFlow::WithFieldTable(direct, config.airframe, options.field_table);
    nodes = tabulated.Table()->Stats().nodes;
    benchmark::DoNotOptimize(nodes);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_FieldTableBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
