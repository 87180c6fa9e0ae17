// The aircraft executive: the LOOP3 / 2 x LOOP2 cycle holds a trim, integrates at second order,
// responds to its controls, lands and rolls out, fills the environment's Kinematics and the
// avionics signals, and is bit-identical for identical inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "aircraft/core/calibrate/targets.hpp"
#include "aircraft/core/integrator.hpp"
#include "aircraft/core/trim.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

using namespace sharp::aircraft;

namespace {

TrimResult approach_trim(const AircraftConfig& config) {
  return trim(AircraftModel(config), calibration::trim_request(calibration::kApproachRow));
}

ControlCommands approach_commands() { return holding_commands(approach_trim(AircraftConfig{}).state.controls); }

// A made-up but deterministic gust sequence.
AirMotion gust(int cycle) {
  AirMotion a;
  const double t = cycle * kCycleSeconds;
  a.gust_body_fps = Eigen::Vector3d(2 * std::sin(0.7 * t), 1.5 * std::sin(1.3 * t), 1.0 * std::cos(0.9 * t));
  a.gust_rates_rps = Eigen::Vector3d(0.002 * std::sin(2.1 * t), 0, 0.001 * std::cos(1.7 * t));
  return a;
}

}  // namespace

TEST_CASE("a trimmed aircraft stays trimmed through the cycles", "[simulation]") {
  const AircraftConfig config;
  const TrimResult t = approach_trim(config);
  Aircraft aircraft(config, t.state);
  const ControlCommands hold = holding_commands(t.state.controls);
  for (int i = 0; i < 400; ++i) aircraft.cycle(hold, {});
  const AvionicsSignals s = aircraft.signals();
  CHECK(aircraft.state().time_s == Approx(20));
  CHECK(s.theta_deg == Approx(t.theta_deg).margin(0.1));
  CHECK(s.alpha_deg == Approx(t.alpha_deg).margin(0.05));
  CHECK(s.equivalent_airspeed_kt == Approx(72.15).margin(0.3));
  CHECK(s.pclp_deg == t.pclp_deg);
  // 20 s down the -6 deg path (the denser air lower down flattens it a little at constant power).
  CHECK(s.height_ft == Approx(600 - 20 * t.true_airspeed_fps * std::sin(rad(6))).margin(5));
  CHECK(std::abs(s.phi_deg) < 0.5);
}

TEST_CASE("Heun's method on the full aircraft converges at second order", "[simulation]") {
  const AircraftConfig config;
  const AircraftModel model(config);
  const TrimResult t = approach_trim(config);
  StateVector x0 = t.state.body.x;
  x0[11] = 0.05;  // pitch rate and sideslip disturbance
  x0[4] = 5;
  const auto run = [&](double h) {
    StateVector x = x0;
    for (int i = 0; i < static_cast<int>(std::lround(4.0 / h)); ++i) {
      x = heun_step(x, h, [&](const StateVector& y) { return model.evaluate(y, t.held, t.air).derivative; });
    }
    return x;
  };
  const StateVector reference = run(0.025 / 32);
  std::vector<double> errors;
  for (const double h : {0.05, 0.025, 0.0125}) errors.push_back((run(h) - reference).norm());
  CHECK(errors[1] < 0.05);  // at the LOOP2 step, over 4 s of a disturbed motion
  CHECK(errors[0] / errors[1] == Approx(4).margin(0.5));
  CHECK(errors[1] / errors[2] == Approx(4).margin(0.5));
}

TEST_CASE("the aircraft answers its controls with the right sense", "[simulation]") {
  const AircraftConfig config;
  const TrimResult t = approach_trim(config);
  Aircraft up(config, t.state), right(config, t.state), power(config, t.state);
  ControlCommands pull = approach_commands(), roll = approach_commands(), throttle = approach_commands();
  pull.elevator_deg = -3;     // trailing edge up
  roll.aileron_deg = 5;       // right wing down
  throttle.throttle_rate_dps = 5;
  for (int i = 0; i < 40; ++i) {
    up.cycle(pull, {});
    right.cycle(roll, {});
    power.cycle(throttle, {});
  }
  CHECK(up.signals().theta_deg > t.theta_deg + 2);
  CHECK(right.signals().phi_deg > 5);
  CHECK(power.signals().pclp_deg == Approx(t.pclp_deg + 10));
  CHECK(power.signals().throttle_rate_dps == Approx(5));
  CHECK(power.state().engines[0].thrust_lb > 2 * t.state.engines[0].thrust_lb);
}

