#include "engine/clearance/separation_criteria.hpp"

#include <cmath>
#include <sstream>

namespace storesep::clearance {
namespace {

std::string Sentence(const auto&... parts) {
  std::ostringstream out;
  out.precision(6);
  (out << ... << parts);
  return out.str();
}

}  // namespace

SeparationVerdict EvaluateSeparationCriteria(const SeparationCriteria& criteria, const CriteriaInputs& in) {
  SeparationVerdict verdict;
  const auto record = [&](std::string name, bool passed, std::string detail) {
    if (!passed && verdict.safe) {
      verdict.safe = false;
      verdict.first_failed = name;
    }
    verdict.outcomes.push_back({std::move(name), passed, std::move(detail)});
  };

  if (criteria.no_collision) {
    record("no_collision", !in.collided,
           in.collided ? Sentence("collided with ", in.collision_component, " at t = ", in.collision_t_s, " s")
                       : std::string("no contact"));
  }
  if (criteria.min_miss_distance_m) {
    record("min_miss_distance", in.min_miss_distance_m > *criteria.min_miss_distance_m,
           Sentence("minimum ", in.min_miss_distance_m, " m (", in.min_miss_component, ", t = ", in.min_miss_t_s,
                    " s); must be > ", *criteria.min_miss_distance_m, " m"));
  }
  if (criteria.min_vertical_displacement_m && criteria.vertical_displacement_by_s) {
    const double t_limit = *criteria.vertical_displacement_by_s;
    // The first sample at or after the deadline where the store is low enough passes; the
    // displacement must be reached by then, so interpolate at the deadline.
    bool reached = false;
    double dzeta_at = 0.0;
    for (std::size_t i = 0; i < in.samples.size(); ++i) {
      const auto& s = in.samples[i];
      if (s.dzeta_m >= *criteria.min_vertical_displacement_m && s.t_s <= t_limit + 1e-12) reached = true;
      if (s.t_s <= t_limit + 1e-12) dzeta_at = s.dzeta_m;
      if (i > 0 && in.samples[i - 1].t_s < t_limit && s.t_s > t_limit) {
        const auto& a = in.samples[i - 1];
        dzeta_at = a.dzeta_m + (t_limit - a.t_s) / (s.t_s - a.t_s) * (s.dzeta_m - a.dzeta_m);
        if (dzeta_at >= *criteria.min_vertical_displacement_m) reached = true;
      }
    }
    const bool covered = !in.samples.empty() && in.samples.back().t_s >= t_limit - 1e-12;
    record("vertical_displacement", reached,
           reached    ? Sentence(*criteria.min_vertical_displacement_m, " m below carriage by t = ", t_limit, " s")
           : covered  ? Sentence("only ", dzeta_at, " m below carriage at t = ", t_limit, " s; must reach ",
                                 *criteria.min_vertical_displacement_m, " m")
                      : Sentence("the trajectory ended at t = ", in.t_end_s, " s, before reaching ",
                                 *criteria.min_vertical_displacement_m, " m below carriage"));
  }
  const auto attitude = [&](const char* name, const std::optional<double>& limit, double CriteriaSample::*member) {
    if (!limit) return;
    double worst = 0.0, t_worst = 0.0;
    for (const auto& s : in.samples) {
      if (criteria.evaluate_until_s && s.t_s > *criteria.evaluate_until_s + 1e-12) break;
      if (criteria.attitude_window_m && !(s.miss_distance_m < *criteria.attitude_window_m)) continue;
      if (std::abs(s.*member) > worst) {
        worst = std::abs(s.*member);
        t_worst = s.t_s;
      }
    }
    constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
    record(name, worst <= *limit,
           Sentence("largest ", worst * kDegreesPerRadian, " deg at t = ", t_worst, " s; limit ", *limit * kDegreesPerRadian,
                    " deg"));
  };
  attitude("max_abs_pitch", criteria.max_abs_pitch_rad, &CriteriaSample::dtheta_rad);
  attitude("max_abs_yaw", criteria.max_abs_yaw_rad, &CriteriaSample::dpsi_rad);
  attitude("max_abs_roll", criteria.max_abs_roll_rad, &CriteriaSample::dphi_rad);
  if (criteria.max_abs_pitch_rate_radps) {
    double worst = 0.0, t_worst = 0.0;
    for (const auto& s : in.samples) {
      if (criteria.evaluate_until_s && s.t_s > *criteria.evaluate_until_s + 1e-12) break;
      if (std::abs(s.q_radps) > worst) {
        worst = std::abs(s.q_radps);
        t_worst = s.t_s;
      }
    }
    constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
    record("max_abs_pitch_rate", worst <= *criteria.max_abs_pitch_rate_radps,
           Sentence("largest ", worst * kDegreesPerRadian, " deg/s at t = ", t_worst, " s; limit ",
                    *criteria.max_abs_pitch_rate_radps * kDegreesPerRadian, " deg/s"));
  }
  return verdict;
}

}  // namespace storesep::clearance
