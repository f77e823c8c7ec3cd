#include "tools/storesep/validate_command.hpp"

#include <ostream>
#include <sstream>

#include "engine/common/units.hpp"
#include "engine/config/config_reader.hpp"

namespace storesep::cli {
namespace {

std::string Count(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace

std::string SummarizeConfiguration(const std::string& display_name, const config::Configuration& config) {
  std::ostringstream line;
  line.precision(4);
  line << display_name << ": valid: " << (config.units == units::UnitSystem::kUS ? "US" : "SI") << " units; Mach "
       << config.flight.mach << ", " << config.flight.altitude_m << " m, alpha "
       << units::RadiansToDegrees(config.flight.alpha_rad) << " deg; ";
  std::vector<std::string> parts;
  if (config.airframe.fuselage) parts.push_back("fuselage");
  if (config.airframe.wing) parts.push_back("wing (" + Count(config.airframe.wing->stations.size() - 1, "segment", "segments") + ")");
  if (!config.airframe.pylons.empty()) parts.push_back(Count(config.airframe.pylons.size(), "pylon", "pylons"));
  if (!config.airframe.racks.empty()) parts.push_back(Count(config.airframe.racks.size(), "rack", "racks"));
  if (!config.airframe.stores.empty()) parts.push_back(Count(config.airframe.stores.size(), "store", "stores"));
  for (std::size_t i = 0; i < parts.size(); ++i) line << (i ? ", " : "") << parts[i];
  if (parts.empty()) line << "no components";
  if (config.release) line << "; releases " << config.release->store;
  return line.str();
}

int RunValidate(const std::vector<std::string>& files, std::ostream& out, std::ostream& err) {
  bool all_valid = true;
  for (const std::string& file : files) {
    const config::LoadResult result = config::LoadConfiguration(file, file);
    if (result.configuration) {
      out << SummarizeConfiguration(file, *result.configuration) << '\n';
      continue;
    }
    all_valid = false;
    for (const std::string& error : result.errors) err << error << '\n';
  }
  return all_valid ? 0 : 2;
}

}  // namespace storesep::cli
