// Wing-pylon lattice: field interactions per second (vortices with images, and thickness strips)
// and build (layout + influence matrix + right-hand sides) and solve times, for the reference
// configuration and for the 3,072-vortex lattice of the same wing (issue 17). The thickness strips three
// ways: the scalar per-strip sum AddSourceStripVelocity (the path before SourceStripField), the
// batched exact sheets and the batched far-field rules, with the store points at carriage and
// dropped 1 m and 3 m (second argument, in cm).

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <benchmark/benchmark.h>

#include "engine/config/config_reader.hpp"
#include "engine/flow/dense_lu.hpp"
#include "engine/flow/source_strip_field.hpp"
#include "engine/flow/wing_pylon_field.hpp"
#include "engine/flow/wing_pylon_solution.hpp"

namespace {

using storesep::Vec3;
using storesep::Vec3Batch;
namespace flow = storesep::flow;

storesep::config::Configuration Reference() {
  return *storesep::config::LoadConfiguration(std::filesystem::path(STORESEP_SOURCE_DIR) / "configs" /
                                              "single_sc_unfinned.json")
              .configuration;
}

Vec3Batch StorePoints(int n, double drop_m = 0.0) {
  Vec3Batch p(n);
  for (int i = 0; i < n; ++i) p.Set(i, Vec3(-8.15 - 2.44 * i / n, -1.78, 0.58 + drop_m + 0.3 * (i % 3)));
  return p;
}

std::shared_ptr<const flow::WingPylonSolution> Solve(const storesep::config::Configuration& c, int chordwise, int spanwise) {
  auto wing = *c.airframe.wing;
  wing.lattice.chordwise = chordwise;
  wing.lattice.spanwise = spanwise;
  return std::make_shared<const flow::WingPylonSolution>(
      flow::WingPylonSolution::Solve(flow::AssembleWingPylonProblem(wing, c.airframe.pylons, nullptr, {}, 0.4)));
}

void BM_VortexField(benchmark::State& state) {
  const auto config = Reference();
  const flow::WingPylonField field(Solve(config, 4, 12), 0.1);
  const Vec3Batch p = StorePoints(static_cast<int>(state.range(0)));
  Vec3Batch u(p.size());
  for (auto _ : state) {
    field.AddVortexVelocity(p, u);
    benchmark::DoNotOptimize(u.x.data());
  }
  // One interaction: one field point and one horseshoe or its image (three legs).
  state.counters["interactions_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * p.size() * 2.0 * field.Solution()->Lattice().size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VortexField)->Arg(64)->Arg(1024);

enum class StripPath { kScalarSum, kBatchedExact, kBatchedFarField };

void ThicknessField(benchmark::State& state, StripPath path) {
  const auto config = Reference();
  auto solution = Solve(config, 4, 12);
  const auto& strips = solution->Strips();
  const flow::SourceStripField wing(strips.wing), pylon(strips.pylon);
  const Vec3Batch p = StorePoints(static_cast<int>(state.range(0)), 0.01 * static_cast<double>(state.range(1)));
  Vec3Batch u(p.size());
  for (auto _ : state) {
    switch (path) {
      case StripPath::kScalarSum:
        flow::AddSourceStripVelocity(strips.wing, p, u);
        flow::AddSourceStripVelocity(strips.pylon, p, u);
        break;
      case StripPath::kBatchedExact:
        wing.AddExactVelocity(p, u);
        pylon.AddExactVelocity(p, u);
        break;
      case StripPath::kBatchedFarField:
        wing.AddVelocity(p, u);
        pylon.AddVelocity(p, u);
        break;
    }
    benchmark::DoNotOptimize(u.x.data());
  }
  state.counters["interactions_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * p.size() * (strips.wing.size() + strips.pylon.size()), benchmark::Counter::kIsRate);
}
void BM_ThicknessFieldScalarSum(benchmark::State& state) { ThicknessField(state, StripPath::kScalarSum); }
void BM_ThicknessFieldBatchedExact(benchmark::State& state) { ThicknessField(state, StripPath::kBatchedExact); }
void BM_ThicknessFieldFarField(benchmark::State& state) { ThicknessField(state, StripPath::kBatchedFarField); }
BENCHMARK(BM_ThicknessFieldScalarSum)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});
BENCHMARK(BM_ThicknessFieldBatchedExact)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});
BENCHMARK(BM_ThicknessFieldFarField)->ArgNames({"points", "drop_cm"})->Args({64, 0})->Args({64, 100})->Args({64, 300});

