// The shard partition: every run in exactly one shard for N = 1..7 (real plans with invalid runs and
// bare groups), determinism, whole groups unless split, and balance against a brute-force optimum
// (Graham's bound for longest-processing-time-first list scheduling).

#include <algorithm>
#include <functional>
#include <numeric>
#include <set>

#include <gtest/gtest.h>

#include "sweep/planner.hpp"
#include "sweep/shard_partition.hpp"
#include "sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;

// Every run 0..run_count-1 in exactly one shard, each shard's runs ascending.
void ExpectExactCover(const ShardPartition& partition, std::uint64_t run_count, const std::string& what) {
  std::vector<int> seen(run_count, 0);
  for (const Shard& shard : partition.shards) {
    EXPECT_TRUE(std::is_sorted(shard.runs.begin(), shard.runs.end())) << what;
    for (std::uint64_t id : shard.runs) {
      ASSERT_LT(id, run_count) << what;
      ++seen[id];
    }
  }
  for (std::uint64_t id = 0; id < run_count; ++id) EXPECT_EQ(seen[id], 1) << what << ": run " << id;
}

// Two store heights (the lower one is invalid: the store overlaps its pylon) x two Mach x 2 alpha x
// 6 samples: 48 runs, 24 of them invalid, 4 flows of 6 runs.
json StudyWithInvalidRuns() {
  return {{"sweep", {{"axes", {{{"pointer", "/stores/0/nose/zeta"}, {"name", "store_zeta"}, {"values", {1.893, 1.2}}},
                               {{"parameter", "mach"}, {"values", {0.4, 0.6}}},
                               {{"parameter", "alpha_deg"}, {"values", {0.0, 4.0}}}}}}},
          {"monte_carlo", {{"samples", 6}, {"seed", 3},
                           {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}}}}}}};
}

TEST(ShardPartition, EveryRunOfARealPlanIsInExactlyOneShardForOneToSevenShards) {
  const auto folder = testing::ScratchFolder("shard_partition_plan");
  const StudyPlan plan = PlanStudy(testing::SpecOrDie(folder, StudyWithInvalidRuns()));
  ASSERT_EQ(plan.run_count, 48u);
  ASSERT_EQ(plan.invalid_runs, 24u);
  ASSERT_EQ(plan.flows.size(), 4u);
  for (std::size_t n = 1; n <= 7; ++n) {
    const ShardPartition partition = PartitionStudy(plan, n);
    ASSERT_EQ(partition.shards.size(), n);
    ExpectExactCover(partition, plan.run_count, std::to_string(n) + " shards");
    // A shard's flows are exactly the flows of its valid runs.
    for (const Shard& shard : partition.shards) {
      std::set<std::size_t> flows;
      std::size_t invalid = 0;
      for (std::uint64_t id : shard.runs) {
        if (plan.runs[id].valid) flows.insert(static_cast<std::size_t>(plan.runs[id].flow_index));
        else ++invalid;
      }
      EXPECT_EQ(std::vector<std::size_t>(flows.begin(), flows.end()), shard.flows);
      EXPECT_EQ(invalid, shard.invalid_runs);
    }
  }
}

TEST(ShardPartition, EveryRunOfBareGroupsIsInExactlyOneShard) {
  // Interleaved groups (run = point x samples + sample with the flow varying fastest), sizes 1..9,
  // some runs in no group.
  std::vector<std::vector<std::uint64_t>> groups(9);
  std::uint64_t id = 0;
  for (std::size_t round = 0; round < 9; ++round) {
    for (std::size_t g = round; g < groups.size(); ++g) groups[g].push_back(id++);
    ++id;  // an invalid run
  }
  for (auto& runs : groups) std::sort(runs.begin(), runs.end());
  for (std::size_t n = 1; n <= 7; ++n) {
    for (double build : {0.0, 3.0, 100.0}) {
      const ShardPartition partition = PartitionGroups(groups, id, n, {.flow_build_runs = build});
      ExpectExactCover(partition, id, std::to_string(n) + " shards, build " + std::to_string(build));
    }
  }
}

TEST(ShardPartition, IsDeterministicAndKeepsGroupsWholeUnlessOneExceedsTheShare) {
  const std::vector<std::vector<std::uint64_t>> groups = {{0, 1, 2}, {3, 4}, {5, 6, 7, 8}, {9}, {10, 11, 12}};
  const ShardPartition a = PartitionGroups(groups, 13, 3, {.flow_build_runs = 2.0});
  const ShardPartition b = PartitionGroups(groups, 13, 3, {.flow_build_runs = 2.0});
  ASSERT_EQ(a.shards.size(), b.shards.size());
  for (std::size_t s = 0; s < a.shards.size(); ++s) EXPECT_EQ(a.shards[s].runs, b.shards[s].runs);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_TRUE(a.split_flows.empty());
  // Costs 5, 4, 6, 3, 5 (total 23, share 7.67, none split). LPT by hand: 6 -> s1; 5 -> s2; 5 -> s3;
  // 4 -> s2 (loads 6, 5, 5: the lower of the tied); 3 -> s3 (loads 6, 9, 5).
  EXPECT_EQ(a.shards[0].runs, (std::vector<std::uint64_t>{5, 6, 7, 8}));
  EXPECT_EQ(a.shards[1].runs, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.shards[2].runs, (std::vector<std::uint64_t>{9, 10, 11, 12}));
  EXPECT_DOUBLE_EQ(a.shards[0].cost, 6.0);
  EXPECT_DOUBLE_EQ(a.shards[1].cost, 9.0);
  EXPECT_DOUBLE_EQ(a.shards[2].cost, 8.0);
  // Another partition has another hash.
  EXPECT_NE(a.hash, PartitionGroups(groups, 13, 2, {.flow_build_runs = 2.0}).hash);
}

