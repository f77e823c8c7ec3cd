// Shards and merge with the closed-form free-fall stand-in: the shards of a study merged give every
// dataset of a single-machine sweep byte for byte (split groups included, for N = 1..5 and 12), an
// interrupted shard resumes, and merge refuses shards of another spec, duplicated runs and missing
// runs (naming them), or with allow_partial writes the runs present.

#include <gtest/gtest.h>

#include "sweep/shard_merge.hpp"
#include "sweep/shard_partition.hpp"
#include "sweep/study_runner.hpp"
#include "tests/sweep/free_fall_run.hpp"
#include "tests/sweep/sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;
using testing::ReadAllDatasets;
using testing::ScratchFolder;
using testing::SpecOrDie;

// 2 Mach x 2 alpha x 6 samples, one of the store heights invalid: 48 runs, 24 invalid, 4 flows.
json StudyDocument(int seed = 7) {
  return {{"name", "shard test"},
          {"base", {{"overrides", {{"/trajectory/end_time_s", 0.1}}}}},
          {"sweep", {{"design", "grid"},
                     {"axes", {{{"pointer", "/stores/0/nose/zeta"}, {"name", "store_zeta"}, {"values", {1.893, 1.2}}},
                               {{"parameter", "mach"}, {"values", {0.4, 0.6}}},
                               {{"parameter", "alpha_deg"}, {"values", {0.0, 4.0}}}}}}},
          {"monte_carlo", {{"samples", 6}, {"seed", seed},
                           {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}}}}}},
          {"outputs", {{"output_interval_s", 0.01}, {"channels", {"dzeta_m", "dtheta_deg"}}}}};
}

StudyOptions Options(int threads) {
  StudyOptions options;
  options.threads = threads;
  options.make_run = [] { return RunFunction(FreeFallTrajectory); };
  options.info = {.run_function = kFreeFallRunName};
  return options;
}

StudyOptions ShardOptions(const ShardPartition& partition, std::size_t k) {
  StudyOptions options = Options(1);
  options.shard = ShardRecord{.shard = static_cast<std::int64_t>(k),
                              .shard_count = static_cast<std::int64_t>(partition.shard_count),
                              .source = "--shard " + std::to_string(k) + "/" + std::to_string(partition.shard_count),
                              .partition_hash = partition.hash,
                              .partition_rule = PartitionRuleText(partition.model),
                              .runs = partition.shards[k - 1].runs};
  return options;
}

// Shard files of `plan` over n shards in `folder`, in shard order.
std::vector<std::filesystem::path> RunShards(const StudyPlan& plan, std::size_t n, const std::filesystem::path& folder,
                                             const std::string& stem = "out") {
  const ShardPartition partition = PartitionStudy(plan, n);
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 1; k <= n; ++k) {
    files.push_back(folder / (stem + ".shard-" + std::to_string(k) + "-of-" + std::to_string(n) + ".h5"));
    const StudyOutcome outcome = RunStudy(plan, files.back(), ShardOptions(partition, k));
    EXPECT_TRUE(outcome.complete);
    EXPECT_EQ(outcome.runs, partition.shards[k - 1].runs.size());
  }
  return files;
}

// The datasets a single machine writes (the merged file adds /merge, nothing else).
std::map<std::string, std::string> StudyDatasets(const std::filesystem::path& path) {
  auto all = ReadAllDatasets(path);
  for (auto it = all.begin(); it != all.end();) it = it->first.rfind("merge", 0) == 0 ? all.erase(it) : std::next(it);
  return all;
}

TEST(ShardMerge, MergedShardsEqualASingleMachineSweepForOneToFiveShards) {
  const auto folder = ScratchFolder("shard_merge_equal");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  ASSERT_EQ(plan.run_count, 48u);
  ASSERT_EQ(plan.flows.size(), 4u);
  RunStudy(plan, folder / "single.h5", Options(2));
  const auto single = ReadAllDatasets(folder / "single.h5");
  bool split_seen = false;
  for (std::size_t n : {1, 2, 3, 4, 5, 12}) {
    const auto sub = folder / ("n" + std::to_string(n));
    std::filesystem::create_directories(sub);
    split_seen = split_seen || !PartitionStudy(plan, n).split_flows.empty();
    const auto files = RunShards(plan, n, sub);
    // Shards given in any order.
    std::vector<std::filesystem::path> reversed(files.rbegin(), files.rend());
    const MergeReport report = MergeShardFiles(reversed, sub / "merged.h5", {});
    ASSERT_EQ(report.status, MergeReport::Status::kComplete) << n << ": " << (report.errors.empty() ? "" : report.errors[0]);
    EXPECT_EQ(report.runs_written, 48u);
    const auto merged = StudyDatasets(sub / "merged.h5");
    EXPECT_EQ(merged.size(), single.size()) << n;
    for (const auto& [name, bytes] : single) {
      ASSERT_TRUE(merged.count(name)) << n << " shards: " << name << " missing";
      EXPECT_EQ(merged.at(name), bytes) << n << " shards: " << name << " differs";
    }
  }
  // 6 runs per flow, cost 7: 12 shards (share 28 / 12) cut each flow into 3 pieces of cost 3.
  EXPECT_TRUE(split_seen);
}