// The lattice of the AVL comparison in issue 17: 3,072 vortices, the reference wing at 12 x 255
// elements and its pylon at 4 x 3. range(2): pylon rows (the pylon keeps 4 chordwise);
// range(3): 1 to assemble and solve the antisymmetric part too (sideslip, roll and yaw), 0 for
// the symmetric part only (what a flow without sideslip, roll or yaw rate builds); range(4): thickness-strip columns (1, the default, or 0: one per lattice column).
struct LatticeCase {
  storesep::geometry::WingDescription wing;
  std::vector<storesep::geometry::PylonDescription> pylons;
  flow::WingPylonOptions options;
};

LatticeCase CaseOf(const benchmark::State& state) {
  const auto config = Reference();
  LatticeCase c{*config.airframe.wing, config.airframe.pylons, {}};
  c.wing.lattice.chordwise = static_cast<int>(state.range(0));
  c.wing.lattice.spanwise = static_cast<int>(state.range(1));
  for (auto& pylon : c.pylons) pylon.lattice.spanwise = static_cast<int>(state.range(2));
  c.options.thickness.spanwise_strips = static_cast<int>(state.range(4));
  return c;
}

void BM_BuildAndSolve(benchmark::State& state) {
  const LatticeCase c = CaseOf(state);
  const bool with_antisymmetric = state.range(3) != 0;
  int n = 0;
  flow::LatticeLuInfo lu;
  for (auto _ : state) {
    // As AirframeFlow::Build: the antisymmetric matrix is not even assembled for a symmetric flow.
    auto problem = flow::AssembleWingPylonProblem(c.wing, c.pylons, nullptr, {}, 0.4, c.options, with_antisymmetric);
    n = problem.lattice.size();
    const auto solution = flow::WingPylonSolution::Solve(std::move(problem), with_antisymmetric);
    benchmark::DoNotOptimize(solution.Circulation(0.1).data());
    lu = solution.SymmetricLu();
  }
  state.counters["n_vortices"] = n;
  // The symmetric matrix's LU: 1 in mixed precision, with its refinement steps.
  state.counters["mixed"] = lu.precision == flow::LuPrecision::kMixed;
  state.counters["refinement_steps"] = lu.refinement_steps;
  state.SetLabel(flow::DenseLuBackend());  // which library factored (cmake/StoresepOpenBlas.cmake)
}
const std::vector<std::string> kLatticeArgs = {"chordwise", "spanwise", "pylon_rows", "antisym", "strip_cols"};
BENCHMARK(BM_BuildAndSolve)->ArgNames(kLatticeArgs)->Args({4, 12, 2, 1, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildAndSolve)->ArgNames(kLatticeArgs)->Args({12, 248, 2, 1, 1})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BuildAndSolve)
    ->ArgNames(kLatticeArgs)
    ->Args({12, 255, 3, 0, 1})
    ->Args({12, 255, 3, 1, 1})
    ->Args({12, 255, 3, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The symmetric matrix of the 3,072-vortex lattice factored and solved for its three per-unit
// right-hand sides alone (a copy per iteration, not timed), range(5) = 1 in mixed precision
// (float LU + double refinement), 0 in double in place: the LU part of BM_BuildAndSolve.
void BM_LatticeLu(benchmark::State& state) {
  const LatticeCase c = CaseOf(state);
  const auto problem = flow::AssembleWingPylonProblem(c.wing, c.pylons, nullptr, {}, 0.4, c.options, false);
  Eigen::MatrixXd b(problem.influence.rows(), 3);
  b << problem.rhs.alpha_independent, problem.rhs.per_unit_alpha, problem.rhs.per_unit_pitch_rate;
  const auto precision = state.range(5) != 0 ? flow::LuPrecision::kMixed : flow::LuPrecision::kDouble;
  Eigen::MatrixXd matrix, x;
  double rcond = 0.0;
  int steps = 0, mixed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    matrix = problem.influence;
    state.ResumeTiming();
    flow::DenseLu lu(matrix, {.precision = precision});
    x = lu.SolveColumns(b);
    benchmark::DoNotOptimize(x.data());
    rcond = lu.Rcond();
    steps = lu.RefinementSteps();
    mixed = lu.Precision() == flow::LuPrecision::kMixed;
  }
  // After the timed loop: the largest difference from the double solution, relative to max|x|.
  matrix = problem.influence;
  const Eigen::MatrixXd x_double = flow::DenseLu(matrix, {.precision = flow::LuPrecision::kDouble}).SolveColumns(b);
  state.counters["max_rel_dx"] = (x - x_double).cwiseAbs().maxCoeff() / x_double.cwiseAbs().maxCoeff();
  state.counters["rcond"] = rcond;
  state.counters["refinement_steps"] = steps;
  state.counters["mixed"] = mixed;
}
BENCHMARK(BM_LatticeLu)
    ->ArgNames({"chordwise", "spanwise", "pylon_rows", "antisym", "strip_cols", "mixed"})
    ->Args({12, 255, 3, 0, 1, 0})
    ->Args({12, 255, 3, 0, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The path before issue 17, through the public kernels: self + image and self - image matrices
// each with its image kernel, every strip at every control point, LU of a copy. Reports the
// largest difference of its circulations (Gamma_0, Gamma_1, Gamma_beta; m per unit V) from
// WingPylonSolution::Solve's, and their largest magnitude.
void BM_DirectAssemblyAndSolve(benchmark::State& state) {
  const LatticeCase c = CaseOf(state);
  Eigen::VectorXd gamma0, gamma1, gamma_beta;
  for (auto _ : state) {
    auto problem = flow::AssembleWingPylonProblem(c.wing, c.pylons, nullptr, {}, 0.4, c.options);
    const auto& lattice = problem.lattice;
    Vec3Batch external(lattice.size());
    flow::AddSourceStripVelocity(problem.strips.wing, lattice.control_points_I, external);
    flow::AddSourceStripVelocity(problem.strips.pylon, lattice.control_points_I, external);
    const flow::HorseshoeSet horseshoes(lattice.horseshoes);
    const Eigen::MatrixXd symmetric = flow::CalcNormalWashMatrix(horseshoes, lattice.control_points_I, lattice.normals_I,
                                                                 flow::Symmetry::kWithRightPanelImage);
    const Eigen::MatrixXd antisymmetric = flow::CalcNormalWashMatrix(
        horseshoes, lattice.control_points_I, lattice.normals_I, flow::Symmetry::kWithAntisymmetricRightPanelImage);
    const auto rhs = flow::AssembleBoundaryConditions(lattice, problem.stretch, external);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(symmetric), lu_a(antisymmetric);
    gamma0 = lu.solve(rhs.alpha_independent);
    gamma1 = lu.solve(rhs.per_unit_alpha);
    gamma_beta = lu_a.solve(rhs.per_unit_sideslip);
    benchmark::DoNotOptimize(gamma0.data());
  }
  // After the timed loop: not counted.
  const auto solution = flow::WingPylonSolution::Solve(flow::AssembleWingPylonProblem(c.wing, c.pylons, nullptr, {}, 0.4, c.options));
  state.counters["max_abs_dgamma"] = std::max({(solution.AlphaIndependentCirculation() - gamma0).cwiseAbs().maxCoeff(),
                                               (solution.CirculationPerUnitAlpha() - gamma1).cwiseAbs().maxCoeff(),
                                               (solution.AntisymmetricCirculationPerUnitSideslip() - gamma_beta).cwiseAbs().maxCoeff()});
  state.counters["max_abs_gamma"] = std::max({gamma0.cwiseAbs().maxCoeff(), gamma1.cwiseAbs().maxCoeff(), gamma_beta.cwiseAbs().maxCoeff()});
}
BENCHMARK(BM_DirectAssemblyAndSolve)->ArgNames(kLatticeArgs)->Args({4, 12, 2, 1, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DirectAssemblyAndSolve)
    ->ArgNames(kLatticeArgs)
    ->Args({12, 255, 3, 1, 1})
    ->Args({12, 255, 3, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_AssembleOnly(benchmark::State& state) {
  const LatticeCase c = CaseOf(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(flow::AssembleWingPylonProblem(c.wing, c.pylons, nullptr, {}, 0.4, c.options).influence.data());
  }
}
BENCHMARK(BM_AssembleOnly)->ArgNames(kLatticeArgs)->Args({12, 248, 2, 1, 1})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AssembleOnly)
    ->ArgNames(kLatticeArgs)
    ->Args({12, 255, 3, 1, 1})
    ->Args({12, 255, 3, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
