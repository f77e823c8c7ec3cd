#include "tools/storesep/points_csv.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "engine/common/units.hpp"

namespace storesep::cli {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  return fields;
}

bool ParseNumber(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace

PointsReadResult ReadPointsCsv(const std::string& path) {
  PointsReadResult result;
  std::ifstream in(path);
  if (!in) {
    result.errors.push_back(path + ": cannot open file");
    return result;
  }
  std::string line;
  int line_number = 0;
  double metres_per_unit = 0.0;
  std::vector<Vec3> points;
  while (std::getline(in, line)) {
    ++line_number;
    const auto fields = SplitFields(line);
    if (fields.empty() || (fields.size() == 1 && fields[0].empty()) || fields[0].rfind('#', 0) == 0) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (metres_per_unit == 0.0) {
      if (fields == std::vector<std::string>{"xi_m", "eta_m", "zeta_m"}) {
        metres_per_unit = 1.0;
      } else if (fields == std::vector<std::string>{"xi_ft", "eta_ft", "zeta_ft"}) {
        metres_per_unit = units::kMetresPerFoot;
      } else {
        result.errors.push_back(where + "the header must be xi_m,eta_m,zeta_m or xi_ft,eta_ft,zeta_ft");
        return result;
      }
      continue;
    }
    if (fields.size() != 3) {
      result.errors.push_back(where + "expected 3 values, got " + std::to_string(fields.size()));
      continue;
    }
    Vec3 p;
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      if (!ParseNumber(fields[k], p(k))) {
        result.errors.push_back(where + "\"" + fields[k] + "\" is not a number");
        ok = false;
      }
    }
    if (ok) points.push_back(p * metres_per_unit);
  }
  if (metres_per_unit == 0.0 && result.errors.empty()) result.errors.push_back(path + ": no header line");
  result.points_A = Vec3Batch(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) result.points_A.Set(static_cast<Eigen::Index>(i), points[i]);
  return result;
}

}  // namespace storesep::cli
