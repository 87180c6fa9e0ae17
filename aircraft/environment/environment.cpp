#include "aircraft/environment/environment.hpp"

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/frames.hpp"

namespace sharp::aircraft::environment {

namespace {

const Airfield& validated(const Airfield& a) {
  a.validate();
  return a;
}

}  // namespace

Environment::Environment(const EnvironmentConfig& c)
    : airfield_(validated(c.airfield)),
      windc_(c.wind, c.turbulence, c.airfield.runway_heading_mag_rad, c.seed),
      mls_(c.airfield.mls, c.mls, c.seed),
      tacan_(c.airfield.tacan, c.airfield.runway_heading_mag_rad, c.tacan, c.seed),
      sensors_(c.sensors, c.airfield.runway_heading_mag_rad, c.seed) {}

const Eigen::Matrix3d& Environment::runway_to_body(const Eigen::Vector3d& euler) {
  if (euler != euler_) {  // never equal to the initial NaNs
    euler_ = euler;
    runway_to_body_ = environment::runway_to_body(euler);
  }
  return runway_to_body_;
}

AirMotion Environment::air_motion(const Kinematics& k, double dt_s) {
  require_finite(k);
  return windc_.update(k, runway_to_body(k.euler_rad), dt_s);
}

AvionicsInputs Environment::avionics_inputs(const Kinematics& k, double dt_s) {
  require_finite(k);
  AvionicsInputs in;
  in.mls = mls_.generate(k.position_ft, dt_s);
  in.tacan = tacan_.generate(k.position_ft, dt_s);
  in.sensors = sensors_.measure(k, runway_to_body(k.euler_rad).transpose(), dt_s);
  return in;
}

}  // namespace sharp::aircraft::environment
