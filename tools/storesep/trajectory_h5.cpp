#include "tools/storesep/trajectory_h5.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "sweep/hdf5_handles.hpp"

namespace storesep::cli {
namespace {

using sweep::h5::Check;
using sweep::h5::Handle;
using sweep::h5::WriteAttribute;

Handle WriteVector(hid_t parent, const std::string& name, const std::vector<double>& values, const std::string& units) {
  const hsize_t size = values.size();
  Handle space(H5Screate_simple(1, &size, nullptr), H5Sclose, "dataspace of " + name);
  Handle dataset(H5Dcreate2(parent, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose, "dataset " + name);
  if (size > 0) Check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + name);
  WriteAttribute(dataset, "units", units);
  return dataset;
}

}  // namespace

void WriteTrajectoryH5(const trajectory::TrajectoryResult& result, const std::string& config_text,
                       const std::string& path) {
  const std::string temporary = path + ".tmp";
  {
    Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + temporary);
    WriteAttribute(file, "status", trajectory::TrajectoryStatusName(result.status));
    WriteAttribute(file, "message", result.message);
    WriteAttribute(file, "t_end_s", result.t_end_s);
    WriteAttribute(file, "derivative_evaluations", static_cast<std::int64_t>(result.derivative_evaluations));
    WriteAttribute(file, "end_of_stroke_reached", static_cast<std::int64_t>(result.end_of_stroke.reached));
    WriteAttribute(file, "end_of_stroke_t_s", result.end_of_stroke.t_s);
    WriteAttribute(file, "end_of_stroke_w_mps", result.end_of_stroke.w_mps);
    WriteAttribute(file, "end_of_stroke_q_radps", result.end_of_stroke.q_radps);
    WriteAttribute(file, "max_abs_dtheta_rad", result.maxima.max_abs_dtheta_rad);
    WriteAttribute(file, "max_abs_dpsi_rad", result.maxima.max_abs_dpsi_rad);
    WriteAttribute(file, "max_abs_dphi_rad", result.maxima.max_abs_dphi_rad);
    WriteAttribute(file, "max_abs_q_radps", result.maxima.max_abs_q_radps);
    WriteAttribute(file, "config_json", config_text);
    if (result.clearance.evaluated) {
      const trajectory::ClearanceSummary& c = result.clearance;
      std::string names;
      for (const auto& component : c.components) names += (names.empty() ? "" : ",") + component.name;
      // The history's nearest_component channel indexes this comma-separated list.
      WriteAttribute(file, "clearance_component_names", names);
      WriteAttribute(file, "clearance_min_distance_m", c.min_distance_m);
      WriteAttribute(file, "clearance_t_min_s", c.t_min_s);
      WriteAttribute(file, "clearance_nearest_component", c.nearest_component);
      WriteAttribute(file, "clearance_collision_component", c.collision_component);
      WriteAttribute(file, "clearance_collision_t_s", c.collision_t_s);
      WriteAttribute(file, "clearance_verdict", std::string(c.verdict.safe ? "safe" : "unsafe"));
      WriteAttribute(file, "clearance_first_failed_criterion", c.verdict.first_failed);
    }

    Handle time = WriteVector(file, "t_s", result.history.t_s, "s");
    Check(H5DSset_scale(time, "time"), "make t_s a dimension scale");
    Handle history(H5Gcreate2(file, "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "group history");
    for (const auto& channel : result.history.channels) {
      Handle dataset = WriteVector(history, channel.name, channel.values, channel.unit);
      Check(H5DSattach_scale(dataset, time, 0), "attach time to " + channel.name);
    }
    Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace storesep::cli
