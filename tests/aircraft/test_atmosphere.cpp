// The 1976 standard atmosphere against its published values, and the air data derived from it.
#include <catch2/catch.hpp>

#include <cmath>

#include "aircraft/core/atmosphere.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

using namespace sharp::aircraft;

namespace {
constexpr double kPsfPerPa = 0.0208854342;
constexpr double kSlugFt3PerKgM3 = 0.00194032;
double ft(double m) { return m / 0.3048; }
double geometric_ft(double geopotential_m) { return ft(6356766.0 * geopotential_m / (6356766.0 - geopotential_m)); }
}  // namespace

TEST_CASE("sea level and layer boundaries match the 1976 tables", "[atmosphere]") {
  const AtmosphereState sl = standard_atmosphere(0);
  CHECK(sl.temperature_R == Approx(518.67).epsilon(1e-9));
  CHECK(sl.pressure_psf == Approx(2116.22).epsilon(1e-5));
  CHECK(sl.density_slugft3 == Approx(0.00237689).epsilon(1e-5));
  CHECK(sl.speed_of_sound_fps == Approx(1116.45).epsilon(1e-5));
  // Tropopause, 11 km geopotential: 216.65 K, 22 632.06 Pa.
  const AtmosphereState tp = standard_atmosphere(geometric_ft(11000));
  CHECK(tp.temperature_R == Approx(216.65 * 1.8).epsilon(1e-9));
  CHECK(tp.pressure_psf == Approx(22632.06 * kPsfPerPa).epsilon(1e-5));
  // 20 km: 5474.889 Pa; 32 km: 868.0187 Pa, 228.65 K.
  CHECK(standard_atmosphere(geometric_ft(20000)).pressure_psf == Approx(5474.889 * kPsfPerPa).epsilon(1e-5));
  const AtmosphereState s32 = standard_atmosphere(geometric_ft(32000));
  CHECK(s32.pressure_psf == Approx(868.0187 * kPsfPerPa).epsilon(1e-5));
  CHECK(s32.temperature_R == Approx(228.65 * 1.8).epsilon(1e-9));
}

TEST_CASE("the troposphere follows the lapse-rate formulas at 10 000 ft", "[atmosphere]") {
  const AtmosphereState a = standard_atmosphere(10000);
  // 10 000 ft geometric = 3 046.5 m geopotential: 268.35 K, 1 455.6 psf, 0.90478 kg/m^3.
  CHECK(a.temperature_R == Approx(268.35 * 1.8).epsilon(1e-4));
  CHECK(a.pressure_psf == Approx(1455.6).epsilon(2e-4));  // 69 695 Pa
  CHECK(a.density_slugft3 == Approx(0.90478 * kSlugFt3PerKgM3).epsilon(2e-4));
  // 36 kft+ : isothermal above the tropopause.
  CHECK(standard_atmosphere(40000).temperature_R == Approx(389.97).epsilon(1e-4));
}

TEST_CASE("pressure altitude inverts the table in every layer", "[atmosphere]") {
  for (const double h : {-3000.0, 0.0, 632.0, 10000.0, 36089.0, 50000.0, 80000.0, 150000.0, 250000.0}) {
    CHECK(pressure_altitude_ft(standard_atmosphere(h).pressure_psf) == Approx(h).margin(1e-6));
  }
}

TEST_CASE("a temperature offset changes density but not pressure", "[atmosphere]") {
  const AtmosphereState s = standard_atmosphere(2000), hot = standard_atmosphere(2000, 15);
  CHECK(hot.pressure_psf == s.pressure_psf);
  CHECK(hot.density_slugft3 < s.density_slugft3);
  CHECK(hot.temperature_R == Approx(s.temperature_R + 27));
}

TEST_CASE("air data: TAS, EAS, CAS, Mach and dynamic pressure are consistent", "[atmosphere]") {
  const AirData sl = air_data(standard_atmosphere(0), 200);
  CHECK(sl.equivalent_airspeed_fps == Approx(200));
  CHECK(sl.calibrated_airspeed_fps == Approx(200).epsilon(1e-9));  // CAS = TAS at sea level
  CHECK(sl.dynamic_pressure_psf == Approx(0.5 * kSeaLevelDensity * 40000).epsilon(1e-4));
  const AtmosphereState air = standard_atmosphere(632);
  const double tas = true_from_equivalent_airspeed(72.15 * kFpsPerKt, air.density_slugft3);
  const AirData d = air_data(air, tas);
  CHECK(d.equivalent_airspeed_fps / kFpsPerKt == Approx(72.15));
  CHECK(d.mach == Approx(0.1104).margin(2e-4));  // the report's VMACH on the approach
  CHECK(d.true_airspeed_fps == Approx(122.9).margin(0.05));  // its UB at alpha -2.26 deg
  // At altitude and speed, CAS exceeds EAS by the compressibility correction.
  const AirData fast = air_data(standard_atmosphere(20000), 700);
  CHECK(fast.calibrated_airspeed_fps > fast.equivalent_airspeed_fps);
  CHECK(fast.calibrated_airspeed_fps < fast.true_airspeed_fps);
}

TEST_CASE("the atmosphere refuses altitudes outside its table and NaN", "[atmosphere]") {
  CHECK_THROWS_AS(standard_atmosphere(std::nan("")), sharp::Error);
  CHECK_THROWS_AS(standard_atmosphere(-20000), sharp::Error);
  CHECK_THROWS_AS(standard_atmosphere(300000), sharp::Error);
  CHECK_THROWS_AS(standard_atmosphere(0, -300), sharp::Error);
  CHECK_THROWS_AS(pressure_altitude_ft(5000), sharp::Error);
  CHECK_THROWS_WITH(standard_atmosphere(1e6), Catch::Contains("outside the 1976 standard atmosphere"));
}
