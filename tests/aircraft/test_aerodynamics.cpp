// The aerodynamic model's structure: signs and sizes of its derivatives, power effects, ground
// effect, spoilers and the rounded stall, evaluated on the calibrated data set.
#include <catch2/catch.hpp>

#include <cmath>

#include "aircraft/core/aerodynamics.hpp"
#include "aircraft/units.hpp"

using namespace sharp::aircraft;

namespace {

struct Flight {
  double flaps_deg = 40, thrust_lb = 820, alpha_deg = -2.26, beta_deg = 0, v_fps = 122.9;
  double height_ft = 600;
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  SurfacePositions surfaces;
};

AeroResult evaluate(const Flight& f) {
  const C8AData& d = c8a_data();
  const AeroSlow slow = aero3(d, f.flaps_deg, 1, {f.thrust_lb, f.thrust_lb});
  AeroInput in;
  const double a = rad(f.alpha_deg), b = rad(f.beta_deg);
  in.air_velocity_body = f.v_fps * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  in.air_rates = f.rates;
  in.density = 0.002328;
  in.height_ft = f.height_ft;
  return aero2(d, slow, f.surfaces, in);
}

// d(coefficient)/d(variable) by central difference.
template <class Set, class Get>
double derivative(Flight f, Set set, Get get, double step) {
  Flight up = f, down = f;
  set(up, step);
  set(down, -step);
  return (get(evaluate(up).coefficients) - get(evaluate(down).coefficients)) / (2 * step);
}

const auto cl = [](const AeroCoefficients& c) { return c.lift; };
const auto cd = [](const AeroCoefficients& c) { return c.drag; };
const auto cm = [](const AeroCoefficients& c) { return c.pitch; };
const auto cy = [](const AeroCoefficients& c) { return c.side; };
const auto c_roll = [](const AeroCoefficients& c) { return c.roll; };
const auto c_yaw = [](const AeroCoefficients& c) { return c.yaw; };

}  // namespace

TEST_CASE("the rounded lift curve is continuous, peaks at 2 - knee and is odd", "[aero]") {
  const double knee = 0.8;
  for (const double x : {0.3, 0.8, 1.0, 1.2, 1.5}) {
    CHECK(rounded_lift(x + 1e-9, knee) == Approx(rounded_lift(x - 1e-9, knee)).margin(1e-8));
    CHECK(rounded_lift(-x, knee) == -rounded_lift(x, knee));
    const double numeric = (rounded_lift(x + 1e-6, knee) - rounded_lift(x - 1e-6, knee)) / 2e-6;
    CHECK(rounded_lift_slope(x, knee) == Approx(numeric).margin(1e-5));
  }
  CHECK(rounded_lift(0.5, knee) == 0.5);
  CHECK(rounded_lift(1.2, knee) == Approx(1.0));
  CHECK(rounded_lift_slope(1.2, knee) == Approx(0).margin(1e-12));
  CHECK(rounded_lift(1.3, knee) < 1.0);
  CHECK(rounded_lift(5, knee) == Approx(0.6));  // post-stall floor
}

TEST_CASE("longitudinal derivatives have a statically stable, conventional sign pattern", "[aero]") {
  for (const double flaps : {0.0, 40.0}) {
    Flight f;
    f.flaps_deg = flaps;
    f.alpha_deg = flaps > 0 ? -2.26 : 2.2;
    f.v_fps = flaps > 0 ? 122.9 : 236.6;
    const auto alpha = [](Flight& x, double s) { x.alpha_deg += s; };
    const double cl_alpha = derivative(f, alpha, cl, 0.1) * kDegPerRad;
    const double cm_alpha = derivative(f, alpha, cm, 0.1) * kDegPerRad;
    CHECK(cl_alpha > 4.0);
    CHECK(cl_alpha < 7.0);
    CHECK(cm_alpha < -0.5);  // statically stable
    CHECK(-cm_alpha / cl_alpha > 0.05);  // a static margin of some percent of the MAC
    const auto elevator = [](Flight& x, double s) { x.surfaces.elevator_rad += s; };
    CHECK(derivative(f, elevator, cm, 1e-3) < -1.0);  // trailing edge down: nose down
    CHECK(derivative(f, elevator, cl, 1e-3) > 0.1);
    const auto pitch_rate = [&](Flight& x, double s) { x.rates.y() += s * 2 * x.v_fps / c8a_data().geometry.chord_ft; };
    CHECK(derivative(f, pitch_rate, cm, 1e-3) < -15);  // Cm_q
    CHECK(derivative(f, pitch_rate, cm, 1e-3) > -50);
  }
}