TEST_CASE("runs are bit-identical for identical inputs", "[simulation]") {
  const AircraftConfig config;
  const TrimResult t = approach_trim(config);
  Aircraft a(config, t.state), b(config, t.state);
  ControlCommands cmd = approach_commands();
  for (int i = 0; i < 300; ++i) {
    cmd.elevator_deg = std::sin(0.3 * i);
    cmd.throttle_rate_dps = std::cos(0.1 * i);
    a.cycle(cmd, gust(i));
    b.cycle(cmd, gust(i));
  }
  CHECK(a.state().body.x == b.state().body.x);
  CHECK(a.state().engines[0].thrust_lb == b.state().engines[0].thrust_lb);
  Aircraft c(config, t.state);
  for (int i = 0; i < 300; ++i) c.cycle(cmd, gust(i + 1));  // a different gust history
  CHECK(c.state().body.x != a.state().body.x);
}

TEST_CASE("the approach ends in a touchdown and the gear carries a rollout to rest", "[simulation]") {
  AircraftConfig config;
  config.stop_height_ft = -1e9;  // keep going after touchdown
  const TrimResult t = approach_trim(config);
  AircraftState start = t.state;
  start.body.x[2] = -60;  // 60 ft up on the path
  Aircraft aircraft(config, start);
  ControlCommands cmd = approach_commands();
  bool stopped = false;
  for (int i = 0; i < 1600 && !stopped; ++i) {
    if (aircraft.state().touchdown.occurred) {
      cmd.lift_dump = true;
      cmd.brake = 1;
      cmd.throttle_rate_dps = -15;
    }
    aircraft.cycle(cmd, {});
    stopped = aircraft.state().touchdown.occurred && aircraft.signals().true_airspeed_kt < 1;
  }
  const TouchdownRecord& td = aircraft.state().touchdown;
  REQUIRE(td.occurred);
  // Unflared: the nose wheel touches first and pitches the aircraft onto its mains, and the ground
  // effect has already cut the 12.8 ft/s sink rate of the glide.
  CHECK(td.sink_rate_fps > 2);
  CHECK(td.sink_rate_fps < 12.8);
  CHECK(td.x_ft == Approx(52.0 / std::tan(rad(6))).margin(150));
  CHECK(stopped);
  const AvionicsSignals s = aircraft.signals();
  CHECK(s.height_ft == Approx(main_gear_contact_height_ft(config.data.gear)).margin(1));
  CHECK(s.touchdown);
  CHECK(std::abs(s.phi_deg) < 1);
  CHECK(aircraft.evaluation().gear.normal_lb[1] > 5000);  // the mains carry the weight
}

namespace {

// The approach trim put `height_ft` above the runway (CG) at the pitch attitude `theta_deg`, sinking
// along the trim's flight path, flown on its trim controls until the main wheels touch.
Aircraft descend_at_attitude(double theta_deg, double height_ft) {
  AircraftConfig config;
  config.stop_height_ft = -1e9;  // the gear, not the stop height, ends the descent
  const TrimResult t = approach_trim(config);
  AircraftState start = t.state;
  const Eigen::Vector3d inertial = start.body.attitude() * Eigen::Vector3d(start.body.velocity());
  start.body.set_attitude(quaternion_from_euler(0, rad(theta_deg), start.body.euler()[2]));
  start.body.velocity() = start.body.attitude().inverse() * inertial;
  start.body.rates().setZero();
  start.body.x[2] = -height_ft;
  Aircraft aircraft(config, start);
  const ControlCommands hold = holding_commands(t.state.controls);
  for (int i = 0; i < 400 && !aircraft.state().touchdown.occurred; ++i) aircraft.cycle(hold, {});
  return aircraft;
}

}  // namespace

