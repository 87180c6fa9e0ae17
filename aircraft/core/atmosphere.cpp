#include "aircraft/core/atmosphere.hpp"

#include <array>
#include <cmath>
#include <string>

#include "aircraft/units.hpp"
#include "support/error.hpp"

namespace sharp::aircraft {
namespace {

// 1976 constants (SI): the model is defined in them; results are converted to feet and slugs.
constexpr double kG0 = 9.80665;          // m/s^2
constexpr double kMolarMass = 28.9644;   // kg/kmol
constexpr double kGasConstant = 8314.32; // J/(kmol K)
constexpr double kR = kGasConstant / kMolarMass;  // 287.053 J/(kg K)
constexpr double kEarthRadius = 6356766.0;        // m, for geopotential altitude
constexpr double kGamma = 1.4;
constexpr double kPa = 0.3048 * 0.3048 / 4.4482216152605;  // psf per pascal
constexpr double kSlugFt3PerKgM3 = 0.3048 * 0.3048 * 0.3048 / 14.59390294;
constexpr double kRankinePerKelvin = 1.8;

struct Layer {
  double base_km;  // geopotential
  double lapse_K_per_km;
};
constexpr std::array<Layer, 7> kLayers{{{0, -6.5}, {11, 0}, {20, 1.0}, {32, 2.8}, {47, 0}, {51, -2.8},
                                        {71, -2.0}}};
constexpr double kTopKm = 84.852;
constexpr double kBottomKm = -5.0;

struct LayerBase {
  double temperature_K;
  double pressure_Pa;
};

// Base temperature and pressure of each layer, integrated up from sea level once.
const std::array<LayerBase, kLayers.size()>& layer_bases() {
  static const auto bases = [] {
    std::array<LayerBase, kLayers.size()> b{};
    b[0] = {288.15, 101325.0};
    for (std::size_t i = 1; i < kLayers.size(); ++i) {
      const double dh = (kLayers[i].base_km - kLayers[i - 1].base_km) * 1000.0;
      const double lapse = kLayers[i - 1].lapse_K_per_km / 1000.0;
      const double t0 = b[i - 1].temperature_K;
      const double t1 = t0 + lapse * dh;
      const double p1 = lapse == 0 ? b[i - 1].pressure_Pa * std::exp(-kG0 * dh / (kR * t0))
                                   : b[i - 1].pressure_Pa * std::pow(t0 / t1, kG0 / (kR * lapse));
      b[i] = {t1, p1};
    }
    return b;
  }();
  return bases;
}

std::size_t layer_index(double geopotential_km) {
  std::size_t i = 0;
  while (i + 1 < kLayers.size() && geopotential_km >= kLayers[i + 1].base_km) ++i;
  return i;
}

struct StandardPoint {
  double temperature_K;
  double pressure_Pa;
};

StandardPoint standard_point(double geopotential_m) {
  const std::size_t i = layer_index(geopotential_m / 1000.0);
  const LayerBase& base = layer_bases()[i];
  const double lapse = kLayers[i].lapse_K_per_km / 1000.0;
  const double dh = geopotential_m - kLayers[i].base_km * 1000.0;
  const double t = base.temperature_K + lapse * dh;
  const double p = lapse == 0 ? base.pressure_Pa * std::exp(-kG0 * dh / (kR * base.temperature_K))
                              : base.pressure_Pa * std::pow(base.temperature_K / t, kG0 / (kR * lapse));
  return {t, p};
}

}  // namespace

const double kSeaLevelPressure = 101325.0 * kPa;
const double kSeaLevelDensity = 101325.0 / (kR * 288.15) * kSlugFt3PerKgM3;
const double kSeaLevelSpeedOfSound = std::sqrt(kGamma * kR * 288.15) * kFtPerM;

AtmosphereState standard_atmosphere(double altitude_ft, double delta_temperature_K) {
  const double h_m = altitude_ft * 0.3048;
  const double geopotential_m = kEarthRadius * h_m / (kEarthRadius + h_m);
  if (!std::isfinite(altitude_ft) || !std::isfinite(delta_temperature_K) ||
      geopotential_m < kBottomKm * 1000.0 || geopotential_m > kTopKm * 1000.0) {
    throw Error("atmosphere: altitude " + std::to_string(altitude_ft) +
                " ft is outside the 1976 standard atmosphere (-16 404 ft to 278 386 ft)");
  }
  const StandardPoint s = standard_point(geopotential_m);
  const double t = s.temperature_K + delta_temperature_K;
  if (t <= 0) throw Error("atmosphere: temperature offset gives a non-positive temperature");
  AtmosphereState a;
  a.temperature_R = t * kRankinePerKelvin;
  a.pressure_psf = s.pressure_Pa * kPa;
  a.density_slugft3 = s.pressure_Pa / (kR * t) * kSlugFt3PerKgM3;
  a.speed_of_sound_fps = std::sqrt(kGamma * kR * t) * kFtPerM;
  return a;
}

double pressure_altitude_ft(double pressure_psf) {
  const double p = pressure_psf / kPa;
  const auto& bases = layer_bases();
  const double p_top = standard_point(kTopKm * 1000.0).pressure_Pa;
  const double p_bottom = standard_point(kBottomKm * 1000.0).pressure_Pa;
  if (!std::isfinite(p) || p < p_top || p > p_bottom) {
    throw Error("atmosphere: static pressure " + std::to_string(pressure_psf) +
                " psf is outside the 1976 standard atmosphere");
  }
  std::size_t i = 0;
  while (i + 1 < bases.size() && p <= bases[i + 1].pressure_Pa) ++i;
  const double lapse = kLayers[i].lapse_K_per_km / 1000.0;
  const double t0 = bases[i].temperature_K;
  const double dh = lapse == 0 ? -kR * t0 / kG0 * std::log(p / bases[i].pressure_Pa)
                               : t0 / lapse * (std::pow(p / bases[i].pressure_Pa, -kR * lapse / kG0) - 1);
  const double geopotential_m = kLayers[i].base_km * 1000.0 + dh;
  const double h_m = kEarthRadius * geopotential_m / (kEarthRadius - geopotential_m);
  return h_m * kFtPerM;
}

AirData air_data(const AtmosphereState& air, double true_airspeed_fps) {
  AirData d;
  const double v = std::abs(true_airspeed_fps);
  d.true_airspeed_fps = v;
  d.mach = v / air.speed_of_sound_fps;
  d.dynamic_pressure_psf = 0.5 * air.density_slugft3 * v * v;
  d.equivalent_airspeed_fps = v * std::sqrt(air.density_slugft3 / kSeaLevelDensity);
  // Subsonic isentropic pitot relations; the C-8A never approaches M = 1.
  d.impact_pressure_psf = air.pressure_psf * (std::pow(1 + 0.2 * d.mach * d.mach, 3.5) - 1);
  d.calibrated_airspeed_fps =
      kSeaLevelSpeedOfSound *
      std::sqrt(5 * (std::pow(d.impact_pressure_psf / kSeaLevelPressure + 1, 2.0 / 7.0) - 1));
  return d;
}

double true_from_equivalent_airspeed(double equivalent_airspeed_fps, double density_slugft3) {
  return equivalent_airspeed_fps * std::sqrt(kSeaLevelDensity / density_slugft3);
}

}  // namespace sharp::aircraft
