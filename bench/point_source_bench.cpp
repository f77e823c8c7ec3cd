// Throughput of the batched point-source kernel: source/field-point interactions per second.
#include <random>

#include <benchmark/benchmark.h>

#include "engine/flow/point_sources.hpp"

namespace {

using storesep::Vec3;
using storesep::Vec3Batch;
using storesep::flow::PointSourceSet;

// range(0): sources (a store or rack fit has ~60-100, the fuselage ~80-100);
// range(1): field points (a store's stations and fin points per evaluation: ~50-500).
void BM_PointSourceKernel(benchmark::State& state) {
  const auto n_sources = static_cast<Eigen::Index>(state.range(0));
  const auto n_points = static_cast<Eigen::Index>(state.range(1));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const PointSourceSet sources(Vec3::Zero(), Vec3::UnitX(), Eigen::ArrayXd::LinSpaced(n_sources, 0.0, 15.0),
                               Eigen::ArrayXd::Random(n_sources) * 0.01);
  Vec3Batch points(n_points);
  for (Eigen::Index i = 0; i < n_points; ++i) points.Set(i, Vec3(7.5 + 5.0 * uniform(rng), 2.0 + uniform(rng), uniform(rng)));
  Vec3Batch velocity(n_points);
  for (auto _ : state) {
    sources.AddInducedVelocity(points, velocity);
    benchmark::DoNotOptimize(velocity.x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_sources * n_points);
}
BENCHMARK(BM_PointSourceKernel)->Args({64, 64})->Args({100, 256})->Args({100, 1000})->Args({1000, 4096});

}  // namespace

BENCHMARK_MAIN();
