#include "aircraft/environment/environment.hpp"

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/frames.hpp"
#include "aircraft/environment/streams.hpp"

namespace sharp::aircraft::environment {

namespace {

const Airfield& validated(const Airfield& a) {
  a.validate();
  return a;
}

// A navaid off the air: its receiver flags clear (the values are kept, as a receiver's are).
void clear_mls_flags(MlsSignals& mls) {
  mls.azimuth_valid = false;
  mls.elevation_valid.fill(false);
  mls.dme_valid = false;
}

void clear_station_flags(TacanSignals& station) {
  station.bearing_valid = false;
  station.range_valid = false;
}

// Every navaid off the air.
void clear_navaid_flags(AvionicsInputs& in) {
  clear_mls_flags(in.mls);
  clear_station_flags(in.tacan);
  clear_station_flags(in.vor);
  in.ils.localizer_valid = false;
  in.ils.glideslope_valid = false;
}

bool covers(const std::optional<NavaidOutage>& outage, double time_s) { return outage && outage->covers(time_s); }

}  // namespace

Environment::Environment(const EnvironmentConfig& c)
    : airfield_(validated(c.airfield)),
      windc_(c.wind, c.turbulence, c.airfield.runway_heading_mag_rad, c.seed),
      mls_(c.airfield.mls, c.mls, c.seed),
      tacan_(c.airfield.tacan, c.airfield.runway_heading_mag_rad, c.tacan, c.seed),
      vor_(c.airfield.vor, c.airfield.runway_heading_mag_rad, c.vor, c.seed,
           {"VOR/DME", streams::kVorBearing, streams::kVorRange}),
      ils_(c.airfield.ils, c.ils ? *c.ils : IlsErrors::of_category(IlsCategory::one, c.airfield.ils), c.seed),
      sensors_(c.sensors, c.airfield.runway_heading_mag_rad, c.seed),
      navaid_outage_(c.navaid_outage),
      outages_(c.outages) {}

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
  in.vor = vor_.generate(k.position_ft, dt_s);
  in.ils = ils_.generate(k.position_ft, dt_s);
  in.sensors = sensors_.measure(k, runway_to_body(k.euler_rad).transpose(), dt_s);
  if (navaid_outage_ && navaid_outage_->covers(k.time_s)) clear_navaid_flags(in);
  if (covers(outages_.mls, k.time_s)) clear_mls_flags(in.mls);
  if (covers(outages_.tacan, k.time_s)) clear_station_flags(in.tacan);
  if (covers(outages_.vor, k.time_s)) clear_station_flags(in.vor);
  return in;
}

}  // namespace sharp::aircraft::environment
