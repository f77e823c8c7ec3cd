// Cost of the clearance evaluation on the finned reference store (configs/single_sc_finned.json):
// one store-to-component distance, one output-time sample (nearest component), and the tracker's
// work per integrator step along the first 0.3 s of a ballistic drop from the release point (the
// steps where the store is near the pylon, the expensive part), to set against a load evaluation
// (trajectory_bench BM_FinnedStoreLoadEvaluation).

#include <filesystem>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/clearance/clearance_tracker.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/trajectory/simulate.hpp"
#include "engine/trajectory/store_case.hpp"
#include "engine/trajectory/trajectory_clearance.hpp"

namespace {

using namespace storesep;

const config::Configuration& FinnedStore() {
  static const config::Configuration config =
      *config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs/single_sc_finned.json").configuration;
  return config;
}

const trajectory::StoreCase& FinnedCase() {
  static const trajectory::StoreCase store_case = assembly::MakeStoreCase(FinnedStore());
  return store_case;
}

/// Counts the nearest-point queries a distance makes (the unit of work of the clearance evaluation).
class CountingSurface final : public clearance::ClearanceSurface {
 public:
  explicit CountingSurface(const clearance::ClearanceSurface& surface) : surface_(surface) {}
  clearance::SurfacePoint Closest(const Vec3& p_A) const override {
    ++queries_;
    return surface_.Closest(p_A);
  }
  clearance::SurfacePoint ClosestWithin(const Vec3& p_A, double upper_bound_m) const override {
    ++queries_;
    return surface_.ClosestWithin(p_A, upper_bound_m);
  }
  const clearance::Aabb& Bounds() const override { return surface_.Bounds(); }
  long Queries() const { return queries_; }

 private:
  const clearance::ClearanceSurface& surface_;
  mutable long queries_ = 0;
};

/// Ballistic drop from the release state, pitching nose up at 20 deg/s.
clearance::StorePose DropPose(double t) {
  const auto& c = FinnedCase();
  clearance::StorePose pose = trajectory::PoseOf(c.initial_state);
  pose.p_AO_A += c.initial_state.v_AO_A * t + 0.5 * c.flight.g_A * t * t;
  pose.v_AO_A = c.initial_state.v_AO_A + c.flight.g_A * t;
  const double q = 20.0 * units::kRadiansPerDegree;
  pose.R_AB = pose.R_AB * Eigen::AngleAxisd(q * t, Vec3::UnitY()).toRotationMatrix();
  pose.w_AB_B = Vec3(0.0, q, 0.0);
  return pose;
}

void BM_ClearanceModelBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(assembly::MakeClearanceModel(FinnedStore())->Components().size());
}
BENCHMARK(BM_ClearanceModelBuild)->Unit(benchmark::kMillisecond);

void BM_StoreToComponentDistance(benchmark::State& state) {
  const auto& model = *FinnedCase().clearance_model;
  const auto& component = model.Components().at(static_cast<std::size_t>(state.range(0)));
  const clearance::StorePose pose = DropPose(0.0);
  for (auto _ : state) benchmark::DoNotOptimize(model.Store().DistanceTo(*component.surface, pose).signed_distance_m);
  const CountingSurface counting(*component.surface);
  benchmark::DoNotOptimize(model.Store().DistanceTo(counting, pose).signed_distance_m);
  state.counters["closest_queries"] = static_cast<double>(counting.Queries());
  state.SetLabel(component.name);
}
BENCHMARK(BM_StoreToComponentDistance)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_ClearanceSample(benchmark::State& state) {
  const auto& c = FinnedCase();
  clearance::ClearanceTracker tracker(*c.clearance_model, c.clearance, c.carriage_state.p_AO_A, c.ejector_direction_A);
  tracker.SetStrokeEnded(0.0);
  const clearance::StorePose pose = DropPose(0.0);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.Sample(0.0, pose).miss_distance_m);
}
BENCHMARK(BM_ClearanceSample)->Unit(benchmark::kMicrosecond);

