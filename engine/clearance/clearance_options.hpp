#pragma once
// Settings of the clearance evaluation of a trajectory, SI units; engine/assembly fills them from
// the configuration's `/clearance` object (config::ClearanceSettings).

#include "engine/clearance/separation_criteria.hpp"

namespace storesep::clearance {

/// When the components carrying the store (its pylon or rack, and the rack's pylon) start to
/// count: the store touches its hooks legitimately during the ejector stroke. Its fins never do:
/// ClearanceTracker watches them for contact with these components throughout.
struct StrokeExclusion {
  enum class Rule {
    kNone,              ///< they count from the start
    kUntilEndOfStroke,  ///< until the last ejector foot ends its stroke (from the start without ejectors)
    kTravel,            ///< until the moment center has moved travel_m along the ejector direction
  };
  Rule rule = Rule::kUntilEndOfStroke;
  double travel_m = 0.0;
};

struct ClearanceModelOptions {
  double fin_thickness_m = 0.0;  ///< full thickness of every store's fin plates
  bool operator==(const ClearanceModelOptions&) const = default;
};

struct ClearanceOptions {
  /// Contact is declared when the distance reaches this (m, >= 0).
  double contact_margin_m = 0.0;
  StrokeExclusion stroke_exclusion;
  ClearanceModelOptions model;
  SeparationCriteria criteria;
};

}  // namespace storesep::clearance
