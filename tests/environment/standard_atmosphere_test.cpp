// The 1976 U.S. Standard Atmosphere against the standard's own tables (NOAA-S/T 76-1562,
// NASA-TM-X-74335, Table I, geometric altitude, and Table III for the speed of sound and
// viscosity), and its defining relations.
#include <cmath>

#include "support/helpers.hpp"
#include "support/validation_figure.hpp"
#include "storesep/environment/standard_atmosphere.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

/// One printed row of Table I: geometric altitude, temperature, pressure, density, as printed
/// (pressure in millibars there; here in Pa, the digits unchanged). `t_unit` etc. are one unit
/// of the last printed digit.
struct table_row {
  double z_m;
  double temperature_K, t_unit;
  double pressure_Pa, p_unit;
  double density, rho_unit;
};

// NOAA-S/T 76-1562 Table I (pp. 53-67), 5-significant-figure pressure and density and
// three-decimal temperature columns, as printed.
const table_row table_I[] = {
    {0.0, 288.150, 1e-3, 101325.0, 1.0, 1.2250, 1e-4},
    {1000.0, 281.651, 1e-3, 89876.0, 1.0, 1.1117, 1e-4},
    {5000.0, 255.676, 1e-3, 54048.0, 1.0, 0.73643, 1e-5},
    {10000.0, 223.252, 1e-3, 26499.0, 1.0, 0.41351, 1e-5},
    {11000.0, 216.774, 1e-3, 22699.0, 1.0, 0.36480, 1e-5},
    {15000.0, 216.650, 1e-3, 12111.0, 1.0, 0.19476, 1e-5},
    {20000.0, 216.650, 1e-3, 5529.3, 0.1, 8.8910e-2, 1e-6},
    {25000.0, 221.552, 1e-3, 2549.2, 0.1, 4.0084e-2, 1e-6},
    {32000.0, 228.490, 1e-3, 889.06, 0.01, 1.3555e-2, 1e-6},
    {40000.0, 250.350, 1e-3, 287.14, 0.01, 3.9957e-3, 1e-7},
    {45000.0, 264.164, 1e-3, 149.10, 0.01, 1.9663e-3, 1e-7},
    {47400.0, 270.650, 1e-3, 110.22, 0.01, 1.4187e-3, 1e-7},
    {50000.0, 270.650, 1e-3, 79.779, 1e-3, 1.0269e-3, 1e-7},
    {60000.0, 247.021, 1e-3, 21.958, 1e-3, 3.0968e-4, 1e-8},
    {70000.0, 219.585, 1e-3, 5.2209, 1e-4, 8.2829e-5, 1e-9},
    {80000.0, 198.639, 1e-3, 1.0524, 1e-4, 1.8458e-5, 1e-9},
};

}  // namespace

TEST_CASE("The standard atmosphere reproduces the 1976 standard's Table I to its printed digits (NOAA-S/T 76-1562)",
          "[environment][atmosphere]") {
  // Tolerance: one unit of the last printed digit. The table rounds temperature and density but
  // truncates pressure to five figures (at 11 km the formulas give 22699.9 Pa, printed 2.2699e2
  // mb), so a correct implementation differs from a printed entry by up to one unit of its last
  // digit and no more; a wrong layer, lapse rate or constant moves at least one column by more.
  for (const table_row& row : table_I) {
    const auto s = atmosphere::us_standard_1976(row.z_m);
    INFO("Z = " << row.z_m << " m: T " << s.temperature << " K, p " << s.pressure << " Pa, rho "
                << s.density << " kg/m^3");
    const std::string z = "Z = " + test::number_text(row.z_m / 1000.0) + " km: ";
    test::validation_figure("1976 US Standard Atmosphere (NOAA-S/T 76-1562)", z + "temperature", s.temperature, row.temperature_K, row.t_unit, "K",
                            "Table I (one unit of the last printed digit)");
    test::validation_figure("1976 US Standard Atmosphere (NOAA-S/T 76-1562)", z + "pressure", s.pressure, row.pressure_Pa, row.p_unit, "Pa",
                            "Table I (one unit of the last printed digit)");
    test::validation_figure("1976 US Standard Atmosphere (NOAA-S/T 76-1562)", z + "density", s.density, row.density, row.rho_unit, "kg/m^3",
                            "Table I (one unit of the last printed digit)");
    CHECK(std::abs(s.temperature - row.temperature_K) <= row.t_unit);
    CHECK(std::abs(s.pressure - row.pressure_Pa) <= row.p_unit);
    CHECK(std::abs(s.density - row.density) <= row.rho_unit);
  }
}

