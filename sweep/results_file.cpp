#include "sweep/results_file.hpp"

#include <hdf5_hl.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "sweep/hashing.hpp"
#include "sweep/hdf5_handles.hpp"
#include "sweep/output_grid.hpp"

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

Handle WriteStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
  const hsize_t n = values.size();
  Handle type = h5::StringType();
  Handle dataset = CreateDataset(parent, name, type, {n}, {std::max<hsize_t>(1, std::min<hsize_t>(n, kTableChunkRows))},
                                 false, "");
  std::vector<const char*> pointers;
  pointers.reserve(n);
  for (const auto& value : values) pointers.push_back(value.c_str());
  if (n) Check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), "write " + name);
  return dataset;
}

void Attach(hid_t dataset, hid_t scale, unsigned index) { Check(H5DSattach_scale(dataset, scale, index), "attach a dimension scale"); }

}  // namespace

std::size_t HistoryChunkRows(std::size_t runs, std::size_t time_count) {
  const std::size_t row_bytes = std::max<std::size_t>(time_count, 1) * sizeof(double);
  std::size_t rows = 64;
  if (rows * row_bytes < (64u << 10)) rows = ((64u << 10) + row_bytes - 1) / row_bytes;
  if (rows * row_bytes > (1u << 20)) rows = std::max<std::size_t>(1, (1u << 20) / row_bytes);
  return std::max<std::size_t>(1, std::min(rows, runs));
}

void WriteResultsFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                      const LogIndex& index, const ResultsFileInfo& info) {
  const std::size_t n = plan.runs.size();
  const std::size_t nt = plan.time_count;
  for (std::size_t i = 0; i < n; ++i) {
    if (index.offset_of_run.size() != n || index.offset_of_run[i] < 0) {
      throw std::runtime_error(log_path.string() + ": run " + std::to_string(i) + " is not logged");
    }
  }
  std::ifstream log(log_path, std::ios::binary);
  if (!log) throw std::runtime_error(log_path.string() + ": cannot open");

  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path.string());

  // Dimension scales first, so every dataset can attach to them.
  std::vector<std::int64_t> run_ids(n), flow_ids(plan.flows.size());
  for (std::size_t i = 0; i < n; ++i) run_ids[i] = static_cast<std::int64_t>(i);
  for (std::size_t i = 0; i < flow_ids.size(); ++i) flow_ids[i] = static_cast<std::int64_t>(i);
  std::vector<double> times(nt);
  for (std::size_t k = 0; k < nt; ++k) times[k] = static_cast<double>(k) * plan.output_interval_s;
  Handle run_scale = WriteInts(file, "run", run_ids, "1");
  Check(H5DSset_scale(run_scale, "run"), "make run a dimension scale");
  Handle time_scale = WriteDoubles(file, "time", times, "s");
  Check(H5DSset_scale(time_scale, "time"), "make time a dimension scale");
  Handle flow_scale = WriteInts(file, "flow", flow_ids, "1");
  Check(H5DSset_scale(flow_scale, "flow"), "make flow a dimension scale");

  // Time histories, one block of chunk rows at a time so memory stays bounded.
  Handle history = Group(file, "history");
  const std::size_t rows = HistoryChunkRows(n, nt);
  std::vector<Handle> channel_sets;
  std::map<std::string, std::string> channel_units;
  for (const auto& name : plan.spec.outputs.channels) {
    channel_sets.push_back(CreateDataset(history, name, H5T_IEEE_F64LE, {n, nt}, {rows, std::max<hsize_t>(nt, 1)}, true, ""));
  }
  std::vector<std::vector<double>> block(channel_sets.size());
  std::vector<std::string> status(n), message(n);
  std::vector<double> t_end(n), eos_t(n), eos_w(n), eos_q(n), max_theta(n), max_psi(n), max_phi(n), max_q(n), max_r(n);
  std::vector<std::int64_t> evaluations(n), steps(n), eos_reached(n), valid_length(n);
  std::vector<double> miss_distance(n, kNaN), miss_t(n, kNaN), collision_t(n, kNaN);
  std::vector<std::string> miss_component(n), collision_component(n), verdict(n), first_failed(n);
  for (std::size_t first = 0; first < n; first += rows) {
    const std::size_t count = std::min(rows, n - first);
    for (auto& values : block) values.assign(count * nt, kNaN);
    for (std::size_t r = 0; r < count; ++r) {
      const std::size_t i = first + r;
      const RunOutcome outcome = ReadLoggedOutcome(log, index.offset_of_run[i], log_path.string());
      const auto& result = outcome.result;
      status[i] = trajectory::TrajectoryStatusName(result.status);
      message[i] = result.message;
      t_end[i] = result.t_end_s;
      evaluations[i] = result.derivative_evaluations;
      steps[i] = result.accepted_steps;
      eos_reached[i] = result.end_of_stroke.reached ? 1 : 0;
      eos_t[i] = result.end_of_stroke.reached ? result.end_of_stroke.t_s : kNaN;
      eos_w[i] = result.end_of_stroke.reached ? result.end_of_stroke.w_mps : kNaN;
      eos_q[i] = result.end_of_stroke.reached ? result.end_of_stroke.q_radps : kNaN;
      if (const auto& c = result.clearance; c.evaluated) {
        if (!c.nearest_component.empty()) {
          miss_distance[i] = c.min_distance_m;
          miss_t[i] = c.t_min_s;
          miss_component[i] = c.nearest_component;
        }
        if (c.collision) {
          collision_component[i] = c.collision_component;
          collision_t[i] = c.collision_t_s;
        }
        verdict[i] = c.verdict.safe ? "safe" : "unsafe";
        first_failed[i] = c.verdict.first_failed;
      }
      const bool ran = !result.history.t_s.empty();
      max_theta[i] = ran ? result.maxima.max_abs_dtheta_rad : kNaN;
      max_psi[i] = ran ? result.maxima.max_abs_dpsi_rad : kNaN;
      max_phi[i] = ran ? result.maxima.max_abs_dphi_rad : kNaN;
      max_q[i] = ran ? result.maxima.max_abs_q_radps : kNaN;
      max_r[i] = ran ? result.maxima.max_abs_r_radps : kNaN;
      const GridSlots grid = SlotsOnGrid(result.history.t_s, plan.output_interval_s, nt);
      const std::vector<std::ptrdiff_t>& slot = grid.slot;
      valid_length[i] = static_cast<std::int64_t>(grid.valid_length);
      for (std::size_t c = 0; c < channel_sets.size(); ++c) {
        const trajectory::Channel* channel = result.history.Find(plan.spec.outputs.channels[c]);
        if (!channel) continue;
        channel_units.emplace(channel->name, channel->unit);
        for (std::size_t k = 0; k < slot.size() && k < channel->values.size(); ++k) {
          if (slot[k] >= 0) block[c][r * nt + static_cast<std::size_t>(slot[k])] = channel->values[k];
        }
      }
    }
    if (nt == 0) continue;
    const hsize_t start[2] = {first, 0};
    const hsize_t extent[2] = {count, nt};
    for (std::size_t c = 0; c < channel_sets.size(); ++c) {
      Handle file_space(H5Dget_space(channel_sets[c]), H5Sclose, "get a space");
      Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr), "select rows");
      Handle memory_space(H5Screate_simple(2, extent, nullptr), H5Sclose, "create a memory space");
      Check(H5Dwrite(channel_sets[c], H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, block[c].data()),
            "write history " + plan.spec.outputs.channels[c]);
    }
  }
  for (std::size_t c = 0; c < channel_sets.size(); ++c) {
    const auto unit = channel_units.find(plan.spec.outputs.channels[c]);
    Check(H5Adelete(channel_sets[c], "units"), "replace units");
    h5::WriteAttribute(channel_sets[c], "units", unit == channel_units.end() ? std::string() : unit->second);
    Attach(channel_sets[c], run_scale, 0);
    Attach(channel_sets[c], time_scale, 1);
  }

  // The per-run table.
  Handle runs = Group(file, "runs");
  std::vector<Handle> run_columns;
  {
    std::vector<std::int64_t> point(n), sample(n), flow_index(n);
    std::vector<std::uint64_t> seed(n, plan.spec.monte_carlo.seed);
    std::vector<std::string> cache_key(n);
    for (std::size_t i = 0; i < n; ++i) {
      point[i] = static_cast<std::int64_t>(plan.runs[i].sweep_point);
      sample[i] = static_cast<std::int64_t>(plan.runs[i].sample);
      flow_index[i] = plan.runs[i].flow_index;
      cache_key[i] = plan.runs[i].valid ? HexOf(plan.runs[i].cache_key) : "";
    }
    run_columns.push_back(WriteInts(runs, "sweep_point", point, "1"));
    run_columns.push_back(WriteInts(runs, "sample", sample, "1"));
    run_columns.push_back(WriteColumn(runs, "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, seed, "1"));
    run_columns.push_back(WriteStrings(runs, "cache_key", cache_key));
    run_columns.push_back(WriteInts(runs, "flow_index", flow_index, "1"));
    run_columns.push_back(WriteStrings(runs, "status", status));
    run_columns.push_back(WriteStrings(runs, "message", message));
    run_columns.push_back(WriteDoubles(runs, "t_end_s", t_end, "s"));
    run_columns.push_back(WriteInts(runs, "derivative_evaluations", evaluations, "1"));
    run_columns.push_back(WriteInts(runs, "accepted_steps", steps, "1"));
    run_columns.push_back(WriteInts(runs, "end_of_stroke_reached", eos_reached, "1"));
    run_columns.push_back(WriteDoubles(runs, "end_of_stroke_t_s", eos_t, "s"));
    run_columns.push_back(WriteDoubles(runs, "end_of_stroke_w_mps", eos_w, "m/s"));
    run_columns.push_back(WriteDoubles(runs, "end_of_stroke_q_radps", eos_q, "rad/s"));
    run_columns.push_back(WriteDoubles(runs, "max_abs_dtheta_rad", max_theta, "rad"));
    run_columns.push_back(WriteDoubles(runs, "max_abs_dpsi_rad", max_psi, "rad"));
    run_columns.push_back(WriteDoubles(runs, "max_abs_dphi_rad", max_phi, "rad"));
    run_columns.push_back(WriteDoubles(runs, "max_abs_q_radps", max_q, "rad/s"));
    run_columns.push_back(WriteDoubles(runs, "max_abs_r_radps", max_r, "rad/s"));
    run_columns.push_back(WriteInts(runs, "time_valid_length", valid_length, "1"));
    // The clearance evaluation (engine/clearance) against the criteria of root attribute criteria_json.
    run_columns.push_back(WriteDoubles(runs, "miss_distance_m", miss_distance, "m"));
    run_columns.push_back(WriteDoubles(runs, "miss_t_s", miss_t, "s"));
    run_columns.push_back(WriteStrings(runs, "miss_component", miss_component));
    run_columns.push_back(WriteStrings(runs, "collision_component", collision_component));
    run_columns.push_back(WriteDoubles(runs, "collision_t_s", collision_t, "s"));
    run_columns.push_back(WriteStrings(runs, "verdict", verdict));
    run_columns.push_back(WriteStrings(runs, "first_failed_criterion", first_failed));
  }
  for (const auto& column : run_columns) Attach(column, run_scale, 0);

  // Realized inputs, one column per sweep axis and dispersion.
  Handle inputs = Group(file, "inputs");
  // The order in which RunDocument applies the inputs (HDF5 lists datasets by name).
  json order = json::array();
  for (const PlanParameter& parameter : plan.parameters) order.push_back(parameter.target.name);
  h5::WriteAttribute(inputs, "order_json", order.dump());
  for (std::size_t p = 0; p < plan.parameters.size(); ++p) {
    const PlanParameter& parameter = plan.parameters[p];
    Handle column;
    if (parameter.is_string) {
      std::vector<std::string> values(n);
      for (std::size_t i = 0; i < n; ++i) {
        const json& v = plan.runs[i].inputs[p];
        values[i] = v.is_string() ? v.get<std::string>() : v.dump();
      }
      column = WriteStrings(inputs, parameter.target.name, values);
      Check(H5Adelete(column, "units"), "replace units");
      h5::WriteAttribute(column, "units", parameter.unit);
    } else {
      std::vector<double> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = plan.runs[i].inputs[p].get<double>();
      column = WriteDoubles(inputs, parameter.target.name, values, parameter.unit);
    }
    h5::WriteAttribute(column, "source", std::string(parameter.from_monte_carlo ? "monte_carlo" : "sweep"));
    h5::WriteAttribute(column, "target", parameter.target.shortcut.empty() ? parameter.target.pointer : parameter.target.shortcut);
    h5::WriteAttribute(column, "unit_system", plan.unit_system);
    Attach(column, run_scale, 0);
  }

  // One row per distinct AirframeFlow, with the configuration it was built from.
  Handle flows = Group(file, "flows");
  {
    std::vector<double> mach, alpha;
    std::vector<std::string> store, key, config_json;
    std::vector<std::int64_t> run_count;
    for (const auto& group : plan.flows) {
      mach.push_back(group.mach);
      alpha.push_back(group.alpha_deg);
      store.push_back(group.released_store);
      key.push_back(HexOf(group.cache_key));
      config_json.push_back(group.config_json);
      run_count.push_back(static_cast<std::int64_t>(group.runs.size()));
    }
    std::vector<Handle> columns;
    columns.push_back(WriteDoubles(flows, "mach", mach, "1"));
    columns.push_back(WriteDoubles(flows, "alpha_deg", alpha, "deg"));
    columns.push_back(WriteStrings(flows, "released_store", store));
    columns.push_back(WriteStrings(flows, "cache_key", key));
    columns.push_back(WriteStrings(flows, "config_json", config_json));
    columns.push_back(WriteInts(flows, "run_count", run_count, "1"));
    for (const auto& column : columns) Attach(column, flow_scale, 0);
  }

  // The criteria every run was judged by: the base configuration's, with the spec's criteria
  // written over them (LoadStudySpec).
  const json criteria = plan.spec.base_document.contains("/clearance/criteria"_json_pointer)
                            ? plan.spec.base_document["/clearance/criteria"_json_pointer]
                            : json::object();
  h5::WriteAttribute(file, "format", std::string(kResultsFormat));
  h5::WriteAttribute(file, "format_version", kResultsFormatVersion);
  h5::WriteAttribute(file, "storesep_version", info.software_version);
  h5::WriteAttribute(file, "build_type", info.build_type);
  h5::WriteAttribute(file, "run_function", info.run_function);
  h5::WriteAttribute(file, "study_name", plan.spec.name);
  h5::WriteAttribute(file, "spec_hash", HexOf(plan.spec_hash));
  h5::WriteAttribute(file, "spec_json", plan.spec.document.dump());
  h5::WriteAttribute(file, "base_config", plan.spec.base_config_display);
  h5::WriteAttribute(file, "base_config_json", plan.spec.base_document.dump());
  h5::WriteAttribute(file, "criteria_json", criteria.dump());
  h5::WriteAttribute(file, "unit_system", plan.unit_system);
  h5::WriteAttribute(file, "output_interval_s", plan.output_interval_s);
  h5::WriteAttribute(file, "run_count", static_cast<std::int64_t>(n));
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
}

}  // namespace storesep::sweep
