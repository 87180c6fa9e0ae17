#pragma once
// The U.S. Standard Atmosphere 1976 (to 84.852 km geopotential) with an optional temperature offset
// (the report's DELAT, Appendix A), and the air data an airspeed system derives from it.

namespace sharp::aircraft {

struct AtmosphereState {
  double temperature_R = 0;
  double pressure_psf = 0;
  double density_slugft3 = 0;
  double speed_of_sound_fps = 0;
};

// Ambient air at a geometric altitude above mean sea level. A temperature offset (a non-standard
// day) changes temperature and density but not pressure, the usual flight-simulation convention.
// Throws sharp::Error outside -5 km .. 84.852 km geopotential, or for a non-finite argument.
AtmosphereState standard_atmosphere(double altitude_ft, double delta_temperature_K = 0);

// The altitude at which the standard atmosphere has this static pressure (what a barometric
// altimeter set to 29.92 inHg shows). Throws sharp::Error for a pressure outside the table.
double pressure_altitude_ft(double pressure_psf);

// Sea-level standard values, the model's own (101 325 Pa, 288.15 K, 1.225 kg/m^3, 340.294 m/s).
extern const double kSeaLevelDensity;       // slug/ft^3
extern const double kSeaLevelPressure;      // psf
extern const double kSeaLevelSpeedOfSound;  // ft/s

struct AirData {
  double true_airspeed_fps = 0;
  double equivalent_airspeed_fps = 0;
  double calibrated_airspeed_fps = 0;
  double mach = 0;
  double dynamic_pressure_psf = 0;  // 1/2 rho V^2
  double impact_pressure_psf = 0;   // pitot minus static (compressible)
};

// Air data for a true airspeed in the given air (subsonic pitot relations).
AirData air_data(const AtmosphereState& air, double true_airspeed_fps);

// True airspeed that gives this equivalent airspeed in air of this density.
double true_from_equivalent_airspeed(double equivalent_airspeed_fps, double density_slugft3);

}  // namespace sharp::aircraft
