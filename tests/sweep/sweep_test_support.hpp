#pragma once
// Helpers shared by the sweep tests: writing a spec next to a scratch folder, and reading every
// dataset of a results file back as bytes so two files can be compared exactly.

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/planner.hpp"
#include "sweep/study_spec.hpp"

namespace storesep::sweep::testing {

inline const std::filesystem::path kSource(STORESEP_SOURCE_DIR);

/// A fresh folder under the build tree, emptied first.
inline std::filesystem::path ScratchFolder(const std::string& name) {
  const auto folder = std::filesystem::path(STORESEP_BINARY_DIR) / "tests" / "sweep" / "scratch" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

/// Writes `spec` as folder/spec.json with base.config pointing at configs/`config`.
inline std::filesystem::path WriteSpec(const std::filesystem::path& folder, nlohmann::json spec,
                                       const std::string& config = "single_sc_finned.json") {
  if (!spec.contains("base")) spec["base"] = nlohmann::json::object();
  spec["base"]["config"] = std::filesystem::relative(kSource / "configs" / config, folder).string();
  const auto path = folder / "spec.json";
  std::ofstream(path) << spec.dump(2);
  return path;
}

/// Parses a spec document (base relative to `folder`), failing the test on errors.
inline StudySpec SpecOrDie(const std::filesystem::path& folder, const nlohmann::json& spec,
                           const std::string& config = "single_sc_finned.json") {
  const auto path = WriteSpec(folder, spec, config);
  StudySpecLoad load = LoadStudySpec(path, "spec.json");
  if (!load.spec) {
    std::string all;
    for (const auto& e : load.errors) all += e + "\n";
    throw std::runtime_error("spec errors:\n" + all);
  }
  return *load.spec;
}

/// Every dataset's raw values (strings as their text, joined with '\0'), by path.
inline std::map<std::string, std::string> ReadAllDatasets(const std::filesystem::path& path) {
  std::map<std::string, std::string> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + path.string());
  struct Context {
    std::map<std::string, std::string>* out;
  } context{&out};
  H5Ovisit(
      file, H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        auto& result = *static_cast<Context*>(data)->out;
        const hid_t dataset = H5Dopen2(root, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(dataset);
        const hid_t space = H5Dget_space(dataset);
        const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
        std::string bytes;
        if (H5Tis_variable_str(type) > 0) {
          std::vector<char*> strings(n);
          if (n) H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, strings.data());
          for (char* s : strings) bytes += std::string(s ? s : "") + '\0';
          if (n) H5Dvlen_reclaim(type, space, H5P_DEFAULT, strings.data());
        } else {
          const hid_t native = H5Tget_native_type(type, H5T_DIR_ASCEND);
          bytes.resize(n * H5Tget_size(native));
          if (n) H5Dread(dataset, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
          H5Tclose(native);
        }
        result[name] = std::move(bytes);
        H5Sclose(space);
        H5Tclose(type);
        H5Dclose(dataset);
        return 0;
      },
      &context);
  H5Fclose(file);
  return out;
}

/// A column of doubles from a results file.
inline std::vector<double> ReadDoubles(const std::filesystem::path& path, const std::string& dataset_name) {
  const auto all = ReadAllDatasets(path);
  const std::string& bytes = all.at(dataset_name);
  std::vector<double> values(bytes.size() / sizeof(double));
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

/// A column of strings from a results file.
inline std::vector<std::string> ReadStrings(const std::filesystem::path& path, const std::string& dataset_name) {
  const auto all = ReadAllDatasets(path);
  std::vector<std::string> values;
  std::string current;
  for (char c : all.at(dataset_name)) {
    if (c == '\0') {
      values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return values;
}

}  // namespace storesep::sweep::testing
