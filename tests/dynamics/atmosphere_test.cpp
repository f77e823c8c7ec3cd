#include "engine/dynamics/atmosphere.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "engine/common/units.hpp"

namespace storesep::dynamics {
namespace {

constexpr double kR0 = 6356766.0;

double GeometricFromGeopotential(double h) { return kR0 * h / (kR0 - h); }

struct TableRow {
  double z_m;       // geometric altitude
  double t_K;       // kinetic temperature
  double p_Pa;
  double rho;
  double a_mps;     // 0: not compared
  double rel_tol;   // half a unit of the last printed digit, relative
};

// U.S. Standard Atmosphere 1976, Table I (geometric altitude), as printed: T to 0.001 K,
// P and rho to five figures (four at 86 km), sound speed to 0.001 m/s.
constexpr std::array<TableRow, 7> kTableI{{
    {-1000.0, 294.651, 1.1393e5, 1.3470, 0.0, 5e-5},
    {0.0, 288.150, 1.01325e5, 1.2250, 340.294, 5e-5},
    {5000.0, 255.676, 5.4048e4, 7.3643e-1, 320.545, 5e-5},
    {10000.0, 223.252, 2.6500e4, 4.1351e-1, 299.532, 5e-5},
    {11000.0, 216.774, 2.2699e4, 3.6480e-1, 295.154, 5e-5},
    {20000.0, 216.650, 5.5293e3, 8.8910e-2, 295.069, 5e-5},
    {32000.0, 228.490, 8.8906e2, 1.3555e-2, 303.025, 5e-5},
}};

TEST(UsStandardAtmosphere1976, MatchesTableIAtGeometricAltitudes) {
  for (const TableRow& row : kTableI) {
    SCOPED_TRACE(row.z_m);
    const AtmosphereState s = CalcUsStandardAtmosphere1976(row.z_m);
    EXPECT_NEAR(s.temperature_K, row.t_K, 5e-4);
    EXPECT_NEAR(s.pressure_Pa / row.p_Pa, 1.0, row.rel_tol);
    EXPECT_NEAR(s.density_kgpm3 / row.rho, 1.0, row.rel_tol);
    if (row.a_mps > 0.0) {
      // The sound-speed column is truncated, not rounded, in places: one unit of the last digit.
      EXPECT_NEAR(s.speed_of_sound_mps, row.a_mps, 1e-3);
    }
  }
}

TEST(UsStandardAtmosphere1976, FiveThousandFeet) {
  // 5000 ft = 1524 m: 2.0482e-3 slug/ft^3 in the standard's English-unit tables (1.0556 kg/m^3;
  // the often-quoted 1.0555 is that value truncated).
  const double ft = units::kMetresPerFoot;
  const double rho_table = 2.0482e-3 * units::kKilogramsPerSlug / (ft * ft * ft);
  EXPECT_NEAR(CalcUsStandardAtmosphere1976(5000.0 * ft).density_kgpm3 / rho_table, 1.0, 2.5e-5);
}

TEST(UsStandardAtmosphere1976, TopOfTheLowerAtmosphere) {
  // Table I at 86 km: T = 186.87 K (with Table 8's M/M0 = 0.999579), P = 3.7338e-1 Pa,
  // rho = 6.958e-6 kg/m^3; T_M = 186.946 K (Table 4).
  const AtmosphereState s = CalcUsStandardAtmosphere1976(86000.0);
  EXPECT_NEAR(s.temperature_K, 186.87, 5e-3);
  EXPECT_NEAR(s.molecular_temperature_K, 186.946, 5e-3);
  EXPECT_NEAR(s.pressure_Pa / 0.37338, 1.0, 1.5e-4);
  EXPECT_NEAR(s.density_kgpm3 / 6.958e-6, 1.0, 1e-4);
}

// Table 4 of the standard: base geopotential altitude, T_M and P of each layer.
struct LayerRow {
  double h_m;
  double t_K;
  double p_Pa;
  double rho;      // printed density at that altitude (0: not compared)
  double rho_tol;  // half a unit of its last printed digit, relative
};
constexpr std::array<LayerRow, 6> kBases{{{11000.0, 216.65, 22632.06, 0.363918, 2e-6},
                                          {20000.0, 216.65, 5474.889, 0.088035, 6e-6},
                                          {32000.0, 228.65, 868.0187, 0.013225, 4e-5},
                                          {47000.0, 270.65, 110.9063, 0.001428, 4e-4},
                                          {51000.0, 270.65, 66.93887, 0.000862, 6e-4},
                                          {71000.0, 214.65, 3.956420, 0.0, 0.0}}};

TEST(UsStandardAtmosphere1976, LayerBasesMatchTable4) {
  for (const LayerRow& row : kBases) {
    SCOPED_TRACE(row.h_m);
    const AtmosphereState s = CalcUsStandardAtmosphere1976(GeometricFromGeopotential(row.h_m));
    EXPECT_NEAR(s.geopotential_altitude_m, row.h_m, 1e-6);
    EXPECT_NEAR(s.temperature_K, row.t_K, 1e-9);
    EXPECT_NEAR(s.pressure_Pa / row.p_Pa, 1.0, 2e-6);
    if (row.rho > 0.0) {
      EXPECT_NEAR(s.density_kgpm3 / row.rho, 1.0, row.rho_tol);
    }
  }
}

// Independent of the layer formulas: ln P(H) = ln P0 - (g0 M0 / R*) ∫_0^H dH' / T_M(H'), by
// adaptive quadrature of a piecewise-linear T_M written out here; and H(Z) = ∫_0^Z (r0/(r0+z))^2 dz.
TEST(UsStandardAtmosphere1976, PressureIsTheHydrostaticIntegral) {
  auto t_m = [](double h) {
    constexpr std::array<double, 8> hb{0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
    constexpr std::array<double, 8> tb{288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65, 186.946};
    std::size_t i = 0;
    while (i + 2 < hb.size() && h >= hb[i + 1]) ++i;
    return tb[i] + (tb[i + 1] - tb[i]) * (h - hb[i]) / (hb[i + 1] - hb[i]);
  };
  const double k = 9.80665 * 28.9644 / 8314.32;
  using Quadrature = boost::math::quadrature::gauss_kronrod<double, 31>;
  for (double z = -5000.0; z <= 86000.0; z += 2750.0) {
    SCOPED_TRACE(z);
    const double h = Quadrature::integrate([](double s) { return std::pow(kR0 / (kR0 + s), 2); }, 0.0, z, 15, 1e-14);
    // Split at the breakpoints so every panel is smooth.
    double integral = 0.0, lower = std::min(0.0, h);
    for (double b : {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, h}) {
      if (b <= lower || b > std::max(h, 0.0)) continue;
      integral += Quadrature::integrate([&](double s) { return 1.0 / t_m(s); }, lower, b, 15, 1e-14);
      lower = b;
    }
    const double sign = h < 0.0 ? -1.0 : 1.0;
    const double p = 101325.0 * std::exp(-k * sign * integral);
    const AtmosphereState s = CalcUsStandardAtmosphere1976(z);
    EXPECT_NEAR(s.geopotential_altitude_m, h, 1e-6);
    EXPECT_NEAR(s.pressure_Pa / p, 1.0, 1e-11);
    EXPECT_NEAR(s.density_kgpm3, s.pressure_Pa * 28.9644 / (8314.32 * s.molecular_temperature_K), 1e-15);
  }
}

TEST(UsStandardAtmosphere1976, ContinuousAcrossLayerBoundaries) {
  for (const LayerRow& row : kBases) {
    const double z = GeometricFromGeopotential(row.h_m);
    const AtmosphereState below = CalcUsStandardAtmosphere1976(z - 1e-6);
    const AtmosphereState above = CalcUsStandardAtmosphere1976(z + 1e-6);
    EXPECT_NEAR(below.pressure_Pa / above.pressure_Pa, 1.0, 1e-9);
    EXPECT_NEAR(below.temperature_K, above.temperature_K, 1e-7);
  }
}

TEST(UsStandardAtmosphere1976, RejectsAltitudesOutsideItsRange) {
  EXPECT_THROW(CalcUsStandardAtmosphere1976(86000.5), std::domain_error);
  EXPECT_THROW(CalcUsStandardAtmosphere1976(-5001.0), std::domain_error);
  EXPECT_THROW(CalcUsStandardAtmosphere1976(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_NO_THROW(CalcUsStandardAtmosphere1976(-5000.0));
}

}  // namespace
}  // namespace storesep::dynamics
