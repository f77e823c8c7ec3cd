// One source-doublet body-loads evaluation (report App. III) on the report's store Sc: the
// per-evaluation solve with the prefactored gains and the pressure integration, and (for
// comparison) the slender-body path and the one-off model build.

#include <numbers>

#include <benchmark/benchmark.h>

#include "engine/loads/body_loads.hpp"
#include "engine/loads/body_stations.hpp"
#include "engine/loads/source_doublet_body.hpp"

namespace {

using namespace storesep;
constexpr double kFoot = 0.3048;

geometry::BodyProfile StoreSc() {
  geometry::ProfileSegment nose, cylinder;
  nose.shape = geometry::ProfileSegment::Shape::kTangentOgive;
  nose.length_m = 2.5 * kFoot;
  nose.radius_end_m = 0.625 * kFoot;
  cylinder.length_m = 5.5 * kFoot;
  cylinder.radius_start_m = cylinder.radius_end_m = 0.625 * kFoot;
  geometry::BodyProfileSpec spec;
  spec.segments = {nose, cylinder};
  spec.base = geometry::BaseKind::kOpen;
  return geometry::BodyProfile(spec);
}

struct Case {
  geometry::BodyProfile body = StoreSc();
  loads::BodyStations stations;
  loads::ReferenceGeometry reference;
  loads::AxialVelocities velocities;
  explicit Case(int nodes) : stations(loads::MakeBodyStations(body, 0.7 * body.Length(), nodes)) {
    const double a = body.MaxRadius();
    reference = {std::numbers::pi * a * a, 2 * a, 4.0 * kFoot};
    velocities.v_star = Eigen::ArrayXd::LinSpaced(stations.size(), 0.05, 0.02);
    velocities.w_star = Eigen::ArrayXd::LinSpaced(stations.size(), 0.2, 0.1);
  }
};

void BM_SourceDoubletEvaluation(benchmark::State& state) {
  const Case c(static_cast<int>(state.range(0)));
  const loads::SourceDoubletBody model(c.body, c.stations);
  loads::SourceDoubletWorkspace workspace = model.MakeWorkspace();
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.ComputeLoads(c.velocities, c.reference, 1.2, workspace));
  }
  state.counters["singularities"] = static_cast<double>(model.SingularityStations().size());
  state.counters["stations"] = static_cast<double>(c.stations.size());
}
BENCHMARK(BM_SourceDoubletEvaluation)->Arg(20)->Arg(40);

void BM_SlenderBodyEvaluation(benchmark::State& state) {
  const Case c(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(loads::ComputeBodyLoads(c.stations, c.velocities, c.reference, 1.2));
  }
}
BENCHMARK(BM_SlenderBodyEvaluation)->Arg(20)->Arg(40);

void BM_SourceDoubletBuild(benchmark::State& state) {
  const Case c(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(loads::SourceDoubletBody(c.body, c.stations));
}
BENCHMARK(BM_SourceDoubletBuild)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
