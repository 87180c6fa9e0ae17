#pragma once
// WINDC: the motion of the air at the aircraft, the mean wind of the WindModel (IWIND) plus Dryden
// turbulence (ITURB), as the aerodynamics need it (aircraft::AirMotion). Called from LOOP2.

#include "aircraft/environment/turbulence.hpp"
#include "aircraft/environment/wind.hpp"
#include "aircraft/state.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

class Windc {
 public:
  Windc(WindConfig wind, const TurbulenceConfig& turbulence, double runway_heading_mag_rad,
        random::Seed seed);

  // The air motion at the aircraft, turbulence advanced over dt seconds. `runway_to_body` is the
  // attitude matrix of k.euler_rad.
  AirMotion update(const Kinematics& k, const Eigen::Matrix3d& runway_to_body, double dt_s);

  // WINDC's mean-wind outputs (VOS, PSIWND, AMWP) at the last update.
  const MeanWind& mean_wind() const { return mean_; }
  const DrydenTurbulence& turbulence() const { return turbulence_; }

 private:
  WindModel wind_;
  DrydenTurbulence turbulence_;
  MeanWind mean_;
};

}  // namespace sharp::aircraft::environment