TEST_CASE("nose low, the nose wheel's first contact comes before the mains' touchdown", "[simulation][contact]") {
  const Aircraft aircraft = descend_at_attitude(-6, 14);
  const TouchdownRecord& td = aircraft.state().touchdown;
  const FirstContactRecord& first = aircraft.state().first_contact;
  REQUIRE(td.occurred);
  REQUIRE(first.occurred);
  CHECK(first.nose_first);
  INFO("first contact " << first.time_s << " s, x " << first.x_ft << " ft, sink " << first.sink_rate_fps
                        << " ft/s, theta " << deg(first.theta_rad) << " deg; touchdown " << td.time_s << " s, x "
                        << td.x_ft << " ft, sink " << td.sink_rate_fps << " ft/s, theta " << deg(td.theta_rad));
  // 25.4 ft ahead of the CG at -6 deg, the nose wheel is 2.7 ft below the mains: it meets the runway
  // while the CG is still above the mains' contact height, and its strut pitches the nose up.
  CHECK(first.time_s < td.time_s);
  CHECK(first.x_ft < td.x_ft);
  CHECK(deg(first.theta_rad) == Approx(-6).margin(1));
  CHECK(td.theta_rad > first.theta_rad);
  CHECK(first.sink_rate_fps > 3);
  CHECK(first.airspeed_fps == Approx(td.airspeed_fps).margin(10));
  CHECK(std::abs(first.y_ft) < 1);
  CHECK(std::abs(first.phi_rad) < rad(0.5));
}

TEST_CASE("nose high, the mains' touchdown is the first contact", "[simulation][contact]") {
  // Close above the runway: away from its trim attitude, the nose pitches down within a second.
  const Aircraft aircraft = descend_at_attitude(4, 9);
  const TouchdownRecord& td = aircraft.state().touchdown;
  const FirstContactRecord& first = aircraft.state().first_contact;
  REQUIRE(td.occurred);
  REQUIRE(first.occurred);
  CHECK_FALSE(first.nose_first);
  // The same LOOP2 step: the same record.
  CHECK(first.time_s == td.time_s);
  CHECK(first.x_ft == td.x_ft);
  CHECK(first.y_ft == td.y_ft);
  CHECK(first.sink_rate_fps == td.sink_rate_fps);
  CHECK(first.airspeed_fps == td.airspeed_fps);
  CHECK(first.theta_rad == td.theta_rad);
  CHECK(first.phi_rad == td.phi_rad);
  CHECK(deg(td.theta_rad) == Approx(4).margin(1));
  CHECK(td.sink_rate_fps > 3);
  // 9 ft up, the mains 8.15 ft below the CG at +4 deg: 0.85 ft of sink at the path's 12.7 ft/s.
  CHECK(td.time_s == Approx(0.85 / 12.7).margin(kLoop2Seconds));
}

TEST_CASE("the stop height ends an operate run (IZ)", "[simulation]") {
  AircraftConfig config;
  config.stop_height_ft = 500;
  const TrimResult t = approach_trim(config);
  Aircraft aircraft(config, t.state);
  int cycles = 0;
  const ControlCommands hold = holding_commands(t.state.controls);
  while (!aircraft.stop_height_reached() && cycles < 1000) {
    aircraft.cycle(hold, {});
    ++cycles;
  }
  CHECK(aircraft.signals().height_ft <= 500);
  CHECK(cycles == Approx(100 / (t.true_airspeed_fps * std::sin(rad(6))) / kCycleSeconds).margin(3));
  AircraftConfig defaults;
  CHECK(AircraftModel(defaults).stop_height_ft() == main_gear_contact_height_ft(defaults.data.gear));
}

