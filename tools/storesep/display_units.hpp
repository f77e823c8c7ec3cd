#pragma once
// Units of printed summaries and CSV histories (`--units SI|US`). The engine and the stored HDF5
// files are SI with `units` attributes; a US-units user may read the terminal and the CSV in feet,
// ft/s and lbf/ft². Angles stay in degrees, times in seconds, coefficients dimensionless.

#include <string>
#include <string_view>

namespace storesep::cli {

enum class DisplayUnits { kSI, kUS };

/// "SI" or "US" (CLI11 checks the spelling).
DisplayUnits ParseDisplayUnits(std::string_view name);

/// A value of SI unit `si_unit` ("m", "m/s", "Pa", ...), in the display system.
struct DisplayValue {
  double value;
  std::string unit;  ///< e.g. "ft"
};
DisplayValue ToDisplay(double value_si, std::string_view si_unit, DisplayUnits units);

/// A channel or field name with its SI unit suffix replaced for the display system: dzeta_m ->
/// dzeta_ft, vzeta_mps -> vzeta_fps, q_inf_s_Pa -> q_inf_s_psf; names of other units unchanged.
std::string DisplayName(std::string_view si_name, std::string_view si_unit, DisplayUnits units);

}  // namespace storesep::cli
