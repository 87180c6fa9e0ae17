#include "aircraft/core/engine.hpp"

#include <algorithm>
#include <cmath>

#include "aircraft/units.hpp"

namespace sharp::aircraft {
namespace {

constexpr double kSeaLevelTemperatureR = 518.67;
constexpr int kMaxNewtonIterations = 40;
constexpr double kRelativeTolerance = 1e-12;

double softplus(double z) { return z > 30 ? z : std::log1p(std::exp(z)); }

double disk_area(double diameter_ft) { return kPi * diameter_ft * diameter_ft / 4; }

double torque_lbft(double shaft_hp, double rpm) {
  return rpm > 0 ? shaft_hp * kFtLbPerSecPerHp / (rpm * kRadPerSecPerRpm) : 0;
}

double lag_factor(double dt, double tau) { return tau > 0 ? 1 - std::exp(-dt / tau) : 1; }

}  // namespace

double power_lever_shp(const EngineData& e, double pclp_deg) {
  const double x = std::clamp(pclp_deg, 0.0, e.pclp_max_deg);
  const double w = e.knee_width_deg;
  const double base = softplus(-e.knee_pclp_deg / w);
  const double span = softplus((e.pclp_max_deg - e.knee_pclp_deg) / w) - base;
  return e.shp_flight_idle +
         (e.shp_max - e.shp_flight_idle) * (softplus((x - e.knee_pclp_deg) / w) - base) / span;
}

double power_lapse(const AtmosphereState& air) {
  const double delta = air.pressure_psf / kSeaLevelPressure;
  return delta * std::sqrt(air.temperature_R / kSeaLevelTemperatureR);
}

double propeller_thrust_lb(double shaft_hp, double efficiency, double axial_speed_fps, double density,
                           double disk_area_ft2, double guess_lb) {
  const double power = efficiency * std::max(shaft_hp, 0.0) * kFtLbPerSecPerHp;
  if (power <= 0) return 0;
  const double v = std::max(axial_speed_fps, 0.0);
  const double rho_a = density * disk_area_ft2;
  // Actuator disk: T = 2 rho A (V + w) w and P = T (V + w), so the induced velocity w solves
  // g(w) = w (V + w)^2 - c = 0 with c = P / (2 rho A). g is convex and increasing for w >= 0, so
  // Newton's method converges from any positive start (from below, after one step), monotonically
  // from above. Without a guess, start from the upper bounds c^(1/3) and c / V^2.
  const double c = power / (2 * rho_a);
  double w = guess_lb > 0 ? 0.5 * (std::sqrt(v * v + 2 * guess_lb / rho_a) - v) : 0;
  if (!(w > 0)) {
    w = std::cbrt(c);
    if (v > 0) w = std::min(w, c / (v * v));
  }
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    const double vw = v + w;
    const double step = (w * vw * vw - c) / (vw * (v + 3 * w));
    w -= step;
    if (std::abs(step) <= kRelativeTolerance * w) break;
  }
  return 2 * rho_a * (v + w) * w;
}

double equilibrium_rpm(const EngineData& e, double diameter_ft, double shaft_hp, double axial_speed_fps,
                       double density, bool blade_stop, double guess_rpm) {
  if (!blade_stop) return e.governed_rpm;
  // On the stop: P = cp0 (1 - J/J0) rho n^3 D^5, J = V/(n D), i.e. g(n) = n^3 - a n^2 - c = 0. g is
  // convex and increasing above 2a/3 and the root lies above a, so Newton converges from any start
  // above a; without a guess, from the upper bound a + c^(1/3).
  const double a = std::max(axial_speed_fps, 0.0) / (diameter_ft * e.stop_j0);
  const double d2 = diameter_ft * diameter_ft;
  const double c = std::max(shaft_hp, 0.0) * kFtLbPerSecPerHp / (density * d2 * d2 * diameter_ft * e.stop_cp0);
  double n = guess_rpm / 60 > a ? guess_rpm / 60 : a + std::cbrt(c);
  for (int i = 0; i < kMaxNewtonIterations && c > 0; ++i) {
    const double g = n * n * n - a * n * n - c;
    const double step = g / (3 * n * n - 2 * a * n);
    n -= step;
    if (std::abs(step) <= kRelativeTolerance * n) break;
  }
  return std::min(60 * n, e.governed_rpm);
}

EngineState engine_steady(const EngineData& e, double diameter_ft, const EngineConditions& c) {
  EngineState s;
  s.shaft_hp = power_lever_shp(e, c.pclp_deg) * power_lapse(c.air);
  s.thrust_lb = propeller_thrust_lb(s.shaft_hp, e.prop_efficiency, c.axial_airspeed_fps,
                                    c.air.density_slugft3, disk_area(diameter_ft));
  s.rpm = equilibrium_rpm(e, diameter_ft, s.shaft_hp, c.axial_airspeed_fps, c.air.density_slugft3,
                          c.blade_stop);
  s.torque_lbft = torque_lbft(s.shaft_hp, s.rpm);
  return s;
}

EngineState engine_step(const EngineData& e, double diameter_ft, const EngineState& previous,
                        double demanded_shp, const EngineConditions& c, double dt) {
  EngineState s;
  s.shaft_hp = previous.shaft_hp + (demanded_shp - previous.shaft_hp) * lag_factor(dt, e.lag_s);
  s.thrust_lb = propeller_thrust_lb(s.shaft_hp, e.prop_efficiency, c.axial_airspeed_fps,
                                    c.air.density_slugft3, disk_area(diameter_ft), previous.thrust_lb);
  const double target = equilibrium_rpm(e, diameter_ft, s.shaft_hp, c.axial_airspeed_fps,
                                        c.air.density_slugft3, c.blade_stop, previous.rpm);
  s.rpm = previous.rpm + (target - previous.rpm) * lag_factor(dt, e.rpm_lag_s);
  s.torque_lbft = torque_lbft(s.shaft_hp, s.rpm);
  return s;
}

}  // namespace sharp::aircraft
