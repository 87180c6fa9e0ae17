#include "aircraft/environment/windc.hpp"

namespace sharp::aircraft::environment {

Windc::Windc(WindConfig wind, const TurbulenceConfig& turbulence, double runway_heading_mag_rad,
             random::Seed seed)
    : wind_(std::move(wind), runway_heading_mag_rad), turbulence_(turbulence, seed) {}

AirMotion Windc::update(const Kinematics& k, const Eigen::Matrix3d& runway_to_body, double dt_s) {
  mean_ = wind_.at(k.height_ft());
  // Low-altitude turbulence axes lie along the mean wind; in calm air, along the runway.
  const Eigen::Vector2d axis =
      mean_.speed_fps > 0 ? mean_.direction_runway : Eigen::Vector2d::UnitX().eval();
  const Gust g = turbulence_.step(k.height_ft(), k.true_airspeed_fps, dt_s, runway_to_body, axis);
  AirMotion a;
  a.wind_fps = mean_.wind_fps;
  a.gust_body_fps = g.velocity_body_fps;
  a.gust_rates_rps = g.rates_rps;
  return a;
}

}  // namespace sharp::aircraft::environment
