#pragma once
// Scalars only (no frame): U.S. Standard Atmosphere, 1976, lower atmosphere, -5 km to 86 km
// geometric altitude. Temperature in kelvin, pressure in pascals, density in kg/m^3.
//
// Pure function; thread-safe.

namespace storesep::dynamics {

/// Properties of the 1976 standard atmosphere at one altitude.
struct AtmosphereState {
  double geopotential_altitude_m;  ///< H = r0 Z / (r0 + Z), r0 = 6 356 766 m (standard eq 18)
  double temperature_K;            ///< kinetic temperature T = T_M M/M0 (M/M0 from Table 8 above 80 km)
  double molecular_temperature_K;  ///< molecular-scale temperature T_M, linear in H per layer
  double pressure_Pa;              ///< hydrostatic in T_M (standard eq 33a, 33b)
  double density_kgpm3;            ///< P M0 / (R* T_M) (standard eq 42)
  double speed_of_sound_mps;       ///< sqrt(γ R* T_M / M0), γ = 1.4 (standard eq 50)
};

/// U.S. Standard Atmosphere 1976 at geometric altitude Z (m, above mean sea level), valid for
/// -5000 m <= Z <= 86000 m; throws std::domain_error outside that range or for NaN.
AtmosphereState CalcUsStandardAtmosphere1976(double geometric_altitude_m);

}  // namespace storesep::dynamics
