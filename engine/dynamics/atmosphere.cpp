#include "engine/dynamics/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "engine/common/units.hpp"

namespace storesep::dynamics {
namespace {

// Constants of the 1976 standard (its own values, which its tables were computed with; R* differs
// from the 2018 CODATA value in the fifth digit).
constexpr double kGasConstant_JpkmolK = 8314.32;  // R*
constexpr double kSeaLevelMolarMass_kgpkmol = 28.9644;  // M0
constexpr double kEarthRadius_m = 6356766.0;            // r0
constexpr double kG0 = units::kStandardGravity_mps2;
constexpr double kGamma = 1.4;
constexpr double kSeaLevelPressure_Pa = 101325.0;
constexpr double kSeaLevelTemperature_K = 288.15;
constexpr double kMinAltitude_m = -5000.0;
constexpr double kMaxAltitude_m = 86000.0;

struct Layer {
  double base_m;      // geopotential altitude H_b, m'
  double lapse_Kpm;   // dT_M/dH, K/m'
};
// Standard Table 4.
constexpr std::array<Layer, 7> kLayers{{{0.0, -0.0065},
                                        {11000.0, 0.0},
                                        {20000.0, 0.0010},
                                        {32000.0, 0.0028},
                                        {47000.0, 0.0},
                                        {51000.0, -0.0028},
                                        {71000.0, -0.0020}}};

// Standard Table 8: M/M0 at geometric 80.0, 80.5, ..., 86.0 km (the kinetic temperature correction
// above 80 km; pressure, density and sound speed need only T_M and M0).
constexpr double kRatioStart_m = 80000.0;
constexpr double kRatioStep_m = 500.0;
constexpr std::array<double, 13> kMolarMassRatio{1.0,      0.999996, 0.999989, 0.999971, 0.999941,
                                                 0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                 0.999694, 0.999641, 0.999579};

constexpr double kHydrostaticConstant = kG0 * kSeaLevelMolarMass_kgpkmol / kGasConstant_JpkmolK;  // K/m'

double LayerPressure(const Layer& layer, double base_temperature_K, double base_pressure_Pa, double h_m) {
  const double dh = h_m - layer.base_m;
  if (layer.lapse_Kpm == 0.0) {
    return base_pressure_Pa * std::exp(-kHydrostaticConstant * dh / base_temperature_K);
  }
  const double temperature = base_temperature_K + layer.lapse_Kpm * dh;
  return base_pressure_Pa * std::pow(base_temperature_K / temperature, kHydrostaticConstant / layer.lapse_Kpm);
}

struct LayerBase {
  double temperature_K;
  double pressure_Pa;
};

// Base values follow from sea level by the layer formulas themselves, so they are continuous to
// round-off rather than to the standard's printed digits.
const std::array<LayerBase, 7>& LayerBases() {
  static const std::array<LayerBase, 7> bases = [] {
    std::array<LayerBase, 7> b{};
    b[0] = {kSeaLevelTemperature_K, kSeaLevelPressure_Pa};
    for (std::size_t i = 1; i < kLayers.size(); ++i) {
      const Layer& below = kLayers[i - 1];
      const double h = kLayers[i].base_m;
      b[i].temperature_K = b[i - 1].temperature_K + below.lapse_Kpm * (h - below.base_m);
      b[i].pressure_Pa = LayerPressure(below, b[i - 1].temperature_K, b[i - 1].pressure_Pa, h);
    }
    return b;
  }();
  return bases;
}

double MolarMassRatio(double z_m) {
  if (z_m <= kRatioStart_m) return 1.0;
  const double s = (z_m - kRatioStart_m) / kRatioStep_m;
  const std::size_t i = std::min(static_cast<std::size_t>(s), kMolarMassRatio.size() - 2);
  const double f = s - static_cast<double>(i);
  return kMolarMassRatio[i] + f * (kMolarMassRatio[i + 1] - kMolarMassRatio[i]);
}

}  // namespace

AtmosphereState CalcUsStandardAtmosphere1976(double geometric_altitude_m) {
  const double z = geometric_altitude_m;
  if (!(z >= kMinAltitude_m && z <= kMaxAltitude_m)) {
    throw std::domain_error("geometric_altitude_m = " + std::to_string(z) +
                            ": must be within [-5000, 86000] (U.S. Standard Atmosphere 1976, lower part)");
  }
  const double h = kEarthRadius_m * z / (kEarthRadius_m + z);
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && h < kLayers[i].base_m) --i;
  const Layer& layer = kLayers[i];
  const LayerBase& base = LayerBases()[i];

  AtmosphereState s;
  s.geopotential_altitude_m = h;
  s.molecular_temperature_K = base.temperature_K + layer.lapse_Kpm * (h - layer.base_m);
  s.temperature_K = s.molecular_temperature_K * MolarMassRatio(z);
  s.pressure_Pa = LayerPressure(layer, base.temperature_K, base.pressure_Pa, h);
  s.density_kgpm3 = s.pressure_Pa * kSeaLevelMolarMass_kgpkmol / (kGasConstant_JpkmolK * s.molecular_temperature_K);
  s.speed_of_sound_mps =
      std::sqrt(kGamma * kGasConstant_JpkmolK * s.molecular_temperature_K / kSeaLevelMolarMass_kgpkmol);
  return s;
}

}  // namespace storesep::dynamics
