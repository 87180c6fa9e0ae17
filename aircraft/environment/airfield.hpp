#pragma once
// The airfield: runway heading and the navaid ground stations, in runway axes (x along the runway
// toward the stop end, y right, z down; feet). This is the ONE definition of where the antennas are:
// the signal generation here (NAVMLS, VORTC) and the avionics' navigation (SBLGSN, TACAN, ...) are both
// built from the same Airfield object, so the section 5.2 defect (TACAN antenna at different places on
// the 8400 and 1819A sides) cannot recur.

#include <Eigen/Core>
#include <array>
#include <numbers>

#include "aircraft/units.hpp"

namespace sharp::aircraft::environment {

// The volume in which one function's signal is proportional and valid, in the antenna's own angles:
// azimuth from its boresight, positive to the right of an aircraft approaching the antenna; elevation
// above the horizontal through its phase centre.
struct Coverage {
  double azimuth_min_rad = -40 * kRadPerDeg;
  double azimuth_max_rad = 40 * kRadPerDeg;
  double elevation_min_rad = 0;
  double elevation_max_rad = 15 * kRadPerDeg;
  double range_max_ft = 20 * kFtPerNmi;
};

// Azimuth angle conventions of MLS receivers: planar (ILS-like, tan az = right/forward) or conical
// (TRSB, sin az = right/range).
enum class AzimuthConvention { planar, conical };

struct Antenna {
  Eigen::Vector3d position_ft = Eigen::Vector3d::Zero();  // phase centre, runway axes (z down)
  double boresight_rad = std::numbers::pi;  // direction the antenna faces, from runway x (pi: approach)
  Coverage coverage;
  AzimuthConvention convention = AzimuthConvention::planar;
};

// The MLS functions of NAVMLS: azimuth (AZ), range (DME) and two elevation functions, EL2 (approach)
// and EL3 (flare), as the noise switches NOIS3/NOIS4 name them.
inline constexpr int kElevationFunctions = 2;
inline constexpr int kEl2 = 0;
inline constexpr int kEl3 = 1;

struct MlsSites {
  Antenna azimuth;
  Antenna dme;
  std::array<Antenna, kElevationFunctions> elevation;
};

// A TACAN (or VORTAC) station: bearing from the station, measured from magnetic north, and slant range.
struct TacanSite {
  Eigen::Vector3d position_ft = Eigen::Vector3d::Zero();  // runway axes (z down)
  double range_max_ft = 100 * kFtPerNmi;
  double cone_of_confusion_rad = 60 * kRadPerDeg;  // bearing invalid above this elevation angle
  bool radio_horizon = true;                      // range limited to the line of sight as well
};

// The VHF ILS (ils.hpp): a localizer facing the approach, and a glide-slope antenna beside the runway,
// each with its proportional sector (ICAO Annex 10 Vol I 3.1.3.7 and 3.1.5.6): the localizer's DDM is
// 0.155 at the half course sector, the glide slope's 0.0875 at its half sector, 0.12 of the path angle
// above and below it. The fix (SBILS) takes its range from the MLS DME, collocated with the localizer.
struct IlsSites {
  Antenna localizer;
  Antenna glideslope;
  double glide_path_rad = 6 * kRadPerDeg;         // the STOL path, positive: descending at -6 deg
  double localizer_half_sector_rad = 3 * kRadPerDeg;
  double glideslope_half_sector_fraction = 0.12;  // of glide_path_rad
  double glideslope_half_sector_rad() const { return glideslope_half_sector_fraction * glide_path_rad; }
};

struct Airfield {
  double runway_heading_mag_rad = 0;  // runway x axis, from magnetic north
  MlsSites mls;
  TacanSite tacan;
  // vor: the VOR/DME station, the same bearing-and-range geometry as a TACAN's (VOR radial, DME slant
  // range). At the TACAN's site it is a VORTAC (docs/navigation.md, "VOR/DME: VORDME, VORTAC, VORTRY").
  TacanSite vor;
  bool vortac() const { return vor.position_ft == tacan.position_ft; }
  IlsSites ils;

  void validate() const;  // throws sharp::Error naming the bad field
};

// The reconstructed STOLAND layout (docs/environment.md, "Airfield"): the report gives no sites.
Airfield stoland_airfield();

}  // namespace sharp::aircraft::environment
