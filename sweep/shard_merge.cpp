#include "sweep/shard_merge.hpp"

#include <fcntl.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <variant>

#include "sweep/hdf5_handles.hpp"
#include "sweep/results_file.hpp"
#include "sweep/shard_partition.hpp"

namespace storesep::sweep {
namespace {

using h5::Check;
using h5::Handle;

// The groups whose datasets a merged file has as a single machine's (one row per run or per flow).
constexpr const char* kRunGroups[] = {"runs", "inputs", "history"};
constexpr const char* kMergeGroup = "merge";

// Attributes HDF5's dimension-scale API owns; they are recreated by attaching, never copied.
bool IsScaleAttribute(const std::string& name) {
  return name == "DIMENSION_LIST" || name == "REFERENCE_LIST" || name == "CLASS" || name == "NAME";
}

std::string OptionalString(hid_t object, const char* name) {
  return H5Aexists(object, name) > 0 ? h5::ReadStringAttribute(object, name) : std::string();
}

void CopyScalarAttribute(hid_t from, hid_t to, const std::string& name) {
  Handle attribute(H5Aopen(from, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle type(H5Aget_type(attribute), H5Tclose, "get a type");
  switch (H5Tget_class(type)) {
    case H5T_STRING: h5::WriteAttribute(to, name, h5::ReadStringAttribute(from, name)); break;
    case H5T_INTEGER: h5::WriteAttribute(to, name, h5::ReadIntAttribute(from, name)); break;
    default: h5::WriteAttribute(to, name, h5::ReadDoubleAttribute(from, name)); break;
  }
}

std::vector<std::string> AttributeNames(hid_t object) {
  std::vector<std::string> names;
  H5Aiterate2(
      object, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

// Every attribute but the scales' and `units` (CreateResultsDataset writes it).
void CopyDatasetAttributes(hid_t from, hid_t to) {
  for (const std::string& name : AttributeNames(from)) {
    if (!IsScaleAttribute(name) && name != "units") CopyScalarAttribute(from, to, name);
  }
}

std::vector<hsize_t> Dimensions(hid_t dataset) {
  Handle space(H5Dget_space(dataset), H5Sclose, "get a space");
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

Handle OpenDataset(hid_t file, const std::string& path, const std::filesystem::path& name) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(name.string() + ": /" + path + " is missing");
  return Handle(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "open /" + path + " of " + name.string());
}

std::vector<std::int64_t> ReadInts(hid_t file, const std::string& path, const std::filesystem::path& name) {
  Handle dataset = OpenDataset(file, path, name);
  const auto dims = Dimensions(dataset);
  std::vector<std::int64_t> values(dims.size() == 1 ? dims[0] : 0);
  if (!values.empty()) Check(H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read /" + path);
  return values;
}

// A 1-D column of any of the writer's types, read whole.
using Column = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>, std::vector<std::string>>;

Column ReadColumn(hid_t dataset, const std::string& what) {
  Handle type(H5Dget_type(dataset), H5Tclose, "get the type of " + what);
  const auto dims = Dimensions(dataset);
  if (dims.size() != 1) throw std::runtime_error(what + " is not one-dimensional");
  const std::size_t n = dims[0];
  switch (H5Tget_class(type)) {
    case H5T_FLOAT: {
      std::vector<double> values(n);
      if (n) Check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read " + what);
      return values;
    }
    case H5T_INTEGER: {
      if (H5Tget_sign(type) == H5T_SGN_NONE) {
        std::vector<std::uint64_t> values(n);
        if (n) Check(H5Dread(dataset, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read " + what);
        return values;
      }
      std::vector<std::int64_t> values(n);
      if (n) Check(H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read " + what);
      return values;
    }
    case H5T_STRING: {
      Handle string_type = h5::StringType();
      Handle space(H5Dget_space(dataset), H5Sclose, "get a space");
      std::vector<char*> raw(n, nullptr);
      if (n) Check(H5Dread(dataset, string_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "read " + what);
      std::vector<std::string> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = raw[i] ? raw[i] : "";
      if (n) H5Dvlen_reclaim(string_type, space, H5P_DEFAULT, raw.data());
      return values;
    }
    default: throw std::runtime_error(what + " has a type the study writer never writes");
  }
}

Column EmptyLike(const Column& column, std::size_t rows) {
  return std::visit([rows](const auto& v) -> Column {
    using Vector = std::decay_t<decltype(v)>;
    return Vector(rows);
  }, column);
}

// out[rows[i]] = in[i].
void Scatter(const Column& in, const std::vector<std::size_t>& rows, Column& out) {
  std::visit(
      [&](const auto& source) {
        auto& target = std::get<std::decay_t<decltype(source)>>(out);
        for (std::size_t i = 0; i < source.size(); ++i) target.at(rows.at(i)) = source[i];
      },
      in);
}

void WriteColumn(hid_t dataset, const Column& column) {
  std::visit(
      [&](const auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if (values.empty()) return;
        if constexpr (std::is_same_v<T, std::string>) {
          Handle type = h5::StringType();
          std::vector<const char*> pointers;
          pointers.reserve(values.size());
          for (const auto& value : values) pointers.push_back(value.c_str());
          Check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), "write a merged column");
        } else if constexpr (std::is_same_v<T, double>) {
          Check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write a merged column");
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          Check(H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write a merged column");
        } else {
          Check(H5Dwrite(dataset, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write a merged column");
        }
      },
      column);
}

struct OpenShard {
  ShardFileFacts facts;
  Handle file;
  std::vector<std::size_t> rows;       ///< merged row of each of its rows
  std::vector<std::int64_t> flow_ids;  ///< its `flow` scale
};

std::string BuildOf(hid_t file) {
  std::string build;
  for (const char* name : {"storesep_version", "build_type", "instruction_set", "build_flags", "run_function"}) {
    build += std::string(build.empty() ? "" : ", ") + name + " " + OptionalString(file, name);
  }
  return build;
}

ShardFileFacts FactsOf(hid_t file, const std::filesystem::path& path) {
  ShardFileFacts facts;
  facts.path = path;
  if (OptionalString(file, "format") != kResultsFormat) {
    throw std::runtime_error(path.string() + ": not a storesep study results file (root attribute format is not " +
                             std::string(kResultsFormat) + ")");
  }
  facts.format_version = h5::ReadIntAttribute(file, "format_version");
  facts.spec_hash = OptionalString(file, "spec_hash");
  facts.build = BuildOf(file);
  if (H5Lexists(file, kShardGroup, H5P_DEFAULT) <= 0) {
    throw std::runtime_error(path.string() + ": not a shard file (no /shard group; a single machine's study needs no merge)");
  }
  Handle shard(H5Gopen2(file, kShardGroup, H5P_DEFAULT), H5Gclose, "open /shard of " + path.string());
  facts.shard = h5::ReadIntAttribute(shard, "shard");
  facts.shard_count = h5::ReadIntAttribute(shard, "shard_count");
  facts.source = OptionalString(shard, "source");
  facts.partition_hash = OptionalString(shard, "partition_hash");
  facts.study_run_count = h5::ReadIntAttribute(shard, "study_run_count");
  for (const std::int64_t id : ReadInts(file, "run", path)) {
    if (id < 0 || id >= facts.study_run_count) {
      throw std::runtime_error(path.string() + ": /run holds run " + std::to_string(id) + ", outside the study's " +
                               std::to_string(facts.study_run_count) + " runs");
    }
    facts.runs.push_back(static_cast<std::uint64_t>(id));
  }
  if (!std::is_sorted(facts.runs.begin(), facts.runs.end())) {
    throw std::runtime_error(path.string() + ": /run is not in run order");
  }
  return facts;
}

std::vector<std::string> GroupMembers(hid_t file, const char* group_name, const std::filesystem::path& path) {
  if (H5Lexists(file, group_name, H5P_DEFAULT) <= 0) throw std::runtime_error(path.string() + ": /" + group_name + " is missing");
  Handle group(H5Gopen2(file, group_name, H5P_DEFAULT), H5Gclose, std::string("open /") + group_name);
  return h5::MemberNames(group);
}

// The shards against the first: a study's shards come from one spec, one build, one partition.
void CheckAgreement(const std::vector<OpenShard>& shards, MergeReport& report) {
  const ShardFileFacts& first = shards.front().facts;
  for (std::size_t i = 1; i < shards.size(); ++i) {
    const ShardFileFacts& other = shards[i].facts;
    const auto differ = [&](const char* what, const std::string& a, const std::string& b) {
      if (a != b) {
        report.errors.push_back(other.path.string() + ": " + what + " " + b + " differs from " + first.path.string() + "'s " + a);
      }
    };
    differ("spec hash", first.spec_hash, other.spec_hash);
    differ("format version", std::to_string(first.format_version), std::to_string(other.format_version));
    differ("build (", first.build + ")", other.build + ")");
    differ("shard count", std::to_string(first.shard_count), std::to_string(other.shard_count));
    differ("partition hash", first.partition_hash, other.partition_hash);
    differ("study run count", std::to_string(first.study_run_count), std::to_string(other.study_run_count));
    for (const char* group : {"runs", "inputs", "history", "flows"}) {
      if (GroupMembers(shards[i].file, group, other.path) != GroupMembers(shards.front().file, group, first.path)) {
        report.errors.push_back(other.path.string() + ": the datasets of /" + group + " differ from " + first.path.string() + "'s");
      }
    }
  }
  if (first.format_version != kResultsFormatVersion) {
    report.errors.push_back(first.path.string() + ": format version " + std::to_string(first.format_version) +
                            ", this build reads " + std::to_string(kResultsFormatVersion));
  }
}

// Runs held twice or not at all, named; shards given twice or not at all. Returns whether anything
// but missing runs is wrong (the missing runs' message comes last).
bool CheckCoverage(const std::vector<OpenShard>& shards, MergeReport& report, std::vector<bool>& present) {
  const auto n = static_cast<std::size_t>(shards.front().facts.study_run_count);
  std::vector<std::vector<std::size_t>> holders(n);
  std::map<std::int64_t, std::vector<std::string>> files_of_shard;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (const std::uint64_t id : shards[s].facts.runs) holders[id].push_back(s);
    files_of_shard[shards[s].facts.shard].push_back(shards[s].facts.path.string());
  }
  present.assign(n, false);
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::uint64_t>> duplicated_between;
  for (std::size_t id = 0; id < n; ++id) {
    present[id] = !holders[id].empty();
    if (holders[id].empty()) report.missing_runs.push_back(id);
    if (holders[id].size() > 1) {
      report.duplicated_runs.push_back(id);
      duplicated_between[{holders[id][0], holders[id][1]}].push_back(id);
    }
  }
  for (const auto& [shard, files] : files_of_shard) {
    if (files.size() > 1) {
      std::string list;
      for (const auto& file : files) list += (list.empty() ? "" : ", ") + file;
      report.errors.push_back("shard " + std::to_string(shard) + "/" + std::to_string(shards.front().facts.shard_count) +
                              " is given " + std::to_string(files.size()) + " times: " + list);
    }
  }
  for (const auto& [pair, runs] : duplicated_between) {
    report.errors.push_back("runs " + RunRangesText(runs) + " are in both " + shards[pair.first].facts.path.string() +
                            " and " + shards[pair.second].facts.path.string() + " (duplicated)");
  }
  const bool other_errors = !report.errors.empty();
  if (!report.missing_runs.empty()) {
    std::string absent;
    for (std::int64_t k = 1; k <= shards.front().facts.shard_count; ++k) {
      if (!files_of_shard.count(k)) absent += (absent.empty() ? "" : ", ") + std::to_string(k);
    }
    report.errors.push_back(std::to_string(report.missing_runs.size()) + " of " + std::to_string(n) + " runs are missing: " +
                            RunRangesText(report.missing_runs) +
                            (absent.empty() ? std::string(" (every shard is given: a shard file of another partition?)")
                                            : " (shards " + absent + " of " +
                                                  std::to_string(shards.front().facts.shard_count) + " not given)"));
  }
  return other_errors;
}

// One dataset of a per-run group: rows scattered from every shard; 2-D ones block by block.
void MergeRunDataset(hid_t target_group, const std::string& group, const std::string& name, std::vector<OpenShard>& shards,
                     std::size_t rows, hid_t run_scale, hid_t time_scale) {
  const std::string path = group + "/" + name;
  Handle first = OpenDataset(shards.front().file, path, shards.front().facts.path);
  Handle file_type(H5Dget_type(first), H5Tclose, "get the type of /" + path);
  const auto dims = Dimensions(first);
  const std::string units = OptionalString(first, "units");
  if (dims.size() == 1) {
    Handle merged = CreateResultsDataset(target_group, name, file_type, {rows}, units);
    CopyDatasetAttributes(first, merged);
    std::optional<Column> column;
    for (OpenShard& shard : shards) {
      Handle dataset = OpenDataset(shard.file, path, shard.facts.path);
      const Column part = ReadColumn(dataset, shard.facts.path.string() + ": /" + path);
      if (std::visit([](const auto& v) { return v.size(); }, part) != shard.rows.size()) {
        throw std::runtime_error(shard.facts.path.string() + ": /" + path + " does not have a row per run");
      }
      if (!column) column = EmptyLike(part, rows);
      if (column->index() != part.index()) throw std::runtime_error(shard.facts.path.string() + ": /" + path + " has another type");
      Scatter(part, shard.rows, *column);
    }
    if (column) WriteColumn(merged, *column);
    Check(H5DSattach_scale(merged, run_scale, 0), "attach run to /" + path);
    return;
  }
  if (dims.size() != 2) throw std::runtime_error(shards.front().facts.path.string() + ": /" + path + " is neither 1-D nor 2-D");
  const std::size_t nt = dims[1];
  Handle merged = CreateResultsDataset(target_group, name, file_type, {rows, nt}, units);
  CopyDatasetAttributes(first, merged);
  const std::size_t block_rows = HistoryChunkRows(rows, nt);
  std::vector<std::size_t> cursor(shards.size(), 0);
  std::vector<Handle> sources;
  for (OpenShard& shard : shards) {
    sources.push_back(OpenDataset(shard.file, path, shard.facts.path));
    const auto shard_dims = Dimensions(sources.back());
    if (shard_dims.size() != 2 || shard_dims[0] != shard.rows.size() || shard_dims[1] != nt) {
      throw std::runtime_error(shard.facts.path.string() + ": /" + path + " does not have the shape of the others");
    }
  }
  std::vector<double> block, part;
  for (std::size_t first_row = 0; first_row < rows && nt > 0; first_row += block_rows) {
    const std::size_t count = std::min(block_rows, rows - first_row);
    block.assign(count * nt, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t s = 0; s < shards.size(); ++s) {
      // A shard's rows are in run order, so those in this block are consecutive.
      const auto& shard_rows = shards[s].rows;
      const std::size_t lo = cursor[s];
      std::size_t hi = lo;
      while (hi < shard_rows.size() && shard_rows[hi] < first_row + count) ++hi;
      cursor[s] = hi;
      if (hi == lo) continue;
      part.resize((hi - lo) * nt);
      const hsize_t start[2] = {lo, 0}, extent[2] = {hi - lo, nt};
      Handle file_space(H5Dget_space(sources[s]), H5Sclose, "get a space");
      Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr), "select rows of /" + path);
      Handle memory_space(H5Screate_simple(2, extent, nullptr), H5Sclose, "create a memory space");
      Check(H5Dread(sources[s], H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, part.data()), "read /" + path);
      for (std::size_t r = lo; r < hi; ++r) {
        std::copy_n(part.begin() + static_cast<std::ptrdiff_t>((r - lo) * nt), nt,
                    block.begin() + static_cast<std::ptrdiff_t>((shard_rows[r] - first_row) * nt));
      }
    }
    const hsize_t start[2] = {first_row, 0}, extent[2] = {count, nt};
    Handle file_space(H5Dget_space(merged), H5Sclose, "get a space");
    Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, extent, nullptr), "select rows of /" + path);
    Handle memory_space(H5Screate_simple(2, extent, nullptr), H5Sclose, "create a memory space");
    Check(H5Dwrite(merged, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, block.data()), "write /" + path);
  }
  Check(H5DSattach_scale(merged, run_scale, 0), "attach run to /" + path);
  Check(H5DSattach_scale(merged, time_scale, 1), "attach time to /" + path);
}

// /flows: a row per study flow held by any shard, in flow order; the first shard (in the order
// given) holding a flow gives its row, run_count is summed.
void MergeFlows(hid_t file, std::vector<OpenShard>& shards, const std::vector<std::int64_t>& flow_ids, hid_t flow_scale) {
  Handle group(H5Gcreate2(file, "flows", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /flows");
  std::map<std::int64_t, std::size_t> row_of_flow;
  for (std::size_t i = 0; i < flow_ids.size(); ++i) row_of_flow[flow_ids[i]] = i;
  for (const std::string& name : GroupMembers(shards.front().file, "flows", shards.front().facts.path)) {
    const std::string path = "flows/" + name;
    Handle first = OpenDataset(shards.front().file, path, shards.front().facts.path);
    Handle file_type(H5Dget_type(first), H5Tclose, "get the type of /" + path);
    Handle merged = CreateResultsDataset(group, name, file_type, {flow_ids.size()}, OptionalString(first, "units"));
    CopyDatasetAttributes(first, merged);
    std::optional<Column> column;
    std::vector<bool> filled(flow_ids.size(), false);
    for (OpenShard& shard : shards) {
      const Column part = ReadColumn(OpenDataset(shard.file, path, shard.facts.path), shard.facts.path.string() + ": /" + path);
      if (!column) column = EmptyLike(part, flow_ids.size());
      if (column->index() != part.index()) throw std::runtime_error(shard.facts.path.string() + ": /" + path + " has another type");
      std::visit(
          [&](const auto& source) {
            auto& target = std::get<std::decay_t<decltype(source)>>(*column);
            using T = typename std::decay_t<decltype(source)>::value_type;
            if (source.size() != shard.flow_ids.size()) {
              throw std::runtime_error(shard.facts.path.string() + ": /" + path + " does not have a row per flow");
            }
            for (std::size_t i = 0; i < source.size(); ++i) {
              const std::size_t row = row_of_flow.at(shard.flow_ids[i]);
              if constexpr (std::is_same_v<T, std::int64_t>) {
                if (name == "run_count" && filled[row]) {
                  target[row] += source[i];
                  continue;
                }
              }
              if (!filled[row]) target[row] = source[i];
              filled[row] = true;
            }
          },
          part);
    }
    if (column) WriteColumn(merged, *column);
    Check(H5DSattach_scale(merged, flow_scale, 0), "attach flow to /" + path);
  }
}

void SyncPath(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open to sync");
  ::fsync(fd);
  ::close(fd);
}

template <class T>
Handle WriteScale(hid_t file, const char* name, hid_t file_type, hid_t memory_type, const std::vector<T>& values, const char* units) {
  Handle dataset = CreateResultsDataset(file, name, file_type, {values.size()}, units);
  if (!values.empty()) Check(H5Dwrite(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), std::string("write /") + name);
  Check(H5DSset_scale(dataset, name), std::string("make ") + name + " a dimension scale");
  return dataset;
}

void WriteMerged(const std::filesystem::path& path, std::vector<OpenShard>& shards, const std::vector<bool>& present,
                 MergeReport& report) {
  // Merged rows: the runs present, in run order (all of them unless partial).
  std::vector<std::size_t> row_of_run(present.size(), 0);
  std::vector<std::int64_t> run_ids;
  for (std::size_t id = 0; id < present.size(); ++id) {
    if (!present[id]) continue;
    row_of_run[id] = run_ids.size();
    run_ids.push_back(static_cast<std::int64_t>(id));
  }
  std::vector<std::int64_t> flow_ids;
  for (OpenShard& shard : shards) {
    shard.rows.clear();
    for (const std::uint64_t id : shard.facts.runs) shard.rows.push_back(row_of_run[id]);
    shard.flow_ids = ReadInts(shard.file, "flow", shard.facts.path);
    flow_ids.insert(flow_ids.end(), shard.flow_ids.begin(), shard.flow_ids.end());
  }
  std::sort(flow_ids.begin(), flow_ids.end());
  flow_ids.erase(std::unique(flow_ids.begin(), flow_ids.end()), flow_ids.end());
  const hid_t first_file = shards.front().file;
  const std::vector<double> times = [&] {
    Handle dataset = OpenDataset(first_file, "time", shards.front().facts.path);
    const Column column = ReadColumn(dataset, "/time");
    return std::get<std::vector<double>>(column);
  }();

  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path.string());
  Handle run_scale = WriteScale(file, "run", H5T_STD_I64LE, H5T_NATIVE_INT64, run_ids, "1");
  Handle time_scale = WriteScale(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, times, "s");
  Handle flow_scale = WriteScale(file, "flow", H5T_STD_I64LE, H5T_NATIVE_INT64, flow_ids, "1");
  for (const char* group_name : kRunGroups) {
    Handle group(H5Gcreate2(file, group_name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, std::string("create /") + group_name);
    Handle first_group(H5Gopen2(first_file, group_name, H5P_DEFAULT), H5Gclose, std::string("open /") + group_name);
    for (const std::string& name : AttributeNames(first_group)) CopyScalarAttribute(first_group, group, name);
    for (const std::string& name : GroupMembers(first_file, group_name, shards.front().facts.path)) {
      MergeRunDataset(group, group_name, name, shards, run_ids.size(), run_scale, time_scale);
    }
  }
  MergeFlows(file, shards, flow_ids, flow_scale);
  // The single machine's root attributes, in its order, with its run count (the runs present).
  for (const char* name : StudyRootAttributeNames()) {
    if (std::string(name) == "run_count") h5::WriteAttribute(file, name, static_cast<std::int64_t>(run_ids.size()));
    else if (H5Aexists(first_file, name) > 0) CopyScalarAttribute(first_file, file, name);
  }
  Handle merge(H5Gcreate2(file, kMergeGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /merge");
  nlohmann::json listed = nlohmann::json::array();
  std::vector<const OpenShard*> by_number;
  for (const OpenShard& shard : shards) by_number.push_back(&shard);
  std::sort(by_number.begin(), by_number.end(), [](const OpenShard* a, const OpenShard* b) { return a->facts.shard < b->facts.shard; });
  for (const OpenShard* shard : by_number) {
    listed.push_back({{"shard", shard->facts.shard}, {"file", shard->facts.path.filename().string()},
                      {"source", shard->facts.source}, {"runs", RunRangesText(shard->facts.runs, std::numeric_limits<std::size_t>::max())},
                      {"run_count", shard->facts.runs.size()}});
  }
  h5::WriteAttribute(merge, "shard_count", shards.front().facts.shard_count);
  h5::WriteAttribute(merge, "partition_hash", shards.front().facts.partition_hash);
  h5::WriteAttribute(merge, "shards_json", listed.dump());
  h5::WriteAttribute(merge, "complete", static_cast<std::int64_t>(report.missing_runs.empty() ? 1 : 0));
  h5::WriteAttribute(merge, "study_run_count", shards.front().facts.study_run_count);
  h5::WriteAttribute(merge, "missing_runs", RunRangesText(report.missing_runs, std::numeric_limits<std::size_t>::max()));
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + path.string());
  report.runs_written = run_ids.size();
}

}  // namespace

ShardFileFacts ReadShardFileFacts(const std::filesystem::path& path) {
  const h5::QuietErrorStack quiet;
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path.string());
  return FactsOf(file, path);
}

MergeReport MergeShardFiles(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                            const MergeOptions& options) {
  MergeReport report;
  if (inputs.empty()) throw std::invalid_argument("no shard files to merge");
  if (std::filesystem::exists(output)) {
    throw std::runtime_error(output.string() + " exists; remove it to merge again");
  }
  const h5::QuietErrorStack quiet;
  std::vector<OpenShard> shards;
  for (const auto& path : inputs) {
    OpenShard shard;
    shard.file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path.string());
    shard.facts = FactsOf(shard.file, path);
    shards.push_back(std::move(shard));
  }
  report.study_runs = static_cast<std::size_t>(shards.front().facts.study_run_count);
  CheckAgreement(shards, report);
  if (!report.errors.empty()) return report;  // mismatched: coverage would only repeat it
  std::vector<bool> present;
  const bool duplicated = CheckCoverage(shards, report, present);
  if (duplicated || (!report.missing_runs.empty() && !options.allow_partial)) return report;
  const std::filesystem::path temporary = output.string() + ".tmp";
  try {
    WriteMerged(temporary, shards, present, report);
    SyncPath(temporary);
    std::filesystem::rename(temporary, output);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  SyncPath(output.has_parent_path() ? output.parent_path() : std::filesystem::path("."));
  report.status = report.missing_runs.empty() ? MergeReport::Status::kComplete : MergeReport::Status::kPartial;
  return report;
}

}  // namespace storesep::sweep
