// The tabulated AirframeFlow (engine/flow/field_table.hpp) on the reference 1-s finned trajectory
// of configs/single_sc_finned.json: the trajectory with the direct field (argument tabulated 0),
// with the table and its pylon-free table (1, the default) and without the latter (2,
// FieldTableOptions::pylon_free_table false), all with clearance tracking and without the flow, table and
// clearance-model builds, which are measured on their own (BM_FieldTableBuild: the tables alone,
// on a built flow); loads 1 records the loads channels (one load evaluation per output time, as
// `storesep run`), 0 does not. rejected_steps is (derivative evaluations - 6 accepted steps) / 6,
// rounded: dopri5 spends 6 new evaluations per attempt (FSAL), plus one per (re)start.
// BM_FieldTableVelocity: one batch of 59 points (the finned store's sampling points) where the
// fine (drop 0) or coarse grid (drop 1) alone holds them, through AirframeFlow::Velocity.

#include <cmath>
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

// mode 0: direct; 1: tabulated (with the pylon-free table, the default); 2: tabulated without it
// (FieldTableOptions::pylon_free_table false: the refused cells' points evaluated directly).
flow::AirframeFlowOptions Options(int mode) {
  const auto& config = FinnedStore();
  flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
  if (mode != 0) {
    options.field_evaluation = flow::FieldEvaluation::kTabulated;
    options.field_table.reach_time_s = config.trajectory.end_time_s;
    options.field_table.pylon_free_table = mode == 1;
  }
  return options;
}

void BM_FinnedTrajectoryByFieldEvaluation(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, Options(static_cast<int>(state.range(0))));
  trajectory::StoreCase store_case = assembly::MakeStoreCase(config);
  store_case.integration.record_loads = state.range(1) != 0;
  trajectory::TrajectoryWorkspace workspace;
  int evaluations = 0, accepted = 0, derivatives = 0;
  for (auto _ : state) {
    const auto result = trajectory::SimulateTrajectory(airframe, store_case, workspace);
    derivatives = result.derivative_evaluations;
    accepted = result.accepted_steps;
    evaluations = derivatives + (store_case.integration.record_loads ? static_cast<int>(result.history.t_s.size()) : 0);
    benchmark::DoNotOptimize(result.t_end_s);
  }
  state.counters["load_evaluations"] = evaluations;
  state.counters["accepted_steps"] = accepted;
  state.counters["rejected_steps"] = std::round((derivatives - 6.0 * accepted) / 6.0);
  state.counters["per_evaluation_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FinnedTrajectoryByFieldEvaluation)
    ->ArgNames({"tabulated", "loads"})
    ->ArgsProduct({{0, 1, 2}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

void BM_FieldTableVelocity(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlow tabulated = flow::AirframeFlow::Build(config.airframe, Options(1));
  const flow::FieldTableLayout& layout = tabulated.Table()->Layout();
  // 59 points spread over the store's length and a fin span around its axis, below the fine
  // grid's top (drop 0) or in the middle of the coarse grid below the fine one (drop 1).
  const flow::FieldBox& fine = layout.grids.front().box;
  const flow::FieldBox& coarse = layout.grids.back().box;
  const double z_m = state.range(0) == 0 ? fine.lo_A_m.z() + 0.6 * (fine.hi_A_m.z() - fine.lo_A_m.z())
                                         : 0.5 * (fine.hi_A_m.z() + coarse.hi_A_m.z());
  const int n = 59;
  Vec3Batch p(n), u(n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    p.Set(i, Vec3(fine.lo_A_m.x() + (0.3 + 0.4 * s) * (fine.hi_A_m.x() - fine.lo_A_m.x()),
                  0.5 * (fine.lo_A_m.y() + fine.hi_A_m.y()) + 0.2 * std::sin(7.0 * s), z_m + 0.2 * std::cos(5.0 * s)));
  }
  flow::AirframeFlow::Workspace workspace;
  Eigen::ArrayXi missed(n);
  Eigen::ArrayXd direct_weight(n);
  Vec3Batch scratch(n);
  state.counters["direct_points"] = static_cast<double>(tabulated.Table()->Interpolate(p, scratch, missed, direct_weight));
  for (auto _ : state) {
    tabulated.Velocity(p, u, workspace);
    benchmark::DoNotOptimize(u.x.data());
  }
  state.counters["per_point_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FieldTableVelocity)->ArgName("drop")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_FieldTableBuild(benchmark::State& state) {
  const auto& config = FinnedStore();
  const flow::AirframeFlowOptions options = Options(1);
  const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, Options(0));
  flow::FieldTableStats stats, pylon_free;
  for (auto _ : state) {
    const flow::AirframeFlow tabulated = flow::AirframeFlow::WithFieldTable(direct, config.airframe, options.field_table);
    stats = tabulated.Table()->Stats();
    pylon_free = tabulated.PylonFreeTable() ? tabulated.PylonFreeTable()->Stats() : flow::FieldTableStats{};
    benchmark::DoNotOptimize(stats.nodes);
  }
  state.counters["nodes"] = static_cast<double>(stats.nodes);
  state.counters["rejected_cells"] = static_cast<double>(stats.rejected_cells);
  state.counters["pylon_free_nodes"] = static_cast<double>(pylon_free.nodes);
  state.counters["pylon_free_rejected_cells"] = static_cast<double>(pylon_free.rejected_cells);
}
BENCHMARK(BM_FieldTableBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
