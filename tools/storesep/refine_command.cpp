#include "tools/storesep/refine_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "analysis/envelope.hpp"
#include "analysis/refinement.hpp"
#include "analysis/results_reader.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "sweep/field_evaluation_policy.hpp"
#include "sweep/output_lock.hpp"
#include "sweep/study_runner.hpp"
#include "sweep/study_spec.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/sweep_command.hpp"

namespace storesep::cli {
namespace {

using nlohmann::json;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "(none)" : text;
}

// The round's spec: the study's, with its sweep replaced by a zip design over the same axes (same
// targets and names, in the same order) holding the new points' values.
json RoundSpecDocument(const json& study_spec, const std::vector<std::vector<json>>& points) {
  json document = study_spec;
  json axes = json::array();
  const json& study_axes = study_spec["sweep"]["axes"];
  for (std::size_t a = 0; a < study_axes.size(); ++a) {
    json axis = study_axes[a];
    for (const char* key : {"values", "from", "to", "step", "count"}) axis.erase(key);
    json values = json::array();
    for (const auto& point : points) values.push_back(point.at(a));
    axis["values"] = values;
    axes.push_back(axis);
  }
  document["sweep"] = {{"design", "zip"}, {"axes", axes}};
  return document;
}

struct ParsedSpec {
  std::optional<sweep::StudySpec> spec;
  std::vector<std::string> errors;
};

// A spec document of the file as a StudySpec whose base configuration is the file's (overrides and
// criteria already applied): the base file itself may be gone.
ParsedSpec ParseWithFileBase(const json& document, const analysis::StudyResults& results, const std::string& display) {
  ParsedSpec parsed;
  config::Diagnostics diagnostics;
  sweep::StudySpec spec = sweep::ParseStudySpec(document, results.file.parent_path(), display, diagnostics);
  if (!diagnostics.Empty()) {
    parsed.errors = diagnostics.Format(display);
    return parsed;
  }
  try {
    spec.base_document = json::parse(results.base_config_json);
  } catch (const json::exception& error) {
    parsed.errors.push_back(results.file.string() + ": root attribute base_config_json is not JSON: " + error.what());
    return parsed;
  }
  parsed.spec = std::move(spec);
  return parsed;
}

struct Tolerance {
  double value = 0.0;
  std::string rule;
};

Tolerance ChooseTolerance(const RefineRequest& request, const sweep::StudySpec& spec, const std::string& unit) {
  if (request.tolerance) return {*request.tolerance, "--tolerance " + Number(*request.tolerance) + " " + unit};
  std::vector<double> values;
  for (const auto& axis : spec.sweep.axes) {
    if (axis.target.name != request.axis) continue;
    for (const auto& v : axis.values) values.push_back(v.get<double>());
  }
  std::sort(values.begin(), values.end());
  double spacing = INFINITY;
  for (std::size_t i = 0; i + 1 < values.size(); ++i) {
    if (values[i + 1] > values[i]) spacing = std::min(spacing, values[i + 1] - values[i]);
  }
  if (!std::isfinite(spacing)) return {0.0, "default: the spec's axis has a single value"};
  return {spacing * kDefaultToleranceFraction, "default: 1/8 of the smallest spacing " + Number(spacing) + " " + unit +
                                                   " of the spec's values of " + request.axis};
}

void PrintIntervals(const json& before, const json* after, const std::string& axis, const std::string& unit,
                    std::ostream& out) {
  const auto width = [](const json& row) { return row["width"].is_null() ? std::string("-") : Number(row["width"].get<double>()); };
  const auto interval = [](const json& row) {
    const auto end = [](const json& v) { return v.is_null() ? std::string("?") : Number(v.get<double>()); };
    return "[" + end(row["safe_value"]) + ", " + end(row["unsafe_value"]) + "]";
  };
  for (std::size_t r = 0; r < before.size(); ++r) {
    out << "  " << (before[r]["inputs"].empty() ? std::string("(all)") : before[r]["inputs"].dump()) << ": " << axis
        << " boundary " << before[r]["status"].get<std::string>() << " " << interval(before[r]) << " width "
        << width(before[r]);
    if (after && r < after->size()) {
      out << " -> " << (*after)[r]["status"].get<std::string>() << " " << interval((*after)[r]) << " width "
          << width((*after)[r]);
    }
    out << ' ' << unit << '\n';
  }
}

}  // namespace

