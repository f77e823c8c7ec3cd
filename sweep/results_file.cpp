#include "sweep/results_file.hpp"

#include <hdf5_hl.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "engine/common/units.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "sweep/build_info.hpp"
#include "sweep/hashing.hpp"
#include "sweep/hdf5_handles.hpp"
#include "sweep/output_grid.hpp"
#include "sweep/result_fields.hpp"

namespace storesep::sweep {
namespace {

using h5::Check;
using h5::Handle;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kTableChunkRows = 8192;  // 64 KiB of doubles

Handle Group(hid_t parent, const std::string& name) {
  return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group " + name);
}

// Numeric columns are chunked with shuffle+gzip; strings stay unfiltered (the filters would see
// only heap references).
Handle CreateDataset(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& dims,
                     const std::vector<hsize_t>& chunk, bool compress, const std::string& units) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, "create space " + name);
  Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create properties");
  bool empty = false;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (!empty) {
    Check(H5Pset_chunk(properties, static_cast<int>(chunk.size()), chunk.data()), "chunk " + name);
    if (compress) {
      Check(H5Pset_shuffle(properties), "shuffle " + name);
      Check(H5Pset_deflate(properties, 4), "gzip " + name);
    }
  }
  if (H5Tget_class(file_type) == H5T_FLOAT) {
    const double fill = kNaN;
    Check(H5Pset_fill_value(properties, H5T_NATIVE_DOUBLE, &fill), "fill " + name);
  }
  Handle dataset(H5Dcreate2(parent, name.c_str(), file_type, space, H5P_DEFAULT, properties, H5P_DEFAULT), H5Dclose,
                 "create dataset " + name);
  h5::WriteAttribute(dataset, "units", units);
  return dataset;
}

template <class T>
Handle WriteColumn(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type, const std::vector<T>& values,
                   const std::string& units) {
  const hsize_t n = values.size();
  Handle dataset = CreateDataset(parent, name, file_type, {n}, {std::max<hsize_t>(1, std::min<hsize_t>(n, kTableChunkRows))},
                                 true, units);
  if (n) Check(H5Dwrite(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + name);
  return dataset;
}

Handle WriteDoubles(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& units) {
  return WriteColumn(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values, units);
}
Handle WriteInts(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values, const std::string& units) {
  return WriteColumn(parent, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values, units);
}

Handle WriteStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values, const std::string& units) {
  const hsize_t n = values.size();
  Handle type = h5::StringType();
  Handle dataset = CreateDataset(parent, name, type, {n}, {std::max<hsize_t>(1, std::min<hsize_t>(n, kTableChunkRows))},
                                 false, units);
  std::vector<const char*> pointers;
  pointers.reserve(n);
  for (const auto& value : values) pointers.push_back(value.c_str());
  if (n) Check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), "write " + name);
  return dataset;
}

void Attach(hid_t dataset, hid_t scale, unsigned index) { Check(H5DSattach_scale(dataset, scale, index), "attach a dimension scale"); }

