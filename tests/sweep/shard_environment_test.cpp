// Which shard the environment names (Slurm job arrays with min and step, OpenMPI, PMI, PMIx), the
// threads granted, the shard file name, and the --shard option's rule.

#include <map>

#include <gtest/gtest.h>

#include "sweep/shard_environment.hpp"

namespace storesep::sweep {
namespace {

EnvironmentLookup Env(std::map<std::string, std::string> variables) {
  auto shared = std::make_shared<std::map<std::string, std::string>>(std::move(variables));
  return [shared](const char* name) -> const char* {
    const auto it = shared->find(name);
    return it == shared->end() ? nullptr : it->second.c_str();
  };
}

TEST(ShardEnvironment, NoVariablesNoShard) {
  const ShardDetection d = ShardFromEnvironment(Env({}));
  EXPECT_FALSE(d.shard);
  EXPECT_TRUE(d.error.empty());
}

TEST(ShardEnvironment, SlurmArrayTaskMapsToKWithMinAndStep) {
  // sbatch --array=3-7:2 gives ids 3, 5, 7 (count 3): K = (id - min) / step + 1.
  for (const auto& [id, k] : std::vector<std::pair<std::string, std::size_t>>{{"3", 1}, {"5", 2}, {"7", 3}}) {
    const ShardDetection d = ShardFromEnvironment(Env({{"SLURM_ARRAY_TASK_ID", id}, {"SLURM_ARRAY_TASK_MIN", "3"},
                                                       {"SLURM_ARRAY_TASK_STEP", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}));
    ASSERT_TRUE(d.shard) << d.error;
    EXPECT_EQ(d.shard->shard, k);
    EXPECT_EQ(d.shard->count, 3u);
    EXPECT_EQ(d.shard->source.rfind("SLURM_ARRAY_TASK_ID=" + id + " (SLURM_ARRAY_TASK_MIN=3, SLURM_ARRAY_TASK_STEP=2", 0), 0u)
        << d.shard->source;
  }
  // Without MIN and STEP: from 0 in steps of 1; an array of one task is shard 1/1.
  ShardDetection d = ShardFromEnvironment(Env({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}));
  ASSERT_TRUE(d.shard);
  EXPECT_EQ(d.shard->shard, 2u);
  d = ShardFromEnvironment(Env({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "1"}}));
  ASSERT_TRUE(d.shard);
  EXPECT_EQ(d.shard->count, 1u);
  // An id off the step, beyond the count, or no count: an error that says to pass --shard.
  for (const auto& variables : std::vector<std::map<std::string, std::string>>{
           {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "3"}, {"SLURM_ARRAY_TASK_STEP", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}},
           {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "3"}, {"SLURM_ARRAY_TASK_STEP", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}},
           {{"SLURM_ARRAY_TASK_ID", "1"}},
           {{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}}) {
    d = ShardFromEnvironment(Env(variables));
    EXPECT_FALSE(d.shard);
    EXPECT_NE(d.error.find("pass --shard K/N"), std::string::npos) << d.error;
  }
}

TEST(ShardEnvironment, MpiLaunchersRankAndSize) {
  ShardDetection d = ShardFromEnvironment(Env({{"OMPI_COMM_WORLD_RANK", "1"}, {"OMPI_COMM_WORLD_SIZE", "4"}}));
  ASSERT_TRUE(d.shard);
  EXPECT_EQ(d.shard->shard, 2u);
  EXPECT_EQ(d.shard->count, 4u);
  EXPECT_EQ(d.shard->source, "OMPI_COMM_WORLD_RANK=1, OMPI_COMM_WORLD_SIZE=4");
  d = ShardFromEnvironment(Env({{"PMI_RANK", "2"}, {"PMI_SIZE", "3"}}));
  ASSERT_TRUE(d.shard);
  EXPECT_EQ(d.shard->shard, 3u);
  EXPECT_EQ(d.shard->source, "PMI_RANK=2, PMI_SIZE=3");
  d = ShardFromEnvironment(Env({{"PMIX_RANK", "0"}, {"SLURM_NTASKS", "2"}}));
  ASSERT_TRUE(d.shard);
  EXPECT_EQ(d.shard->source, "PMIX_RANK=0, SLURM_NTASKS=2");
  // A size of one is no shard (noted); a rank without a size, or beyond it, is an error.
  d = ShardFromEnvironment(Env({{"PMI_RANK", "0"}, {"PMI_SIZE", "1"}}));
  EXPECT_FALSE(d.shard);
  EXPECT_TRUE(d.error.empty());
  EXPECT_NE(d.note.find("not sharded"), std::string::npos);
  d = ShardFromEnvironment(Env({{"PMIX_RANK", "0"}}));
  EXPECT_NE(d.error.find("without a size"), std::string::npos) << d.error;
  d = ShardFromEnvironment(Env({{"OMPI_COMM_WORLD_RANK", "2"}, {"OMPI_COMM_WORLD_SIZE", "2"}}));
  EXPECT_FALSE(d.error.empty());
  // A job array and an MPI size above one together are ambiguous.
  d = ShardFromEnvironment(Env({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"},
                                {"OMPI_COMM_WORLD_RANK", "0"}, {"OMPI_COMM_WORLD_SIZE", "2"}}));
  EXPECT_FALSE(d.shard);
  EXPECT_NE(d.error.find("both a job array"), std::string::npos);
}

TEST(ShardEnvironment, ThreadsGrantedAndShardOption) {
  EXPECT_EQ(GrantedThreads(Env({{"SLURM_CPUS_PER_TASK", "6"}}), 2).threads, 6);
  EXPECT_EQ(GrantedThreads(Env({{"SLURM_CPUS_PER_TASK", "6"}}), 2).source, "SLURM_CPUS_PER_TASK=6");
  EXPECT_EQ(GrantedThreads(Env({}), 3).threads, 3);
  EXPECT_EQ(GrantedThreads(Env({{"SLURM_CPUS_PER_TASK", "0"}}), 3).source, "the affinity mask");
  EXPECT_EQ(GrantedThreads(Env({}), 0).threads, 0);
  EXPECT_GE(AffinityCpuCount(), 1);

  EXPECT_EQ(ShardOutputPath("dir/out.h5", 2, 4), "dir/out.shard-2-of-4.h5");
  EXPECT_EQ(ShardOutputPath("out", 1, 1), "out.shard-1-of-1");
  std::string error;
  const auto shard = ParseShardOption("3/7", error);
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->shard, 3u);
  EXPECT_EQ(shard->count, 7u);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/2/3"}) {
    EXPECT_FALSE(ParseShardOption(bad, error)) << bad;
    EXPECT_NE(error.find("1 <= K <= N"), std::string::npos);
  }
}

}  // namespace
}  // namespace storesep::sweep
