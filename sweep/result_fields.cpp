#include "sweep/result_fields.hpp"

#include <array>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

#include "engine/common/units.hpp"
#include "engine/config/configuration.hpp"

#include "sweep/hashing.hpp"
#include "sweep/run_outcome.hpp"

namespace storesep::sweep {
namespace {

using trajectory::TrajectoryResult;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Quantities that exist only when something happened (the stroke ended, a component counted, a
// trajectory produced samples) are NaN or empty otherwise, never a misleading zero.
bool Ran(const TrajectoryResult& r) { return !r.history.t_s.empty(); }
bool StrokeEnded(const TrajectoryResult& r) { return r.end_of_stroke.reached; }
bool AnyComponentCounted(const TrajectoryResult& r) {
  return r.clearance.evaluated && !r.clearance.nearest_component.empty();
}
bool Collided(const TrajectoryResult& r) { return r.clearance.evaluated && r.clearance.collision; }

FieldValue Int(long long value) { return static_cast<std::int64_t>(value); }

const ResultField kBaseResultFields[] = {
    {field_name::kStatus, FieldType::kString, "",
     "how the trajectory ended: reached_end_time, collision, nonfinite_state, step_too_small, invalid_input, "
     "internal_error",
     [](const TrajectoryResult& r) -> FieldValue { return std::string(trajectory::TrajectoryStatusName(r.status)); }},
    {field_name::kMessage, FieldType::kString, "", "the reason for the status",
     [](const TrajectoryResult& r) -> FieldValue { return r.message; }},
    {field_name::kTEnd, FieldType::kFloat64, "s", "time the trajectory ended",
     [](const TrajectoryResult& r) -> FieldValue { return r.t_end_s; }},
    {"derivative_evaluations", FieldType::kInt64, "1", "load evaluations of the integrator",
     [](const TrajectoryResult& r) { return Int(r.derivative_evaluations); }},
    {"accepted_steps", FieldType::kInt64, "1", "accepted integrator steps",
     [](const TrajectoryResult& r) { return Int(r.accepted_steps); }},
    {field_name::kFieldEvaluation, FieldType::kString, "",
     "how the airframe field was evaluated: direct or tabulated (the resolved /trajectory/field_evaluation; auto "
     "becomes one of them per flow); empty when the trajectory did not run",
     [](const TrajectoryResult& r) -> FieldValue { return r.field_evaluation; }},
    {"end_of_stroke_reached", FieldType::kInt64, "1", "1 if the ejector stroke ended",
     [](const TrajectoryResult& r) { return Int(r.end_of_stroke.reached ? 1 : 0); }},
    {"end_of_stroke_t_s", FieldType::kFloat64, "s", "time the last ejector foot ended its stroke (NaN when not reached)",
     [](const TrajectoryResult& r) -> FieldValue { return StrokeEnded(r) ? r.end_of_stroke.t_s : kNaN; }},
    {"end_of_stroke_w_mps", FieldType::kFloat64, "m/s",
     "velocity of the moment center along the store's body z axis then, positive down (NaN when not reached)",
     [](const TrajectoryResult& r) -> FieldValue { return StrokeEnded(r) ? r.end_of_stroke.w_mps : kNaN; }},
    {"end_of_stroke_q_radps", FieldType::kFloat64, "rad/s", "pitch rate then, nose up (NaN when not reached)",
     [](const TrajectoryResult& r) -> FieldValue { return StrokeEnded(r) ? r.end_of_stroke.q_radps : kNaN; }},
    {field_name::kMaxAbsDtheta, FieldType::kFloat64, "rad", "largest |pitch change| over the output samples (NaN without a history)",
     [](const TrajectoryResult& r) -> FieldValue { return Ran(r) ? r.maxima.max_abs_dtheta_rad : kNaN; }},
    {"max_abs_dpsi_rad", FieldType::kFloat64, "rad", "largest |yaw change|",
     [](const TrajectoryResult& r) -> FieldValue { return Ran(r) ? r.maxima.max_abs_dpsi_rad : kNaN; }},
    {"max_abs_dphi_rad", FieldType::kFloat64, "rad", "largest |roll change|",
     [](const TrajectoryResult& r) -> FieldValue { return Ran(r) ? r.maxima.max_abs_dphi_rad : kNaN; }},
    {"max_abs_q_radps", FieldType::kFloat64, "rad/s", "largest |pitch rate|",
     [](const TrajectoryResult& r) -> FieldValue { return Ran(r) ? r.maxima.max_abs_q_radps : kNaN; }},
    {"max_abs_r_radps", FieldType::kFloat64, "rad/s", "largest |yaw rate|",
     [](const TrajectoryResult& r) -> FieldValue { return Ran(r) ? r.maxima.max_abs_r_radps : kNaN; }},
    {field_name::kMissDistance, FieldType::kFloat64, "m",
     "minimum distance from the released store to the airframe over the trajectory, refined between integrator "
     "steps, after the stroke exclusion of /clearance/stroke_exclusion; NaN when no component was ever evaluated",
     [](const TrajectoryResult& r) -> FieldValue { return AnyComponentCounted(r) ? r.clearance.min_distance_m : kNaN; }},
    {"miss_t_s", FieldType::kFloat64, "s", "time of that minimum (NaN with it)",
     [](const TrajectoryResult& r) -> FieldValue { return AnyComponentCounted(r) ? r.clearance.t_min_s : kNaN; }},
    {"miss_component", FieldType::kString, "",
     "the component of that minimum (fuselage, wing, a pylon P1 or its right-wing image P1_image, a rack, a "
     "store, a fin S2_fin1); empty with a NaN distance",
     [](const TrajectoryResult& r) -> FieldValue {
       return AnyComponentCounted(r) ? r.clearance.nearest_component : std::string();
     }},
    {"collision_component", FieldType::kString, "", "what the store hit (status collision); empty otherwise",
     [](const TrajectoryResult& r) -> FieldValue { return Collided(r) ? r.clearance.collision_component : std::string(); }},
    {"collision_t_s", FieldType::kFloat64, "s", "when it hit; NaN otherwise",
     [](const TrajectoryResult& r) -> FieldValue { return Collided(r) ? r.clearance.collision_t_s : kNaN; }},
    {field_name::kVerdict, FieldType::kString, "",
     "safe or unsafe against the separation criteria, only for a finished trajectory (reached_end_time or "
     "collision); undetermined for every failed run; empty for a finished run with no airframe to clear",
     [](const TrajectoryResult& r) -> FieldValue { return std::string(trajectory::VerdictName(trajectory::VerdictOf(r))); }},
    {field_name::kFirstFailedCriterion, FieldType::kString, "",
     "for unsafe runs, the first criterion that failed, in the order no_collision, min_miss_distance, "
     "vertical_displacement, max_abs_pitch, max_abs_yaw, max_abs_roll, max_abs_pitch_rate; empty otherwise",
     [](const TrajectoryResult& r) -> FieldValue { return trajectory::FirstFailedCriterion(r); }},
};

constexpr std::string_view kLastStrokeField = "end_of_stroke_q_radps";

// Each ejector foot's end of stroke (trajectory::FootStrokeEnd), one column per quantity and foot
// for as many feet as a configuration may have; NaN for a foot the configuration lacks or whose
// stroke did not end.
template <std::size_t Foot, double trajectory::FootStrokeEnd::*Quantity>
FieldValue FootQuantity(const TrajectoryResult& r) {
  const auto& feet = r.end_of_stroke.feet;
  return Foot < feet.size() && feet[Foot].reached ? feet[Foot].*Quantity : kNaN;
}

struct FootQuantityColumn {
  const char* suffix;
  const char* unit;
  const char* description;
};
constexpr FootQuantityColumn kFootColumns[] = {
    {"t_s", "s", "time foot %d (of /release/ejectors, from 1) ended its stroke (NaN when it has none or did not)"},
    {"w_vertical_mps", "m/s", "velocity of the moment center along the carriage vertical then, down (NaN with t_s)"},
    {"w_body_mps", "m/s", "velocity of the moment center along the body z axis then, down (NaN with t_s)"},
    {"q_radps", "rad/s", "pitch rate then, nose up (NaN with t_s)"},
};

template <std::size_t Foot>
constexpr std::array<FieldValue (*)(const TrajectoryResult&), 4> kFootReaders = {
    &FootQuantity<Foot, &trajectory::FootStrokeEnd::t_s>, &FootQuantity<Foot, &trajectory::FootStrokeEnd::w_vertical_mps>,
    &FootQuantity<Foot, &trajectory::FootStrokeEnd::w_body_mps>, &FootQuantity<Foot, &trajectory::FootStrokeEnd::q_radps>};

template <std::size_t... Foot>
constexpr auto FootReaderTable(std::index_sequence<Foot...>) {
  return std::array{kFootReaders<Foot>...};
}

/// The result table: the base rows with the per-foot rows after the last-foot stroke fields.
/// Built once; names and descriptions of the generated rows live as long as the table.
class ResultTable {
 public:
  ResultTable() {
    static constexpr auto readers = FootReaderTable(std::make_index_sequence<config::kMaxEjectorFeet>{});
    for (std::size_t foot = 0; foot < config::kMaxEjectorFeet; ++foot) {
      for (std::size_t q = 0; q < std::size(kFootColumns); ++q) {
        const std::string number = std::to_string(foot + 1);
        names_.push_back("end_of_stroke_foot" + number + "_" + kFootColumns[q].suffix);
        std::string description = kFootColumns[q].description;
        if (const auto at = description.find("%d"); at != std::string::npos) description.replace(at, 2, number);
        descriptions_.push_back(std::move(description));
      }
    }
    std::size_t generated = 0;
    for (const ResultField& base : kBaseResultFields) {
      fields_.push_back(base);
      if (base.name != kLastStrokeField) continue;
      for (std::size_t foot = 0; foot < config::kMaxEjectorFeet; ++foot) {
        for (std::size_t q = 0; q < std::size(kFootColumns); ++q, ++generated) {
          fields_.push_back({names_[generated].c_str(), FieldType::kFloat64, kFootColumns[q].unit,
                             descriptions_[generated].c_str(), readers[foot][q]});
        }
      }
    }
  }
  std::span<const ResultField> Fields() const { return fields_; }

 private:
  std::deque<std::string> names_, descriptions_;  // stable addresses for the rows' const char*
  std::vector<ResultField> fields_;
};

std::span<const ResultField> ResultFieldTable() {
  static const ResultTable table;
  return table.Fields();
}

const PlanField kPlanFields[] = {
    {field_name::kSweepPoint, FieldType::kInt64, "1", "position in the design (run = sweep_point x samples + sample)",
     [](const PlannedRunFacts& f) { return Int(static_cast<long long>(f.sweep_point)); }},
    {field_name::kSample, FieldType::kInt64, "1", "Monte Carlo sample of the design point",
     [](const PlannedRunFacts& f) { return Int(static_cast<long long>(f.sample)); }},
    {"seed", FieldType::kUInt64, "1",
     "master seed; the run's draws are Philox4x64-10 with key (seed, FNV-1a-64(parameter name)), counter (run, 0, 0, 0)",
     [](const PlannedRunFacts& f) -> FieldValue { return f.seed; }},
    {field_name::kCacheKey, FieldType::kString, "", "AirframeFlow cache key (16 hex digits); empty for invalid runs",
     [](const PlannedRunFacts& f) -> FieldValue { return f.cache_key; }},
    {"flow_index", FieldType::kInt64, "1", "row of /flows; -1 for invalid runs",
     [](const PlannedRunFacts& f) -> FieldValue { return f.flow_index; }},
    {field_name::kTimeValidLength, FieldType::kInt64, "1",
     "number of leading /time samples the run filled; the rest of its history row is NaN",
     [](const PlannedRunFacts& f) -> FieldValue { return f.time_valid_length; }},
};

const FlowField kFlowFields[] = {
    {"mach", FieldType::kFloat64, "1", "free-stream Mach number", [](const FlowFacts& f) -> FieldValue { return f.mach; }},
    {"alpha_deg", FieldType::kFloat64, "deg", "aircraft angle of attack",
     [](const FlowFacts& f) -> FieldValue { return f.alpha_deg; }},
    {"released_store", FieldType::kString, "", "the store removed from the airframe field (primary interference)",
     [](const FlowFacts& f) -> FieldValue { return f.released_store; }},
    {"cache_key", FieldType::kString, "", "AirframeFlow cache key (16 hex digits)",
     [](const FlowFacts& f) -> FieldValue { return f.cache_key; }},
    {"config_json", FieldType::kString, "", "the resolved configuration of the group's first run",
     [](const FlowFacts& f) -> FieldValue { return f.config_json; }},
    {"run_count", FieldType::kInt64, "1", "runs that share this flow",
     [](const FlowFacts& f) -> FieldValue { return f.run_count; }},
    {"peak_local_mach", FieldType::kFloat64, "1",
     "largest local Mach number of the flow on the wing, pylon and body surfaces (isentropic, from the model's own "
     "compressible velocities, aft of 5 % chord on lifting surfaces: a lower bound at lift); NaN when the flow could "
     "not be built",
     [](const FlowFacts& f) -> FieldValue { return f.outcome.peak_local_mach; }},
    {"supercritical", FieldType::kInt64, "1",
     "1 if peak_local_mach exceeds 1 (past the critical Mach number, where the method stops holding; its runs were "
     "refused as invalid_input under /flight/above_critical \"refuse\"), 0 otherwise",
     [](const FlowFacts& f) -> FieldValue { return Int(f.outcome.supercritical ? 1 : 0); }},
    {"peak_local_mach_at", FieldType::kString, "", "where that peak is: surface and location; empty when not built",
     [](const FlowFacts& f) -> FieldValue { return f.outcome.peak_at; }},
    {"sideslip_deg", FieldType::kFloat64, "deg", "aircraft sideslip, wind from the right positive",
     [](const FlowFacts& f) -> FieldValue { return f.sideslip_deg; }},
    {"w_aircraft_xi_degps", FieldType::kFloat64, "deg/s",
     "aircraft angular velocity w = p_a d + q_a (0, 1, 0) (roll p_a about the flight path d, pitch q_a), aircraft-frame "
     "xi component; 0 without rotation",
     [](const FlowFacts& f) -> FieldValue { return units::RadiansToDegrees(f.w_aircraft_A_radps.x()); }},
    {"w_aircraft_eta_degps", FieldType::kFloat64, "deg/s", "aircraft angular velocity, eta component",
     [](const FlowFacts& f) -> FieldValue { return units::RadiansToDegrees(f.w_aircraft_A_radps.y()); }},
    {"w_aircraft_zeta_degps", FieldType::kFloat64, "deg/s", "aircraft angular velocity, zeta component",
     [](const FlowFacts& f) -> FieldValue { return units::RadiansToDegrees(f.w_aircraft_A_radps.z()); }},
    {"rotation_center_xi_m", FieldType::kFloat64, "m",
     "aircraft-frame point the aircraft rotates about (flight.rotation_center), xi; 0 without rotation (then not part "
     "of the flow key)",
     [](const FlowFacts& f) -> FieldValue { return f.p_rotation_center_A_m.x(); }},
    {"rotation_center_eta_m", FieldType::kFloat64, "m", "rotation center, eta",
     [](const FlowFacts& f) -> FieldValue { return f.p_rotation_center_A_m.y(); }},
    {"rotation_center_zeta_m", FieldType::kFloat64, "m", "rotation center, zeta",
     [](const FlowFacts& f) -> FieldValue { return f.p_rotation_center_A_m.z(); }},
    {"rotation_speed_mps", FieldType::kFloat64, "m/s",
     "flight speed that scales the rotation's onset flow w x r / V (part of the flow key only with rotation; 0 "
     "without)",
     [](const FlowFacts& f) -> FieldValue { return f.rotation_speed_mps; }},
};

}  // namespace

std::span<const FlowField> FlowFields() { return kFlowFields; }

const char* FieldTypeName(FieldType type) {
  switch (type) {
    case FieldType::kFloat64: return "float64";
    case FieldType::kInt64: return "int64";
    case FieldType::kUInt64: return "uint64";
    case FieldType::kString: return "string";
  }
  return "string";
}

std::span<const ResultField> TrajectoryResultFields() { return ResultFieldTable(); }
std::span<const PlanField> PlanFields() { return kPlanFields; }

std::string CutResultText(std::string text) {
  if (text.size() <= kMaxResultTextBytes) return text;
  constexpr std::string_view kEllipsis = "...";
  std::size_t end = kMaxResultTextBytes - kEllipsis.size();
  // Back off to the start of a UTF-8 character (continuation bytes are 10xxxxxx).
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  text.resize(end);
  text += kEllipsis;
  return text;
}

ResultRow ResultRowOf(const TrajectoryResult& result) {
  ResultRow row;
  const auto fields = ResultFieldTable();
  row.reserve(fields.size());
  for (const ResultField& f : fields) {
    FieldValue value = f.read(result);
    if (auto* text = std::get_if<std::string>(&value)) *text = CutResultText(std::move(*text));
    row.push_back(std::move(value));
  }
  return row;
}

std::size_t ResultFieldIndex(std::string_view name) {
  const auto fields = ResultFieldTable();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (name == fields[i].name) return i;
  }
  throw std::logic_error("no result field named " + std::string(name));
}

const std::string& StringField(const ResultRow& row, std::string_view name) {
  return std::get<std::string>(row.at(ResultFieldIndex(name)));
}

bool RowIsFailure(const ResultRow& row) {
  const std::string& status = StringField(row, field_name::kStatus);
  for (const auto candidate : trajectory::kAllTrajectoryStatuses) {
    if (status == trajectory::TrajectoryStatusName(candidate)) return IsFailure(candidate);
  }
  return true;  // a status this build does not know is not an answer it can vouch for
}

std::uint64_t ResultTableSignature() {
  std::uint64_t hash = HashString("storesep result fields");
  for (const ResultField& f : ResultFieldTable()) {
    hash = HashString(f.name, hash);
    hash = HashString(FieldTypeName(f.type), hash);
  }
  // The log also holds one record per built flow (FlowOutcome).
  hash = HashString("flow records: peak_local_mach supercritical peak_at", hash);
  return hash;
}

}  // namespace storesep::sweep