/// One column of the per-run table, filled row by row and written once.
class ColumnBuffer {
 public:
  ColumnBuffer(FieldType type, std::size_t rows) : type_(type) {
    switch (type_) {
      case FieldType::kFloat64: doubles_.assign(rows, kNaN); break;
      case FieldType::kInt64: ints_.assign(rows, 0); break;
      case FieldType::kUInt64: unsigned_.assign(rows, 0); break;
      case FieldType::kString: strings_.assign(rows, std::string()); break;
    }
  }
  void Set(std::size_t row, FieldValue value) {
    switch (type_) {
      case FieldType::kFloat64: doubles_[row] = std::get<double>(value); break;
      case FieldType::kInt64: ints_[row] = std::get<std::int64_t>(value); break;
      case FieldType::kUInt64: unsigned_[row] = std::get<std::uint64_t>(value); break;
      case FieldType::kString: strings_[row] = std::move(std::get<std::string>(value)); break;
    }
  }
  /// Reads the whole 1-D `dataset` into rows 0.. of the buffer (a column of the study a refinement
  /// round continues); throws when its type class or length does not fit.
  void Load(hid_t dataset, std::size_t rows, const std::string& name) {
    Handle space(H5Dget_space(dataset), H5Sclose, "get the space of " + name);
    hsize_t dims[1] = {0};
    const bool one_dimensional = H5Sget_simple_extent_ndims(space) == 1;
    if (one_dimensional) H5Sget_simple_extent_dims(space, dims, nullptr);
    if (!one_dimensional || dims[0] != rows) {
      throw std::runtime_error(name + " does not have " + std::to_string(rows) + " rows");
    }
    if (rows == 0) return;
    switch (type_) {
      case FieldType::kFloat64: Check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, doubles_.data()), "read " + name); break;
      case FieldType::kInt64: Check(H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ints_.data()), "read " + name); break;
      case FieldType::kUInt64: Check(H5Dread(dataset, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, unsigned_.data()), "read " + name); break;
      case FieldType::kString: {
        Handle type = h5::StringType();
        std::vector<char*> raw(rows, nullptr);
        Check(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "read " + name);
        for (std::size_t i = 0; i < rows; ++i) strings_[i] = raw[i] ? raw[i] : "";
        H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
        break;
      }
    }
  }
  void AddInt(std::size_t row, std::int64_t delta) { ints_.at(row) += delta; }
  const std::string& StringAt(std::size_t row) const { return strings_.at(row); }

  Handle Write(hid_t parent, const std::string& name, const std::string& units) const {
    switch (type_) {
      case FieldType::kFloat64: return WriteDoubles(parent, name, doubles_, units);
      case FieldType::kInt64: return WriteInts(parent, name, ints_, units);
      case FieldType::kUInt64: return WriteColumn(parent, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, unsigned_, units);
      case FieldType::kString: return WriteStrings(parent, name, strings_, units);
    }
    throw std::logic_error("unknown field type");
  }

 private:
  FieldType type_;
  std::vector<double> doubles_;
  std::vector<std::int64_t> ints_;
  std::vector<std::uint64_t> unsigned_;
  std::vector<std::string> strings_;
};

struct DimensionScales {
  Handle run, time, flow;
};

// The study a file is written for: a fresh sweep (`existing` < 0: the plan is the whole study), or a
// finished study continued by a refinement round (the plan's runs follow the file's runs).
struct Layout {
  hid_t existing = -1;          ///< the finished study's file, open read-only; -1 for a sweep
  std::size_t old_runs = 0;     ///< its runs (rows 0..old_runs-1 come from it)
  std::size_t runs = 0;         ///< old_runs + the plan's runs
  std::size_t time_count = 0;   ///< the common grid (a round keeps the study's)
  double output_interval_s = 0.0;
  std::size_t flows = 0;        ///< rows of /flows
  std::vector<std::int64_t> flow_of_group;  ///< the plan's flow groups' rows in /flows (-1: not in the file)
  std::size_t old_flows = 0;
  /// A shard (WriteShardResultsFile): the plan runs written, ascending, its rows' study run ids; its
  /// flows' study indices per row of /flows (the `flow` scale); its runs of each plan group. Empty:
  /// every plan run, row = flow index, a group's run count.
  std::vector<std::uint64_t> plan_runs;
  std::vector<std::int64_t> flow_id_of_row;
  std::vector<std::int64_t> runs_of_group;

  std::size_t PlanRun(std::size_t local) const { return plan_runs.empty() ? local : plan_runs[local]; }
  std::int64_t FlowId(std::int64_t row) const {
    return flow_id_of_row.empty() || row < 0 ? row : flow_id_of_row.at(static_cast<std::size_t>(row));
  }
};

DimensionScales WriteDimensionScales(hid_t file, const Layout& layout) {
  const std::size_t n = layout.runs;
  std::vector<std::int64_t> run_ids(n), flow_ids(layout.flows);
  for (std::size_t i = 0; i < n; ++i) {
    run_ids[i] = static_cast<std::int64_t>(i < layout.old_runs ? i : layout.old_runs + layout.PlanRun(i - layout.old_runs));
  }
  for (std::size_t i = 0; i < flow_ids.size(); ++i) flow_ids[i] = layout.FlowId(static_cast<std::int64_t>(i));
  std::vector<double> times(layout.time_count);
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = static_cast<double>(k) * layout.output_interval_s;
  DimensionScales scales{WriteInts(file, "run", run_ids, "1"), WriteDoubles(file, "time", times, "s"),
                         WriteInts(file, "flow", flow_ids, "1")};
  Check(H5DSset_scale(scales.run, "run"), "make run a dimension scale");
  Check(H5DSset_scale(scales.time, "time"), "make time a dimension scale");
  Check(H5DSset_scale(scales.flow, "flow"), "make flow a dimension scale");
  return scales;
}

