#pragma once
// WINDC's mean wind: zero (IWIND = 1), fixed (IWIND = 4) or altitude-variable (IWIND = 2: a shear
// profile). Directions are those of the meteorological report, the direction the wind blows FROM,
// measured from magnetic north; WINDC's outputs give the report's other conventions too.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "aircraft/environment/airfield.hpp"

namespace sharp::aircraft::environment {

// One level of a tabulated profile.
struct WindLevel {
  double height_ft = 0;    // above the runway
  double speed_fps = 0;    // horizontal
  double from_rad = 0;     // from magnetic north
  double updraft_fps = 0;  // vertical air velocity, positive up (negative: downdraft)
};

// The mean wind as a function of height above the runway.
class WindProfile {
 public:
  WindProfile() = default;  // calm at every height
  // MIL-F-8785C mean-wind profile: speed = W20 ln(h/z0) / ln(20/z0) for z0 < h < top, zero at and below
  // z0, constant above `top_ft`; z0 = 0.15 ft for Category C (terminal) flight phases, 2.0 ft otherwise.
  static WindProfile log_law(double w20_fps, double from_rad, double z0_ft = 0.15,
                             double top_ft = 1000);
  // Piecewise linear in height between levels (speed and updraft linearly, direction along the shorter
  // arc), held beyond the first and last. Heights must not decrease; two levels at the same height
  // make a step (a knife-edge shear).
  static WindProfile table(std::vector<WindLevel> levels);

  WindLevel at(double height_ft) const;

 private:
  enum class Kind { log_law, table };
  Kind kind_ = Kind::table;
  WindLevel reference_;  // log law: W20 and direction
  double z0_ft_ = 0.15, top_ft_ = 1000;
  std::vector<WindLevel> levels_{WindLevel{}};
};

// The reconstructed "STOLAND wind" of the report's Table 4.4 deck (withheld from the working copy;
// docs/environment.md): an altitude-variable wind tabulated from the MIL-F-8785C terminal boundary
// layer (z0 = 0.15 ft): `w20_fps` at 20 ft, 1.80 W20 at 1,000 ft and above, from `surface_from_rad` at
// the ground, veering `veer_rad` (clockwise, linearly in height) up to 1,000 ft.
WindProfile stoland_wind(double w20_fps = 15 * kFpsPerKt, double surface_from_rad = 0,
                         double veer_rad = 0);

enum class WindKind { zero = 1, altitude_variable = 2, fixed = 4 };  // the values of IWIND

struct WindConfig {
  WindKind kind = WindKind::zero;
  double speed_fps = 0;  // fixed wind
  double from_rad = 0;   // fixed wind, from magnetic north
  WindProfile profile;   // altitude-variable wind

  static WindConfig zero() { return {}; }
  static WindConfig fixed(double speed_fps, double from_rad);
  static WindConfig altitude_variable(WindProfile profile);
};

// WINDC's mean-wind outputs at one height.
struct MeanWind {
  Eigen::Vector3d wind_fps = Eigen::Vector3d::Zero();  // the air's velocity, runway axes (z down)
  double speed_fps = 0;      // VOS: horizontal magnitude
  double to_mag_rad = 0;     // PSIWND: direction blowing to, from magnetic north, [0, 2 pi)
  double from_runway_rad = 0;  // AMWP: direction coming from, relative to the runway, (-pi, pi]
  Eigen::Vector2d direction_runway = Eigen::Vector2d::UnitX();  // blowing toward, runway x-y, unit
};

class WindModel {
 public:
  WindModel(WindConfig config, double runway_heading_mag_rad);
  MeanWind at(double height_ft) const;

 private:
  WindConfig config_;
  double runway_heading_rad_;
  // A memo of the last direction's unit vector: most profiles keep one direction over many heights.
  mutable double memo_from_rad_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::Vector2d memo_direction_ = Eigen::Vector2d::UnitX();
};

// Angle helpers shared by the navaid and sensor models.
double wrap_two_pi(double a);  // to [0, 2 pi)
double wrap_pi(double a);      // to (-pi, pi]

}  // namespace sharp::aircraft::environment
