#pragma once
// The configuration's option sections converted, member by member, into the option structs the
// physics layers own (SI units on both sides; no vectors).

#include "engine/clearance/clearance_options.hpp"
#include "engine/config/configuration.hpp"
#include "engine/trajectory/trajectory_options.hpp"

namespace storesep::assembly {

/// `/trajectory` mode, damping and rolling moment (report 6.2).
trajectory::TrajectoryOptions TrajectoryOptionsFrom(const config::TrajectorySettings& settings);

/// `/trajectory` end time, output interval and integrator tolerances.
trajectory::IntegrationOptions IntegrationOptionsFrom(const config::TrajectorySettings& settings);

/// `/clearance`: contact margin, stroke exclusion, fin thickness and criteria.
clearance::ClearanceOptions ClearanceOptionsFrom(const config::ClearanceSettings& settings);

/// `/clearance/criteria` (or a study's criteria read with config::ReadSeparationCriteria).
clearance::SeparationCriteria SeparationCriteriaFrom(const config::SeparationCriteriaSettings& settings);

}  // namespace storesep::assembly