/// The /history datasets of the spec's channels, written one block of chunk rows at a time so
/// memory stays bounded however many runs the study has.
class HistoryWriter {
 public:
  HistoryWriter(hid_t file, const StudyPlan& plan, const Layout& layout)
      : plan_(plan), layout_(layout), group_(Group(file, "history")) {
    const std::size_t n = layout.runs, nt = layout.time_count;
    rows_ = HistoryChunkRows(n, nt);
    for (const auto& name : plan.spec.outputs.channels) {
      const auto* definition = trajectory::FindHistoryChannel(name);
      sets_.push_back(CreateDataset(group_, name, H5T_IEEE_F64LE, {n, nt}, {rows_, std::max<hsize_t>(nt, 1)}, true,
                                    definition ? definition->unit : ""));
    }
    block_.resize(sets_.size());
  }
  std::size_t BlockRows() const { return rows_; }

  void StartBlock(std::size_t first, std::size_t count) {
    first_ = first;
    count_ = count;
    for (auto& values : block_) values.assign(count * layout_.time_count, kNaN);
  }
  /// Copies rows [first, first + count) of the continued study's histories into the block's first
  /// rows (the block starts at `first`).
  void CopyExistingRows(std::size_t count) {
    if (count == 0 || layout_.time_count == 0) return;
    const hsize_t start[2] = {first_, 0};
    const hsize_t extent[2] = {count, layout_.time_count};
    for (std::size_t c = 0; c < sets_.size(); ++c) {
      const std::string path = "history/" + plan_.spec.outputs.channels[c];
      if (H5Lexists(layout_.existing, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(path + " is missing");
      Handle dataset(H5Dopen2(layout_.existing, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path);
      Handle file_space(H5Dget_space(dataset), H5Sclose, "get a space");
      Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr), "select rows of " + path);
      Handle memory_space(H5Screate_simple(2, extent, nullptr), H5Sclose, "create a memory space");
      Check(H5Dread(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, block_[c].data()), "read " + path);
    }
  }
  /// Places run `first + r`'s samples on the grid; returns the number of grid samples it filled.
  std::int64_t Add(std::size_t r, const trajectory::TimeHistory& history) {
    const std::size_t nt = layout_.time_count;
    const GridSlots grid = SlotsOnGrid(history.t_s, layout_.output_interval_s, nt);
    for (std::size_t c = 0; c < sets_.size(); ++c) {
      const trajectory::Channel* channel = history.Find(plan_.spec.outputs.channels[c]);
      if (!channel) continue;
      for (std::size_t k = 0; k < grid.slot.size() && k < channel->values.size(); ++k) {
        if (grid.slot[k] >= 0) block_[c][r * nt + static_cast<std::size_t>(grid.slot[k])] = channel->values[k];
      }
    }
    return static_cast<std::int64_t>(grid.valid_length);
  }
  void WriteBlock() {
    if (layout_.time_count == 0) return;
    const hsize_t start[2] = {first_, 0};
    const hsize_t extent[2] = {count_, layout_.time_count};
    for (std::size_t c = 0; c < sets_.size(); ++c) {
      Handle file_space(H5Dget_space(sets_[c]), H5Sclose, "get a space");
      Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr), "select rows");
      Handle memory_space(H5Screate_simple(2, extent, nullptr), H5Sclose, "create a memory space");
      Check(H5Dwrite(sets_[c], H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, block_[c].data()),
            "write history " + plan_.spec.outputs.channels[c]);
    }
  }
  void AttachScales(const DimensionScales& scales) {
    for (const auto& set : sets_) {
      Attach(set, scales.run, 0);
      Attach(set, scales.time, 1);
    }
  }

 private:
  const StudyPlan& plan_;
  const Layout& layout_;
  Handle group_;
  std::size_t rows_ = 1;
  std::vector<Handle> sets_;
  std::vector<std::vector<double>> block_;
  std::size_t first_ = 0, count_ = 0;
};

