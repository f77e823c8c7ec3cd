#include "sweep/field_evaluation_policy.hpp"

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

}  // namespace storesep::sweep
