// Benchmarks of the store equations of motion: one state-derivative evaluation (the per-stage
// cost added to the loads evaluation), and a whole 1 s torque-free tumbling trajectory.

#include <boost/numeric/odeint.hpp>
#include <benchmark/benchmark.h>

#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/gravity.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/dynamics/state_derivative.hpp"

namespace storesep::dynamics {
namespace {

MassProperties BenchStore() {
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  return MassProperties::AboutCenterOfMass(250.0, Vec3(-0.1, 0.02, 0.04), r * Vec3(2.0, 30.0, 31.0).asDiagonal() * r.transpose());
}

StateArray BenchState() {
  RigidBodyState s;
  s.p_AO_A = Vec3(-4.0, 1.0, 1.2);
  s.v_AO_A = Vec3(0.5, 0.0, 5.0);
  s.q_AB = QuaternionFromYawPitchRoll({0.1, -0.2, 0.3});
  s.w_AB_B = Vec3(1.2, -0.8, 0.4);
  return PackState(s);
}

void BM_StateDerivative(benchmark::State& bench) {
  const MassProperties mp = BenchStore();
  const Vec3 g_A = CalcGravityInAircraftFrame(0.05, 0.0);
  auto loads = [](double, const RigidBodyState& s) {
    return BodyLoads{Vec3(-200.0, 30.0, -1500.0), Vec3(10.0, -300.0, 20.0) - 5.0 * s.w_AB_B};
  };
  StateArray x = BenchState(), dxdt{};
  double t = 0.0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(x);
    CalcStateDerivative(mp, g_A, loads, x, dxdt, t);
    benchmark::DoNotOptimize(dxdt);
  }
}
BENCHMARK(BM_StateDerivative);

void BM_TorqueFreeTrajectory1s(benchmark::State& bench) {
  namespace odeint = boost::numeric::odeint;
  const MassProperties mp = BenchStore();
  const double tol = bench.range(0) == 0 ? 1e-8 : 1e-12;
  auto rhs = [&mp](const StateArray& x, StateArray& dxdt, double t) {
    CalcStateDerivative(mp, Vec3::Zero(), NoLoads{}, x, dxdt, t);
  };
  std::size_t steps = 0;
  for (auto _ : bench) {
    StateArray x = BenchState();
    steps = odeint::integrate_adaptive(odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<StateArray>()),
                                       rhs, x, 0.0, 1.0, 1e-3);
    benchmark::DoNotOptimize(x);
  }
  bench.counters["steps"] = static_cast<double>(steps);
  bench.counters["tol"] = tol;
}
BENCHMARK(BM_TorqueFreeTrajectory1s)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace storesep::dynamics

BENCHMARK_MAIN();