/// Streams every logged run into the history datasets and the per-run table, then writes the
/// table (TrajectoryResultFields and PlanFields: sweep/result_fields.hpp).
void WriteRunsAndHistory(hid_t file, const StudyPlan& plan, const std::filesystem::path& log_path, const LogIndex& index,
                         const DimensionScales& scales, const Layout& layout) {
  std::ifstream log(log_path, std::ios::binary);
  if (!log) throw std::runtime_error(log_path.string() + ": cannot open");
  const std::size_t n = layout.runs;
  const auto result_fields = TrajectoryResultFields();
  const auto plan_fields = PlanFields();
  std::vector<ColumnBuffer> result_columns, plan_columns;
  for (const auto& field : result_fields) result_columns.emplace_back(field.type, n);
  for (const auto& field : plan_fields) plan_columns.emplace_back(field.type, n);
  if (layout.existing >= 0) {
    // The continued study's rows, as its file holds them.
    const auto load = [&](ColumnBuffer& column, const char* name) {
      const std::string path = std::string("runs/") + name;
      if (H5Lexists(layout.existing, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(path + " is missing");
      column.Load(Handle(H5Dopen2(layout.existing, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path), layout.old_runs,
                  path);
    };
    for (std::size_t f = 0; f < result_fields.size(); ++f) load(result_columns[f], result_fields[f].name);
    for (std::size_t f = 0; f < plan_fields.size(); ++f) load(plan_columns[f], plan_fields[f].name);
  }
  const std::uint64_t samples = static_cast<std::uint64_t>(std::max(1, plan.spec.monte_carlo.samples));
  const std::uint64_t first_point = plan.first_run_id / samples;

  HistoryWriter history(file, plan, layout);
  for (std::size_t first = 0; first < n; first += history.BlockRows()) {
    const std::size_t count = std::min(history.BlockRows(), n - first);
    history.StartBlock(first, count);
    history.CopyExistingRows(first < layout.old_runs ? std::min(count, layout.old_runs - first) : 0);
    for (std::size_t r = first < layout.old_runs ? layout.old_runs - first : 0; r < count; ++r) {
      const std::size_t i = first + r;
      const std::size_t local = layout.PlanRun(i - layout.old_runs);
      LoggedRun logged = ReadLoggedRun(log, index, index.offset_of_run[local], log_path.string());
      for (std::size_t f = 0; f < result_fields.size(); ++f) result_columns[f].Set(i, std::move(logged.fields[f]));
      const PlannedRun& run = plan.runs[local];
      const PlannedRunFacts facts{
          .sweep_point = first_point + run.sweep_point,
          .sample = run.sample,
          .seed = plan.spec.monte_carlo.seed,
          .cache_key = run.valid ? HexOf(run.cache_key) : "",
          .flow_index = run.valid ? layout.FlowId(layout.flow_of_group.at(static_cast<std::size_t>(run.flow_index))) : -1,
          .time_valid_length = history.Add(r, logged.history),
      };
      for (std::size_t f = 0; f < plan_fields.size(); ++f) plan_columns[f].Set(i, plan_fields[f].read(facts));
    }
    history.WriteBlock();
  }
  history.AttachScales(scales);

  Handle runs = Group(file, "runs");
  for (std::size_t f = 0; f < plan_fields.size(); ++f) {
    Attach(plan_columns[f].Write(runs, plan_fields[f].name, plan_fields[f].unit), scales.run, 0);
  }
  for (std::size_t f = 0; f < result_fields.size(); ++f) {
    Attach(result_columns[f].Write(runs, result_fields[f].name, result_fields[f].unit), scales.run, 0);
  }
}

/// Realized inputs, one column per sweep axis and dispersion.
void WriteInputs(hid_t file, const StudyPlan& plan, const DimensionScales& scales, const Layout& layout) {
  const std::size_t n = layout.runs, old = layout.old_runs;
  Handle inputs = Group(file, "inputs");
  // The order in which RunDocument applies the inputs (HDF5 lists datasets by name).
  json order = json::array();
  for (const PlanParameter& parameter : plan.parameters) order.push_back(parameter.target.name);
  h5::WriteAttribute(inputs, "order_json", order.dump());
  // How the samples of a sweep point are arranged (results_schema/hdf5_layout.md): the analysis
  // finds the pick-freeze rows of a "sobol_indices" study from this and each run's `sample`.
  h5::WriteAttribute(inputs, "monte_carlo_sampling",
                     plan.spec.monte_carlo.sampling == MonteCarloSampling::kSobolIndices ? "sobol_indices" : "independent");
  for (std::size_t p = 0; p < plan.parameters.size(); ++p) {
    const PlanParameter& parameter = plan.parameters[p];
    ColumnBuffer values(parameter.is_string ? FieldType::kString : FieldType::kFloat64, n);
    if (layout.existing >= 0) {
      const std::string path = "inputs/" + parameter.target.name;
      if (H5Lexists(layout.existing, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(path + " is missing");
      values.Load(Handle(H5Dopen2(layout.existing, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path), old, path);
    }
    for (std::size_t i = old; i < n; ++i) {
      const json& v = plan.runs[layout.PlanRun(i - old)].inputs[p];
      if (parameter.is_string) values.Set(i, v.is_string() ? v.get<std::string>() : v.dump());
      else values.Set(i, v.get<double>());
    }
    Handle column = values.Write(inputs, parameter.target.name, parameter.unit);
    h5::WriteAttribute(column, "source", std::string(parameter.from_monte_carlo ? "monte_carlo" : "sweep"));
    h5::WriteAttribute(column, "target", parameter.target.shortcut.empty() ? parameter.target.pointer : parameter.target.shortcut);
    h5::WriteAttribute(column, "unit_system", plan.unit_system);
    Attach(column, scales.run, 0);
  }
}

/// One row per distinct AirframeFlow, with the configuration it was built from.
void WriteFlows(hid_t file, const StudyPlan& plan, const LogIndex& index, const DimensionScales& scales,
                const Layout& layout) {
  Handle flows = Group(file, "flows");
  const auto fields = FlowFields();
  std::vector<ColumnBuffer> columns;
  for (const auto& field : fields) columns.emplace_back(field.type, layout.flows);
  std::size_t run_count_column = fields.size();
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (std::string(fields[f].name) == "run_count") run_count_column = f;
    if (layout.existing < 0) continue;
    const std::string path = std::string("flows/") + fields[f].name;
    if (H5Lexists(layout.existing, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(path + " is missing");
    columns[f].Load(Handle(H5Dopen2(layout.existing, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path),
                    layout.old_flows, path);
  }
  for (std::size_t g = 0; g < plan.flows.size(); ++g) {
    const FlowGroup& group = plan.flows[g];
    if (layout.flow_of_group[g] < 0) continue;  // a flow of another shard
    const auto row = static_cast<std::size_t>(layout.flow_of_group[g]);
    const auto run_count =
        layout.runs_of_group.empty() ? static_cast<std::int64_t>(group.runs.size()) : layout.runs_of_group[g];
    if (row < layout.old_flows) {
      // A flow the study had already: its row stays, with the round's runs counted.
      if (run_count_column < fields.size()) columns[run_count_column].AddInt(row, static_cast<std::int64_t>(group.runs.size()));
      continue;
    }
    FlowFacts facts{
        .mach = group.mach,
        .alpha_deg = group.alpha_deg,
        .released_store = group.released_store,
        .cache_key = HexOf(group.cache_key),
        .config_json = group.config_json,
        .run_count = run_count,
        .outcome = {},
    };
    facts.sideslip_deg = units::RadiansToDegrees(group.key.options.sideslip_rad);
    facts.w_aircraft_A_radps = group.key.options.w_aircraft_A_radps;
    facts.p_rotation_center_A_m = group.key.options.p_rotation_center_A_m;
    facts.rotation_speed_mps = group.key.options.speed_mps;
    if (const auto logged = index.flows.find(static_cast<std::int64_t>(g)); logged != index.flows.end()) {
      facts.outcome = logged->second;
    }
    for (std::size_t f = 0; f < fields.size(); ++f) columns[f].Set(row, fields[f].read(facts));
  }
  for (std::size_t f = 0; f < fields.size(); ++f) Attach(columns[f].Write(flows, fields[f].name, fields[f].unit), scales.flow, 0);
}

struct RootAttribute {
  const char* name;
  FieldValue (*value)(const StudyPlan&, const ResultsFileInfo&);
};

// Provenance (the build's attributes, WriteBuildAttributes) is written before these.
const RootAttribute kStudyAttributes[] = {
    {"format", [](const StudyPlan&, const ResultsFileInfo&) -> FieldValue { return std::string(kResultsFormat); }},
    {"format_version", [](const StudyPlan&, const ResultsFileInfo&) -> FieldValue { return kResultsFormatVersion; }},
    {"run_function", [](const StudyPlan&, const ResultsFileInfo& info) -> FieldValue { return info.run_function; }},
    {"study_name", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.spec.name; }},
    {"spec_hash", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return HexOf(plan.spec_hash); }},
    {"spec_json", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.spec.document.dump(); }},
    {"base_config", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.spec.base_config_display; }},
    {"base_config_json",
     [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.spec.base_document.dump(); }},
    // The criteria every run was judged by: the base configuration's, with the spec's criteria
    // written over them (LoadStudySpec).
    {"criteria_json",
     [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue {
       const json& base = plan.spec.base_document;
       return (base.contains("/clearance/criteria"_json_pointer) ? base["/clearance/criteria"_json_pointer] : json::object())
           .dump();
     }},
    {"unit_system", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.unit_system; }},
    {"output_interval_s", [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return plan.output_interval_s; }},
    {"run_count",
     [](const StudyPlan& plan, const ResultsFileInfo&) -> FieldValue { return static_cast<std::int64_t>(plan.runs.size()); }},
};

struct BuildAttribute {
  const char* name;
  const std::string BuildInfo::*value;
};

const BuildAttribute kBuildAttributes[] = {
    {"storesep_version", &BuildInfo::software_version},
    {"build_type", &BuildInfo::build_type},
    {"instruction_set", &BuildInfo::instruction_set},
    {"build_flags", &BuildInfo::build_flags},
};

std::vector<const char*> AllStudyAttributeNames() {
  std::vector<const char*> names;
  for (const auto& attribute : kBuildAttributes) names.push_back(attribute.name);
  for (const auto& attribute : kStudyAttributes) names.push_back(attribute.name);
  return names;
}

}  // namespace

void WriteFieldAttribute(hid_t object, const std::string& name, const FieldValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::uint64_t>) {
          h5::WriteAttribute(object, name, static_cast<std::int64_t>(v));
        } else {
          h5::WriteAttribute(object, name, v);
        }
      },
      value);
}

