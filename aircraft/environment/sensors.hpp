#pragma once
// The sensor side of UTIL2/INPUT: what the 8400 hands the 1819A besides the navaid signals, with
// optional errors. Appendix B-1 names: IACCXB/IACCYB/IACCZB (body accelerometers), IPHI/ITHETA/IPSI
// (Euler angles), IPHDOT/ITHDOT/IPSDOT (their rates), IPSIA (heading), and the radar altitude.
// Every channel's error is an ErrorSpec; all zero (the default) reproduces the report's exact
// transfer of the aircraft state.

#include <Eigen/Core>
#include <array>

#include "aircraft/environment/error_model.hpp"
#include "aircraft/environment/streams.hpp"
#include "aircraft/units.hpp"
#include "aircraft/state.hpp"
#include "random/random.hpp"

namespace sharp::aircraft::environment {

struct RadarAltimeter {
  Eigen::Vector3d antenna_body_ft = Eigen::Vector3d::Zero();  // from the CG, body axes
  double range_max_ft = 2500;
  double attitude_limit_rad = 30 * kRadPerDeg;  // no valid return beyond this |phi| or |theta|
};

struct SensorErrors {
  std::array<ErrorSpec, 3> accelerometer;  // ft/s^2, body x, y, z
  std::array<ErrorSpec, 3> attitude;       // rad: phi, theta, psi
  std::array<ErrorSpec, 3> rate_gyro;      // rad/s: body p, q, r
  ErrorSpec heading;                       // rad
  ErrorSpec radar_altimeter;               // ft
  RadarAltimeter radar;

  void validate() const;
};

struct SensorOutputs {
  Eigen::Vector3d accel_body_fps2 = Eigen::Vector3d::Zero();   // IACCXB, IACCYB, IACCZB
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();         // IPHI, ITHETA, IPSI
  Eigen::Vector3d body_rates_rps = Eigen::Vector3d::Zero();    // rate gyros p, q, r
  Eigen::Vector3d euler_rates_rps = Eigen::Vector3d::Zero();   // IPHDOT, ITHDOT, IPSDOT
  double heading_mag_rad = 0;                                  // IPSIA, from magnetic north
  double radar_altitude_ft = 0;
  bool radar_altitude_valid = false;
};

class Sensors {
 public:
  Sensors(const SensorErrors& errors, double runway_heading_mag_rad, random::Seed seed);

  // `body_to_runway` is the attitude matrix of k.euler_rad (the caller has it already).
  SensorOutputs measure(const Kinematics& k, const Eigen::Matrix3d& body_to_runway, double dt_s);

 private:
  RadarAltimeter radar_;
  double runway_heading_rad_;
  std::array<ErrorModel, streams::kSensorChannels> channels_;  // in streams::sensor(i) order
};

}  // namespace sharp::aircraft::environment
