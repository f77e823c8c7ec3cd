#include "tools/storesep/schema_command.hpp"

#include <ostream>

#include <nlohmann/json.hpp>

#include "engine/trajectory/history_channels.hpp"
#include "engine/trajectory/trajectory_result.hpp"
#include "sweep/result_fields.hpp"
#include "sweep/results_file.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/trajectory_h5.hpp"

namespace storesep::cli {
namespace {

using nlohmann::json;

struct FieldRow {
  const char* name;
  sweep::FieldType type;
  const char* unit;
  const char* description;
  const char* source;  // "plan" (study files only) or "result" (study and single-run files)
};

std::vector<FieldRow> RunsTable() {
  std::vector<FieldRow> rows;
  for (const auto& f : sweep::PlanFields()) rows.push_back({f.name, f.type, f.unit, f.description, "plan"});
  for (const auto& f : sweep::TrajectoryResultFields()) rows.push_back({f.name, f.type, f.unit, f.description, "result"});
  return rows;
}

json ResultsJson() {
  json runs = json::array();
  for (const FieldRow& row : RunsTable()) {
    runs.push_back({{"name", row.name},
                    {"type", sweep::FieldTypeName(row.type)},
                    {"unit", row.unit},
                    {"description", row.description},
                    {"source", row.source}});
  }
  json channels = json::array();
  for (const auto& c : trajectory::HistoryChannelDefinitions()) {
    channels.push_back({{"name", c.name}, {"unit", c.unit}, {"description", c.description}});
  }
  json statuses = json::array();
  for (const auto status : trajectory::kAllTrajectoryStatuses) {
    statuses.push_back({{"name", trajectory::TrajectoryStatusName(status)}, {"finished", trajectory::IsFinished(status)}});
  }
  json verdicts = json::array();
  for (const auto verdict : {trajectory::Verdict::kNone, trajectory::Verdict::kSafe, trajectory::Verdict::kUnsafe,
                             trajectory::Verdict::kUndetermined}) {
    verdicts.push_back(trajectory::VerdictName(verdict));
  }
  json flows = json::array();
  for (const auto& f : sweep::FlowFields()) {
    flows.push_back({{"name", f.name}, {"type", sweep::FieldTypeName(f.type)}, {"unit", f.unit}, {"description", f.description}});
  }
  json root_attributes = json::array();
  for (const char* name : sweep::StudyRootAttributeNames()) root_attributes.push_back(name);
  return {{"format", sweep::kResultsFormat},
          {"format_version", sweep::kResultsFormatVersion},
          {"single_run_format", kTrajectoryFormat},
          {"single_run_format_version", kTrajectoryFormatVersion},
          {"runs", runs},
          {"flows", flows},
          {"history_channels", channels},
          {"statuses", statuses},
          {"verdicts", verdicts},
          {"root_attributes", root_attributes}};
}

void PrintResultsMarkdown(std::ostream& out) {
  out << "| dataset | type | units | in single-run files | content |\n|---|---|---|---|---|\n";
  for (const FieldRow& row : RunsTable()) {
    out << "| `" << row.name << "` | " << sweep::FieldTypeName(row.type) << " | " << row.unit << " | "
        << (std::string(row.source) == "result" ? "yes" : "no") << " | " << row.description << " |\n";
  }
  out << "\n| channel | units | content |\n|---|---|---|\n";
  for (const auto& c : trajectory::HistoryChannelDefinitions()) {
    out << "| `" << c.name << "` | " << c.unit << " | " << c.description << " |\n";
  }
}

json ExitCodesJson() {
  json codes = json::array();
  for (const auto& e : ExitCodeDefinitions()) {
    codes.push_back({{"code", e.code}, {"name", e.name}, {"meaning", e.meaning}, {"subcommands", e.subcommands}});
  }
  return codes;
}

void PrintExitCodesMarkdown(std::ostream& out) {
  out << "| exit | name | subcommands | meaning |\n|---|---|---|---|\n";
  for (const auto& e : ExitCodeDefinitions()) {
    out << "| " << e.code << " | `" << e.name << "` | " << e.subcommands << " | " << e.meaning << " |\n";
  }
}

}  // namespace

int RunSchema(const SchemaRequest& request, std::ostream& out, std::ostream& err) {
  if (request.json && request.markdown) {
    err << "storesep schema: --json and --markdown exclude each other\n";
    return kExitInvalidInput;
  }
  if (request.table == "results") {
    if (request.markdown) {
      PrintResultsMarkdown(out);
    } else {
      out << ResultsJson().dump(request.json ? -1 : 1) << '\n';
    }
    return kExitOk;
  }
  if (request.table == "exit-codes") {
    if (request.markdown) {
      PrintExitCodesMarkdown(out);
    } else {
      out << ExitCodesJson().dump(request.json ? -1 : 1) << '\n';
    }
    return kExitOk;
  }
  err << "storesep schema: unknown table \"" << request.table << "\" (results, exit-codes)\n";
  return kExitInvalidInput;
}

}  // namespace storesep::cli
