#pragma once
// `storesep validate FILE...`: checks configuration files and study specs (a document with a
// top-level "base") and prints a summary or every error.

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/config/configuration.hpp"
#include "sweep/study_spec.hpp"

namespace storesep::cli {

/// One line describing a valid configuration, e.g.
/// "configs/ter_sc.json: valid: US units; Mach 0.4, 1524 m, alpha 4 deg; fuselage, wing, 1 pylon, 1 rack, 3 stores; releases S1".
std::string SummarizeConfiguration(const std::string& display_name, const config::Configuration& config);

/// One line describing a valid study spec and its base configuration (overrides applied), e.g.
/// "configs/studies/smoke_study.json: valid study spec: grid design, 2 axes (mach, alpha_deg),
/// 4 points x 8 samples = 32 runs; 3 dispersions; base configs/single_sc_finned.json: US units; ...".
std::string SummarizeStudySpec(const std::string& display_name, const sweep::StudySpec& spec,
                               const config::Configuration& base);

/// Exit status: 0 if every file is valid, 2 if any is invalid. A study spec is checked by
/// sweep::LoadStudySpec (errors name the spec file and JSON pointer), then its base
/// configuration, with the spec's overrides and criteria applied, by the configuration rules.
int RunValidate(const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
