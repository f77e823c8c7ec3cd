#pragma once
// The one table of per-run result fields. Each field is declared here once: name, type, unit,
// description and how its value is read. The completion-log codec, the study writer (`/runs`),
// the single-run `.h5` writer (root attributes of the same names), `storesep rerun`,
// `storesep schema results` (and through it the Python checker and the layout document's test)
// all iterate these tables; none of them spells a field again. Adding a field is one row here.
//
// Three tables: fields of a trajectory's result (in study and single-run files alike), the fields
// a study adds from its plan (design point, seed, flow group, grid length), and the columns of its
// table of AirframeFlows.
//
// Thread safety: immutable tables and pure functions.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/common/vector_types.hpp"
#include "engine/trajectory/trajectory_result.hpp"
#include "sweep/run_outcome.hpp"

namespace storesep::sweep {

enum class FieldType { kFloat64, kInt64, kUInt64, kString };

/// "float64", "int64", "uint64", "string": the names `storesep schema results` prints.
const char* FieldTypeName(FieldType type);

using FieldValue = std::variant<double, std::int64_t, std::uint64_t, std::string>;

/// The fields code interprets rather than only copies (each is also a row of a table below).
namespace field_name {
inline constexpr const char* kStatus = "status";
inline constexpr const char* kMessage = "message";
inline constexpr const char* kTEnd = "t_end_s";
inline constexpr const char* kTimeValidLength = "time_valid_length";
inline constexpr const char* kMissDistance = "miss_distance_m";
inline constexpr const char* kVerdict = "verdict";
inline constexpr const char* kFirstFailedCriterion = "first_failed_criterion";
inline constexpr const char* kMaxAbsDtheta = "max_abs_dtheta_rad";
inline constexpr const char* kFieldEvaluation = "field_evaluation";
inline constexpr const char* kCacheKey = "cache_key";  // a plan field
inline constexpr const char* kSweepPoint = "sweep_point";  // plan fields, read by analysis/
inline constexpr const char* kSample = "sample";
}  // namespace field_name

struct ResultField {
  const char* name;         ///< dataset in /runs, root attribute of a single-run file
  FieldType type;
  const char* unit;         ///< "1" for counts and flags, "" for strings
  const char* description;  ///< one line for the layout document
  FieldValue (*read)(const trajectory::TrajectoryResult&);
};

/// Fields of a trajectory's result, in /runs order.
std::span<const ResultField> TrajectoryResultFields();

/// Longest text of a string result field (a run's message, a component name), in bytes. Messages
/// are a few hundred bytes; an exception's text or a component name from a configuration is not
/// bounded otherwise, and this bound is what bounds a completion-log record (completion_log.hpp).
inline constexpr std::size_t kMaxResultTextBytes = 4096;

/// `text` cut to kMaxResultTextBytes at a UTF-8 character boundary, ending in "..." when cut.
std::string CutResultText(std::string text);

/// A trajectory result's values of TrajectoryResultFields(), in table order.
/// Every consumer of a result (the completion log, the writers, rerun's comparison) reads it through
/// ResultRowOf, which cuts string fields with CutResultText, so all of them see the same values.
using ResultRow = std::vector<FieldValue>;
ResultRow ResultRowOf(const trajectory::TrajectoryResult& result);

/// What a study knows of a run besides its result.
struct PlannedRunFacts {
  std::uint64_t sweep_point = 0;
  std::uint64_t sample = 0;
  std::uint64_t seed = 0;
  std::string cache_key;       ///< hex; empty for invalid runs
  std::int64_t flow_index = -1;
  std::int64_t time_valid_length = 0;
};

struct PlanField {
  const char* name;
  FieldType type;
  const char* unit;
  const char* description;
  FieldValue (*read)(const PlannedRunFacts&);
};

/// Fields a study adds from its plan, in /runs order (they precede the result fields).
std::span<const PlanField> PlanFields();

/// What a study knows of one of its AirframeFlows (a row of /flows).
struct FlowFacts {
  double mach = 0.0;
  double alpha_deg = 0.0;
  std::string released_store;
  std::string cache_key;    ///< hex
  std::string config_json;  ///< the configuration of the group's first run
  std::int64_t run_count = 0;
  FlowOutcome outcome;      ///< what the executor logged when it built the flow
  // The flow key's issue-16 inputs, as the key holds them (SI, aircraft frame A; zero when absent).
  double sideslip_deg = 0.0;
  Vec3 w_aircraft_A_radps = Vec3::Zero();
  Vec3 p_rotation_center_A_m = Vec3::Zero();
  double rotation_speed_mps = 0.0;
};

struct FlowField {
  const char* name;
  FieldType type;
  const char* unit;
  const char* description;
  FieldValue (*read)(const FlowFacts&);
};

/// The columns of /flows, one row per distinct AirframeFlow.
std::span<const FlowField> FlowFields();

/// Index of `name` in TrajectoryResultFields(); throws std::logic_error if there is none.
std::size_t ResultFieldIndex(std::string_view name);

/// A row's value of the string field `name` (e.g. field_name::kStatus).
const std::string& StringField(const ResultRow& row, std::string_view name);

/// Whether a row's status is a failed run (sweep::IsFailure of its status).
bool RowIsFailure(const ResultRow& row);

/// One signature of the tables' names and types, so a completion log written by a build with a
/// different table is recognised instead of misread.
std::uint64_t ResultTableSignature();

}  // namespace storesep::sweep