int RunRefine(const RefineRequest& request, std::ostream& out, std::ostream& err) {
  const std::string me = "storesep refine: ";
  if (request.tolerance && !(std::isfinite(*request.tolerance) && *request.tolerance > 0.0)) {
    err << me << "--tolerance " << *request.tolerance << ": must be a finite number > 0\n";
    return kExitInvalidInput;
  }
  if (request.max_runs && *request.max_runs < 1) {
    err << me << "--max-runs " << *request.max_runs << ": must be >= 1\n";
    return kExitInvalidInput;
  }
  if (request.threads < 0) {
    err << me << "--threads " << request.threads << ": must be >= 1 (0: all cores)\n";
    return kExitInvalidInput;
  }
  analysis::SafeEnd safe_end = analysis::SafeEnd::kLow;
  if (request.safe_end == "high") safe_end = analysis::SafeEnd::kHigh;
  else if (request.safe_end == "auto") safe_end = analysis::SafeEnd::kDetect;
  else if (request.safe_end != "low") {
    err << me << "--safe-end " << request.safe_end << ": must be low, high or auto\n";
    return kExitInvalidInput;
  }
  if (!std::filesystem::is_regular_file(request.results_file)) {
    err << me << request.results_file << ": no such results file\n";
    return kExitInvalidInput;
  }
  // The file's one writer (sweep/output_lock.hpp), before it is read: no sweep, refine or resume
  // can change it between the plan and the rename.
  std::optional<sweep::OutputLock> lock;
  try {
    std::string refusal;
    lock = sweep::OutputLock::TryAcquire(request.results_file, refusal);
    if (!lock) {
      err << me << refusal << '\n';
      return kExitInternalError;
    }
  } catch (const std::runtime_error& error) {
    err << me << error.what() << '\n';
    return kExitInternalError;
  }

  analysis::StudyResults results;
  try {
    results = analysis::ReadStudyResults(request.results_file);
  } catch (const analysis::ResultsInputError& error) {
    err << me << error.what() << '\n';
    return kExitInvalidInput;
  }
  const std::string design = results.Design();
  if (design != "grid" && design != "zip") {
    err << me << request.results_file << ": a " << design
        << " design: refine bisects between neighbouring values of a grid or zip sweep axis; a continuous design's "
           "binned cells have no sweep values to bisect\n";
    return kExitInvalidInput;
  }
  const std::vector<std::string> sweep_axes = analysis::SweepAxisNames(results);
  std::vector<std::string> numeric_axes;
  for (const auto& name : sweep_axes) {
    if (!results.FindInput(name)->is_string) numeric_axes.push_back(name);
  }
  if (std::find(numeric_axes.begin(), numeric_axes.end(), request.axis) == numeric_axes.end()) {
    err << me << request.results_file << ": --axis " << request.axis << ": not a numeric sweep axis of the study (valid: "
        << Join(numeric_axes) << ")\n";
    return kExitInvalidInput;
  }
  const std::string unit = results.FindInput(request.axis)->unit;

  const ParsedSpec study = ParseWithFileBase(results.spec, results, request.results_file + " spec_json");
  if (!study.spec) {
    for (const auto& error : study.errors) err << error << '\n';
    return kExitInvalidInput;
  }
  const std::int64_t samples = std::max(1, study.spec->monte_carlo.samples);
  if (results.run_count % samples != 0) {
    err << me << request.results_file << ": " << results.run_count << " runs are not whole sweep points of " << samples
        << " samples\n";
    return kExitInvalidInput;
  }
  analysis::Envelope envelope;
  try {
    envelope = analysis::ComputeEnvelope(results, analysis::EnvelopeRequest{{}, request.max_risk, 0.95, analysis::kDefaultBins,
                                                                            request.axis, safe_end});
  } catch (const std::invalid_argument& error) {
    err << me << request.results_file << ": " << error.what() << '\n';
    return kExitInvalidInput;
  }
  const analysis::EnvelopeBoundary& boundary = *envelope.boundary;
  const json before = analysis::BoundaryIntervalsJson(boundary, envelope.grouping);
  const Tolerance tolerance = ChooseTolerance(request, *study.spec, unit);

  std::optional<std::size_t> max_points;
  std::string max_runs_rule = "none";
  if (request.max_runs) {
    if (*request.max_runs < samples) {
      err << me << "--max-runs " << *request.max_runs << ": below one sweep point's " << samples
          << " Monte Carlo samples\n";
      return kExitInvalidInput;
    }
    max_points = static_cast<std::size_t>(*request.max_runs / samples);
  }
  const auto changes = analysis::FindVerdictChanges(boundary);
  const analysis::RefinementSelection selection = analysis::SelectRefinement(changes, tolerance.value, max_points);
  if (request.max_runs) {
    max_runs_rule = "--max-runs " + std::to_string(*request.max_runs) + ": " +
                    (selection.trimmed ? "trimmed " + std::to_string(selection.trimmed) +
                                             " points (kept the widest intervals first)"
                                       : std::string("not reached"));
  }
  const std::int64_t round = results.refinement_rounds + 1;

  if (selection.planned.empty()) {
    if (request.json) {
      out << json{{"axis", request.axis}, {"unit", unit}, {"tolerance", tolerance.value}, {"tolerance_rule", tolerance.rule},
                  {"nothing_to_refine", true}, {"round", nullptr}, {"runs", 0}, {"verdict_changes", changes.size()},
                  {"intervals_before", before}, {"intervals_after", before}}
                 .dump(2)
          << '\n';
    } else {
      out << request.results_file << ": nothing to refine along " << request.axis << ": " << changes.size()
          << " changes of verdict between neighbouring cells, all within the tolerance " << Number(tolerance.value) << " "
          << unit << " (" << tolerance.rule << ")\n";
      PrintIntervals(before, nullptr, request.axis, unit, out);
    }
    return kExitOk;
  }

  std::vector<std::vector<json>> points;
  for (const auto& change : selection.planned) {
    points.push_back(analysis::SweepPointOf(boundary, envelope.grouping, change.row, change.Midpoint()));
  }
  const json round_document = RoundSpecDocument(results.spec, points);
  const ParsedSpec round_spec = ParseWithFileBase(
      round_document, results, request.results_file + " /refinements/" + sweep::RefinementRoundGroupName(round));
  if (!round_spec.spec) {
    for (const auto& error : round_spec.errors) err << error << '\n';
    return kExitInvalidInput;
  }
  std::optional<sweep::StudyPlan> plan;
  try {
    plan = sweep::PlanStudy(*round_spec.spec, {.first_run_id = static_cast<std::uint64_t>(results.run_count)});
    plan->recorded_field_evaluation = sweep::RecordedFieldEvaluationOfFlows(results.cache_key, results.field_evaluation);
  } catch (const std::invalid_argument& error) {
    err << me << request.results_file << ": " << error.what() << '\n';
    return kExitInvalidInput;
  }

  sweep::RefinementTarget target;
  target.round = {.round = round,
                  .axis = request.axis,
                  .unit = unit,
                  .tolerance = tolerance.value,
                  .tolerance_rule = tolerance.rule,
                  .max_risk = request.max_risk,
                  .max_runs_rule = max_runs_rule,
                  .boundary_before_json = before.dump()};
  json after;
  target.before_replace = [&](const std::filesystem::path& temporary) {
    // The boundary after the round, from the round's file itself, as `storesep envelope` will see it.
    const analysis::StudyResults refined = analysis::ReadStudyResults(temporary);
    const analysis::Envelope next = analysis::ComputeEnvelope(
        refined, analysis::EnvelopeRequest{{}, request.max_risk, 0.95, analysis::kDefaultBins, request.axis, safe_end});
    after = analysis::BoundaryIntervalsJson(*next.boundary, next.grouping);
    sweep::WriteRefinementOutcome(temporary, round, after.dump());
  };
  sweep::StudyOptions options;
  options.threads = request.threads;
  options.make_run = CliRunFunction(trajectory::AnyHistoryChannelNeedsLoads(plan->spec.outputs.channels));
  options.info = {.run_function = CliRunFunctionName()};
  sweep::StudyOutcome outcome;
  try {
    outcome = sweep::RunRefinementRound(*plan, request.results_file, options, target);
  } catch (const sweep::StudyEnvironmentError& error) {
    err << me << error.what() << '\n';
    return kExitInternalError;
  } catch (const std::runtime_error& error) {
    err << me << error.what() << "; remove " << sweep::RefinementLogPathOf(request.results_file).string()
        << " to drop an interrupted round of another refine command\n";
    return kExitInvalidInput;
  }
  if (request.json) {
    out << json{{"axis", request.axis},
                {"unit", unit},
                {"tolerance", tolerance.value},
                {"tolerance_rule", tolerance.rule},
                {"max_runs_rule", max_runs_rule},
                {"nothing_to_refine", false},
                {"round", round},
                {"first_run", results.run_count},
                {"runs", outcome.runs},
                {"resumed", outcome.resumed},
                {"failed", outcome.failed},
                {"new_points", points},
                {"verdict_changes", changes.size()},
                {"intervals_before", before},
                {"intervals_after", after}}
               .dump(2)
        << '\n';
  } else {
    out << request.results_file << ": refinement round " << round << " along " << request.axis << ": "
        << points.size() << " new sweep points x " << samples << " samples = " << outcome.runs << " runs (ids "
        << results.run_count << " to " << results.run_count + static_cast<std::int64_t>(outcome.runs) - 1 << "; "
        << outcome.resumed << " resumed from the log), " << outcome.failed << " failed; tolerance "
        << Number(tolerance.value) << " " << unit << " (" << tolerance.rule << ")";
    if (selection.trimmed) out << "; " << max_runs_rule;
    out << '\n';
    PrintIntervals(before, &after, request.axis, unit, out);
  }
  return kExitOk;
}

}  // namespace storesep::cli
