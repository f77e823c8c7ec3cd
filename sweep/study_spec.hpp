#pragma once
// A study spec (results_schema/study.schema.json is its contract) as plain data: the base
// configuration, the sweep design, the Monte Carlo dispersions, the separation criteria and the
// outputs. Values are in the base configuration's unit system, exactly as they would be written
// in the configuration itself.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "engine/config/diagnostics.hpp"
#include "sweep/dispersion.hpp"

namespace storesep::sweep {

/// What a sweep axis or a dispersion changes: a named shortcut (parameters.hpp) or any JSON
/// pointer into the configuration document.
struct ParameterTarget {
  std::string name;      ///< column name in the results: the shortcut, or "name" of a pointer target
  std::string shortcut;  ///< e.g. "mach", "cg_x"; empty for a pointer target
  std::string pointer;   ///< e.g. "/flight/mach"; empty for a shortcut
};

enum class DesignKind { kGrid, kZip, kLatinHypercube, kSobol };

struct SweepAxis {
  ParameterTarget target;
  std::vector<nlohmann::json> values;  ///< grid and zip: the expanded list (numbers, or strings for released_store)
  double from = 0.0;                   ///< latin_hypercube and sobol: the interval [from, to]
  double to = 0.0;
};

struct SweepSpec {
  DesignKind design = DesignKind::kGrid;
  std::vector<SweepAxis> axes;  ///< empty: a single sweep point, the base configuration
  int points = 0;               ///< latin_hypercube and sobol: number of design points
  std::uint64_t seed = 0;       ///< latin_hypercube: stream seed of its permutations and jitter
};

struct DispersionSpec {
  ParameterTarget target;
  Dispersion dispersion;
};

/// Most runs one study may plan: sweep points x Monte Carlo samples (and each factor alone). The
/// spec reader refuses more at /monte_carlo/samples (or at the design's axes), before any run
/// table is built.
inline constexpr int kMaxStudyRuns = 10'000'000;

/// How a sweep point's Monte Carlo samples are drawn.
enum class MonteCarloSampling {
  kIndependent,   ///< "independent": every sample from its own streams
  /// "sobol_indices": pick-freeze rows for variance-based sensitivity (Saltelli 2010): samples =
  /// N (k + 2) for k dispersions, arranged as A, B, AB_1..AB_k per row (PickFreezeSlotOf in
  /// monte_carlo.hpp). Dispersions must be independent (no correlations).
  kSobolIndices,
};

struct MonteCarloSpec {
  int samples = 1;  ///< per sweep point
  MonteCarloSampling sampling = MonteCarloSampling::kIndependent;
  std::uint64_t seed = 0;
  std::vector<DispersionSpec> dispersions;
  /// Lower Cholesky factor of the correlation matrix of the normal dispersions, in the order of
  /// `correlated` (indices into dispersions); empty when no correlation is given.
  std::vector<std::size_t> correlated;
  Eigen::MatrixXd cholesky;
};

/// Channels recorded when the spec names none (TrajectoryResult channel names).
inline const std::vector<std::string> kDefaultChannels = {"dxi_m", "deta_m", "dzeta_m", "dphi_deg", "dtheta_deg", "dpsi_deg"};

struct OutputsSpec {
  std::optional<double> output_interval_s;  ///< replaces /trajectory/output_interval_s of every run
  std::vector<std::string> channels = kDefaultChannels;
};

struct StudySpec {
  std::string name;
  std::string description;
  std::filesystem::path base_config_path;  ///< resolved against the spec's folder
  std::string base_config_display;         ///< as messages name it
  nlohmann::json overrides = nlohmann::json::object();  ///< pointer -> value
  SweepSpec sweep;
  MonteCarloSpec monte_carlo;
  /// Safe-separation criteria: the object of a configuration's /clearance/criteria (same keys,
  /// the base configuration's units), written over it in base_document; null when absent.
  nlohmann::json criteria;
  /// "direct", "tabulated" or "auto" written over the base configuration's
  /// /trajectory/field_evaluation (engine/flow/airframe_flow.hpp FieldEvaluation); empty when absent.
  std::string field_evaluation;
  OutputsSpec outputs;
  nlohmann::json document;       ///< the spec as read, for provenance
  nlohmann::json base_document;  ///< the base configuration with the overrides applied
};

/// Strict structural and semantic reading; every problem goes to `diagnostics` with its JSON
/// pointer. `spec_folder` resolves the relative base path; `spec_display` names it in messages.
StudySpec ParseStudySpec(const nlohmann::json& document, const std::filesystem::path& spec_folder,
                         const std::string& spec_display, config::Diagnostics& diagnostics);

struct StudySpecLoad {
  std::optional<StudySpec> spec;  ///< set only when there are no errors
  std::vector<std::string> errors;  ///< formatted `FILE: POINTER = VALUE: RULE`
};

/// Reads and checks the spec file; messages name it as `display_name`.
StudySpecLoad LoadStudySpec(const std::filesystem::path& path, const std::string& display_name);

}  // namespace storesep::sweep
