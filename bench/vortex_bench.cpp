// Horseshoe-vortex kernel throughput: items = horseshoe x field-point interactions (an image
// counts as a second interaction).
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/flow/horseshoe_vortex.hpp"

namespace storesep::flow {
namespace {

struct Problem {
  HorseshoeSet horseshoes;
  Eigen::ArrayXd circulation;
  Vec3Batch points;
};

Problem MakeProblem(int n_horseshoes, int n_points) {
  std::mt19937_64 engine(42);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  };
  std::vector<Horseshoe> list;
  for (int j = 0; j < n_horseshoes; ++j) {
    list.push_back(MakeReportHorseshoe(Vec3(uniform(-4, -2), uniform(-5, -1), uniform(-0.1, 0.1)), 0.1,
                                       uniform(0.3, 0.6), j % 5 == 4 ? -1.5707963267948966 : 0.05, 0.01));
  }
  Problem p{HorseshoeSet(list), Eigen::ArrayXd::Ones(n_horseshoes), Vec3Batch(n_points)};
  for (int i = 0; i < n_points; ++i) p.points.Set(i, Vec3(uniform(-5, -2), uniform(-4, -2), uniform(0.3, 1.0)));
  return p;
}

void BM_AddHorseshoeVelocity(benchmark::State& state) {
  const Problem p = MakeProblem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Symmetry symmetry = state.range(2) != 0 ? Symmetry::kWithRightPanelImage : Symmetry::kNone;
  Vec3Batch v(p.points.size());
  for (auto _ : state) {
    AddHorseshoeVelocity(p.horseshoes, p.circulation, p.points, symmetry, v);
    benchmark::DoNotOptimize(v.x.data());
    benchmark::ClobberMemory();
  }
  const std::int64_t per_call = state.range(0) * state.range(1) * (symmetry == Symmetry::kNone ? 1 : 2);
  state.SetItemsProcessed(state.iterations() * per_call);
}
BENCHMARK(BM_AddHorseshoeVelocity)
    ->ArgNames({"horseshoes", "points", "image"})
    ->Args({200, 64, 0})
    ->Args({200, 64, 1})
    ->Args({800, 256, 1})
    ->Args({50, 1024, 1});

void BM_SingleHorseshoe(benchmark::State& state) {
  const Problem p = MakeProblem(64, 64);
  for (auto _ : state) {
    Vec3 sum = Vec3::Zero();
    for (Eigen::Index j = 0; j < p.horseshoes.size(); ++j) {
      const Horseshoe h = p.horseshoes(j);
      for (Eigen::Index i = 0; i < p.points.size(); ++i) sum += CalcHorseshoeVelocityPerUnitCirculation(h, p.points(i));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 64 * 64);
}
BENCHMARK(BM_SingleHorseshoe);

void BM_NormalWashMatrix(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = MakeProblem(n, n);
  Vec3Batch normals(n);
  normals.z.setOnes();
  for (auto _ : state) {
    Eigen::MatrixXd a = CalcNormalWashMatrix(p.horseshoes, p.points, normals, Symmetry::kWithRightPanelImage);
    benchmark::DoNotOptimize(a.data());
  }
  state.SetItemsProcessed(state.iterations() * 2 * n * n);
}
BENCHMARK(BM_NormalWashMatrix)->Arg(300);

}  // namespace
}  // namespace storesep::flow

BENCHMARK_MAIN();
