#include "aircraft/core/aerodynamics.hpp"

#include <algorithm>
#include <cmath>

#include "aircraft/units.hpp"

namespace sharp::aircraft {
namespace {

constexpr double kPostStallFloor = 0.6;

// Dynamic-pressure rise over the wing behind one propeller: far-wake ratio 1 + T/(q A) (actuator
// disk), developed to a fraction of its far-wake velocity rise at the wing.
double slipstream_pressure_rise(double thrust_over_q_disk, double development) {
  const double far_wake = std::sqrt(1 + std::max(thrust_over_q_disk, 0.0));
  const double velocity_ratio = 1 + development * (far_wake - 1);
  return velocity_ratio * velocity_ratio - 1;
}

}  // namespace

double rounded_lift(double x, double knee) {
  const double ax = std::abs(x);
  const double peak = 2 - knee;
  const double curvature = 1 / (4 * (1 - knee));
  double y;
  if (ax <= knee) {
    y = ax;
  } else if (ax <= peak) {
    y = 1 - curvature * (peak - ax) * (peak - ax);
  } else {
    y = std::max(kPostStallFloor, 1 - curvature * (ax - peak) * (ax - peak));
  }
  return std::copysign(y, x);
}

double rounded_lift_slope(double x, double knee) {
  const double ax = std::abs(x);
  const double peak = 2 - knee;
  const double curvature = 1 / (4 * (1 - knee));
  if (ax <= knee) return 1;
  if (ax <= peak) return 2 * curvature * (peak - ax);
  return 1 - curvature * (ax - peak) * (ax - peak) > kPostStallFloor ? -2 * curvature * (ax - peak) : 0;
}

double ground_effect_factor(double height_over_span) {
  const double x = 16 * std::max(height_over_span, 0.0);
  return x * x / (1 + x * x);
}

AeroSlow aero3(const C8AData& d, double flap_deg, double gear_position,
               const std::array<double, 2>& thrust_lb) {
  const double lift_shape = flap_lift_shape(flap_deg);
  AeroSlow s;
  s.flap_deg = flap_deg;
  s.alpha0 = blend_lift(d.lift.alpha_zero_lift_rad, flap_deg);
  s.lift_slope = blend_lift(d.lift.lift_slope, flap_deg);
  s.cl_max = blend_lift(d.lift.cl_max, flap_deg);
  s.inverse_cl_max = 1 / s.cl_max;
  s.inverse_tail_cl_max = 1 / d.pitch.tail_cl_max;
  s.cd0 = blend_drag(d.drag.cd0, flap_deg);
  s.induced_factor = blend_lift(d.drag.induced_factor, flap_deg);
  s.gear_cd = d.drag.gear_cd * std::clamp(gear_position, 0.0, 1.0);
  // Turning grows with flap deflection; its momentum loss (1 - cos) with the square of it.
  s.turning_lift = d.power.turning_lift_40 * lift_shape;
  s.turning_drag = d.power.turning_drag_40 * lift_shape * lift_shape;
  s.cm_ac = blend_lift(d.pitch.cm_ac, flap_deg);
  s.aero_centre = blend_lift(d.pitch.aero_centre_mac, flap_deg);
  s.tail_setting = blend_lift(d.pitch.tail_setting_rad, flap_deg);
  s.cy_beta = blend_lift(d.lateral.cy_beta, flap_deg);
  s.cl_beta = blend_lift(d.lateral.cl_beta, flap_deg);
  s.cn_beta = blend_lift(d.lateral.cn_beta, flap_deg);
  s.cn_r = blend_lift(d.lateral.cn_r, flap_deg);
  s.cn_da = blend_lift(d.lateral.cn_da, flap_deg);
  s.spoiler_lift = d.spoiler.lift_full * (1 + lift_shape);
  s.thrust_lb = thrust_lb;
  return s;
}

AeroResult aero2(const C8AData& d, const AeroSlow& s, const SurfacePositions& u, const AeroInput& in) {
  AeroResult r;
  const double v = in.air_velocity_body.norm();
  if (!(v >= kMinimumAirspeedFps)) return r;
  const GeometryData& g = d.geometry;
  const Eigen::Vector3d& va = in.air_velocity_body;
  const double alpha = std::atan2(va.z(), va.x());
  const double beta = std::asin(std::clamp(va.y() / v, -1.0, 1.0));
  // Reciprocals once: the evaluation is bound by division latency.
  const double inv_v = 1 / v;
  const double qbar = 0.5 * in.density * v * v;
  const double qs = qbar * g.wing_area_ft2;
  const double inv_qs = 1 / qs;
  const double v_xz = std::sqrt(va.x() * va.x() + va.z() * va.z());
  const double inv_v_xz = v_xz > 0 ? 1 / v_xz : 0;
  const double ca = v_xz > 0 ? va.x() * inv_v_xz : 1, sa = va.z() * inv_v_xz;
  const double p_hat = in.air_rates.x() * g.span_ft * 0.5 * inv_v;
  const double q_hat = in.air_rates.y() * g.chord_ft * 0.5 * inv_v;
  const double r_hat = in.air_rates.z() * g.span_ft * 0.5 * inv_v;
  const double h_cg = d.mass.cg_mac + in.cg_shift_mac;
  const double tail_arm = g.tail_arm_ft + in.cg_shift_mac * g.chord_ft;

  // Ground effect on the wing (its reference height above the runway).
  const double ge = ground_effect_factor((in.height_ft - g.wing_z_ft) / g.span_ft);

  // Wing-body lift, power-off.
  const double x_stall = s.lift_slope * (alpha - s.alpha0) * s.inverse_cl_max;
  const double cl_wb = s.cl_max * rounded_lift(x_stall, d.lift.stall_knee) *
                       (1 + d.lift.ground_lift_gain * (1 - ge));

  // Power effects, per side: slipstream over the immersed wing and flap turning of the slipstream.
  const double disk_area = kPi * g.prop_diameter_ft * g.prop_diameter_ft / 4;
  std::array<double, 2> d_lift{}, d_drag{};
  double thrust_coefficient = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const double tc = s.thrust_lb[i] * inv_qs;
    const double rise = slipstream_pressure_rise(s.thrust_lb[i] * inv_qs * g.wing_area_ft2 / disk_area,
                                                 d.power.development);
    const double immersed = 0.5 * d.power.immersed_area_fraction;
    d_lift[i] = immersed * d.power.height_factor * cl_wb * rise + s.turning_lift * tc;
    d_drag[i] = immersed * s.cd0 * rise + s.turning_drag * tc;
    thrust_coefficient += tc;
  }
  const double spoilers = u.spoiler_left + u.spoiler_right;
  const double power_lift = d_lift[0] + d_lift[1];
  const double cl_w = cl_wb + power_lift - 0.5 * s.spoiler_lift * spoilers;
  const double stall_excess = std::max(std::abs(x_stall) - d.lift.stall_knee, 0.0);
  const double cd_w = s.cd0 + s.gear_cd + s.induced_factor * ge * cl_w * cl_w + d_drag[0] + d_drag[1] +
                      d.drag.stall_cd * stall_excess * stall_excess + d.drag.sideslip_cd * beta * beta +
                      0.5 * d.spoiler.drag_full * spoilers;