TEST_CASE("Speed of sound and viscosity match the 1976 standard's Table III (NOAA-S/T 76-1562)",
          "[environment][atmosphere]") {
  // Table III prints a to 3 decimals and mu to 5 significant figures: one unit of the last digit.
  struct row {
    double z_m, a, mu;
  };
  const row rows[] = {{0.0, 340.294, 1.7894e-5},
                      {1000.0, 336.435, -1},
                      {5000.0, 320.545, -1},
                      {11000.0, 295.154, -1},
                      {20000.0, 295.069, -1}};
  for (const row& r : rows) {
    const auto s = atmosphere::us_standard_1976(r.z_m);
    INFO("Z = " << r.z_m << " m: a " << s.speed_of_sound << " m/s, mu " << s.dynamic_viscosity);
    test::validation_figure("1976 US Standard Atmosphere (NOAA-S/T 76-1562)", "Z = " + test::number_text(r.z_m / 1000.0) + " km: speed of sound",
                            s.speed_of_sound, r.a, 1e-3, "m/s", "Table III (last printed digit)");
    CHECK(std::abs(s.speed_of_sound - r.a) <= 1e-3);
    if (r.mu > 0) CHECK(std::abs(s.dynamic_viscosity - r.mu) <= 1e-9);
  }
}

TEST_CASE("Geometric and geopotential altitudes convert both ways and layers join continuously (1976 standard eqs. 18, 19, 33)",
          "[environment][atmosphere]") {
  using c = atmosphere::us1976_constants;
  // Eq. 18 at 11 km geometric: H = r0 Z / (r0 + Z), about 19 m lower (Z²/r0 at first order).
  const double H = atmosphere::geopotential_altitude(11000.0);
  CHECK(H == Approx(c::earth_radius * 11000.0 / (c::earth_radius + 11000.0)).epsilon(1e-15));
  CHECK(11000.0 - H == Approx(11000.0 * 11000.0 / c::earth_radius).epsilon(2e-3));
  CHECK(atmosphere::geometric_altitude(H) == Approx(11000.0).epsilon(1e-14));
  // Temperature and pressure are continuous at every layer base (eqs. 33a/33b chained from p0);
  // just below and above a base (1 mm geopotential) they differ by the gradient times 2 mm.
  for (double Hb : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    const double zb = atmosphere::geometric_altitude(Hb);
    const auto below = atmosphere::us_standard_1976(zb - 1e-3);
    const auto above = atmosphere::us_standard_1976(zb + 1e-3);
    INFO("layer base H = " << Hb << " m'");
    CHECK(std::abs(above.temperature - below.temperature) <= 6.5e-3 * 2e-3);  // |L| <= 6.5 K/km'
    // dp/dH = -rho g0 (hydrostatics): over 2 mm the pressure changes by rho g0 * 2e-3 at most.
    CHECK(std::abs(above.pressure - below.pressure) <= 1.01 * below.density * c::gravity * 2e-3);
  }
  // The state equation and the speed of sound (eqs. 42, 50) hold everywhere.
  const auto s = atmosphere::us_standard_1976(7777.0);
  CHECK(s.density == Approx(s.pressure / (c::gas_constant * s.temperature)).epsilon(1e-15));
  CHECK(s.speed_of_sound == Approx(std::sqrt(1.4 * c::gas_constant * s.temperature)).epsilon(1e-15));
}

TEST_CASE("The standard atmosphere rejects altitudes outside -5 km to 80 km and NaN, naming the field (1976 standard range)",
          "[environment][atmosphere][errors]") {
  CHECK_NOTHROW(atmosphere::us_standard_1976(-5000.0));
  CHECK_NOTHROW(atmosphere::us_standard_1976(80000.0));
  for (double z : {-5000.1, 80000.1, 1e9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    INFO("Z = " << z);
    try {
      atmosphere::us_standard_1976(z, "case.flight.altitude");
      FAIL("no exception");
    } catch (const invalid_input& e) {
      CHECK(e.field() == "case.flight.altitude");
    }
  }
}

}  // namespace STORESEP_UNITY_ID