std::span<const char* const> StudyRootAttributeNames() {
  static const std::vector<const char*> kNames = AllStudyAttributeNames();
  return kNames;
}

void WriteBuildAttributes(hid_t file) {
  for (const auto& attribute : kBuildAttributes) h5::WriteAttribute(file, attribute.name, ThisBuild().*attribute.value);
}

Handle CreateResultsDataset(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& dims,
                            const std::string& units) {
  std::vector<hsize_t> chunk;
  if (dims.size() == 1) {
    chunk = {std::max<hsize_t>(1, std::min<hsize_t>(dims[0], kTableChunkRows))};
  } else {
    chunk = {HistoryChunkRows(dims.at(0), dims.at(1)), std::max<hsize_t>(dims.at(1), 1)};
  }
  return CreateDataset(parent, name, file_type, dims, chunk, H5Tget_class(file_type) != H5T_STRING, units);
}

std::size_t HistoryChunkRows(std::size_t runs, std::size_t time_count) {
  const std::size_t row_bytes = std::max<std::size_t>(time_count, 1) * sizeof(double);
  std::size_t rows = 64;
  if (rows * row_bytes < (64u << 10)) rows = ((64u << 10) + row_bytes - 1) / row_bytes;
  if (rows * row_bytes > (1u << 20)) rows = std::max<std::size_t>(1, (1u << 20) / row_bytes);
  return std::max<std::size_t>(1, std::min(rows, runs));
}

