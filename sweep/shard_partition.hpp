#pragma once
// The partition of a study's run table over N shards (`storesep sweep --shard K/N`, `storesep plan
// --shards N`): whole cache groups (all runs of one AirframeFlow on one shard, so a shard builds each
// flow it needs once), balanced by longest-processing-time-first over the groups' estimated cost.
// The partition is a pure function of the plan and N: every shard computes it for itself and they
// agree without talking to each other, so it must not depend on timings, threads or the host.
//
// Cost model (the planner's estimate, sweep/study_estimate.hpp, is flows x build + runs x
// trajectory; the partition uses it in trajectory units with a fixed build-to-trajectory ratio,
// since a measured ratio would differ from shard to shard): a group of r valid runs costs
// flow_build_runs + r. Split rule: a group costing more than the share (total cost / N) is cut into
// p = min(N, r, ceil(cost / share)) pieces of consecutive runs (in run order, sizes differing by at
// most one, larger first), each of which builds the flow again; the pieces go to distinct shards.
// The split partition is taken only when its largest shard cost is below the whole-groups one's.
// Invalid runs (no flow; recorded without running) go to shard (run mod N) + 1.
//
// Thread safety: pure functions.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sweep/planner.hpp"

namespace storesep::sweep {

struct ShardCostModel {
  /// One AirframeFlow build (body source fits, wing-pylon lattice solve, thickness strips) in
  /// trajectories of the same study. Measured with `storesep plan SPEC --threads 1` (calibration on two
  /// runs, a loaded machine): configs/studies/smoke_study.json build 0.121 s, trajectory 0.167 s (0.3 s
  /// runs); envelope_example.json 0.095 s, 0.302 s; manoeuvre_study.json 0.090 s, 0.476 s: a ratio of
  /// 0.2-0.7, so one trajectory's worth. Its error moves a group boundary, never a result.
  double flow_build_runs = 1.0;
};

struct Shard {
  std::vector<std::uint64_t> runs;  ///< study run ids, ascending
  std::vector<std::size_t> flows;   ///< flow groups (StudyPlan::flows) with runs here, ascending
  std::size_t valid_runs = 0;       ///< runs of those groups here
  std::size_t invalid_runs = 0;
  double cost = 0.0;  ///< flows x flow_build_runs + valid runs, in trajectories
};

/// A group cut by the split rule.
struct SplitFlow {
  std::size_t flow = 0;
  std::vector<std::size_t> shards;  ///< 1-based shard numbers holding its pieces, in run order of the pieces
  std::vector<std::size_t> runs;    ///< runs of each piece
};

struct ShardPartition {
  std::size_t shard_count = 0;
  std::vector<Shard> shards;  ///< shard K is shards[K - 1]
  std::vector<SplitFlow> split_flows;
  double share = 0.0;        ///< total cost / shard count, in trajectories
  std::uint64_t hash = 0;    ///< FNV-1a of every shard's run ids: two shards of one partition agree on it
  ShardCostModel model;
};

/// Partitions the plan's run table (with or without its run table: the flows' run lists and the run
/// count suffice). Throws std::invalid_argument when shard_count is 0.
ShardPartition PartitionStudy(const StudyPlan& plan, std::size_t shard_count, const ShardCostModel& model = {});

/// The same over bare groups: group_runs[g] are the runs (ascending) of flow group g; the runs
/// 0..run_count-1 in no group are invalid runs.
ShardPartition PartitionGroups(std::span<const std::vector<std::uint64_t>> group_runs, std::uint64_t run_count,
                               std::size_t shard_count, const ShardCostModel& model = {});

/// The rule above in one sentence, with the model's numbers, for `storesep plan --shards`.
std::string PartitionRuleText(const ShardCostModel& model);

/// "0-15, 32, 40-47": ascending run ids as ranges; beyond `max_ranges` ranges, "... (N runs in all)".
std::string RunRangesText(std::span<const std::uint64_t> runs, std::size_t max_ranges = 12);

}  // namespace storesep::sweep
