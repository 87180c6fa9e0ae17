#pragma once
// NAVMLS: the MLS signals the aircraft receives: azimuth (AZ), the two elevation functions EL2
// (approach) and EL3 (flare), and DME, each from its own antenna with its own coverage volume,
// validity flag, bias and noise. Noise switches of Appendix B-2: NOIS1 DME, NOIS2 azimuth, NOIS3 EL2,
// NOIS4 EL3. Each function's validity depends on its own antenna only: the section 5.2 defect
// (azimuth declared invalid as the aircraft passed over the first elevation antenna) is excluded by
// construction and by test.

#include <Eigen/Core>
#include <array>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/error_model.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

// One antenna as seen from a receiver: angles in the antenna's frame (see Coverage), slant range.
struct AntennaView {
  double azimuth_rad = 0;    // in the antenna's azimuth convention
  double elevation_rad = 0;
  double range_ft = 0;
  bool in_coverage = false;
};

AntennaView view_from(const Antenna& antenna, const Eigen::Vector3d& receiver_ft);

// An antenna prepared for per-cycle use: its boresight trigonometry and coverage tangents computed
// once, so that the coverage test needs no inverse trigonometric function.
class AntennaModel {
 public:
  struct Geometry {
    double forward = 0, right = 0, up = 0;  // receiver relative to the phase centre, antenna frame
    double horizontal = 0, range = 0;
  };

  AntennaModel() = default;
  explicit AntennaModel(const Antenna& antenna);

  Geometry geometry(const Eigen::Vector3d& receiver_ft) const;
  bool covers(const Geometry& g) const;
  double azimuth(const Geometry& g) const;  // in the antenna's convention
  static double elevation(const Geometry& g);

 private:
  Antenna antenna_;
  double cos_b_ = 1, sin_b_ = 0;
  bool narrow_ = true;  // both azimuth limits inside +-90 deg: a tangent test decides
  double tan_az_min_ = 0, tan_az_max_ = 0, tan_el_min_ = 0, tan_el_max_ = 0;
};

struct MlsErrors {
  ErrorSpec azimuth;  // rad; bias.value = ABIAS (BT 54, deg in the report)
  ErrorSpec dme;      // ft; bias.value = RBIAS (BT 51)
  // rad; EL2 bias.value = E2BIAS (BT 53, deg); EL3 bias.value: BT 52 (its name is not legible in the
  // working copy; docs/environment.md)
  std::array<ErrorSpec, kElevationFunctions> elevation;
  bool nois1 = true;  // DME noise on
  bool nois2 = true;  // azimuth noise on
  bool nois3 = true;  // EL2 noise on
  bool nois4 = true;  // EL3 noise on

  // Zero report biases, and the reconstructed MODILS error levels of docs/environment.md.
  static MlsErrors reconstructed();
  void validate() const;
};

struct MlsSignals {
  double azimuth_rad = 0;
  bool azimuth_valid = false;
  std::array<double, kElevationFunctions> elevation_rad{};
  std::array<bool, kElevationFunctions> elevation_valid{};
  double dme_ft = 0;
  bool dme_valid = false;
};

class Navmls {
 public:
  Navmls(const MlsSites& sites, const MlsErrors& errors, random::Seed seed);

  // The signals at the receiver position (runway axes), noise advanced over dt seconds. The values are
  // computed inside and outside coverage; the flags say which the avionics may use.
  MlsSignals generate(const Eigen::Vector3d& receiver_ft, double dt_s);

  const MlsSites& sites() const { return sites_; }

 private:
  MlsSites sites_;
  AntennaModel azimuth_antenna_, dme_antenna_;
  std::array<AntennaModel, kElevationFunctions> elevation_antennas_;
  ErrorModel azimuth_, dme_;
  std::array<ErrorModel, kElevationFunctions> elevation_;
};

}  // namespace sharp::aircraft::environment