TEST_CASE("lateral-directional derivatives have their conventional signs", "[aero]") {
  for (const double flaps : {0.0, 40.0}) {
    Flight f;
    f.flaps_deg = flaps;
    const auto beta = [](Flight& x, double s) { x.beta_deg += s; };
    CHECK(derivative(f, beta, cy, 0.1) < 0);
    CHECK(derivative(f, beta, c_roll, 0.1) < 0);  // dihedral effect
    CHECK(derivative(f, beta, c_yaw, 0.1) > 0);   // weathercock stability
    const auto roll_rate = [](Flight& x, double s) { x.rates.x() += s; };
    const auto yaw_rate = [](Flight& x, double s) { x.rates.z() += s; };
    CHECK(derivative(f, roll_rate, c_roll, 1e-3) < 0);  // roll damping
    CHECK(derivative(f, yaw_rate, c_yaw, 1e-3) < 0);    // yaw damping
    CHECK(derivative(f, yaw_rate, c_roll, 1e-3) > 0);
    const auto aileron = [](Flight& x, double s) { x.surfaces.aileron_rad += s; };
    const auto rudder = [](Flight& x, double s) { x.surfaces.rudder_rad += s; };
    CHECK(derivative(f, aileron, c_roll, 1e-3) > 0.1);  // + right wing down
    CHECK(derivative(f, aileron, c_yaw, 1e-3) < 0);     // adverse yaw
    CHECK(derivative(f, rudder, c_yaw, 1e-3) < 0);      // + trailing edge left: nose left
    CHECK(derivative(f, rudder, cy, 1e-3) > 0);
  }
  Flight symmetric;
  const AeroCoefficients c = evaluate(symmetric).coefficients;
  CHECK(c.side == 0);
  CHECK(c.roll == 0);
  CHECK(c.yaw == 0);
}

TEST_CASE("power raises lift and drag on the flapped wing, far more than on the clean one", "[aero]") {
  const auto thrust = [](Flight& x, double s) { x.thrust_lb += s; };
  Flight approach;
  const double qs = 0.5 * 0.002328 * 122.9 * 122.9 * c8a_data().geometry.wing_area_ft2;
  const double dcl_dtc = derivative(approach, thrust, cl, 10) * qs / 2;  // per unit of CT = 2T/(qS)
  const double dcd_dtc = derivative(approach, thrust, cd, 10) * qs / 2;
  CHECK(dcl_dtc > 0.5);  // deflected-slipstream lift
  CHECK(dcd_dtc > 0.2);
  Flight clean = approach;
  clean.flaps_deg = 0;
  clean.alpha_deg = 2.2;
  CHECK(derivative(clean, thrust, cl, 10) * qs / 2 < 0.3 * dcl_dtc);
  // One engine idle: the blown wing's lift is asymmetric and rolls the aircraft.
  const C8AData& d = c8a_data();
  AeroInput in;
  in.air_velocity_body = Eigen::Vector3d(122.8, 0, -4.85);
  in.density = 0.002328;
  const AeroResult left_out = aero2(d, aero3(d, 40, 1, {0, 3000}), {}, in);
  CHECK(left_out.coefficients.roll < -0.01);  // more lift on the right wing: roll left
  CHECK(left_out.coefficients.yaw > 0);       // more drag on the right: nose right
}

TEST_CASE("ground effect adds lift and removes induced drag near the runway", "[aero]") {
  Flight high, low;
  low.height_ft = 10;
  const AeroCoefficients h = evaluate(high).coefficients, l = evaluate(low).coefficients;
  CHECK(l.lift > h.lift);
  CHECK(l.lift < 1.1 * h.lift);
  CHECK(l.drag < h.drag);
  CHECK(ground_effect_factor(0) == 0);
  CHECK(ground_effect_factor(1) > 0.99);
}

TEST_CASE("spoilers dump lift and add drag, and deployed on one side they roll", "[aero]") {
  Flight f;
  const AeroCoefficients clean = evaluate(f).coefficients;
  f.surfaces.spoiler_left = f.surfaces.spoiler_right = 1;
  const AeroCoefficients dumped = evaluate(f).coefficients;
  CHECK(clean.lift - dumped.lift > 0.4);
  CHECK(dumped.drag > clean.drag);
  f.surfaces.spoiler_left = 0;
  CHECK(evaluate(f).coefficients.roll > 0);  // right spoiler up: right wing down
}

TEST_CASE("below a minimum airspeed the aerodynamic loads vanish", "[aero]") {
  Flight f;
  f.v_fps = 0.5;
  const AeroResult r = evaluate(f);
  CHECK(r.force_body.norm() == 0);
  CHECK(r.moment_body.norm() == 0);
}
