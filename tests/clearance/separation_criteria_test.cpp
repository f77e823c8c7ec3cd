// Safe-separation verdicts: each criterion passes and fails where it should, and the first
// failed one is named.

#include <gtest/gtest.h>

#include "engine/clearance/separation_criteria.hpp"

namespace storesep::clearance {
namespace {

CriteriaInputs Falling() {
  CriteriaInputs in;
  in.min_miss_distance_m = 0.08;
  in.min_miss_component = "P1";
  in.t_end_s = 1.0;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i;
    // dzeta = 5 t^2, pitch 0.2 t rad, yaw -0.05 t, q 0.2 rad/s; miss distance grows 0.08 + 5 t^2.
    // Roll 0.5 t rad.
    in.samples.push_back({t, 5.0 * t * t, 0.2 * t, -0.05 * t, 0.5 * t, 0.2, 0.08 + 5.0 * t * t});
  }
  return in;
}

TEST(SeparationCriteria, AllPassIsSafe) {
  SeparationCriteria criteria;
  criteria.min_miss_distance_m = 0.0254;
  criteria.min_vertical_displacement_m = 1.0;
  criteria.vertical_displacement_by_s = 0.5;  // 1.25 m by then
  criteria.max_abs_pitch_rad = 0.25;
  criteria.max_abs_yaw_rad = 0.1;
  criteria.max_abs_pitch_rate_radps = 1.0;
  const SeparationVerdict verdict = EvaluateSeparationCriteria(criteria, Falling());
  EXPECT_TRUE(verdict.safe);
  EXPECT_EQ(verdict.first_failed, "");
  EXPECT_EQ(verdict.outcomes.size(), 6u);
}

TEST(SeparationCriteria, FirstFailedIsNamedInOrder) {
  SeparationCriteria criteria;
  criteria.min_miss_distance_m = 0.1;  // 0.08 found
  criteria.max_abs_pitch_rate_radps = 0.1;
  const SeparationVerdict verdict = EvaluateSeparationCriteria(criteria, Falling());
  EXPECT_FALSE(verdict.safe);
  EXPECT_EQ(verdict.first_failed, "min_miss_distance");
  EXPECT_FALSE(verdict.outcomes.back().passed);

  CriteriaInputs collided = Falling();
  collided.collided = true;
  collided.collision_component = "wing";
  collided.collision_t_s = 0.3;
  const SeparationVerdict crash = EvaluateSeparationCriteria(criteria, collided);
  EXPECT_EQ(crash.first_failed, "no_collision");
  EXPECT_NE(crash.outcomes.front().detail.find("wing"), std::string::npos);
}

TEST(SeparationCriteria, VerticalDisplacementByTimeInterpolatesAtTheDeadline) {
  SeparationCriteria criteria;
  criteria.min_vertical_displacement_m = 1.0;
  criteria.vertical_displacement_by_s = 0.44;  // 5 t^2 on the 0.1 s grid: 0.98 interpolated (0.968 exact)
  EXPECT_FALSE(EvaluateSeparationCriteria(criteria, Falling()).safe);
  criteria.vertical_displacement_by_s = 0.46;  // 1.07 interpolated
  EXPECT_TRUE(EvaluateSeparationCriteria(criteria, Falling()).safe);
  criteria.vertical_displacement_by_s = 2.0;
  criteria.min_vertical_displacement_m = 10.0;  // never reached, the trajectory ends at 1 s
  const SeparationVerdict verdict = EvaluateSeparationCriteria(criteria, Falling());
  EXPECT_EQ(verdict.first_failed, "vertical_displacement");
  EXPECT_NE(verdict.outcomes.back().detail.find("ended"), std::string::npos);
}

TEST(SeparationCriteria, AttitudeLimitsApplyOnlyWithinTheWindow) {
  SeparationCriteria criteria;
  criteria.max_abs_pitch_rad = 0.1;  // 0.2 t exceeds it after t = 0.5
  EXPECT_EQ(EvaluateSeparationCriteria(criteria, Falling()).first_failed, "max_abs_pitch");
  criteria.attitude_window_m = 1.0;  // miss distance < 1 m until t = 0.42
  EXPECT_TRUE(EvaluateSeparationCriteria(criteria, Falling()).safe);
}

TEST(SeparationCriteria, RollLimitAndEvaluationEnd) {
  SeparationCriteria criteria;
  criteria.max_abs_roll_rad = 0.3;  // 0.5 t exceeds it after t = 0.6
  EXPECT_EQ(EvaluateSeparationCriteria(criteria, Falling()).first_failed, "max_abs_roll");
  criteria.evaluate_until_s = 0.55;
  EXPECT_TRUE(EvaluateSeparationCriteria(criteria, Falling()).safe);
}

}  // namespace
}  // namespace storesep::clearance
