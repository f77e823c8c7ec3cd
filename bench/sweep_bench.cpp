// Sweep executor throughput: with the free-fall stand-in trajectory (parallel overhead on 1 and 2
// threads, optionally with a synthetic per-run cost), with the real trajectory of the finned
// reference store in a Monte Carlo study (runs per second and the 2-thread speed-up), and the
// time to build one AirframeFlow and one run's configuration.
//   build/bench/sweep_bench --benchmark_filter=Executor
//   build/bench/sweep_bench --benchmark_filter=FinnedMonteCarlo

#include <chrono>
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/trajectory/simulate.hpp"
#include "sweep/executor.hpp"
#include "tests/sweep/free_fall_run.hpp"
#include "sweep/planner.hpp"

namespace storesep::sweep {
namespace {

const std::filesystem::path kSource(STORESEP_BENCH_SOURCE_DIR);

class NullSink : public RunSink {
 public:
  void Accept(const RunOutcome& outcome) override { checksum_ += outcome.result.t_end_s; }
  double checksum_ = 0.0;
};

StudyPlan BenchPlan(int samples) {
  const auto folder = std::filesystem::temp_directory_path() / "storesep_sweep_bench";
  std::filesystem::create_directories(folder);
  const nlohmann::json spec = {
      {"base", {{"config", (kSource / "configs/single_sc_finned.json").string()}}},
      {"monte_carlo", {{"samples", samples}, {"seed", 1},
                       {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}},
                                        {{"parameter", "cg_x"}, {"uniform", {{"min", -0.1}, {"max", 0.1}}}}}}}},
      {"outputs", {{"output_interval_s", 0.01}}}};
  std::ofstream(folder / "spec.json") << spec.dump();
  auto load = LoadStudySpec(folder / "spec.json", "spec.json");
  if (!load.spec) throw std::runtime_error(load.errors.front());
  return PlanStudy(*load.spec);
}