TEST(ShardPartition, SplitsOnlyWhenThatLowersTheLargestShardCost) {
  // Four groups of 8 (cost 9) on 5 shards: split in two (cost 5 each) three shards would carry two
  // pieces (10 > 9), so the groups stay whole and one shard idles.
  std::vector<std::vector<std::uint64_t>> groups(4);
  for (std::uint64_t id = 0; id < 32; ++id) groups[id / 8].push_back(id);
  const ShardPartition partition = PartitionGroups(groups, 32, 5, {.flow_build_runs = 1.0});
  EXPECT_TRUE(partition.split_flows.empty());
  double makespan = 0.0;
  for (const Shard& shard : partition.shards) makespan = std::max(makespan, shard.cost);
  EXPECT_DOUBLE_EQ(makespan, 9.0);
  // On 16 shards (share 2.25) quarters of cost 3 go one per shard: split.
  EXPECT_EQ(PartitionGroups(groups, 32, 16, {.flow_build_runs = 1.0}).split_flows.size(), 4u);
}

TEST(ShardPartition, SplitsAGroupLargerThanItsShareIntoConsecutivePiecesOnDistinctShards) {
  std::vector<std::uint64_t> big(100);
  std::iota(big.begin(), big.end(), 0);
  const std::vector<std::vector<std::uint64_t>> one_group = {big};
  for (std::size_t n = 2; n <= 7; ++n) {
    // Cost 120, share 120 / n: ceil(n) = n pieces, one per shard, sizes differing by at most one.
    const ShardPartition partition = PartitionGroups(one_group, 100, n, {.flow_build_runs = 20.0});
    ASSERT_EQ(partition.split_flows.size(), 1u) << n;
    const SplitFlow& split = partition.split_flows[0];
    EXPECT_EQ(split.shards.size(), n);
    EXPECT_EQ(std::set<std::size_t>(split.shards.begin(), split.shards.end()).size(), n);
    std::uint64_t next = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Shard& shard = partition.shards[split.shards[k] - 1];
      EXPECT_EQ(shard.runs.size(), split.runs[k]);
      EXPECT_EQ(shard.runs.front(), next) << "piece " << k << " continues the previous one";
      EXPECT_EQ(shard.runs.back(), next + shard.runs.size() - 1);
      next += shard.runs.size();
      EXPECT_LE(shard.runs.size(), 100 / n + 1);
      EXPECT_GE(shard.runs.size(), 100 / n);
    }
  }
}

// The optimal makespan over all assignments of whole groups (brute force, N^G assignments).
double OptimalMakespan(const std::vector<double>& costs, std::size_t n) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> load(n, 0.0);
  std::function<void(std::size_t)> place = [&](std::size_t g) {
    if (g == costs.size()) {
      best = std::min(best, *std::max_element(load.begin(), load.end()));
      return;
    }
    for (std::size_t s = 0; s < n; ++s) {
      load[s] += costs[g];
      if (load[s] < best) place(g + 1);
      load[s] -= costs[g];
    }
  };
  place(0);
  return best;
}

TEST(ShardPartition, IsWithinGrahamsBoundOfTheOptimalMakespan) {
  // R. L. Graham, "Bounds on multiprocessing timing anomalies", SIAM J. Appl. Math. 17 (1969) 416-429:
  // LPT's makespan is at most (4/3 - 1/(3N)) of the optimum. Pseudo-random group sizes, no group
  // above the share (so nothing is split and the bound applies), optimum by brute force.
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  int cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 2 + next() % 2;
    const std::size_t g = 4 + next() % 5;
    std::vector<std::vector<std::uint64_t>> groups(g);
    std::uint64_t id = 0;
    std::vector<double> costs;
    for (auto& runs : groups) {
      const std::size_t size = 1 + next() % 12;
      for (std::size_t k = 0; k < size; ++k) runs.push_back(id++);
      costs.push_back(1.0 + static_cast<double>(size));
    }
    const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
    if (*std::max_element(costs.begin(), costs.end()) > total / static_cast<double>(n)) continue;
    const ShardPartition partition = PartitionGroups(groups, id, n, {.flow_build_runs = 1.0});
    ASSERT_TRUE(partition.split_flows.empty());
    double makespan = 0.0;
    for (const Shard& shard : partition.shards) makespan = std::max(makespan, shard.cost);
    const double optimum = OptimalMakespan(costs, n);
    EXPECT_LE(makespan, (4.0 / 3.0 - 1.0 / (3.0 * static_cast<double>(n))) * optimum + 1e-12) << "trial " << trial;
    // The list-scheduling bound as well: no shard above the mean by more than the largest group.
    EXPECT_LE(makespan, total / static_cast<double>(n) + *std::max_element(costs.begin(), costs.end()));
    ++cases;
  }
  EXPECT_GT(cases, 20);
}

TEST(ShardPartition, RefusesZeroShardsAndPrintsRunRanges) {
  EXPECT_THROW(PartitionGroups({}, 3, 0), std::invalid_argument);
  const std::vector<std::uint64_t> runs = {0, 1, 2, 3, 7, 9, 10};
  EXPECT_EQ(RunRangesText(runs), "0-3, 7, 9-10");
  EXPECT_EQ(RunRangesText(runs, 2), "0-3, 7, ... (7 runs in all)");
  EXPECT_EQ(RunRangesText({}), "");
}

}  // namespace
}  // namespace storesep::sweep