TEST_CASE("Kinematics and the avionics signals describe the state", "[simulation]") {
  AircraftConfig config;
  config.runway_heading_deg = 310;
  config.runway_elevation_ft = 100;
  config.altimeter_bias_ft = 20;
  const TrimResult t = approach_trim(config);
  Aircraft aircraft(config, t.state);
  aircraft.cycle(approach_commands(), {});
  const Kinematics k = aircraft.kinematics();
  const AvionicsSignals s = aircraft.signals();
  CHECK(k.time_s == Approx(0.05));
  CHECK(k.height_ft() == Approx(s.height_ft));
  CHECK(k.velocity_fps.x() == Approx(t.true_airspeed_fps * std::cos(rad(6))).margin(0.5));
  CHECK(k.velocity_fps.z() == Approx(t.true_airspeed_fps * std::sin(rad(6))).margin(0.5));
  CHECK(k.true_airspeed_fps == Approx(t.true_airspeed_fps).margin(0.1));
  // In steady flight the accelerometers sense the reaction to gravity.
  CHECK(k.specific_force_fps2.z() == Approx(-kGravityFps2 * std::cos(rad(t.theta_deg))).margin(0.1));
  CHECK(k.specific_force_fps2.x() == Approx(kGravityFps2 * std::sin(rad(t.theta_deg))).margin(0.1));
  CHECK(s.body_acceleration_fps2 == k.specific_force_fps2);
  CHECK(s.heading_deg == Approx(std::fmod(310 + s.psi_deg + 360, 360)));
  CHECK(s.runway_altitude_ft == 100);
  CHECK(s.baro_altitude_ft == Approx(s.height_ft + 100 + 20).margin(0.01));
  CHECK(s.throttle_not_min);
  CHECK(s.throttle_not_max);
  CHECK(s.flap_deg == 40);
  CHECK(s.flap_in_position);
  CHECK(s.theta_dot_rps == Approx(k.rates_rps.y()).margin(1e-3));
  CHECK(s.calibrated_airspeed_kt == Approx(s.equivalent_airspeed_kt).margin(0.2));
  // INPUT's inertial pickups, in runway axes: the -6 degree path's sink and its horizontal speed.
  CHECK(s.climb_rate_fps == Approx(-t.true_airspeed_fps * std::sin(rad(6))).margin(0.5));
  CHECK(s.ground_speed_fps == Approx(t.true_airspeed_fps * std::cos(rad(6))).margin(0.5));
  CHECK(s.mach == Approx(s.true_airspeed_kt * kFpsPerKt / standard_atmosphere(s.height_ft + 100).speed_of_sound_fps));
  // A sudden 10 ft/s headwind: more airspeed, more lift (a load-factor rise), same inertial speed.
  Aircraft gusted(config, t.state);
  AirMotion headwind;
  headwind.wind_fps = Eigen::Vector3d(-10, 0, 0);
  gusted.cycle(approach_commands(), headwind);
  CHECK(gusted.kinematics().true_airspeed_fps == Approx(k.true_airspeed_fps + 10).margin(0.5));
  CHECK(gusted.kinematics().specific_force_fps2.z() < k.specific_force_fps2.z() - 3);
}

TEST_CASE("holding commands keep a clean trim clean and an approach trim configured", "[simulation]") {
  const ControlCommands approach = approach_commands();
  CHECK(approach.flap_deg == 40);
  CHECK(approach.gear_down);
  CHECK(approach.throttle_rate_dps == 0);
  TrimRequest r;
  r.veq_kt = 137.1;
  r.height_ft = 1500;
  r.flaps_deg = 0;
  const AircraftConfig config;
  const TrimResult clean = trim(AircraftModel(config), r);
  const ControlCommands hold = holding_commands(clean.state.controls);
  CHECK_FALSE(hold.gear_down);
  Aircraft aircraft(config, clean.state);
  for (int i = 0; i < 200; ++i) aircraft.cycle(hold, {});
  CHECK(aircraft.state().controls.gear_position == 0);
  CHECK(aircraft.state().controls.flap_deg == 0);
  CHECK(aircraft.signals().equivalent_airspeed_kt == Approx(137.1).margin(0.3));
}

TEST_CASE("a bad configuration or a non-finite state is refused", "[simulation]") {
  AircraftConfig config;
  config.cg_shift_mac = 0.5;
  CHECK_THROWS_WITH(AircraftModel(config), Catch::Contains("CG shift"));
  config = {};
  config.delta_temperature_K = std::nan("");
  CHECK_THROWS_AS(AircraftModel(config), sharp::Error);
  config = {};
  config.data.mass.ixx = -1;
  CHECK_THROWS_AS(AircraftModel(config), sharp::Error);
  AircraftState s = approach_trim(AircraftConfig{}).state;
  s.body.x[3] = std::nan("");
  CHECK_THROWS_WITH(Aircraft(AircraftConfig{}, s), Catch::Contains("not finite"));
}