// Executes every run of `plan` on `threads` threads per benchmark iteration, all on one AirframeFlow
// built once per plan (the trajectory cost, not the flow build), and reports runs per second.
void ExecuteOnOneFlow(benchmark::State& state, const StudyPlan& plan, const RunFunctionFactory& make_run, int threads) {
  const auto flow = BuildAirframeFlow(*MaterializeRun(plan, plan.runs[0]).configuration);
  const FlowBuilder shared = [flow](const config::Configuration&, std::shared_ptr<const flow::WingPylonSolution>) {
    return flow;
  };
  NullSink sink;
  ExecutorOptions options;
  options.threads = threads;
  for (auto _ : state) ExecuteRuns(plan, {}, make_run, shared, sink, options);
  benchmark::DoNotOptimize(sink.checksum_);
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(plan.runs.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

// Arguments: threads, synthetic work per run in microseconds (a stand-in for the trajectory's cost).
void BM_ExecutorFreeFall(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto work = std::chrono::microseconds(state.range(1));
  static const StudyPlan plan = BenchPlan(2000);
  const RunFunctionFactory make_run = [work] {
    return RunFunction([work](const config::Configuration& c, const flow::AirframeFlow& f) {
      const auto until = std::chrono::steady_clock::now() + work;
      while (std::chrono::steady_clock::now() < until) {
      }
      return FreeFallTrajectory(c, f);
    });
  };
  ExecuteOnOneFlow(state, plan, make_run, threads);
}
BENCHMARK(BM_ExecutorFreeFall)->Args({1, 0})->Args({2, 0})->Args({1, 500})->Args({2, 500})->Unit(benchmark::kMillisecond)->UseRealTime();

// Arguments: threads. 48 Monte Carlo samples (ejection velocity, CG) of the finned reference
// store, 0.3 s each, on one shared AirframeFlow: the trajectory cost, not the flow build.
void BM_FinnedMonteCarlo(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  static const StudyPlan plan = [] {
    StudyPlan p = BenchPlan(48);
    p.spec.base_document["trajectory"]["end_time_s"] = 0.3;
    return p;
  }();
  const RunFunctionFactory make_run = [] {
    // As storesep sweep's run function: a workspace and a clearance-model memo per thread.
    auto workspace = std::make_shared<trajectory::TrajectoryWorkspace>();
    auto clearance = std::make_shared<assembly::ClearanceModelMemo>();
    return RunFunction([workspace, clearance](const config::Configuration& c, const flow::AirframeFlow& f) {
      return trajectory::SimulateTrajectory(f, assembly::MakeStoreCase(c, *clearance), *workspace);
    });
  };
  ExecuteOnOneFlow(state, plan, make_run, threads);
}
BENCHMARK(BM_FinnedMonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A run's configuration from the base document and its realized inputs (patch and strict parse),
// which the planner does once per run to check it and the executor once more to run it: compare
// with the trajectory's cost per run (BM_FinnedMonteCarlo). Argument: 0 without a carriage-check
// memo, 1 with one (as the planner and, since issue 17, the executor materialize runs).
void BM_MaterializeRun(benchmark::State& state) {
  static const StudyPlan plan = BenchPlan(48);
  config::CarriageCheckMemo memo;
  config::CarriageCheckMemo* with = state.range(0) == 1 ? &memo : nullptr;
  std::size_t run = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(MaterializeRun(plan, plan.runs[run], with));
    run = (run + 1) % plan.runs.size();
  }
}
BENCHMARK(BM_MaterializeRun)->ArgName("memo")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// PlanStudy per run (expand, draw, patch, strict parse and checks, flow key, grouping) on a
// sweep of 4 Mach numbers x `samples` Monte Carlo samples on `threads` threads of the finned store on its pylon, with a
// CG dispersion wide enough that some runs are invalid. Reports microseconds per planned run;
// bench/measure_plan_memory.sh measures the bytes per run of `storesep plan`.
//   build/bench/sweep_bench --benchmark_filter=PlanStudy
void BM_PlanStudy(benchmark::State& state) {
  const auto folder = std::filesystem::temp_directory_path() / "storesep_plan_bench";
  std::filesystem::create_directories(folder);
  const nlohmann::json spec = {
      {"base", {{"config", (kSource / "configs/single_sc_finned.json").string()}}},
      {"sweep", {{"axes", {{{"parameter", "mach"}, {"values", {0.3, 0.4, 0.5, 0.6}}}}}}},
      {"monte_carlo", {{"samples", state.range(0)}, {"seed", 1},
                       {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}},
                                        {{"parameter", "mass"}, {"normal", {{"mean", 15.53}, {"stddev", 0.2}}}},
                                        {{"parameter", "cg_x"}, {"uniform", {{"min", -2.5}, {"max", 2.5}}}}}}}}};
  std::ofstream(folder / "plan_spec.json") << spec.dump();
  const auto load = LoadStudySpec(folder / "plan_spec.json", "plan_spec.json");
  if (!load.spec) throw std::runtime_error(load.errors.front());
  tbb::task_arena arena(static_cast<int>(state.range(1)));
  std::size_t runs = 0;
  for (auto _ : state) {
    arena.execute([&] {
      const StudyPlan plan = PlanStudy(*load.spec);
      runs += plan.runs.size();
      benchmark::DoNotOptimize(plan.flows.size());
    });
  }
  // Seconds per run, printed with an SI prefix (u: microseconds).
  state.counters["per_run"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// Arguments: Monte Carlo samples per Mach number, threads.
BENCHMARK(BM_PlanStudy)->Args({250, 1})->Args({2500, 1})->Args({2500, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AirframeFlowBuild(benchmark::State& state) {
  const auto loaded = config::LoadConfiguration(kSource / "configs/single_sc_finned.json");
  for (auto _ : state) benchmark::DoNotOptimize(BuildAirframeFlow(*loaded.configuration));
}
BENCHMARK(BM_AirframeFlowBuild)->Unit(benchmark::kMillisecond);

// A flow of a sweep after the first of its Mach number: the wing-pylon solution is shared
// (WingSolutionCache), so what remains is the body source fits, the placement, the thickness strips
// and the wing-pylon field at this alpha. Argument: 0 fits the bodies (BuildAirframeFlow alone),
// 1 takes them from the study's warm flow::BodySourceFitCache (CachedFlowBuilder).
// Compare with BM_BodySourceFits.
void BM_AirframeFlowBuildSharedWing(benchmark::State& state) {
  const auto loaded = config::LoadConfiguration(kSource / "configs/single_sc_finned.json");
  const auto first = BuildAirframeFlow(*loaded.configuration);
  const FlowBuilder build = state.range(0) == 1 ? CachedFlowBuilder() : FlowBuilder(BuildAirframeFlow);
  for (auto _ : state) benchmark::DoNotOptimize(build(*loaded.configuration, first->WingPylon().Solution()));
}
BENCHMARK(BM_AirframeFlowBuildSharedWing)->ArgName("cached_fits")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The body source fits alone of one flow of configs/single_sc_finned.json (each distinct shape once,
// as AirframeFlow::Build fits them).
void BM_BodySourceFits(benchmark::State& state) {
  const auto loaded = config::LoadConfiguration(kSource / "configs/single_sc_finned.json");
  const config::Configuration& c = *loaded.configuration;
  const flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(c);
  for (auto _ : state) {
    for (const auto& [name, shape] : c.airframe.shapes) {
      flow::SourceFitParams params = options.source_fit;
      params.first_source_fraction = shape.sources.first_source_s_over_length;
      params.spacing_fraction = shape.sources.spacing_over_local_radius;
      benchmark::DoNotOptimize(flow::FitBodySources(geometry::BodyProfile(shape.profile), c.flight.mach, params).Sources().size());
    }
  }
  state.counters["shapes"] = static_cast<double>(c.airframe.shapes.size());
}
BENCHMARK(BM_BodySourceFits)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace storesep::sweep

BENCHMARK_MAIN();
