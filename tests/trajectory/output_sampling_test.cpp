// Output sampling without load evaluations (IntegrationOptions::record_loads) and the
// allocation-free load evaluation of the trajectory's inner loop.

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "engine/trajectory/simulate.hpp"
#include "engine/trajectory/store_aerodynamics.hpp"
#include "tests/trajectory/bundled_configs.hpp"

// Counting allocator: every malloc (Eigen's arrays, std::vector through operator new) counts while
// g_counting is set. glibc's __libc_* entry points do the work.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void Count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace
extern "C" {
void* malloc(std::size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  Count();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  Count();
  return __libc_realloc(p, size);
}
}

namespace storesep::trajectory {
namespace {

using testing::Bundled;
using testing::Parse;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(OutputSampling, WithoutTheLoadsChannelsEveryOtherChannelIsBitIdentical) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
  StoreCase with_loads = assembly::MakeStoreCase(config);
  StoreCase without_loads = assembly::MakeStoreCase(config);
  without_loads.integration.record_loads = false;
  TrajectoryWorkspace workspace;
  const TrajectoryResult a = SimulateTrajectory(airframe, with_loads, workspace);
  const TrajectoryResult b = SimulateTrajectory(airframe, without_loads, workspace);
  ASSERT_EQ(a.status, TrajectoryStatus::kReachedEndTime) << a.message;
  ASSERT_EQ(b.status, a.status);

  int loads_channels = 0;
  for (const HistoryChannelDefinition& d : HistoryChannelDefinitions()) {
    loads_channels += d.needs_loads;
    EXPECT_NE(a.history.Find(d.name), nullptr) << d.name;
    EXPECT_EQ(b.history.Find(d.name) != nullptr, !d.needs_loads) << d.name;
  }
  EXPECT_EQ(loads_channels, 16);  // alpha_deg .. q_inf_s_Pa
  ASSERT_EQ(b.history.channels.size() + 16, a.history.channels.size());
  ASSERT_EQ(b.history.t_s, a.history.t_s);
  for (const Channel& channel : b.history.channels) {
    const Channel* reference = a.history.Find(channel.name);
    ASSERT_NE(reference, nullptr);
    ASSERT_EQ(channel.values.size(), reference->values.size());
    for (std::size_t k = 0; k < channel.values.size(); ++k) {
      ASSERT_TRUE(SameBits(channel.values[k], reference->values[k])) << channel.name << " at " << a.history.t_s[k];
    }
  }
  // The integration and what is derived from it are the same.
  EXPECT_EQ(b.derivative_evaluations, a.derivative_evaluations);
  EXPECT_EQ(b.accepted_steps, a.accepted_steps);
  EXPECT_TRUE(SameBits(b.clearance.min_distance_m, a.clearance.min_distance_m));
  EXPECT_EQ(b.clearance.verdict.safe, a.clearance.verdict.safe);
}

TEST(OutputSampling, AChannelListNeedsTheLoadsOnlyWhenItNamesALoadsChannel) {
  const std::string position[] = {"dxi_m", "dzeta_m", "dtheta_deg", "miss_distance_m"};
  const std::string with_cn[] = {"dxi_m", "CN"};
  const std::string unknown[] = {"no_such_channel"};
  EXPECT_FALSE(AnyHistoryChannelNeedsLoads(position));
  EXPECT_TRUE(AnyHistoryChannelNeedsLoads(with_cn));
  EXPECT_TRUE(AnyHistoryChannelNeedsLoads(unknown));
}

TEST(LoadEvaluation, AllocatesNothingOnceItsWorkspaceIsSized) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  const flow::AirframeFlow airframe = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
  const StoreCase store_case = assembly::MakeStoreCase(config);
  const StoreAerodynamics aerodynamics(store_case);
  AerodynamicsWorkspace workspace;
  dynamics::RigidBodyState state = store_case.initial_state;
  double normal = aerodynamics.Evaluate(airframe, state, workspace).total.normal;  // sizes the workspace
  // The counter sees allocations at all (it is not optimised away).
  g_allocations = 0;
  g_counting = true;
  void* probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.load(), 1);

  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 50; ++i) {
    // Moving, pitching and rolling: every branch of the field and loads code a trajectory takes.
    state.p_AO_A.z() += 0.01;
    state.v_AO_A = Vec3(0.1, 0.02, 3.0);
    state.w_AB_B = Vec3(0.5, 0.3, -0.1);
    state.q_AB = (state.q_AB * Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Vec3(0.3, 1.0, 0.1).normalized()))).normalized();
    normal += aerodynamics.Evaluate(airframe, state, workspace, 0.01 * i).total.normal;
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "allocations in 50 load evaluations";
  EXPECT_TRUE(std::isfinite(normal));

  // A whole trajectory allocates for its history, the integrator and the clearance tracker, but
  // not per load evaluation.
  TrajectoryWorkspace trajectory_workspace;
  StoreCase quiet = store_case;
  quiet.integration.record_loads = false;
  (void)SimulateTrajectory(airframe, quiet, trajectory_workspace);
  g_allocations = 0;
  g_counting = true;
  const TrajectoryResult result = SimulateTrajectory(airframe, quiet, trajectory_workspace);
  g_counting = false;
  std::printf("[ measured ] one trajectory: %ld allocations for %d load evaluations\n", g_allocations.load(),
              result.derivative_evaluations);
  EXPECT_LT(g_allocations.load(), result.derivative_evaluations);
}

