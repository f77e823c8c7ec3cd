#pragma once
// Reads the configuration's optional `/clearance` object (results_schema/config.schema.json) into
// config::ClearanceSettings, converting lengths from the file's unit system; and the criteria
// object alone, for other documents that carry safe-separation criteria (e.g. a study spec).
// A JSON-taking header (ObjectReader): its users link nlohmann-json themselves (config_document.hpp).

#include <optional>

#include "engine/config/clearance_settings.hpp"
#include "engine/config/json_reader.hpp"

namespace storesep::config {

/// Absent: the defaults (contact margin 0, carrying components excluded until the end of the
/// ejector stroke, fins of zero thickness, only the no-collision criterion).
ClearanceSettings ReadClearanceSettings(std::optional<ObjectReader> in);

/// The `criteria` object: lengths in the reader's unit system, angles in degrees (`_deg`),
/// pitch rate in deg/s.
SeparationCriteriaSettings ReadSeparationCriteria(ObjectReader& in);

}  // namespace storesep::config
