// ENGINE: power-lever schedule, momentum-theory thrust, propeller speed on and off the blade stop,
// and the engine lag.
#include <catch2/catch.hpp>

#include <cmath>

#include "aircraft/core/calibrate/targets.hpp"
#include "aircraft/core/engine.hpp"
#include "aircraft/units.hpp"

using namespace sharp::aircraft;

namespace {
const EngineData& e() { return c8a_data().engine; }
double diameter() { return c8a_data().geometry.prop_diameter_ft; }
double disk() { return kPi * diameter() * diameter() / 4; }

EngineConditions approach(double pclp) {
  EngineConditions c;
  c.pclp_deg = pclp;
  c.axial_airspeed_fps = 122.8;
  c.air = standard_atmosphere(632);
  c.blade_stop = true;
  return c;
}
}  // namespace

TEST_CASE("the power-lever schedule runs from flight idle to the take-off rating, monotonically", "[engine]") {
  CHECK(power_lever_shp(e(), 0) == Approx(e().shp_flight_idle));
  CHECK(power_lever_shp(e(), 75) == Approx(2650));
  double previous = 0;
  for (double p = 0; p <= 75; p += 0.5) {
    const double shp = power_lever_shp(e(), p);
    CHECK(shp > previous);
    previous = shp;
  }
  CHECK(power_lever_shp(e(), 90) == power_lever_shp(e(), 75));  // clamped to the quadrant
  CHECK(power_lapse(standard_atmosphere(0)) == Approx(1));
  CHECK(power_lapse(standard_atmosphere(10000)) == Approx(0.688 * std::sqrt(0.9312)).epsilon(2e-3));
}

TEST_CASE("momentum-theory thrust satisfies T (V + v_i) = eta P from static to cruise", "[engine]") {
  for (const double v : {0.0, 50.0, 122.8, 375.0}) {
    const double rho = 0.0023;
    const double t = propeller_thrust_lb(1000, 0.85, v, rho, disk());
    const double vi = 0.5 * (-v + std::sqrt(v * v + 2 * t / (rho * disk())));
    CHECK(t * (v + vi) == Approx(0.85 * 1000 * kFtLbPerSecPerHp).epsilon(1e-12));
  }
  CHECK(propeller_thrust_lb(1000, 0.85, 200, 0.0023, disk()) < propeller_thrust_lb(1000, 0.85, 100, 0.0023, disk()));
  CHECK(propeller_thrust_lb(0, 0.85, 100, 0.0023, disk()) == 0);
  // A warm start converges to the same thrust.
  const double cold = propeller_thrust_lb(700, 0.85, 150, 0.0023, disk());
  CHECK(propeller_thrust_lb(700, 0.85, 150, 0.0023, disk(), 0.3 * cold) == Approx(cold).epsilon(1e-13));
  CHECK(propeller_thrust_lb(700, 0.85, 150, 0.0023, disk(), 3 * cold) == Approx(cold).epsilon(1e-13));
}

TEST_CASE("on the blade stop the propeller runs below governed speed, faster with power", "[engine]") {
  const calibration::ApproachPrintout& p = calibration::kApproach;
  const EngineState trim = engine_steady(e(), diameter(), approach(21.43));
  const EngineState ic = engine_steady(e(), diameter(), approach(p.ic_pclp_deg));
  CHECK(trim.rpm == Approx(p.rpm).margin(5));     // RPMP on the approach print-out
  CHECK(ic.rpm == Approx(p.ic_rpm).margin(5));    // and before the trim
  CHECK(trim.thrust_lb == Approx(p.thrust_lb).margin(10));
  CHECK(ic.thrust_lb == Approx(p.ic_thrust_lb).margin(10));
  CHECK(trim.torque_lbft == Approx(trim.shaft_hp * 550 / (trim.rpm * kRadPerSecPerRpm)));
  // The report's torque print (159.1 at this state, 152.2 before the trim) is in an unstated
  // unit; its ratio between the two states is matched.
  CHECK(trim.torque_lbft / ic.torque_lbft == Approx(p.torque / p.ic_torque).epsilon(0.01));
  CHECK(engine_steady(e(), diameter(), approach(60)).rpm == e().governed_rpm);  // governor in control
  EngineConditions governed = approach(21.43);
  governed.blade_stop = false;
  CHECK(engine_steady(e(), diameter(), governed).rpm == e().governed_rpm);
}

TEST_CASE("the engine lag is first order with its time constant", "[engine]") {
  EngineState s = engine_steady(e(), diameter(), approach(21.43));
  const EngineConditions c = approach(50);
  const double demanded = power_lever_shp(e(), 50) * power_lapse(c.air);
  const double start = s.shaft_hp;
  const int steps = static_cast<int>(std::lround(e().lag_s / 0.05));
  for (int i = 0; i < steps; ++i) s = engine_step(e(), diameter(), s, demanded, c, 0.05);
  CHECK((s.shaft_hp - start) / (demanded - start) == Approx(1 - std::exp(-1)).epsilon(1e-9));
  for (int i = 0; i < 400; ++i) s = engine_step(e(), diameter(), s, demanded, c, 0.05);
  const EngineState steady = engine_steady(e(), diameter(), c);
  CHECK(s.shaft_hp == Approx(steady.shaft_hp).epsilon(1e-9));
  CHECK(s.thrust_lb == Approx(steady.thrust_lb).epsilon(1e-9));
  CHECK(s.rpm == Approx(steady.rpm).epsilon(1e-9));
}
