#pragma once
// Reads the configuration's optional `/clearance` object (results_schema/config.schema.json) into
// clearance::ClearanceOptions, converting lengths from the file's unit system; and the criteria
// object alone, for other documents that carry safe-separation criteria (e.g. a study spec).

#include <optional>

#include "engine/clearance/clearance_options.hpp"
#include "engine/config/json_reader.hpp"

namespace storesep::config {

/// Absent: the defaults (contact margin 0, carrying components excluded until the end of the
/// ejector stroke, fins of zero thickness, only the no-collision criterion).
clearance::ClearanceOptions ReadClearanceOptions(std::optional<ObjectReader> in);

/// The `criteria` object: lengths in the reader's unit system, angles in degrees (`_deg`),
/// pitch rate in deg/s.
clearance::SeparationCriteria ReadSeparationCriteria(ObjectReader& in);

}  // namespace storesep::config
