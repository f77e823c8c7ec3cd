#include "sweep/field_evaluation_policy.hpp"

#include <charconv>
#include <stdexcept>

namespace storesep::sweep {

void ResolveFieldEvaluation(config::Configuration& configuration, std::size_t runs_served) {
  auto& mode = configuration.trajectory.field_evaluation;
  if (mode != config::FieldEvaluationMode::kAuto) return;
  mode = runs_served >= kAutoTabulateMinRuns ? config::FieldEvaluationMode::kTabulated : config::FieldEvaluationMode::kDirect;
}

void ApplyRecordedFieldEvaluation(config::Configuration& configuration, const std::string& recorded) {
  if (recorded == "direct") configuration.trajectory.field_evaluation = config::FieldEvaluationMode::kDirect;
  if (recorded == "tabulated") configuration.trajectory.field_evaluation = config::FieldEvaluationMode::kTabulated;
  ResolveFieldEvaluation(configuration, 1);
}

std::unordered_map<std::uint64_t, std::string> RecordedFieldEvaluationOfFlows(std::span<const std::string> cache_keys,
                                                                               std::span<const std::string> modes) {
  if (cache_keys.size() != modes.size()) {
    throw std::invalid_argument("recorded field evaluation: " + std::to_string(cache_keys.size()) + " cache keys but " +
                                std::to_string(modes.size()) + " modes");
  }
  std::unordered_map<std::uint64_t, std::string> recorded;
  for (std::size_t run = 0; run < cache_keys.size(); ++run) {
    const std::string& key = cache_keys[run];
    if (key.empty() || (modes[run] != "direct" && modes[run] != "tabulated")) continue;
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(key.data(), key.data() + key.size(), value, 16);
    if (error != std::errc() || end != key.data() + key.size()) {
      throw std::invalid_argument("recorded field evaluation: run " + std::to_string(run) + "'s cache key \"" + key +
                                  "\" is not hexadecimal");
    }
    recorded.emplace(value, modes[run]);
  }
  return recorded;
}

}  // namespace storesep::sweep