namespace {

// Every run of the plan (or of `only`, a shard's runs) is in the log.
void CheckLogged(const StudyPlan& plan, const std::filesystem::path& log_path, const LogIndex& index,
                 const std::vector<std::uint64_t>* only = nullptr) {
  const std::size_t n = plan.runs.size();
  const std::size_t count = only ? only->size() : n;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = only ? (*only)[k] : k;
    if (index.offset_of_run.size() != n || i >= n || index.offset_of_run[i] < 0) {
      throw std::runtime_error(log_path.string() + ": run " + std::to_string(i) + " is not logged");
    }
  }
}

hsize_t LengthOfDataset(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(path + " is missing");
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path);
  Handle space(H5Dget_space(dataset), H5Sclose, "get the space of " + path);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  return dims[0];
}

// A root attribute of the continued study, copied by its type class.
void CopyScalarAttribute(hid_t from, hid_t to, const char* name) {
  if (H5Aexists(from, name) <= 0) return;
  Handle attribute(H5Aopen(from, name, H5P_DEFAULT), H5Aclose, std::string("open attribute ") + name);
  Handle type(H5Aget_type(attribute), H5Tclose, "get a type");
  switch (H5Tget_class(type)) {
    case H5T_STRING: h5::WriteAttribute(to, name, h5::ReadStringAttribute(from, name)); break;
    case H5T_INTEGER: h5::WriteAttribute(to, name, h5::ReadIntAttribute(from, name)); break;
    default: h5::WriteAttribute(to, name, h5::ReadDoubleAttribute(from, name)); break;
  }
}