TEST(ShardMerge, MoreShardsThanPiecesLeaveEmptyShardFilesThatMergeToo) {
  const auto folder = ScratchFolder("shard_merge_empty");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  RunStudy(plan, folder / "single.h5", Options(2));
  // 60 shards: the 24 valid runs one per shard (every flow cut into 6 pieces), the invalid runs 24-47
  // on shards 25-48 (run mod 60), shards 49-60 empty.
  const ShardPartition partition = PartitionStudy(plan, 60);
  EXPECT_TRUE(partition.shards[59].runs.empty());
  const auto files = RunShards(plan, 60, folder);
  const MergeReport report = MergeShardFiles(files, folder / "merged.h5", {});
  ASSERT_EQ(report.status, MergeReport::Status::kComplete) << (report.errors.empty() ? "" : report.errors[0]);
  EXPECT_EQ(StudyDatasets(folder / "merged.h5"), ReadAllDatasets(folder / "single.h5"));
}

TEST(ShardMerge, AnInterruptedShardResumes) {
  const auto folder = ScratchFolder("shard_merge_resume");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  const ShardPartition partition = PartitionStudy(plan, 2);
  RunStudy(plan, folder / "whole.shard-1-of-2.h5", ShardOptions(partition, 1));
  StudyOptions first = ShardOptions(partition, 1);
  first.max_runs = 5;
  const auto output = folder / "resumed.shard-1-of-2.h5";
  EXPECT_FALSE(RunStudy(plan, output, first).complete);
  const StudyOutcome resumed = RunStudy(plan, output, ShardOptions(partition, 1));
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.resumed, 5u);
  EXPECT_EQ(ReadAllDatasets(output), ReadAllDatasets(folder / "whole.shard-1-of-2.h5"));
  // The log of shard 1 is not taken for shard 2's.
  first.max_runs = 2;
  const auto other = folder / "other.h5";
  RunStudy(plan, other, first);
  EXPECT_THROW(RunStudy(plan, other, ShardOptions(partition, 2)), std::runtime_error);
}

bool Mentions(const MergeReport& report, const std::string& text) {
  for (const auto& error : report.errors) {
    if (error.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(ShardMerge, RefusesMismatchedSpecsDuplicatedAndMissingRuns) {
  const auto folder = ScratchFolder("shard_merge_refuse");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  const auto files = RunShards(plan, 3, folder);
  const ShardPartition partition = PartitionStudy(plan, 3);

  // Another spec (another seed): same run table shape, another hash.
  const StudyPlan other_plan = PlanStudy(SpecOrDie(folder, StudyDocument(8)));
  const auto other = RunShards(other_plan, 3, folder, "other");
  MergeReport report = MergeShardFiles({files[0], other[1], files[2]}, folder / "mismatch.h5", {});
  EXPECT_EQ(report.status, MergeReport::Status::kRefused);
  EXPECT_TRUE(Mentions(report, "spec hash")) << report.errors.at(0);
  EXPECT_FALSE(std::filesystem::exists(folder / "mismatch.h5"));

  // A shard given twice: its runs are duplicated, named.
  report = MergeShardFiles({files[0], files[1], files[1], files[2]}, folder / "duplicated.h5", {.allow_partial = true});
  EXPECT_EQ(report.status, MergeReport::Status::kRefused);
  EXPECT_EQ(report.duplicated_runs, partition.shards[1].runs);
  EXPECT_TRUE(Mentions(report, "runs " + RunRangesText(partition.shards[1].runs) + " are in both"));
  EXPECT_TRUE(Mentions(report, "shard 2/3 is given 2 times"));
  EXPECT_FALSE(std::filesystem::exists(folder / "duplicated.h5"));

  // A shard missing: refused, naming its runs and the shard.
  report = MergeShardFiles({files[0], files[2]}, folder / "missing.h5", {});
  EXPECT_EQ(report.status, MergeReport::Status::kRefused);
  EXPECT_EQ(report.missing_runs, partition.shards[1].runs);
  EXPECT_TRUE(Mentions(report, RunRangesText(partition.shards[1].runs) + " (shards 2 of 3 not given)"));
  EXPECT_FALSE(std::filesystem::exists(folder / "missing.h5"));

  // With allow_partial: the runs present, in run order, the missing ones listed in /merge.
  report = MergeShardFiles({files[2], files[0]}, folder / "partial.h5", {.allow_partial = true});
  EXPECT_EQ(report.status, MergeReport::Status::kPartial);
  const std::size_t present = partition.shards[0].runs.size() + partition.shards[2].runs.size();
  EXPECT_EQ(report.runs_written, present);
  const auto partial = ReadAllDatasets(folder / "partial.h5");
  EXPECT_EQ(partial.at("run").size(), present * sizeof(std::int64_t));
  std::vector<std::int64_t> runs(present);
  std::memcpy(runs.data(), partial.at("run").data(), partial.at("run").size());
  EXPECT_TRUE(std::is_sorted(runs.begin(), runs.end()));

  // A single machine's file is not a shard; an existing output is never overwritten.
  RunStudy(plan, folder / "single.h5", Options(1));
  EXPECT_THROW(MergeShardFiles({folder / "single.h5"}, folder / "x.h5", {}), std::runtime_error);
  EXPECT_THROW(MergeShardFiles(files, folder / "partial.h5", {}), std::runtime_error);
}

}  // namespace
}  // namespace storesep::sweep
