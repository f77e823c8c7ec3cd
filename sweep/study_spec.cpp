#include "sweep/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "engine/config/clearance_reader.hpp"
#include "engine/config/configuration.hpp"
#include "engine/config/json_file.hpp"
#include "engine/config/json_reader.hpp"
#include "engine/config/json_text.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "sweep/designs.hpp"
#include "sweep/parameters.hpp"
#include "sweep/sobol.hpp"

namespace storesep::sweep {
namespace {

using config::ArrayReader;
using config::NumberRule;
using config::ObjectReader;
using nlohmann::json;

constexpr int kMaxRuns = kMaxStudyRuns;
// Linux's PATH_MAX: a longer base.config could not be opened anyway.
constexpr std::size_t kMaxBaseConfigPathLength = 4096;

std::string Quoted(const std::string& text) { return config::ShortJsonText(json(text)); }

std::string ShortcutList() {
  std::string list;
  for (const auto& name : ShortcutNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// Reads "parameter" or "pointer" (+ optional "name") of an axis or a dispersion.
ParameterTarget ReadTarget(ObjectReader& in) {
  ParameterTarget target;
  const bool has_parameter = in.Has("parameter");
  const bool has_pointer = in.Has("pointer");
  if (has_parameter == has_pointer) in.FailHere("must give exactly one of \"parameter\" or \"pointer\"");
  if (auto parameter = in.OptionalString("parameter")) {
    if (IsShortcut(*parameter)) {
      target.shortcut = *parameter;
      target.name = *parameter;
    } else {
      in.Fail("parameter", "unknown parameter (known: " + ShortcutList() + ")");
    }
    if (in.Has("name")) in.Fail("name", "applies only to \"pointer\" targets");
    in.Raw("name");
  }
  if (auto pointer = in.OptionalString("pointer")) {
    if (pointer->empty() || pointer->front() != '/') {
      in.Fail("pointer", "must be a JSON pointer starting with \"/\"");
    } else if (const auto problem = config::JsonPointerProblem(*pointer)) {
      in.Fail("pointer", *problem);
    } else {
      target.pointer = *pointer;
      // The default column name keeps the pointer readable without "/" (an HDF5 path separator).
      std::string name;
      for (char c : pointer->substr(1)) name += c == '/' ? '.' : c;
      target.name = in.StringOr("name", name);
      if (target.name.empty() || target.name.find('/') != std::string::npos || target.name == "." ||
          target.name == "..") {
        in.Fail("name", "must be a non-empty name without \"/\"");
      }
    }
  }
  return target;
}

bool ReadUnsigned(ObjectReader& in, std::string_view key, std::uint64_t& out) {
  const json* value = in.Raw(key);
  if (!value) return false;
  if (!value->is_number_unsigned()) {
    in.Fail(key, "must be an integer >= 0");
    return false;
  }
  out = value->get<std::uint64_t>();
  return true;
}

std::vector<json> RangeValues(ObjectReader& in, const std::string& axis_pointer) {
  std::vector<json> values;
  const double from = in.Number("from");
  const double to = in.Number("to");
  const bool has_step = in.Has("step");
  const bool has_count = in.Has("count");
  if (has_step == has_count) {
    in.FailHere("a range must give exactly one of \"step\" or \"count\"");
    in.Raw("step");
    in.Raw("count");
    return values;
  }
  if (has_step) {
    const auto step = in.OptionalNumber("step", NumberRule::Positive());
    if (!step) return values;
    if (to < from) {
      in.Fail("to", "must be >= \"from\"");
      return values;
    }
    // Inclusive of "to" up to rounding, so 0.4 to 0.8 by 0.1 has five points.
    // Counted as a double and compared before any cast: a step so small that the count passes
    // 2^63 made the cast undefined (a negative count, so no values: issue 14).
    const double count = std::floor((to - from) / *step + 1e-9) + 1.0;
    if (!(count <= static_cast<double>(kMaxRuns))) {
      in.Fail("step", "gives " + config::CountText(count) + " values, more than the limit of " + std::to_string(kMaxRuns));
      return values;
    }
    const auto n = static_cast<long long>(count);
    for (long long i = 0; i < n; ++i) values.push_back(from + static_cast<double>(i) * *step);
  } else {
    const int count = in.Integer("count", 1, kMaxRuns);
    for (int i = 0; i < count; ++i) {
      values.push_back(count == 1 ? from : from + (to - from) * static_cast<double>(i) / (count - 1));
    }
  }
  (void)axis_pointer;
  return values;
}

SweepAxis ReadAxis(ObjectReader in, DesignKind design) {
  SweepAxis axis;
  axis.target = ReadTarget(in);
  const bool string_axis = IsStringShortcut(axis.target.shortcut);
  if (design == DesignKind::kGrid || design == DesignKind::kZip) {
    if (in.Has("values") == (in.Has("from") || in.Has("to"))) {
      in.FailHere("must give either \"values\" or a range \"from\", \"to\" with \"step\" or \"count\"");
    }
    if (const json* values = in.Raw("values")) {
      if (!values->is_array() || values->empty()) {
        in.Fail("values", "must be a non-empty array");
      } else {
        for (std::size_t i = 0; i < values->size(); ++i) {
          const json& value = (*values)[i];
          const std::string pointer = in.PointerTo("values") + "/" + std::to_string(i);
          if (string_axis && !value.is_string()) {
            in.Errors().Add(pointer, config::ShortJsonText(value), "must be a string (a store name)");
          } else if (!string_axis && (!value.is_number() || !std::isfinite(value.get<double>()))) {
            in.Errors().Add(pointer, config::ShortJsonText(value), "must be a finite number");
          } else {
            axis.values.push_back(value);
          }
        }
      }
    } else if (in.Has("from") || in.Has("to")) {
      if (string_axis) in.FailHere("released_store takes \"values\", not a range");
      axis.values = RangeValues(in, in.Pointer());
    }
  } else {
    for (const char* key : {"values", "step", "count"}) {
      if (in.Has(key)) in.Fail(key, "applies only to the grid and zip designs (this design takes \"from\" and \"to\")");
      in.Raw(key);
    }
    if (string_axis) in.FailHere("released_store cannot be sampled by a latin_hypercube or sobol design");
    axis.from = in.Number("from");
    axis.to = in.Number("to");
    if (in.Has("from") && in.Has("to") && !(axis.to > axis.from)) in.Fail("to", "must be > \"from\"");
  }
  return axis;
}

SweepSpec ReadSweep(std::optional<ObjectReader> in) {
  SweepSpec sweep;
  if (!in) return sweep;
  sweep.design = in->ChoiceOr<DesignKind>("design", DesignKind::kGrid,
                                          {{"grid", DesignKind::kGrid},
                                           {"zip", DesignKind::kZip},
                                           {"latin_hypercube", DesignKind::kLatinHypercube},
                                           {"sobol", DesignKind::kSobol}});
  const bool sampled = sweep.design == DesignKind::kLatinHypercube || sweep.design == DesignKind::kSobol;
  if (sampled) {
    sweep.points = in->Integer("points", 1, kMaxRuns);
  } else if (in->Has("points")) {
    in->Fail("points", "applies only to the latin_hypercube and sobol designs");
  }
  if (!sampled) in->Raw("points");
  ReadUnsigned(*in, "seed", sweep.seed);
  if (sweep.design != DesignKind::kLatinHypercube && in->Has("seed")) {
    in->Fail("seed", "applies only to the latin_hypercube design");
  }
  ArrayReader axes = in->Array("axes", 1);
  // Each repeat is reported once, against the first axis of its name: comparing with every earlier
  // repeat made a spec of 1500 copies of one axis print a million lines (issue 14 fuzzing).
  std::map<std::string, std::string> first_axis_of;
  for (std::size_t i = 0; i < axes.Size(); ++i) {
    ObjectReader axis_in = axes.ObjectAt(i);
    const std::string axis_pointer = axis_in.Pointer();
    SweepAxis axis = ReadAxis(std::move(axis_in), sweep.design);
    if (!axis.target.name.empty()) {
      const auto [first, inserted] = first_axis_of.emplace(axis.target.name, axis_pointer);
      if (!inserted) {
        in->Errors().Add(axis_pointer, "", "sweeps \"" + axis.target.name + "\" again (already " + first->second + ")");
      }
    }
    if (sweep.design == DesignKind::kZip && !sweep.axes.empty() && !axis.values.empty() &&
        !sweep.axes.front().values.empty() && axis.values.size() != sweep.axes.front().values.size()) {
      in->Errors().Add(axis_pointer, "",
                       "a zip design needs as many values on every axis (" + std::to_string(axis.values.size()) +
                           " here, " + std::to_string(sweep.axes.front().values.size()) + " on the first)");
    }
    sweep.axes.push_back(std::move(axis));
  }
  if (sweep.design == DesignKind::kSobol && sweep.axes.size() > kSobolMaxDimensions) {
    in->Fail("axes", "a sobol design takes at most " + std::to_string(kSobolMaxDimensions) + " axes");
  }
  if (sweep.design == DesignKind::kGrid) {
    double total = 1.0;
    for (const auto& axis : sweep.axes) total *= static_cast<double>(std::max<std::size_t>(axis.values.size(), 1));
    if (total > kMaxRuns) in->Fail("axes", "the grid has more than " + std::to_string(kMaxRuns) + " points");
  }
  return sweep;
}

Dispersion ReadDistribution(ObjectReader& in, bool string_target) {
  Dispersion d;
  int kinds = 0;
  for (const char* key : {"normal", "truncated_normal", "uniform", "triangular", "discrete"}) kinds += in.Has(key) ? 1 : 0;
  if (kinds != 1) {
    in.FailHere("must give exactly one distribution: \"normal\", \"truncated_normal\", \"uniform\", \"triangular\" or \"discrete\"");
  }
  if (string_target && !in.Has("discrete")) in.FailHere("released_store takes only a \"discrete\" distribution");
  if (auto normal = in.OptionalObject("normal")) {
    d.kind = DispersionKind::kNormal;
    d.mean = normal->Number("mean");
    d.stddev = normal->Number("stddev", NumberRule::Positive());
  }
  if (auto truncated = in.OptionalObject("truncated_normal")) {
    d.kind = DispersionKind::kTruncatedNormal;
    d.mean = truncated->Number("mean");
    d.stddev = truncated->Number("stddev", NumberRule::Positive());
    d.min = truncated->Number("min");
    d.max = truncated->Number("max");
    if (truncated->Has("min") && truncated->Has("max") && !(d.max > d.min)) {
      truncated->Fail("max", "must be > \"min\"");
    } else if (d.stddev > 0.0) {
      // Beyond about 38 standard deviations the region's probability is below the smallest
      // normal double: no draw can be mapped into it (and it has no practical meaning).
      const double mass = TruncatedNormalMass(d.mean, d.stddev, d.min, d.max);
      if (!(mass >= std::numeric_limits<double>::min())) {
        std::ostringstream rule;
        rule.precision(4);
        const double sigmas = std::max({(d.min - d.mean) / d.stddev, (d.mean - d.max) / d.stddev, 0.0});
        rule << "[min, max] = [" << d.min << ", " << d.max << "] starts " << sigmas
             << " standard deviations from the mean: its probability mass underflows double (below "
             << std::numeric_limits<double>::min() << "), so no draw can be mapped into it";
        truncated->FailHere(rule.str());
      }
    }
  }
  if (auto uniform = in.OptionalObject("uniform")) {
    d.kind = DispersionKind::kUniform;
    d.min = uniform->Number("min");
    d.max = uniform->Number("max");
    if (uniform->Has("min") && uniform->Has("max") && !(d.max > d.min)) uniform->Fail("max", "must be > \"min\"");
  }
  if (auto triangular = in.OptionalObject("triangular")) {
    d.kind = DispersionKind::kTriangular;
    d.min = triangular->Number("min");
    d.mode = triangular->Number("mode");
    d.max = triangular->Number("max");
    if (!(d.max > d.min)) {
      triangular->Fail("max", "must be > \"min\"");
    } else if (!(d.mode >= d.min && d.mode <= d.max)) {
      triangular->Fail("mode", "must be within [\"min\", \"max\"]");
    }
  }
  if (auto discrete = in.OptionalObject("discrete")) {
    d.kind = DispersionKind::kDiscrete;
    const json* values = discrete->Raw("values");
    if (!values) {
      discrete->FailHere("missing required key \"values\"");
    } else if (!values->is_array() || values->empty()) {
      discrete->Fail("values", "must be a non-empty array");
    } else {
      for (std::size_t i = 0; i < values->size(); ++i) {
        const json& value = (*values)[i];
        const bool ok = string_target ? value.is_string() : value.is_number();
        if (!ok) {
          in.Errors().Add(discrete->PointerTo("values") + "/" + std::to_string(i), config::ShortJsonText(value),
                          string_target ? "must be a string (a store name)" : "must be a number");
        }
        d.values.push_back(value);
      }
    }
    if (discrete->Has("weights")) {
      d.weights = discrete->NumberList("weights", NumberRule::NonNegative());
      if (d.weights.size() != d.values.size()) {
        discrete->Fail("weights", "must have one weight per value (" + std::to_string(d.values.size()) + ")");
      } else {
        double total = 0.0;
        for (double w : d.weights) total += w;
        if (!(total > 0.0)) discrete->Fail("weights", "must have a positive sum");
      }
    } else {
      d.weights.assign(d.values.size(), 1.0);
    }
  }
  return d;
}

MonteCarloSpec ReadMonteCarlo(std::optional<ObjectReader> in, const SweepSpec& sweep) {
  MonteCarloSpec mc;
  if (!in) return mc;
  mc.samples = in->IntegerOr("samples", 1, 1, kMaxRuns);
  mc.sampling = in->ChoiceOr("sampling", MonteCarloSampling::kIndependent,
                             {{"independent", MonteCarloSampling::kIndependent},
                              {"sobol_indices", MonteCarloSampling::kSobolIndices}});
  if (!in->Has("seed")) in->FailHere("missing required key \"seed\"");
  ReadUnsigned(*in, "seed", mc.seed);
  std::map<std::string, std::size_t> by_name;
  if (auto dispersions = in->OptionalArray("dispersions")) {
    for (std::size_t i = 0; i < dispersions->Size(); ++i) {
      ObjectReader item = dispersions->ObjectAt(i);
      DispersionSpec spec;
      spec.target = ReadTarget(item);
      spec.dispersion = ReadDistribution(item, IsStringShortcut(spec.target.shortcut));
      for (const auto& axis : sweep.axes) {
        if (!spec.target.name.empty() && axis.target.name == spec.target.name) {
          item.FailHere("\"" + spec.target.name + "\" is already a sweep axis");
        }
      }
      if (!spec.target.name.empty() && !by_name.emplace(spec.target.name, i).second) {
        item.FailHere("\"" + spec.target.name + "\" is dispersed twice");
      }
      mc.dispersions.push_back(std::move(spec));
    }
  }
  if (auto correlations = in->OptionalArray("correlations")) {
    std::vector<std::tuple<std::size_t, std::size_t, double>> pairs;
    for (std::size_t i = 0; i < correlations->Size(); ++i) {
      ObjectReader item = correlations->ObjectAt(i);
      const double rho = item.Number("coefficient", NumberRule{-1.0, std::nullopt, 1.0, std::nullopt});
      const json* between = item.Raw("between");
      if (!between) {
        item.FailHere("missing required key \"between\"");
        continue;
      }
      if (!between->is_array() || between->size() != 2 || !(*between)[0].is_string() || !(*between)[1].is_string()) {
        item.Fail("between", "must be two dispersion names");
        continue;
      }
      std::size_t index[2] = {0, 0};
      bool ok = true;
      for (int k = 0; k < 2; ++k) {
        const std::string name = (*between)[k].get<std::string>();
        const std::string pointer = item.PointerTo("between") + "/" + std::to_string(k);
        const auto found = by_name.find(name);
        if (found == by_name.end()) {
          in->Errors().Add(pointer, Quoted(name), "is not a dispersion of this study");
          ok = false;
        } else if (mc.dispersions[found->second].dispersion.kind != DispersionKind::kNormal) {
          in->Errors().Add(pointer, Quoted(name), "correlations apply only to \"normal\" dispersions");
          ok = false;
        } else {
          index[k] = found->second;
        }
      }
      if (ok && index[0] == index[1]) {
        item.Fail("between", "must name two different dispersions");
        ok = false;
      }
      if (ok) pairs.emplace_back(index[0], index[1], rho);
    }
    if (in->Errors().Empty() && !pairs.empty()) {
      // Dispersion order (not pair order) fixes the factor, so reordering pairs changes nothing.
      std::set<std::size_t> members;
      for (const auto& [a, b, rho] : pairs) {
        members.insert(a);
        members.insert(b);
      }
      mc.correlated.assign(members.begin(), members.end());
      const auto n = static_cast<Eigen::Index>(mc.correlated.size());
      Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
      const auto position = [&](std::size_t d) {
        return static_cast<Eigen::Index>(std::find(mc.correlated.begin(), mc.correlated.end(), d) - mc.correlated.begin());
      };
      for (const auto& [a, b, rho] : pairs) {
        r(position(a), position(b)) = rho;
        r(position(b), position(a)) = rho;
      }
      Eigen::LLT<Eigen::MatrixXd> llt(r);
      if (llt.info() != Eigen::Success) {
        in->Fail("correlations", "the correlation matrix is not positive definite");
      } else {
        mc.cholesky = llt.matrixL();
      }
    }
  }
  if (mc.sampling == MonteCarloSampling::kSobolIndices) {
    // Pick-freeze needs independent inputs (correlated ones have no Sobol decomposition) and whole
    // rows of A, B and one AB_i per dispersion.
    const std::size_t k = mc.dispersions.size();
    if (k == 0) in->Fail("sampling", "\"sobol_indices\" needs at least one dispersion");
    if (in->Has("correlations")) in->Fail("correlations", "must be absent with sampling \"sobol_indices\" (its inputs must be independent)");
    if (k > 0 && mc.samples % static_cast<int>(k + 2) != 0) {
      in->Fail("samples", "must be a multiple of k + 2 = " + std::to_string(k + 2) + " with sampling \"sobol_indices\" (" +
                              std::to_string(k) + " dispersions: rows of A, B and one AB_i each)");
    }
  }
  return mc;
}

// The criteria keep their JSON form: LoadStudySpec writes them over the base configuration's
// /clearance/criteria, where each run's trajectory applies them in the configuration's units. They
// are checked here with the configuration's own rules, so errors name the spec's /criteria.
nlohmann::json ReadCriteria(ObjectReader& root) {
  const json* raw = root.Raw("criteria");
  if (!raw) return nullptr;
  ObjectReader in(*raw, "/criteria", root.ToSI(), root.Errors());
  (void)config::ReadSeparationCriteria(in);
  return *raw;
}

OutputsSpec ReadOutputs(std::optional<ObjectReader> in) {
  OutputsSpec outputs;
  if (!in) return outputs;
  outputs.output_interval_s = in->OptionalNumber("output_interval_s", NumberRule::Positive());
  if (const json* channels = in->Raw("channels")) {
    outputs.channels.clear();
    if (!channels->is_array() || channels->empty()) {
      in->Fail("channels", "must be a non-empty array of channel names");
    } else {
      std::set<std::string> seen;
      for (std::size_t i = 0; i < channels->size(); ++i) {
        const json& name = (*channels)[i];
        const std::string pointer = in->PointerTo("channels") + "/" + std::to_string(i);
        if (!name.is_string() || name.get<std::string>().empty() || name.get<std::string>().find('/') != std::string::npos) {
          in->Errors().Add(pointer, config::ShortJsonText(name), "must be a channel name (non-empty, without \"/\")");
        } else if (!trajectory::FindHistoryChannel(name.get<std::string>())) {
          std::string known;
          for (const auto& channel : trajectory::HistoryChannelDefinitions()) known += (known.empty() ? "" : ", ") + std::string(channel.name);
          in->Errors().Add(pointer, config::ShortJsonText(name), "is not a history channel (one of " + known + ")");
        } else if (!seen.insert(name.get<std::string>()).second) {
          in->Errors().Add(pointer, config::ShortJsonText(name), "is listed twice");
        } else {
          outputs.channels.push_back(name.get<std::string>());
        }
      }
    }
  }
  return outputs;
}

}  // namespace

StudySpec ParseStudySpec(const json& document, const std::filesystem::path& spec_folder, const std::string& spec_display,
                         config::Diagnostics& diagnostics) {
  StudySpec spec;
  spec.document = document;
  ObjectReader root(document, "", units::ToSI::For(units::UnitSystem::kSI), diagnostics);
  if (!root.IsObject()) return spec;
  root.Raw("$schema");
  spec.name = root.StringOr("name", "");
  spec.description = root.StringOr("description", "");
  {
    ObjectReader base = root.Object("base");
    const std::string config = base.String("config");
    const bool too_long = config.size() > kMaxBaseConfigPathLength;
    if (const json* name = base.Raw("config"); name && name->is_string() && config.empty()) {
      base.Fail("config", "must name the base configuration file (the name is empty)");
    } else if (too_long) {
      // Longer than any path the system opens; refused here so no message repeats it whole.
      base.Fail("config", "is " + std::to_string(config.size()) + " characters long, more than the limit of " +
                              std::to_string(kMaxBaseConfigPathLength) + " for a file name");
    }
    if (!config.empty() && !too_long) {
      spec.base_config_path = (spec_folder / config).lexically_normal();
      spec.base_config_display =
          (std::filesystem::path(spec_display).parent_path() / config).lexically_normal().string();
    }
    if (const json* overrides = base.Raw("overrides")) {
      if (!overrides->is_object()) {
        base.Fail("overrides", "must be an object of JSON pointer: value");
      } else {
        for (const auto& [pointer, value] : overrides->items()) {
          const auto problem = pointer.empty() ? std::optional<std::string>("must be a JSON pointer starting with \"/\"")
                                               : config::JsonPointerProblem(pointer);
          if (problem) {
            // Checked here, so that building the pointer when the base is read cannot throw.
            diagnostics.Add(config::ShortPointer(base.PointerTo("overrides") + "/" + config::EscapePointerToken(pointer)),
                            "", *problem);
          } else {
            spec.overrides[pointer] = value;
          }
        }
      }
    }
  }
  spec.sweep = ReadSweep(root.OptionalObject("sweep"));
  spec.monte_carlo = ReadMonteCarlo(root.OptionalObject("monte_carlo"), spec.sweep);
  // Each factor is bounded above; the product is the run table's size, so it is bounded here,
  // before any table is built (4e7 runs reached 4.5 GB in 20 s, issue 14).
  if (diagnostics.Empty()) {
    const double runs = static_cast<double>(DesignPointCount(spec.sweep)) * static_cast<double>(spec.monte_carlo.samples);
    if (runs > kMaxRuns) {
      diagnostics.Add(root.PointerTo("monte_carlo") + "/samples", std::to_string(spec.monte_carlo.samples),
                      std::to_string(DesignPointCount(spec.sweep)) + " sweep points x " +
                          std::to_string(spec.monte_carlo.samples) + " Monte Carlo samples = " + config::CountText(runs) +
                          " runs, more than the limit of " + std::to_string(kMaxRuns) + " runs per study");
    }
  }
  spec.criteria = ReadCriteria(root);
  spec.field_evaluation = root.ChoiceOr<std::string>("field_evaluation", "", {{"direct", "direct"}, {"tabulated", "tabulated"}, {"auto", "auto"}});
  spec.outputs = ReadOutputs(root.OptionalObject("outputs"));
  root.Finish();
  return spec;
}

StudySpecLoad LoadStudySpec(const std::filesystem::path& path, const std::string& display_name) {
  StudySpecLoad result;
  const auto document = config::ReadJsonFile(path, display_name, result.errors);
  if (!document) return result;
  config::Diagnostics diagnostics;
  StudySpec spec = ParseStudySpec(*document, path.parent_path(), display_name, diagnostics);
  if (!diagnostics.Empty()) {
    result.errors = diagnostics.Format(display_name);
    return result;
  }
  // The base is read only once the spec is sound, and its errors name the base file.
  const auto base = config::ReadJsonFile(spec.base_config_path, spec.base_config_display, result.errors);
  if (!base) {
    // The base file's own error names that file; this line says which spec and key asked for it.
    result.errors.push_back(display_name + ": /base/config: the base configuration " + spec.base_config_display +
                            " could not be read (see above)");
    return result;
  }
  if (!base->is_object()) {
    result.errors.push_back(spec.base_config_display + ": (document root): must be an object");
    return result;
  }
  spec.base_document = *base;
  for (const auto& [pointer, value] : spec.overrides.items()) {
    const json::json_pointer target(pointer);
    const bool parent_ok = target.parent_pointer().empty() ||
                           (spec.base_document.contains(target.parent_pointer()) &&
                            spec.base_document[target.parent_pointer()].is_structured());
    if (!spec.base_document.contains(target) && !parent_ok) {
      result.errors.push_back(display_name + ": /base/overrides/" + config::EscapePointerToken(pointer) +
                              ": no such object in " + spec.base_config_display);
      continue;
    }
    spec.base_document[target] = value;
  }
  if (!spec.criteria.is_null()) spec.base_document["clearance"]["criteria"] = spec.criteria;
  if (!spec.field_evaluation.empty()) spec.base_document["trajectory"]["field_evaluation"] = spec.field_evaluation;
  if (result.errors.empty()) result.spec = std::move(spec);
  return result;
}

}  // namespace storesep::sweep
