// CONTR2 / CONTR3: servos, flap drive and its IFLAP flag, the throttle servo that integrates a rate
// command, the throttle-limit discretes, trims and their limits, gear extension.
#include <catch2/catch.hpp>

#include "aircraft/core/controls.hpp"
#include "aircraft/units.hpp"

using namespace sharp::aircraft;

namespace {
const ControlData& c() { return c8a_data().controls; }
}  // namespace

TEST_CASE("surface servos follow with a lag, a rate limit and their travel limits", "[controls]") {
  ControlState s;
  ControlCommands cmd;
  cmd.elevator_deg = 1.0;
  contr2(c(), s, cmd, 0.025);
  CHECK(s.elevator_deg == Approx(1 - std::exp(-0.025 / c().elevator.lag_s)));
  s = {};
  cmd.elevator_deg = -40;  // a large step: rate limited, then held at the travel limit
  contr2(c(), s, cmd, 0.025);
  CHECK(s.elevator_deg == Approx(-c().elevator.rate_dps * 0.025));
  for (int i = 0; i < 200; ++i) contr2(c(), s, cmd, 0.025);
  CHECK(s.elevator_deg == Approx(c().elevator.min_deg));  // the lag approaches the limit
  CHECK(s.elevator_deg >= c().elevator.min_deg);
  cmd.rudder_deg = 90;
  cmd.aileron_deg = -90;
  for (int i = 0; i < 200; ++i) contr2(c(), s, cmd, 0.025);
  CHECK(s.rudder_deg == Approx(c().rudder.max_deg));
  CHECK(s.rudder_deg <= c().rudder.max_deg);
  CHECK(s.aileron_deg == Approx(c().aileron.min_deg));
}

TEST_CASE("the elevator's travel is shared by the servo and the trim", "[controls]") {
  ControlState s;
  s.trims.deltrim_rad = rad(5);  // 5 deg nose up, trailing edge up
  ControlCommands cmd;
  cmd.elevator_deg = -40;
  for (int i = 0; i < 200; ++i) contr2(c(), s, cmd, 0.025);
  const SurfacePositions p = surface_positions(c8a_data(), s, false);
  CHECK(deg(p.elevator_rad) == Approx(c().elevator.min_deg));
  CHECK(s.elevator_deg == Approx(c().elevator.min_deg + 5));
  s.trims.deltrim_rad = 1.0;  // beyond the elevator: CONTR3 limits it
  contr3(c(), s, cmd, 0.05);
  CHECK(s.trims.deltrim_rad == Approx(rad(-c().elevator.min_deg)));
  s.trims.delatt_rad = 0.5;
  s.trims.dptrim_rad = -0.5;
  contr3(c(), s, cmd, 0.05);
  CHECK(s.trims.delatt_rad == c().aileron_trim_limit_rad);
  CHECK(s.trims.dptrim_rad == -c().rudder_trim_limit_rad);
}

TEST_CASE("the flaps run at their rate and raise IFLAP on reaching the command", "[controls]") {
  ControlState s;
  s.flap_deg = 0;
  ControlCommands cmd;
  cmd.flap_deg = 40;
  contr3(c(), s, cmd, 0.05);
  CHECK(s.flap_deg == Approx(c().flap_rate_dps * 0.05));
  CHECK_FALSE(s.flap_in_position);
  for (int i = 0; i < 400; ++i) contr3(c(), s, cmd, 0.05);
  CHECK(s.flap_deg == 40);
  CHECK(s.flap_in_position);
  cmd.flap_deg = 55;  // beyond the travel: the drive stops at 40
  contr3(c(), s, cmd, 0.05);
  CHECK(s.flap_deg == 40);
  CHECK(s.flap_in_position);
}

TEST_CASE("the throttle servo integrates the rate command between its stops", "[controls]") {
  ControlState s;
  s.pclp_deg = 21.7;
  ControlCommands cmd;
  cmd.throttle_rate_dps = 2;
  for (int i = 0; i < 20; ++i) contr3(c(), s, cmd, 0.05);
  CHECK(s.pclp_deg == Approx(23.7));
  CHECK(s.throttle_rate_dps == Approx(2));
  cmd.throttle_rate_dps = 1000;  // rate limited
  contr3(c(), s, cmd, 0.05);
  CHECK(s.throttle_rate_dps == Approx(c().throttle_rate_max_dps));
  CHECK(throttle_not_min(c(), s));
  CHECK(throttle_not_max(c(), s));
  for (int i = 0; i < 200; ++i) contr3(c(), s, cmd, 0.05);
  CHECK(s.pclp_deg == c().throttle_max_deg);
  CHECK(s.throttle_rate_dps == 0);  // on the stop the servo does not move
  CHECK_FALSE(throttle_not_max(c(), s));
  cmd.throttle_rate_dps = -1000;
  for (int i = 0; i < 200; ++i) contr3(c(), s, cmd, 0.05);
  CHECK_FALSE(throttle_not_min(c(), s));
  CHECK(throttle_not_max(c(), s));
}

TEST_CASE("spoilers follow the aileron beyond its dead band, or all deploy for lift dump", "[controls]") {
  ControlState s;
  s.aileron_deg = 1;
  SurfacePositions p = surface_positions(c8a_data(), s, false);
  CHECK(p.spoiler_left == 0);
  CHECK(p.spoiler_right == 0);
  s.aileron_deg = 17;
  p = surface_positions(c8a_data(), s, false);
  CHECK(p.spoiler_right == 1);  // right wing down: right spoiler up
  CHECK(p.spoiler_left == 0);
  p = surface_positions(c8a_data(), s, true);
  CHECK(p.spoiler_left == 1);
}

TEST_CASE("the gear runs up and down in its transit times", "[controls]") {
  ControlState s;
  ControlCommands cmd;
  cmd.gear_down = false;
  for (int i = 0; i < 80; ++i) contr3(c(), s, cmd, 0.05);
  CHECK(s.gear_position == Approx(1 - 4 / c().gear_up_time_s));
  for (int i = 0; i < 200; ++i) contr3(c(), s, cmd, 0.05);
  CHECK(s.gear_position == 0);
}
