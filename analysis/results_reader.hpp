#pragma once
// What the envelope needs of a finished study, read from its HDF5 results file
// (results_schema/hdf5_layout.md): the realized inputs (/inputs), each run's status, verdict,
// miss distance and first failed criterion (/runs), and the study's provenance (root attributes).
//
// Thread safety: ReadStudyResults uses HDF5 (not thread-safe in this build): one thread at a time.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace storesep::analysis {

/// The file is not a readable storesep study (missing, not HDF5, wrong format, a dataset absent
/// or of the wrong length): bad input, exit 2. The message names the file and the dataset.
class ResultsInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One column of /inputs.
struct InputColumn {
  std::string name;    ///< dataset name in /inputs (shortcut or axis name)
  std::string unit;    ///< attribute units (the base configuration's unit system)
  std::string source;  ///< attribute source: "sweep" or "monte_carlo"
  bool is_string = false;
  std::vector<double> numbers;       ///< per run, when !is_string
  std::vector<std::string> strings;  ///< per run, when is_string
};

struct StudyResults {
  std::filesystem::path file;
  std::int64_t run_count = 0;
  std::string study_name;
  std::string spec_hash;
  nlohmann::json spec;                ///< root attribute spec_json, parsed
  std::vector<InputColumn> inputs;    ///< in the order of /inputs' order_json (else by name)
  std::vector<std::string> status;    ///< /runs/status, per run
  std::vector<std::string> verdict;   ///< /runs/verdict
  std::vector<std::string> first_failed_criterion;  ///< /runs/first_failed_criterion
  std::vector<double> miss_distance_m;              ///< /runs/miss_distance_m
  std::vector<double> max_abs_dtheta_rad;           ///< /runs/max_abs_dtheta_rad (NaN when the file lacks it)
  /// /runs/cache_key and /runs/field_evaluation per run ("" for an invalid run, or when the file
  /// lacks the dataset).
  std::vector<std::string> cache_key;
  std::vector<std::string> field_evaluation;
  /// /runs/sweep_point per run; when the file lacks it, run / (spec's monte_carlo.samples, else 1),
  /// the layout's rule run = sweep_point x samples + sample.
  std::vector<std::int64_t> sweep_point;
  /// /runs/sample per run; when absent, run mod samples by the same rule.
  std::vector<std::int64_t> sample;
  nlohmann::json criteria = nlohmann::json::object();  ///< root attribute criteria_json ({} when absent)
  std::string unit_system = "SI";     ///< root attribute unit_system ("SI" when absent): criteria's units
  std::string monte_carlo_sampling = "independent";  ///< /inputs attribute (files before it: independent)
  std::string base_config_json;       ///< root attribute base_config_json ("" when absent)
  /// Refinement rounds recorded in /refinements (attribute rounds; 0 when the group is absent).
  std::int64_t refinement_rounds = 0;

  /// The input column `name`, or nullptr.
  const InputColumn* FindInput(const std::string& name) const;
  /// Whether the study dispersed any input (an /inputs column with source monte_carlo).
  bool HasMonteCarlo() const;
  /// The sweep design of the spec: "grid" (the default), "zip", "latin_hypercube" or "sobol".
  std::string Design() const;
};

/// Reads the study; throws ResultsInputError naming the file (and the dataset) on any problem.
StudyResults ReadStudyResults(const std::filesystem::path& file);

}  // namespace storesep::analysis
