#include "sweep/shard_partition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "sweep/hashing.hpp"

namespace storesep::sweep {
namespace {

struct Piece {
  std::size_t flow = 0;
  std::size_t piece = 0;  // of its flow, in run order
  std::size_t first = 0;  // into the flow's runs
  std::size_t count = 0;
  double cost = 0.0;
};

// A tolerance on "more than the share": the share is a quotient, and a group costing exactly the
// share must not be split by a rounding error.
constexpr double kShareTolerance = 1e-9;

}  // namespace

ShardPartition PartitionGroups(std::span<const std::vector<std::uint64_t>> group_runs, std::uint64_t run_count,
                               std::size_t shard_count, const ShardCostModel& model) {
  if (shard_count == 0) throw std::invalid_argument("the shard count must be at least 1");
  ShardPartition partition;
  partition.shard_count = shard_count;
  partition.model = model;
  partition.shards.resize(shard_count);
  const auto n = static_cast<double>(shard_count);
  double total = 0.0;
  for (const auto& runs : group_runs) total += model.flow_build_runs + static_cast<double>(runs.size());
  partition.share = total / n;

  // The pieces of every group, split by the rule or all whole.
  const auto make_pieces = [&](bool split) {
    std::vector<Piece> pieces;
    for (std::size_t g = 0; g < group_runs.size(); ++g) {
      const std::size_t r = group_runs[g].size();
      const double cost = model.flow_build_runs + static_cast<double>(r);
      std::size_t p = 1;
      if (split && r >= 2 && shard_count >= 2 && cost > partition.share * (1.0 + kShareTolerance)) {
        p = std::min({shard_count, r, static_cast<std::size_t>(std::ceil(cost / partition.share - kShareTolerance))});
      }
      std::size_t first = 0;
      for (std::size_t k = 0; k < p; ++k) {
        const std::size_t count = r / p + (k < r % p ? 1 : 0);
        pieces.push_back({g, k, first, count, model.flow_build_runs + static_cast<double>(count)});
        first += count;
      }
    }
    // Longest processing time first: the costliest piece goes to the least loaded shard (ties: the
    // lower shard), never to a shard holding a piece of the same flow (p <= N leaves one free).
    std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.cost > b.cost; });
    return pieces;
  };
  const auto assign = [&](const std::vector<Piece>& pieces, std::vector<std::size_t>& shard_of_piece) {
    std::vector<double> load(shard_count, 0.0);
    shard_of_piece.assign(pieces.size(), 0);
    std::vector<std::vector<std::size_t>> shards_of_flow(group_runs.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece& piece = pieces[i];
      std::size_t best = shard_count;
      for (std::size_t s = 0; s < shard_count; ++s) {
        const auto& taken = shards_of_flow[piece.flow];
        if (std::find(taken.begin(), taken.end(), s) != taken.end()) continue;
        if (best == shard_count || load[s] < load[best]) best = s;
      }
      load[best] += piece.cost;
      shards_of_flow[piece.flow].push_back(best);
      shard_of_piece[i] = best;
    }
    return load.empty() ? 0.0 : *std::max_element(load.begin(), load.end());
  };
  // Splitting rebuilds flows: it is taken only when it lowers the largest shard's cost (five groups
  // of 9 on 5 shards stay whole; one group on 5 shards is cut).
  std::vector<Piece> pieces = make_pieces(false);
  std::vector<std::size_t> shard_of_piece;
  const double whole_makespan = assign(pieces, shard_of_piece);
  {
    std::vector<Piece> split = make_pieces(true);
    std::vector<std::size_t> split_shards;
    if (split.size() > pieces.size() && assign(split, split_shards) < whole_makespan * (1.0 - kShareTolerance)) {
      pieces = std::move(split);
      shard_of_piece = std::move(split_shards);
    }
  }

  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> split_pieces(group_runs.size());  // (piece, shard)
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Piece& piece = pieces[i];
    Shard& shard = partition.shards[shard_of_piece[i]];
    const auto& runs = group_runs[piece.flow];
    shard.runs.insert(shard.runs.end(), runs.begin() + static_cast<std::ptrdiff_t>(piece.first),
                      runs.begin() + static_cast<std::ptrdiff_t>(piece.first + piece.count));
    shard.flows.push_back(piece.flow);
    shard.valid_runs += piece.count;
    shard.cost += piece.cost;
    if (piece.piece > 0 || (piece.count < runs.size())) split_pieces[piece.flow].push_back({piece.piece, shard_of_piece[i] + 1});
  }
  for (std::size_t g = 0; g < group_runs.size(); ++g) {
    auto& split = split_pieces[g];
    if (split.empty()) continue;
    std::sort(split.begin(), split.end());
    SplitFlow record;
    record.flow = g;
    const std::size_t r = group_runs[g].size(), p = split.size();
    for (std::size_t k = 0; k < p; ++k) {
      record.shards.push_back(split[k].second);
      record.runs.push_back(r / p + (k < r % p ? 1 : 0));
    }
    partition.split_flows.push_back(std::move(record));
  }

  // The runs in no group: invalid ones.
  std::vector<bool> grouped(run_count, false);
  for (const auto& runs : group_runs) {
    for (std::uint64_t id : runs) {
      if (id >= run_count) throw std::invalid_argument("run " + std::to_string(id) + " is beyond the run count");
      grouped[id] = true;
    }
  }
  for (std::uint64_t id = 0; id < run_count; ++id) {
    if (grouped[id]) continue;
    Shard& shard = partition.shards[id % shard_count];
    shard.runs.push_back(id);
    ++shard.invalid_runs;
  }
  std::uint64_t hash = HashString("storesep shard partition");
  for (std::size_t s = 0; s < shard_count; ++s) {
    Shard& shard = partition.shards[s];
    std::sort(shard.runs.begin(), shard.runs.end());
    std::sort(shard.flows.begin(), shard.flows.end());
    const std::uint64_t size = shard.runs.size();
    hash = HashBytes(&size, sizeof size, hash);
    if (!shard.runs.empty()) hash = HashBytes(shard.runs.data(), shard.runs.size() * sizeof(std::uint64_t), hash);
  }
  partition.hash = hash;
  return partition;
}

