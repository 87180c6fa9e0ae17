#include "aircraft/core/controls.hpp"

#include <algorithm>
#include <cmath>

#include "aircraft/units.hpp"

namespace sharp::aircraft {
namespace {

constexpr double kThrottleDetentDeg = 1e-6;

// A first-order servo with a rate limit, its position held within [lo, hi].
double servo_step(const ActuatorData& a, double position, double command, double lo, double hi,
                  double dt) {
  const double target = std::clamp(command, lo, hi);
  const double lagged = (target - position) * (a.lag_s > 0 ? 1 - std::exp(-dt / a.lag_s) : 1);
  const double move = std::clamp(lagged, -a.rate_dps * dt, a.rate_dps * dt);
  return std::clamp(position + move, lo, hi);
}

double spoiler_from_aileron(const SpoilerData& sp, double aileron_deg) {
  return std::clamp((aileron_deg - sp.aileron_dead_band_deg) /
                        (sp.aileron_full_deg - sp.aileron_dead_band_deg),
                    0.0, 1.0);
}

}  // namespace

ControlCommands holding_commands(const ControlState& s) {
  ControlCommands c;
  c.flap_deg = s.flap_deg;
  c.gear_down = s.gear_position >= 0.5;
  return c;
}

Trims limited_trims(const ControlData& c, const Trims& t) {
  Trims l;
  l.deltrim_rad = std::clamp(t.deltrim_rad, -rad(c.elevator.max_deg), -rad(c.elevator.min_deg));
  l.delatt_rad = std::clamp(t.delatt_rad, -c.aileron_trim_limit_rad, c.aileron_trim_limit_rad);
  l.dptrim_rad = std::clamp(t.dptrim_rad, -c.rudder_trim_limit_rad, c.rudder_trim_limit_rad);
  return l;
}

void contr2(const ControlData& c, ControlState& s, const ControlCommands& cmd, double dt) {
  // Each surface's travel is shared by its servo and its trim.
  const double e_trim = deg(s.trims.deltrim_rad), a_trim = deg(s.trims.delatt_rad),
               r_trim = deg(s.trims.dptrim_rad);
  s.elevator_deg = servo_step(c.elevator, s.elevator_deg, cmd.elevator_deg, c.elevator.min_deg + e_trim,
                              c.elevator.max_deg + e_trim, dt);
  s.aileron_deg = servo_step(c.aileron, s.aileron_deg, cmd.aileron_deg, c.aileron.min_deg - a_trim,
                             c.aileron.max_deg - a_trim, dt);
  s.rudder_deg = servo_step(c.rudder, s.rudder_deg, cmd.rudder_deg, c.rudder.min_deg - r_trim,
                            c.rudder.max_deg - r_trim, dt);
}

void contr3(const ControlData& c, ControlState& s, const ControlCommands& cmd, double dt) {
  const double flap_target = std::clamp(cmd.flap_deg, 0.0, c.flap_max_deg);
  s.flap_deg += std::clamp(flap_target - s.flap_deg, -c.flap_rate_dps * dt, c.flap_rate_dps * dt);
  s.flap_in_position = std::abs(s.flap_deg - flap_target) <= c.flap_in_position_deg;

  const double rate = std::clamp(cmd.throttle_rate_dps, -c.throttle_rate_max_dps, c.throttle_rate_max_dps);
  const double previous = s.pclp_deg;
  s.pclp_deg = std::clamp(s.pclp_deg + rate * dt, c.throttle_min_deg, c.throttle_max_deg);
  s.throttle_rate_dps = (s.pclp_deg - previous) / dt;

  s.trims = limited_trims(c, s.trims);

  const double travel = cmd.gear_down ? dt / c.gear_down_time_s : -dt / c.gear_up_time_s;
  s.gear_position = std::clamp(s.gear_position + travel, 0.0, 1.0);
}

SurfacePositions surface_positions(const C8AData& d, const ControlState& s, bool lift_dump) {
  SurfacePositions p;
  const double aileron_deg = s.aileron_deg + deg(s.trims.delatt_rad);
  p.elevator_rad = rad(s.elevator_deg) - s.trims.deltrim_rad;
  p.aileron_rad = rad(aileron_deg);
  p.rudder_rad = rad(s.rudder_deg) + s.trims.dptrim_rad;
  p.spoiler_right = lift_dump ? 1.0 : spoiler_from_aileron(d.spoiler, aileron_deg);
  p.spoiler_left = lift_dump ? 1.0 : spoiler_from_aileron(d.spoiler, -aileron_deg);
  return p;
}

bool throttle_not_min(const ControlData& c, const ControlState& s) {
  return s.pclp_deg > c.throttle_min_deg + kThrottleDetentDeg;
}

bool throttle_not_max(const ControlData& c, const ControlState& s) {
  return s.pclp_deg < c.throttle_max_deg - kThrottleDetentDeg;
}

}  // namespace sharp::aircraft
