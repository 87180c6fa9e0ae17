// The C-8A's dynamics from a linearisation about its trims: STOL-transport-like modes (the values
// are documented in docs/aircraft-model.md).
#include <catch2/catch.hpp>

#include <cmath>

#include "aircraft/core/linear_model.hpp"
#include "aircraft/units.hpp"

using namespace sharp::aircraft;

namespace {

struct Case {
  double veq, h, gamma, flaps;
};

LinearModel linear_at(const Case& c) {
  AircraftConfig config;
  config.blade_stop = c.flaps > 0;
  const AircraftModel model(config);
  TrimRequest r;
  r.veq_kt = c.veq;
  r.height_ft = c.h;
  r.gamma_deg = c.gamma;
  r.flaps_deg = c.flaps;
  return linearize(model, trim(model, r));
}

Modes modes_at(const Case& c) { return modes(linear_at(c)); }

}  // namespace

TEST_CASE("on the STOL approach the modes are those of a STOL transport", "[dynamics]") {
  const Modes m = modes_at({72.15, 600, -6, 40});
  // Short period: well damped, about 1.2 to 2.5 rad/s.
  CHECK(m.short_period.oscillatory());
  CHECK(m.short_period.frequency_rps > 1.2);
  CHECK(m.short_period.frequency_rps < 2.5);
  CHECK(m.short_period.damping_ratio > 0.35);
  CHECK(m.short_period.damping_ratio < 0.9);
  // Phugoid: lightly damped, period near sqrt(2) pi V / g (19.8 s at 122.9 ft/s).
  CHECK(m.phugoid.oscillatory());
  CHECK(m.phugoid.period_s > 12);
  CHECK(m.phugoid.period_s < 30);
  CHECK(m.phugoid.damping_ratio > 0);
  CHECK(m.phugoid.damping_ratio < 0.3);
  // Dutch roll: 0.6 to 1.5 rad/s, damping of some tenths.
  CHECK(m.dutch_roll.oscillatory());
  CHECK(m.dutch_roll.frequency_rps > 0.6);
  CHECK(m.dutch_roll.frequency_rps < 1.5);
  CHECK(m.dutch_roll.damping_ratio > 0.08);
  CHECK(m.dutch_roll.damping_ratio < 0.5);
  // Roll subsidence under 1.5 s; spiral stable or doubling no faster than in 8 s.
  CHECK(m.roll.time_constant_s > 0.3);
  CHECK(m.roll.time_constant_s < 1.5);
  CHECK((m.spiral.time_constant_s > 0 || -m.spiral.time_constant_s * std::log(2.0) > 8));
}

TEST_CASE("in clean cruise the modes are faster and the phugoid longer", "[dynamics]") {
  const Modes approach = modes_at({72.15, 600, -6, 40});
  const Modes cruise = modes_at({212.2, 3220, 0, 0});
  CHECK(cruise.short_period.frequency_rps > approach.short_period.frequency_rps);
  CHECK(cruise.short_period.damping_ratio > 0.35);
  CHECK(cruise.phugoid.period_s > 1.5 * approach.phugoid.period_s);
  CHECK(cruise.dutch_roll.frequency_rps > approach.dutch_roll.frequency_rps);
  CHECK(cruise.roll.time_constant_s < approach.roll.time_constant_s);
}

TEST_CASE("the linear model's control columns have the expected signs", "[dynamics]") {
  const LinearModel lm = linear_at({72.15, 600, -6, 40});
  CHECK(lm.b(4, 0) < 0);  // elevator trailing edge down: pitch acceleration nose down
  CHECK(lm.b(3, 1) > 0);  // aileron: roll right
  CHECK(lm.b(5, 2) < 0);  // rudder trailing edge left: yaw left
  CHECK(lm.b(0, 3) > 0);  // power: accelerates
  CHECK(lm.b(2, 3) < 0);  // and, on the flapped wing, lifts (w_dot < 0)
}