ShardPartition PartitionStudy(const StudyPlan& plan, std::size_t shard_count, const ShardCostModel& model) {
  std::vector<std::vector<std::uint64_t>> group_runs;
  group_runs.reserve(plan.flows.size());
  for (const FlowGroup& flow : plan.flows) group_runs.push_back(flow.runs);
  return PartitionGroups(group_runs, plan.run_count, shard_count, model);
}

std::string PartitionRuleText(const ShardCostModel& model) {
  char text[720];
  std::snprintf(text, sizeof text,
                "whole AirframeFlow groups, longest processing time first over their cost (%.6g trajectories per flow "
                "build + 1 per run) to the least loaded shard; a group costing more than the share (total / N) is cut "
                "into min(N, runs, ceil(cost / share)) pieces of consecutive runs on distinct shards, each building the "
                "flow, when that lowers the largest shard's cost; invalid runs go to shard (run mod N) + 1",
                model.flow_build_runs);
  return text;
}

std::string RunRangesText(std::span<const std::uint64_t> runs, std::size_t max_ranges) {
  std::string text;
  std::size_t ranges = 0;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1) ++j;
    if (ranges == max_ranges) {
      text += ", ... (" + std::to_string(runs.size()) + " runs in all)";
      return text;
    }
    if (ranges) text += ", ";
    text += std::to_string(runs[i]);
    if (j > i) text += "-" + std::to_string(runs[j]);
    ++ranges;
    i = j + 1;
  }
  return text;
}

}  // namespace storesep::sweep
