// "auto" field evaluation per flow (sweep/field_evaluation_policy.hpp): the group-size rule, a
// rerun's recorded mode, and the modes a refinement round reads back from the study's /runs.

#include <gtest/gtest.h>

#include "sweep/field_evaluation_policy.hpp"

namespace storesep::sweep {
namespace {

using config::FieldEvaluationMode;

config::Configuration WithMode(FieldEvaluationMode mode) {
  config::Configuration configuration;
  configuration.trajectory.field_evaluation = mode;
  return configuration;
}

TEST(FieldEvaluationPolicy, AutoTabulatesOnlyAFlowServingEnoughRuns) {
  auto small = WithMode(FieldEvaluationMode::kAuto);
  ResolveFieldEvaluation(small, kAutoTabulateMinRuns - 1);
  EXPECT_EQ(small.trajectory.field_evaluation, FieldEvaluationMode::kDirect);
  auto large = WithMode(FieldEvaluationMode::kAuto);
  ResolveFieldEvaluation(large, kAutoTabulateMinRuns);
  EXPECT_EQ(large.trajectory.field_evaluation, FieldEvaluationMode::kTabulated);
  // An explicit mode is the user's: never changed by the group size.
  auto direct = WithMode(FieldEvaluationMode::kDirect);
  ResolveFieldEvaluation(direct, 1000);
  EXPECT_EQ(direct.trajectory.field_evaluation, FieldEvaluationMode::kDirect);
}

TEST(FieldEvaluationPolicy, ARecordedModeWinsOverAuto) {
  auto configuration = WithMode(FieldEvaluationMode::kAuto);
  ApplyRecordedFieldEvaluation(configuration, "tabulated");
  EXPECT_EQ(configuration.trajectory.field_evaluation, FieldEvaluationMode::kTabulated);
  auto older_file = WithMode(FieldEvaluationMode::kAuto);
  ApplyRecordedFieldEvaluation(older_file, "");
  EXPECT_EQ(older_file.trajectory.field_evaluation, FieldEvaluationMode::kDirect);
}

TEST(FieldEvaluationPolicy, ModesOfFlowsComeFromTheRunsThatRecordedOne) {
  const std::vector<std::string> keys = {"00000000000000ff", "", "00000000000000ff", "a000000000000001", "0000000000000002"};
  const std::vector<std::string> modes = {"tabulated", "", "tabulated", "direct", ""};
  const auto recorded = RecordedFieldEvaluationOfFlows(keys, modes);
  ASSERT_EQ(recorded.size(), 2u);  // the invalid run and the run that never started add nothing
  EXPECT_EQ(recorded.at(0xffu), "tabulated");
  EXPECT_EQ(recorded.at(0xa000000000000001u), "direct");
}

TEST(FieldEvaluationPolicy, RecordedModesRefuseAMalformedFile) {
  const std::vector<std::string> one_key = {"00000000000000ff"};
  const std::vector<std::string> no_modes;
  EXPECT_THROW(RecordedFieldEvaluationOfFlows(one_key, no_modes), std::invalid_argument);
  const std::vector<std::string> bad_key = {"00000000000000fz"};
  const std::vector<std::string> one_mode = {"direct"};
  EXPECT_THROW(RecordedFieldEvaluationOfFlows(bad_key, one_mode), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::sweep
