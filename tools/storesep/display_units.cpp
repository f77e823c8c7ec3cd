#include "tools/storesep/display_units.hpp"

#include "engine/common/units.hpp"

namespace storesep::cli {
namespace {

struct Conversion {
  std::string_view si_unit;
  std::string_view si_suffix;
  double si_per_us;  // one US unit in SI
  std::string_view us_unit;
  std::string_view us_suffix;
};

constexpr double kFoot = units::kMetresPerFoot;
constexpr Conversion kConversions[] = {
    {"m", "_m", kFoot, "ft", "_ft"},
    {"m/s", "_mps", kFoot, "ft/s", "_fps"},
    {"Pa", "_Pa", units::kNewtonsPerPoundForce / (kFoot * kFoot), "lbf/ft^2", "_psf"},
    {"N", "_N", units::kNewtonsPerPoundForce, "lbf", "_lbf"},
    {"kg", "_kg", units::kKilogramsPerSlug, "slug", "_slug"},
};

const Conversion* ConversionOf(std::string_view si_unit) {
  for (const auto& conversion : kConversions) {
    if (conversion.si_unit == si_unit) return &conversion;
  }
  return nullptr;
}

}  // namespace

DisplayUnits ParseDisplayUnits(std::string_view name) { return name == "US" ? DisplayUnits::kUS : DisplayUnits::kSI; }

DisplayValue ToDisplay(double value_si, std::string_view si_unit, DisplayUnits units) {
  const Conversion* conversion = ConversionOf(si_unit);
  if (units == DisplayUnits::kSI || !conversion) return {value_si, std::string(si_unit)};
  return {value_si / conversion->si_per_us, std::string(conversion->us_unit)};
}

std::string DisplayName(std::string_view si_name, std::string_view si_unit, DisplayUnits units) {
  const Conversion* conversion = ConversionOf(si_unit);
  if (units == DisplayUnits::kSI || !conversion || !si_name.ends_with(conversion->si_suffix)) return std::string(si_name);
  return std::string(si_name.substr(0, si_name.size() - conversion->si_suffix.size())) + std::string(conversion->us_suffix);
}

}  // namespace storesep::cli
