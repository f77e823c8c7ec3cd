#pragma once
// The configuration's `/clearance` object as plain configuration data (SI units, radians; no
// vectors). engine/assembly/option_conversion.hpp turns it into clearance::ClearanceOptions.

#include <optional>

namespace storesep::config {

/// `/clearance/stroke_exclusion/rule`: when the components carrying the store (its pylon or rack,
/// and the rack's pylon) start to count.
enum class StrokeExclusionRule {
  kNone,              ///< "none": from the start
  kUntilEndOfStroke,  ///< "end_of_stroke": until the last ejector foot ends its stroke
  kTravel,            ///< "travel": until the moment center has moved a given travel along the ejector direction
};

/// `/clearance/criteria`, and a study spec's `/criteria`: safe-separation thresholds. An absent
/// one is not evaluated (clearance/separation_criteria.hpp says what each one checks).
struct SeparationCriteriaSettings {
  std::optional<double> min_miss_distance_m;
  bool no_collision = true;
  std::optional<double> min_vertical_displacement_m;  ///< `vertical_displacement/below`, positive down
  std::optional<double> vertical_displacement_by_s;   ///< `vertical_displacement/by_time_s`
  std::optional<double> max_abs_pitch_rad;            ///< `max_abs_pitch_deg`
  std::optional<double> max_abs_yaw_rad;              ///< `max_abs_yaw_deg`
  std::optional<double> max_abs_roll_rad;             ///< `max_abs_roll_deg`
  std::optional<double> attitude_window_m;
  std::optional<double> max_abs_pitch_rate_radps;     ///< `max_abs_pitch_rate_deg_s`
  std::optional<double> evaluate_until_s;
};

/// `/clearance`. Absent: contact margin 0, carrying components excluded until the end of the
/// ejector stroke, fins of zero thickness, only the no-collision criterion.
struct ClearanceSettings {
  double contact_margin_m = 0.0;  ///< contact is declared when the distance reaches this
  StrokeExclusionRule stroke_exclusion = StrokeExclusionRule::kUntilEndOfStroke;
  double stroke_exclusion_travel_m = 0.0;  ///< `stroke_exclusion/travel`, with kTravel only
  double fin_thickness_m = 0.0;            ///< full thickness of every store's fin plates
  SeparationCriteriaSettings criteria;
};

}  // namespace storesep::config