// /refinements: the continued study's rounds (copied) and this one.
void WriteRefinementRound(hid_t file, hid_t existing, const StudyPlan& plan, const RefinementRound& round) {
  if (H5Lexists(existing, "refinements", H5P_DEFAULT) > 0) {
    Check(H5Ocopy(existing, "refinements", file, "refinements", H5P_DEFAULT, H5P_DEFAULT), "copy /refinements");
  } else {
    Group(file, "refinements");
  }
  Handle group(H5Gopen2(file, "refinements", H5P_DEFAULT), H5Gclose, "open /refinements");
  if (H5Aexists(group, "rounds") > 0) Check(H5Adelete(group, "rounds"), "replace /refinements rounds");
  h5::WriteAttribute(group, "rounds", round.round);
  Handle record = Group(group, RefinementRoundGroupName(round.round));
  const std::uint64_t samples = static_cast<std::uint64_t>(std::max(1, plan.spec.monte_carlo.samples));
  h5::WriteAttribute(record, "round", round.round);
  h5::WriteAttribute(record, "axis", round.axis);
  h5::WriteAttribute(record, "unit", round.unit);
  h5::WriteAttribute(record, "tolerance", round.tolerance);
  h5::WriteAttribute(record, "tolerance_rule", round.tolerance_rule);
  h5::WriteAttribute(record, "max_risk", round.max_risk);
  h5::WriteAttribute(record, "max_runs_rule", round.max_runs_rule);
  h5::WriteAttribute(record, "spec_json", plan.spec.document.dump());
  h5::WriteAttribute(record, "spec_hash", HexOf(plan.spec_hash));
  h5::WriteAttribute(record, "first_run", static_cast<std::int64_t>(plan.first_run_id));
  h5::WriteAttribute(record, "run_count", static_cast<std::int64_t>(plan.runs.size()));
  h5::WriteAttribute(record, "first_sweep_point", static_cast<std::int64_t>(plan.first_run_id / samples));
  h5::WriteAttribute(record, "sweep_points", static_cast<std::int64_t>(plan.runs.size() / samples));
  for (const auto& attribute : kBuildAttributes) h5::WriteAttribute(record, attribute.name, ThisBuild().*attribute.value);
  h5::WriteAttribute(record, "boundary_before_json", round.boundary_before_json);
}

// A new results file with the groups every study file holds (scales, /runs, /history, /inputs,
// /flows and the build attributes) in `layout`; the caller adds the study attributes.
Handle CreateStudyFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                       const LogIndex& index, const Layout& layout) {
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path.string());
  const DimensionScales scales = WriteDimensionScales(file, layout);
  WriteRunsAndHistory(file, plan, log_path, index, scales, layout);
  WriteInputs(file, plan, scales, layout);
  WriteFlows(file, plan, index, scales, layout);
  WriteBuildAttributes(file);
  return file;
}

}  // namespace

std::string RefinementRoundGroupName(std::int64_t round) { return "round_" + std::to_string(round); }

void WriteResultsFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                      const LogIndex& index, const ResultsFileInfo& info) {
  CheckLogged(plan, log_path, index);
  const h5::QuietErrorStack quiet;
  Layout layout;
  layout.runs = plan.runs.size();
  layout.time_count = plan.time_count;
  layout.output_interval_s = plan.output_interval_s;
  layout.flows = plan.flows.size();
  for (std::size_t g = 0; g < plan.flows.size(); ++g) layout.flow_of_group.push_back(static_cast<std::int64_t>(g));
  const Handle file = CreateStudyFile(path, plan, log_path, index, layout);
  for (const auto& attribute : kStudyAttributes) WriteFieldAttribute(file, attribute.name, attribute.value(plan, info));
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
}

void WriteShardResultsFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                           const LogIndex& index, const ResultsFileInfo& info, const ShardRecord& shard) {
  if (!std::is_sorted(shard.runs.begin(), shard.runs.end()) ||
      std::adjacent_find(shard.runs.begin(), shard.runs.end()) != shard.runs.end()) {
    throw std::logic_error("a shard's runs must be ascending and distinct");
  }
  CheckLogged(plan, log_path, index, &shard.runs);
  const h5::QuietErrorStack quiet;
  Layout layout;
  layout.runs = shard.runs.size();
  layout.plan_runs = shard.runs;
  layout.time_count = plan.time_count;
  layout.output_interval_s = plan.output_interval_s;
  layout.flow_of_group.assign(plan.flows.size(), -1);
  layout.runs_of_group.assign(plan.flows.size(), 0);
  for (const std::uint64_t id : shard.runs) {
    const PlannedRun& run = plan.runs.at(id);
    if (run.valid) ++layout.runs_of_group.at(static_cast<std::size_t>(run.flow_index));
  }
  for (std::size_t g = 0; g < plan.flows.size(); ++g) {
    if (layout.runs_of_group[g] == 0) continue;
    layout.flow_of_group[g] = static_cast<std::int64_t>(layout.flow_id_of_row.size());
    layout.flow_id_of_row.push_back(static_cast<std::int64_t>(g));
  }
  layout.flows = layout.flow_id_of_row.size();
  const Handle file = CreateStudyFile(path, plan, log_path, index, layout);
  for (const auto& attribute : kStudyAttributes) {
    if (std::string(attribute.name) == "run_count") h5::WriteAttribute(file, attribute.name, static_cast<std::int64_t>(layout.runs));
    else WriteFieldAttribute(file, attribute.name, attribute.value(plan, info));
  }
  Handle record = Group(file, kShardGroup);
  h5::WriteAttribute(record, "shard", shard.shard);
  h5::WriteAttribute(record, "shard_count", shard.shard_count);
  h5::WriteAttribute(record, "source", shard.source);
  h5::WriteAttribute(record, "partition_hash", HexOf(shard.partition_hash));
  h5::WriteAttribute(record, "partition_rule", shard.partition_rule);
  h5::WriteAttribute(record, "study_run_count", static_cast<std::int64_t>(plan.runs.size()));
  h5::WriteAttribute(record, "study_flow_count", static_cast<std::int64_t>(plan.flows.size()));
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
}