/// Allocations of one trajectory of `store_case` (after a first run has sized the workspace) and
/// its load evaluations.
struct AllocationCount {
  long allocations = 0;
  int evaluations = 0;
};
AllocationCount CountTrajectoryAllocations(const flow::AirframeFlow& airframe, const StoreCase& store_case) {
  TrajectoryWorkspace workspace;
  (void)SimulateTrajectory(airframe, store_case, workspace);
  g_allocations = 0;
  g_counting = true;
  const TrajectoryResult result = SimulateTrajectory(airframe, store_case, workspace);
  g_counting = false;
  EXPECT_EQ(result.status, TrajectoryStatus::kReachedEndTime) << result.message;
  return {g_allocations.load(), result.derivative_evaluations};
}

// Issue 17, "no allocation per load evaluation", over a whole trajectory with either field
// evaluation and with the loads channels (their extra evaluations) on: a tighter tolerance makes
// the integrator take more steps and evaluations on the same output grid, and the allocation count
// must not grow with them. The history is reserved for its output grid, so its channels do not
// reallocate as they fill either: what is left is a fixed number per trajectory.
TEST(LoadEvaluation, ATrajectoryAllocatesTheSameWhateverItsEvaluationCount) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  flow::AirframeFlowOptions tabulated_options = assembly::AirframeFlowOptionsFor(config);
  tabulated_options.field_evaluation = flow::FieldEvaluation::kTabulated;
  tabulated_options.field_table.reach_time_s = config.trajectory.end_time_s;
  const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
  const flow::AirframeFlow tabulated = flow::AirframeFlow::WithFieldTable(direct, config.airframe, tabulated_options.field_table);
  ASSERT_NE(tabulated.Table(), nullptr);
  const StoreCase store_case = assembly::MakeStoreCase(config);
  StoreCase tight = store_case;
  tight.integration.relative_tolerance = 1e-10;
  tight.integration.absolute_tolerance = 1e-12;
  for (const flow::AirframeFlow* airframe : {&direct, &tabulated}) {
    const AllocationCount reference = CountTrajectoryAllocations(*airframe, store_case);
    const AllocationCount more = CountTrajectoryAllocations(*airframe, tight);
    std::printf("[ measured ] %s: %ld allocations for %d load evaluations, %ld for %d\n",
                airframe->Table() ? "tabulated" : "direct", reference.allocations, reference.evaluations,
                more.allocations, more.evaluations);
    ASSERT_GT(more.evaluations, reference.evaluations + 100);
    EXPECT_EQ(more.allocations, reference.allocations) << (airframe->Table() ? "tabulated" : "direct");
    // Per trajectory: the history's channels and times, the integrator, the clearance tracker.
    EXPECT_LT(reference.allocations, 120) << (airframe->Table() ? "tabulated" : "direct");
  }
}

}  // namespace
}  // namespace storesep::trajectory
