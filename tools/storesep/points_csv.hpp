#pragma once
// Field points for surveys: a CSV file whose header names the aircraft-frame axes and their unit,
// `xi_m,eta_m,zeta_m` or `xi_ft,eta_ft,zeta_ft`; one point per line; blank lines and lines
// starting with '#' are skipped.

#include <string>
#include <vector>

#include "engine/common/vector_types.hpp"

namespace storesep::cli {

struct PointsReadResult {
  Vec3Batch points_A;               ///< metres, aircraft frame
  std::vector<std::string> errors;  ///< "FILE:LINE: rule", all of them
};

PointsReadResult ReadPointsCsv(const std::string& path);

}  // namespace storesep::cli