void BM_ClearancePerIntegratorStep(benchmark::State& state) {
  const auto& c = FinnedCase();
  const double step = 0.005;
  const int steps = 60;
  long evaluations = 0;
  for (auto _ : state) {
    clearance::ClearanceTracker tracker(*c.clearance_model, c.clearance, c.carriage_state.p_AO_A, c.ejector_direction_A);
    tracker.SetStrokeEnded(0.0);
    benchmark::DoNotOptimize(tracker.Start(0.0, DropPose(0.0)));
    for (int k = 0; k < steps; ++k) benchmark::DoNotOptimize(tracker.Step(k * step, (k + 1) * step, DropPose));
    evaluations = tracker.DistanceEvaluations();
  }
  state.counters["distance_evaluations_per_step"] = static_cast<double>(evaluations) / (steps + 1);
  state.counters["per_step_s"] =
      benchmark::Counter(steps + 1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClearancePerIntegratorStep)->Unit(benchmark::kMillisecond);

/// The case's clearance model with every component's queries counted (same surfaces, same store).
struct CountingModel {
  std::shared_ptr<const clearance::AirframeClearanceModel> original;  ///< owns the counted surfaces
  std::vector<const CountingSurface*> counters;
  std::shared_ptr<const clearance::AirframeClearanceModel> model;
};
CountingModel MakeCountingModel(std::shared_ptr<const clearance::AirframeClearanceModel> model) {
  CountingModel counting;
  counting.original = std::move(model);
  const clearance::AirframeClearanceModel& original = *counting.original;
  std::vector<clearance::ClearanceComponent> components;
  for (const auto& c : original.Components()) {
    auto surface = std::make_unique<CountingSurface>(*c.surface);
    counting.counters.push_back(surface.get());
    components.push_back({c.name, c.kind, c.owner, std::move(surface)});
  }
  counting.model = std::make_shared<const clearance::AirframeClearanceModel>(
      std::move(components), std::make_unique<const clearance::StoreSurface>(original.Store()),
      original.CarryingComponents());
  return counting;
}

/// The whole 1-s finned trajectory (tabulated 1: the field table, as field_table_bench) with
/// clearance tracking (clearance 1) or without (0): the difference is the clearance's cost per
/// trajectory. Counters: distance evaluations and nearest-point queries per trajectory, and the
/// queries of the busiest components.
void BM_FinnedTrajectoryClearance(benchmark::State& state) {
  const auto& config = FinnedStore();
  flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
  if (state.range(0) == 1) {
    options.field_evaluation = flow::FieldEvaluation::kTabulated;
    options.field_table.reach_time_s = config.trajectory.end_time_s;
  }
  static std::map<int, std::unique_ptr<const flow::AirframeFlow>> flows;
  auto& airframe = flows[static_cast<int>(state.range(0))];
  if (!airframe) airframe = std::make_unique<const flow::AirframeFlow>(flow::AirframeFlow::Build(config.airframe, options));
  trajectory::StoreCase store_case = assembly::MakeStoreCase(config);
  store_case.integration.record_loads = false;
  const CountingModel counting = MakeCountingModel(store_case.clearance_model);
  if (state.range(1) == 0) store_case.clearance_model.reset();
  trajectory::TrajectoryWorkspace workspace;
  trajectory::TrajectoryResult result;
  for (auto _ : state) {
    result = trajectory::SimulateTrajectory(*airframe, store_case, workspace);
    benchmark::DoNotOptimize(result.t_end_s);
  }
  if (state.range(1) == 1) {
    store_case.clearance_model = counting.model;
    result = trajectory::SimulateTrajectory(*airframe, store_case, workspace);
    long queries = 0;
    for (std::size_t c = 0; c < counting.counters.size(); ++c) {
      queries += counting.counters[c]->Queries();
      if (counting.counters[c]->Queries() > 0) {
        state.counters["q_" + counting.model->Components()[c].name] = static_cast<double>(counting.counters[c]->Queries());
      }
    }
    state.counters["closest_queries"] = static_cast<double>(queries);
    state.counters["distance_evaluations"] = static_cast<double>(result.clearance.distance_evaluations);
  }
  state.counters["accepted_steps"] = result.accepted_steps;
}
BENCHMARK(BM_FinnedTrajectoryClearance)
    ->ArgNames({"tabulated", "clearance"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