void AppendResultsFile(const std::filesystem::path& path, const std::filesystem::path& existing_path,
                       const StudyPlan& round_plan, const std::filesystem::path& log_path, const LogIndex& index,
                       const RefinementRound& round) {
  CheckLogged(round_plan, log_path, index);
  const h5::QuietErrorStack quiet;
  Handle existing(H5Fopen(existing_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + existing_path.string());
  Layout layout;
  layout.existing = existing;
  layout.old_runs = static_cast<std::size_t>(h5::ReadIntAttribute(existing, "run_count"));
  if (layout.old_runs != round_plan.first_run_id) {
    throw std::runtime_error(existing_path.string() + " holds " + std::to_string(layout.old_runs) +
                             " runs; the refinement round starts at run " + std::to_string(round_plan.first_run_id));
  }
  layout.runs = layout.old_runs + round_plan.runs.size();
  layout.time_count = LengthOfDataset(existing, "time");
  layout.output_interval_s = h5::ReadDoubleAttribute(existing, "output_interval_s");
  if (round_plan.time_count > layout.time_count || round_plan.output_interval_s != layout.output_interval_s) {
    throw std::runtime_error("the refinement round's output grid (" + std::to_string(round_plan.time_count) +
                             " samples) does not fit the study's (" + std::to_string(layout.time_count) + ")");
  }
  // The round's flows: one the study built already (same cache key) keeps its row, a new one is
  // appended.
  layout.old_flows = LengthOfDataset(existing, "flows/cache_key");
  ColumnBuffer old_keys(FieldType::kString, layout.old_flows);
  old_keys.Load(Handle(H5Dopen2(existing, "flows/cache_key", H5P_DEFAULT), H5Dclose, "open flows/cache_key"),
                layout.old_flows, "flows/cache_key");
  std::map<std::string, std::int64_t> row_of_key;
  for (std::size_t j = 0; j < layout.old_flows; ++j) row_of_key.emplace(old_keys.StringAt(j), static_cast<std::int64_t>(j));
  layout.flows = layout.old_flows;
  for (const FlowGroup& group : round_plan.flows) {
    const auto found = row_of_key.find(HexOf(group.cache_key));
    layout.flow_of_group.push_back(found != row_of_key.end() ? found->second : static_cast<std::int64_t>(layout.flows++));
  }

  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path.string());
  const DimensionScales scales = WriteDimensionScales(file, layout);
  WriteRunsAndHistory(file, round_plan, log_path, index, scales, layout);
  WriteInputs(file, round_plan, scales, layout);
  WriteFlows(file, round_plan, index, scales, layout);
  // The study's provenance stays (its spec, base configuration and first build); the round's own
  // is in its /refinements record.
  for (const char* name : StudyRootAttributeNames()) {
    if (std::string(name) == "run_count") h5::WriteAttribute(file, name, static_cast<std::int64_t>(layout.runs));
    else CopyScalarAttribute(existing, file, name);
  }
  WriteRefinementRound(file, existing, round_plan, round);
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
}

void WriteRefinementOutcome(const std::filesystem::path& path, std::int64_t round, const std::string& boundary_after_json) {
  const h5::QuietErrorStack quiet;
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + path.string());
  const std::string name = "refinements/" + RefinementRoundGroupName(round);
  Handle record(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose, "open /" + name);
  h5::WriteAttribute(record, "boundary_after_json", boundary_after_json);
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
}

}  // namespace storesep::sweep