  // Horizontal tail: its own angle of attack, lift limit and induced drag.
  const double tail_ratio = g.tail_area_ft2 / g.wing_area_ft2 * g.tail_efficiency;
  const double tail_volume = g.tail_area_ft2 * tail_arm / (g.wing_area_ft2 * g.chord_ft);
  const double downwash = g.downwash_per_cl * ge * cl_w;
  const double alpha_tail = alpha + s.tail_setting - downwash + g.elevator_effectiveness * u.elevator_rad +
                            in.air_rates.y() * tail_arm * inv_v;
  const double tail_x = g.tail_lift_slope * alpha_tail * s.inverse_tail_cl_max;
  const double cl_t = d.pitch.tail_cl_max * rounded_lift(tail_x, d.pitch.tail_knee);
  const double tail_slope = g.tail_lift_slope * rounded_lift_slope(tail_x, d.pitch.tail_knee);

  const double cl = cl_w + tail_ratio * cl_t;
  const double cd = cd_w + tail_ratio * d.pitch.tail_induced_factor * cl_t * cl_t;

  // Pitching moment about the CG: wing-body lift at its aerodynamic centre, power lift at its own
  // centre, wing forces acting above the CG, the tail, wing-body damping.
  const double cn_wb = cl_wb * ca + cd_w * sa;
  const double ca_w = cd_w * ca - cl_w * sa;
  const double cm = s.cm_ac + (h_cg - s.aero_centre) * cn_wb +
                    (h_cg - d.pitch.power_lift_centre_mac) * power_lift * ca -
                    g.wing_z_ft / g.chord_ft * ca_w - tail_volume * g.tail_efficiency * cl_t +
                    d.pitch.cmq_wing_body * q_hat;
  // Lagged downwash: the tail sees the downwash of l_t / V ago.
  const double dq_dadot = -tail_volume * g.tail_efficiency * tail_slope * g.downwash_per_cl * ge *
                          s.lift_slope * tail_arm * inv_v;

  // Lateral-directional, body axes.
  const double lateral_arm = g.engine_y_ft / g.span_ft;
  const double cy = s.cy_beta * beta + d.lateral.cy_dr * u.rudder_rad + d.lateral.cy_p * p_hat +
                    d.lateral.cy_r * r_hat;
  const double c_roll = s.cl_beta * beta + d.lateral.cl_p * p_hat +
                        (d.lateral.cl_r_base + d.lateral.cl_r_per_cl * cl_w) * r_hat +
                        d.lateral.cl_da * u.aileron_rad + d.lateral.cl_dr * u.rudder_rad +
                        d.spoiler.roll_full * (u.spoiler_right - u.spoiler_left) -
                        lateral_arm * (d_lift[1] - d_lift[0]);
  const double c_yaw = s.cn_beta * beta + d.lateral.cn_p_per_cl * cl_w * p_hat + s.cn_r * r_hat +
                       s.cn_da * u.aileron_rad + d.lateral.cn_dr * u.rudder_rad +
                       d.spoiler.yaw_full * (u.spoiler_right - u.spoiler_left) +
                       lateral_arm * (d_drag[1] - d_drag[0]);

  const double cx = -cd * ca + cl * sa;
  const double cz = -cd * sa - cl * ca;
  r.force_body = qs * Eigen::Vector3d(cx, cy, cz);
  r.moment_body = qs * Eigen::Vector3d(g.span_ft * c_roll, g.chord_ft * cm, g.span_ft * c_yaw);
  r.pitch_moment_per_alpha_dot = qs * g.chord_ft * dq_dadot;
  r.alpha = alpha;
  r.beta = beta;
  r.airspeed = v;
  r.dynamic_pressure = qbar;
  r.coefficients = {.lift = cl, .drag = cd, .side = cy, .axial = cx, .normal = cz, .roll = c_roll, .pitch = cm,
                    .yaw = c_yaw, .wing_lift = cl_w, .power_lift = power_lift, .tail_lift = cl_t,
                    .thrust = thrust_coefficient};
  return r;
}

}  // namespace sharp::aircraft
