#include "analysis/results_reader.hpp"

#include <algorithm>
#include <limits>

#include "sweep/hdf5_handles.hpp"
#include "sweep/result_fields.hpp"
#include "sweep/results_file.hpp"

namespace storesep::analysis {
namespace {

using sweep::h5::Check;
using sweep::h5::Handle;
using sweep::h5::MemberNames;

Handle OpenDataset(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error("dataset /" + path + " is missing");
  return Handle(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "open /" + path);
}

// A one-dimensional dataset's length; anything else is not a per-run column.
hsize_t CheckedLength(hid_t dataset, const std::string& path, std::int64_t run_count) {
  Handle space(H5Dget_space(dataset), H5Sclose, "get the space of /" + path);
  hsize_t dims[1] = {0};
  if (H5Sget_simple_extent_ndims(space) != 1) throw std::runtime_error("/" + path + " is not one-dimensional");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (static_cast<std::int64_t>(dims[0]) != run_count) {
    throw std::runtime_error("/" + path + " has " + std::to_string(dims[0]) + " rows, not run_count = " +
                             std::to_string(run_count));
  }
  return dims[0];
}

bool IsString(hid_t dataset) {
  Handle type(H5Dget_type(dataset), H5Tclose, "get a type");
  return H5Tget_class(type) == H5T_STRING;
}

std::vector<double> ReadDoubles(hid_t file, const std::string& path, std::int64_t run_count) {
  Handle dataset = OpenDataset(file, path);
  if (IsString(dataset)) throw std::runtime_error("/" + path + " holds strings, not numbers");
  std::vector<double> values(CheckedLength(dataset, path, run_count));
  if (!values.empty()) {
    Check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read /" + path);
  }
  return values;
}

std::vector<std::string> ReadStrings(hid_t file, const std::string& path, std::int64_t run_count) {
  Handle dataset = OpenDataset(file, path);
  if (!IsString(dataset)) throw std::runtime_error("/" + path + " does not hold strings");
  const hsize_t n = CheckedLength(dataset, path, run_count);
  std::vector<char*> raw(n, nullptr);
  std::vector<std::string> values;
  values.reserve(n);
  if (n == 0) return values;
  Handle type = sweep::h5::StringType();
  Check(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "read /" + path);
  for (char* text : raw) values.emplace_back(text ? text : "");
  Handle space(H5Dget_space(dataset), H5Sclose, "get a space");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  return values;
}

std::vector<std::int64_t> ReadInts(hid_t file, const std::string& path, std::int64_t run_count) {
  Handle dataset = OpenDataset(file, path);
  if (IsString(dataset)) throw std::runtime_error("/" + path + " holds strings, not numbers");
  std::vector<std::int64_t> values(CheckedLength(dataset, path, run_count));
  if (!values.empty()) {
    Check(H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read /" + path);
  }
  return values;
}

std::string StringAttribute(hid_t object, const char* name, const std::string& where) {
  if (H5Aexists(object, name) <= 0) throw std::runtime_error("attribute " + std::string(name) + " of " + where + " is missing");
  return sweep::h5::ReadStringAttribute(object, name);
}

void ReadInputs(hid_t file, StudyResults& results) {
  if (H5Lexists(file, "inputs", H5P_DEFAULT) <= 0) throw std::runtime_error("group /inputs is missing");
  Handle group(H5Gopen2(file, "inputs", H5P_DEFAULT), H5Gclose, "open /inputs");
  if (H5Aexists(group, "monte_carlo_sampling") > 0) {
    results.monte_carlo_sampling = sweep::h5::ReadStringAttribute(group, "monte_carlo_sampling");
  }
  std::vector<std::string> order = MemberNames(group);
  if (H5Aexists(group, "order_json") > 0) {
    order = nlohmann::json::parse(sweep::h5::ReadStringAttribute(group, "order_json")).get<std::vector<std::string>>();
  }
  for (const std::string& name : order) {
    const std::string path = "inputs/" + name;
    InputColumn column;
    column.name = name;
    {
      Handle dataset = OpenDataset(file, path);
      column.unit = StringAttribute(dataset, "units", "/" + path);
      column.source = StringAttribute(dataset, "source", "/" + path);
      column.is_string = IsString(dataset);
    }
    if (column.is_string) {
      column.strings = ReadStrings(file, path, results.run_count);
    } else {
      column.numbers = ReadDoubles(file, path, results.run_count);
    }
    results.inputs.push_back(std::move(column));
  }
}

}  // namespace

const InputColumn* StudyResults::FindInput(const std::string& name) const {
  for (const InputColumn& column : inputs) {
    if (column.name == name) return &column;
  }
  return nullptr;
}

bool StudyResults::HasMonteCarlo() const {
  return std::any_of(inputs.begin(), inputs.end(), [](const InputColumn& c) { return c.source == "monte_carlo"; });
}

std::string StudyResults::Design() const {
  if (spec.is_object() && spec.contains("sweep") && spec["sweep"].is_object() && spec["sweep"].contains("design") &&
      spec["sweep"]["design"].is_string()) {
    return spec["sweep"]["design"].get<std::string>();
  }
  return "grid";
}

StudyResults ReadStudyResults(const std::filesystem::path& file) {
  const std::string label = file.string();
  if (!std::filesystem::is_regular_file(file)) throw ResultsInputError(label + ": no such file");
  const sweep::h5::QuietErrorStack quiet;
  StudyResults results;
  results.file = file;
  try {
    if (H5Fis_hdf5(label.c_str()) <= 0) throw std::runtime_error("not an HDF5 file");
    Handle handle(H5Fopen(label.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open the file as HDF5");
    if (H5Aexists(handle, "format") <= 0 || sweep::h5::ReadStringAttribute(handle, "format") != sweep::kResultsFormat) {
      throw std::runtime_error(std::string("not a storesep study results file (root attribute format != ") +
                               sweep::kResultsFormat + ")");
    }
    results.run_count = sweep::h5::ReadIntAttribute(handle, "run_count");
    if (results.run_count < 0) throw std::runtime_error("root attribute run_count is negative");
    results.study_name = StringAttribute(handle, "study_name", "the root");
    results.spec_hash = StringAttribute(handle, "spec_hash", "the root");
    try {
      results.spec = nlohmann::json::parse(StringAttribute(handle, "spec_json", "the root"));
    } catch (const nlohmann::json::exception& error) {
      throw std::runtime_error(std::string("root attribute spec_json is not JSON: ") + error.what());
    }
    results.status = ReadStrings(handle, std::string("runs/") + sweep::field_name::kStatus, results.run_count);
    results.verdict = ReadStrings(handle, std::string("runs/") + sweep::field_name::kVerdict, results.run_count);
    results.first_failed_criterion = ReadStrings(handle, std::string("runs/") + sweep::field_name::kFirstFailedCriterion, results.run_count);
    results.miss_distance_m = ReadDoubles(handle, std::string("runs/") + sweep::field_name::kMissDistance, results.run_count);
    ReadInputs(handle, results);
    const std::string pitch = std::string("runs/") + sweep::field_name::kMaxAbsDtheta;
    results.max_abs_dtheta_rad = H5Lexists(handle, pitch.c_str(), H5P_DEFAULT) > 0
                                     ? ReadDoubles(handle, pitch, results.run_count)
                                     : std::vector<double>(static_cast<std::size_t>(results.run_count),
                                                           std::numeric_limits<double>::quiet_NaN());
    for (const auto& [name, column] : {std::pair{sweep::field_name::kCacheKey, &results.cache_key},
                                       std::pair{sweep::field_name::kFieldEvaluation, &results.field_evaluation}}) {
      const std::string path = std::string("runs/") + name;
      *column = H5Lexists(handle, path.c_str(), H5P_DEFAULT) > 0
                    ? ReadStrings(handle, path, results.run_count)
                    : std::vector<std::string>(static_cast<std::size_t>(results.run_count));
    }
    const std::int64_t samples = std::max<std::int64_t>(1, results.spec.value(nlohmann::json::json_pointer("/monte_carlo/samples"), std::int64_t{1}));
    for (const auto& [name, column] : {std::pair{sweep::field_name::kSweepPoint, &results.sweep_point},
                                       std::pair{sweep::field_name::kSample, &results.sample}}) {
      const std::string path = std::string("runs/") + name;
      if (H5Lexists(handle, path.c_str(), H5P_DEFAULT) > 0) {
        *column = ReadInts(handle, path, results.run_count);
      } else {
        for (std::int64_t run = 0; run < results.run_count; ++run) {
          column->push_back(column == &results.sweep_point ? run / samples : run % samples);
        }
      }
    }
    if (H5Aexists(handle, "base_config_json") > 0) {
      results.base_config_json = sweep::h5::ReadStringAttribute(handle, "base_config_json");
    }
    if (H5Lexists(handle, "refinements", H5P_DEFAULT) > 0) {
      Handle refinements(H5Gopen2(handle, "refinements", H5P_DEFAULT), H5Gclose, "open /refinements");
      results.refinement_rounds = sweep::h5::ReadIntAttribute(refinements, "rounds");
    }
    if (H5Aexists(handle, "unit_system") > 0) results.unit_system = sweep::h5::ReadStringAttribute(handle, "unit_system");
    if (H5Aexists(handle, "criteria_json") > 0) {
      try {
        results.criteria = nlohmann::json::parse(sweep::h5::ReadStringAttribute(handle, "criteria_json"));
      } catch (const nlohmann::json::exception& error) {
        throw std::runtime_error(std::string("root attribute criteria_json is not JSON: ") + error.what());
      }
      if (!results.criteria.is_object()) throw std::runtime_error("root attribute criteria_json is not a JSON object");
    }
    if (results.unit_system != "SI" && results.unit_system != "US") {
      throw std::runtime_error("root attribute unit_system is " + results.unit_system + ", not SI or US");
    }
  } catch (const ResultsInputError&) {
    throw;
  } catch (const std::exception& error) {
    throw ResultsInputError(label + ": " + error.what());
  }
  return results;
}

}  // namespace storesep::analysis
