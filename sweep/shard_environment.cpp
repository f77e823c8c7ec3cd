#include "sweep/shard_environment.hpp"

#include <sched.h>

#include <cstdlib>
#include <initializer_list>
#include <limits>

namespace storesep::sweep {
namespace {

// A non-negative decimal integer and nothing else (no sign, no spaces: a variable that holds
// anything else was not set by the launcher we expect).
std::optional<std::size_t> ParseCount(const char* text) {
  if (!text || !*text) return std::nullopt;
  std::size_t value = 0;
  for (const char* c = text; *c; ++c) {
    if (*c < '0' || *c > '9') return std::nullopt;
    const auto digit = static_cast<std::size_t>(*c - '0');
    if (value > (std::numeric_limits<std::size_t>::max() - digit) / 10) return std::nullopt;
    value = value * 10 + digit;
  }
  return value;
}

std::string Assignment(const char* name, const char* value) { return std::string(name) + "=" + value; }

ShardDetection FromSlurmArray(const EnvironmentLookup& env) {
  ShardDetection out;
  const char* id_text = env("SLURM_ARRAY_TASK_ID");
  const char* count_text = env("SLURM_ARRAY_TASK_COUNT");
  const char* min_text = env("SLURM_ARRAY_TASK_MIN");
  const char* step_text = env("SLURM_ARRAY_TASK_STEP");
  const auto id = ParseCount(id_text);
  const auto count = ParseCount(count_text);
  const auto min = min_text ? ParseCount(min_text) : std::optional<std::size_t>(0);
  const auto step = step_text ? ParseCount(step_text) : std::optional<std::size_t>(1);
  std::string source = Assignment("SLURM_ARRAY_TASK_ID", id_text) + " (";
  source += min_text ? Assignment("SLURM_ARRAY_TASK_MIN", min_text) : "SLURM_ARRAY_TASK_MIN unset: 0";
  source += step_text ? ", " + Assignment("SLURM_ARRAY_TASK_STEP", step_text) : ", SLURM_ARRAY_TASK_STEP unset: 1";
  source += count_text ? ", " + Assignment("SLURM_ARRAY_TASK_COUNT", count_text) : "";
  source += ")";
  if (!id || !count || !min || !step || *count == 0 || *step == 0) {
    out.error = source + ": a job array needs a task id, SLURM_ARRAY_TASK_COUNT >= 1 and, when set, a "
                         "SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_STEP >= 1 (non-negative integers); pass --shard K/N";
    return out;
  }
  if (*id < *min || (*id - *min) % *step != 0 || (*id - *min) / *step >= *count) {
    out.error = source + ": the task id is not min + (K - 1) x step for a K from 1 to the count (an array given "
                         "as a list, not a range?); pass --shard K/N";
    return out;
  }
  out.shard = ShardChoice{(*id - *min) / *step + 1, *count, source};
  return out;
}

// An MPI launcher's rank and size; nullopt when `rank_name` is not set.
std::optional<ShardDetection> FromLauncher(const EnvironmentLookup& env, const char* rank_name,
                                           std::initializer_list<const char*> size_names) {
  const char* rank_text = env(rank_name);
  if (!rank_text) return std::nullopt;
  ShardDetection out;
  const char* size_name = nullptr;
  const char* size_text = nullptr;
  for (const char* name : size_names) {
    if ((size_text = env(name))) {
      size_name = name;
      break;
    }
  }
  std::string source = Assignment(rank_name, rank_text);
  if (!size_text) {
    out.error = source + " without a size (";
    for (const char* name : size_names) out.error += std::string(name == *size_names.begin() ? "" : ", ") + name;
    out.error += " unset); pass --shard K/N";
    return out;
  }
  source += ", " + Assignment(size_name, size_text);
  const auto rank = ParseCount(rank_text);
  const auto size = ParseCount(size_text);
  if (!rank || !size || *size == 0 || *rank >= *size) {
    out.error = source + ": the rank must be an integer from 0 to the size - 1; pass --shard K/N";
    return out;
  }
  if (*size == 1) {
    out.note = source + ": one process, not sharded";
    return out;
  }
  out.shard = ShardChoice{*rank + 1, *size, source};
  return out;
}

}  // namespace

EnvironmentLookup ProcessEnvironment() {
  return [](const char* name) -> const char* { return std::getenv(name); };
}

std::optional<ShardChoice> ParseShardOption(const std::string& text, std::string& error) {
  const auto slash = text.find('/');
  const auto shard = slash == std::string::npos ? std::nullopt : ParseCount(text.substr(0, slash).c_str());
  const auto count = slash == std::string::npos ? std::nullopt : ParseCount(text.substr(slash + 1).c_str());
  if (!shard || !count || *count == 0 || *shard == 0 || *shard > *count) {
    error = "--shard " + text + ": must be K/N with 1 <= K <= N (K counts from 1)";
    return std::nullopt;
  }
  return ShardChoice{*shard, *count, "--shard " + text};
}

ShardDetection ShardFromEnvironment(const EnvironmentLookup& environment) {
  std::optional<ShardDetection> array;
  if (environment("SLURM_ARRAY_TASK_ID")) array = FromSlurmArray(environment);
  std::optional<ShardDetection> launcher = FromLauncher(environment, "OMPI_COMM_WORLD_RANK", {"OMPI_COMM_WORLD_SIZE"});
  if (!launcher) launcher = FromLauncher(environment, "PMI_RANK", {"PMI_SIZE"});
  if (!launcher) {
    launcher = FromLauncher(environment, "PMIX_RANK",
                            {"PMIX_SIZE", "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS", "SLURM_NTASKS"});
  }
  if (array && launcher && launcher->shard) {
    ShardDetection out;
    out.error = "both a job array (" + (array->shard ? array->shard->source : std::string("SLURM_ARRAY_TASK_ID")) +
                ") and an MPI launcher (" + launcher->shard->source + ") say which shard this is; pass --shard K/N";
    return out;
  }
  if (array) return *array;
  if (launcher) return *launcher;
  return {};
}

ThreadGrant GrantedThreads(const EnvironmentLookup& environment, int affinity_cpus) {
  if (const char* text = environment("SLURM_CPUS_PER_TASK")) {
    const auto cpus = ParseCount(text);
    if (cpus && *cpus > 0 && *cpus <= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      return {static_cast<int>(*cpus), Assignment("SLURM_CPUS_PER_TASK", text)};
    }
  }
  if (affinity_cpus > 0) return {affinity_cpus, "the affinity mask"};
  return {};
}

int AffinityCpuCount() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 0;
  return CPU_COUNT(&set);
}

std::filesystem::path ShardOutputPath(const std::filesystem::path& output, std::size_t shard, std::size_t count) {
  const std::string tag = ".shard-" + std::to_string(shard) + "-of-" + std::to_string(count);
  std::filesystem::path path = output;
  if (!output.has_extension()) return path += tag;
  return path.replace_extension(tag + output.extension().string());
}

}  // namespace storesep::sweep
