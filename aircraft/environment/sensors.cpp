#include "aircraft/environment/sensors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/streams.hpp"
#include "aircraft/environment/wind.hpp"

namespace sharp::aircraft::environment {

namespace {

enum Channel : std::size_t { kAccel = 0, kAttitude = 3, kRate = 6, kHeading = 9, kRadar = 10 };

std::array<ErrorSpec, streams::kSensorChannels> channel_specs(const SensorErrors& e) {
  return {e.accelerometer[0], e.accelerometer[1], e.accelerometer[2], e.attitude[0],
          e.attitude[1],      e.attitude[2],      e.rate_gyro[0],     e.rate_gyro[1],
          e.rate_gyro[2],     e.heading,          e.radar_altimeter};
}

constexpr const char* kChannelNames[streams::kSensorChannels] = {
    "accelerometer x", "accelerometer y", "accelerometer z", "attitude phi",
    "attitude theta",  "attitude psi",    "rate gyro p",     "rate gyro q",
    "rate gyro r",     "heading",         "radar altimeter"};

// Euler angle rates from body rates: the kinematic equations of the 3-2-1 sequence.
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& pqr) {
  const double sf = std::sin(euler[0]), cf = std::cos(euler[0]);
  const double ct = std::cos(euler[1]);
  const double ct_safe = std::abs(ct) < 1e-9 ? std::copysign(1e-9, ct) : ct;  // at +-90 deg pitch
  const double qr = pqr[1] * sf + pqr[2] * cf;
  return {pqr[0] + std::sin(euler[1]) / ct_safe * qr, pqr[1] * cf - pqr[2] * sf, qr / ct_safe};
}

}  // namespace

void SensorErrors::validate() const {
  const auto specs = channel_specs(*this);
  for (std::size_t i = 0; i < specs.size(); ++i) specs[i].validate(kChannelNames[i]);
  for (int i = 0; i < 3; ++i)
    require_finite(fmt::format("radar altimeter antenna position[{}]", i), radar.antenna_body_ft[i]);
  require_positive("radar altimeter range limit", radar.range_max_ft);
  require_positive("radar altimeter attitude limit", radar.attitude_limit_rad);
}

Sensors::Sensors(const SensorErrors& errors, double runway_heading_mag_rad, random::Seed seed)
    : radar_(errors.radar), runway_heading_rad_(runway_heading_mag_rad) {
  errors.validate();
  require_finite("runway heading", runway_heading_mag_rad);
  const auto specs = channel_specs(errors);
  for (std::size_t i = 0; i < specs.size(); ++i)
    channels_[i] = ErrorModel(specs[i], seed, streams::sensor(static_cast<int>(i)), true);
}

SensorOutputs Sensors::measure(const Kinematics& k, const Eigen::Matrix3d& body_to_runway,
                               double dt_s) {
  require_step(dt_s);
  SensorOutputs o;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto axis = static_cast<Eigen::Index>(i);
    o.accel_body_fps2[axis] = channels_[kAccel + i].measure(k.specific_force_fps2[axis], dt_s);
    o.euler_rad[axis] = channels_[kAttitude + i].measure(k.euler_rad[axis], dt_s);
    o.body_rates_rps[axis] = channels_[kRate + i].measure(k.rates_rps[axis], dt_s);
  }
  o.euler_rates_rps = euler_rates(o.euler_rad, o.body_rates_rps);
  o.heading_mag_rad =
      wrap_two_pi(channels_[kHeading].measure(runway_heading_rad_ + k.euler_rad[2], dt_s));

  const double antenna_height = -(k.position_ft + body_to_runway * radar_.antenna_body_ft).z();
  o.radar_altitude_ft = std::max(0.0, channels_[kRadar].measure(antenna_height, dt_s));
  o.radar_altitude_valid = antenna_height >= 0 && antenna_height <= radar_.range_max_ft &&
                           std::abs(k.euler_rad[0]) <= radar_.attitude_limit_rad &&
                           std::abs(k.euler_rad[1]) <= radar_.attitude_limit_rad;
  return o;
}

}  // namespace sharp::aircraft::environment
