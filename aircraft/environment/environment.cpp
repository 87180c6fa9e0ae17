#include "aircraft/environment/environment.hpp"

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/frames.hpp"

namespace sharp::aircraft::environment {

namespace {

const Airfield& validated(const Airfield& a) {
  a.validate();
  return a;
}

// The navaids off the air: every receiver flag clear (the values are kept, as a receiver's are).
void clear_navaid_flags(AvionicsInputs& in) {
  in.mls.azimuth_valid = false;
  in.mls.elevation_valid.fill(false);
  in.mls.dme_valid = false;
  in.tacan.bearing_valid = false;
  in.tacan.range_valid = false;
  in.ils.localizer_valid = false;
  in.ils.glideslope_valid = false;
}

}  // namespace

Environment::Environment(const EnvironmentConfig& c)
    : airfield_(validated(c.airfield)),
      windc_(c.wind, c.turbulence, c.airfield.runway_heading_mag_rad, c.seed),
      mls_(c.airfield.mls, c.mls, c.seed),
      tacan_(c.airfield.tacan, c.airfield.runway_heading_mag_rad, c.tacan, c.seed),
      ils_(c.airfield.ils, c.ils ? *c.ils : IlsErrors::of_category(IlsCategory::one, c.airfield.ils), c.seed),
      sensors_(c.sensors, c.airfield.runway_heading_mag_rad, c.seed),
      navaid_outage_(c.navaid_outage) {}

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
  in.ils = ils_.generate(k.position_ft, dt_s);
  in.sensors = sensors_.measure(k, runway_to_body(k.euler_rad).transpose(), dt_s);
  if (navaid_outage_ && navaid_outage_->covers(k.time_s)) clear_navaid_flags(in);
  return in;
}

}  // namespace sharp::aircraft::environment
