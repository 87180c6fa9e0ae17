// The sensor side of UTIL2/INPUT: exact transfer by default, heading, Euler rates, radar altimeter,
// and optional sensor errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "aircraft/environment/frames.hpp"
#include "aircraft/environment/sensors.hpp"
#include "statistics.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::aircraft::Kinematics;
using sharp::random::Seed;

namespace {

Kinematics approach_state() {
  Kinematics k;
  k.position_ft = {-6036, -12, -632};
  k.velocity_fps = {121.6, 0, 12.8};
  k.euler_rad = {2 * kRadPerDeg, -8.26 * kRadPerDeg, 350 * kRadPerDeg};
  k.rates_rps = {0.01, -0.02, 0.03};
  k.specific_force_fps2 = {-4.6, 0.1, -31.9};
  k.true_airspeed_fps = 122.9;
  return k;
}

SensorOutputs measure_once(Sensors& s, const Kinematics& k) {
  return s.measure(k, runway_to_body(k.euler_rad).transpose(), 0.05);
}

}  // namespace

TEST_CASE("without errors the sensors pass the aircraft state through") {
  Sensors s(SensorErrors{}, 45 * kRadPerDeg, Seed{1});
  const Kinematics k = approach_state();
  const SensorOutputs o = measure_once(s, k);
  CHECK(o.accel_body_fps2 == k.specific_force_fps2);
  CHECK(o.euler_rad == k.euler_rad);
  CHECK(o.body_rates_rps == k.rates_rps);
  // IPSIA: magnetic heading = runway heading + yaw, wrapped: 45 + 350 = 35 deg.
  CHECK(o.heading_mag_rad / kRadPerDeg == Approx(35));
  CHECK(o.radar_altitude_ft == Approx(632));
  CHECK(o.radar_altitude_valid);
}

TEST_CASE("Euler angle rates follow the 3-2-1 kinematic equations") {
  Sensors s(SensorErrors{}, 0, Seed{1});
  Kinematics k = approach_state();
  k.euler_rad = {20 * kRadPerDeg, 10 * kRadPerDeg, 0.4};
  k.rates_rps = {0.05, 0.02, -0.04};
  const SensorOutputs o = measure_once(s, k);
  // Check against the rotation itself: d/dt C^T(euler) = C^T [omega x] for body rates omega.
  const double h = 1e-6;
  const Eigen::Matrix3d c0 = runway_to_body(k.euler_rad).transpose();
  const Eigen::Matrix3d c1 = runway_to_body(k.euler_rad + h * o.euler_rates_rps).transpose();
  Eigen::Matrix3d omega_cross;
  omega_cross << 0, -k.rates_rps.z(), k.rates_rps.y(), k.rates_rps.z(), 0, -k.rates_rps.x(),
      -k.rates_rps.y(), k.rates_rps.x(), 0;
  CHECK(((c1 - c0) / h - c0 * omega_cross).norm() < 1e-6);
  // Wings level, no pitch: the Euler rates are the body rates.
  k.euler_rad = {0, 0, 1.0};
  CHECK(measure_once(s, k).euler_rates_rps.isApprox(k.rates_rps));
}

TEST_CASE("the radar altimeter measures its antenna's height, within range and attitude limits") {
  SensorErrors e;
  e.radar.antenna_body_ft = {10, 0, 5};  // 10 ft forward, 5 ft below the CG
  Sensors s(e, 0, Seed{1});
  Kinematics k = approach_state();
  k.euler_rad = {0, 10 * kRadPerDeg, 0};
  // Nose up 10 deg: the antenna is 10 sin 10 - 5 cos 10 = -3.19 ft relative to the CG height.
  CHECK(measure_once(s, k).radar_altitude_ft ==
        Approx(632 + 10 * std::sin(10 * kRadPerDeg) - 5 * std::cos(10 * kRadPerDeg)));
  k.position_ft.z() = -3000;
  CHECK_FALSE(measure_once(s, k).radar_altitude_valid);  // beyond 2,500 ft
  k.position_ft.z() = -300;
  k.euler_rad = {40 * kRadPerDeg, 0, 0};
  CHECK_FALSE(measure_once(s, k).radar_altitude_valid);  // banked beyond 30 deg
}

TEST_CASE("sensor biases, scale factors and noise are applied per channel") {
  SensorErrors e;
  e.accelerometer[2].bias = {0.5, 0};
  e.rate_gyro[1].scale_factor = {0.02, 0};
  e.attitude[1].white_sigma = 0.001;
  e.heading.bias = {-1 * kRadPerDeg, 0};
  e.radar_altimeter.white_sigma = 1.0;
  e.radar_altimeter.scale_factor = {0.0, 0.02};  // 2 % per run
  Sensors s(e, 0, Seed{33});
  const Kinematics k = approach_state();
  std::vector<double> theta_error;
  const SensorOutputs first = measure_once(s, k);
  CHECK(first.accel_body_fps2.z() == Approx(k.specific_force_fps2.z() + 0.5));
  CHECK(first.accel_body_fps2.x() == k.specific_force_fps2.x());
  CHECK(first.body_rates_rps.y() == Approx(1.02 * k.rates_rps.y()));
  CHECK(first.heading_mag_rad / kRadPerDeg == Approx(349));
  for (int i = 0; i < 20000; ++i) theta_error.push_back(measure_once(s, k).euler_rad.y() - k.euler_rad.y());
  CHECK(std::sqrt(sharp::test::variance(theta_error)) == Approx(0.001).epsilon(0.04));
}

TEST_CASE("bad sensor inputs are clear errors") {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  SensorErrors e;
  e.rate_gyro[2].white_sigma = -1;
  CHECK_THROWS_WITH(Sensors(e, 0, Seed{}), Catch::Contains("rate gyro r"));
  e = SensorErrors{};
  e.radar.range_max_ft = 0;
  CHECK_THROWS_WITH(Sensors(e, 0, Seed{}), Catch::Contains("radar altimeter range"));
  e = SensorErrors{};
  e.accelerometer[0].quantum = nan;
  CHECK_THROWS_WITH(Sensors(e, 0, Seed{}), Catch::Contains("accelerometer x quantum"));
  CHECK_THROWS_AS(Sensors(SensorErrors{}, nan, Seed{}), sharp::Error);
}
