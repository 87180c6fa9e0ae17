// The environment as the aircraft executive drives it: two WINDC updates and one set of avionics
// inputs per 50 ms cycle. Whole runs are bit-identical for a seed; sources are independent streams.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "aircraft/environment/environment.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::aircraft::AirMotion;
using sharp::aircraft::Kinematics;
using sharp::random::Seed;

namespace {

EnvironmentConfig stormy(Seed seed) {
  EnvironmentConfig c;
  c.seed = seed;
  c.wind = WindConfig::altitude_variable(stoland_wind(15 * kFpsPerKt, 20 * kRadPerDeg));
  c.turbulence = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::moderate);
  c.sensors.accelerometer[2].white_sigma = 0.1;
  return c;
}

// A straight -6 deg approach from the report's initial condition, one state per LOOP2 step.
Kinematics on_glide_path(double t) {
  Kinematics k;
  k.time_s = t;
  const double ground_speed = 122.2, sink = 12.8;
  k.position_ft = {-6036 + ground_speed * t, -12, -632 + sink * t};
  k.velocity_fps = {ground_speed, 0, sink};
  k.euler_rad = {0, -8.26 * kRadPerDeg, 0};
  k.specific_force_fps2 = {-4.6, 0, -31.9};
  k.true_airspeed_fps = 122.9;
  return k;
}

struct Trace {
  std::vector<double> values;
  void add(const AirMotion& a) {
    for (int i = 0; i < 3; ++i) {
      values.push_back(a.wind_fps[i]);
      values.push_back(a.gust_body_fps[i]);
      values.push_back(a.gust_rates_rps[i]);
    }
  }
  void add(const AvionicsInputs& in) {
    values.insert(values.end(), {in.mls.azimuth_rad, in.mls.elevation_rad[0], in.mls.elevation_rad[1],
                                 in.mls.dme_ft, in.tacan.bearing_rad, in.tacan.range_ft,
                                 in.sensors.accel_body_fps2.z(), in.sensors.radar_altitude_ft});
  }
};

Trace run(const EnvironmentConfig& c, int cycles, bool avionics = true) {
  Environment env(c);
  Trace t;
  for (int n = 0; n < cycles; ++n) {
    t.add(env.air_motion(on_glide_path(0.05 * n), 0.025));
    t.add(env.air_motion(on_glide_path(0.05 * n + 0.025), 0.025));
    if (avionics) t.add(env.avionics_inputs(on_glide_path(0.05 * n), 0.05));
  }
  return t;
}

}  // namespace

TEST_CASE("a whole environment run is bit-identical for one seed and differs for another") {
  const Trace a = run(stormy(Seed{1975}), 800);
  const Trace b = run(stormy(Seed{1975}), 800);
  const Trace c = run(stormy(Seed{1976}), 800);
  REQUIRE(a.values.size() == b.values.size());
  CHECK(a.values == b.values);
  CHECK(a.values != c.values);
}

TEST_CASE("the turbulence does not depend on whether or how the navaids and sensors draw") {
  EnvironmentConfig quiet = stormy(Seed{3});
  quiet.mls.nois1 = quiet.mls.nois2 = quiet.mls.nois3 = quiet.mls.nois4 = false;
  quiet.tacan.inois4 = quiet.tacan.inois5 = false;
  Environment noisy_env(stormy(Seed{3})), quiet_env(quiet), air_only(stormy(Seed{3}));
  for (int n = 0; n < 200; ++n) {
    const Kinematics k = on_glide_path(0.05 * n);
    const AirMotion a = noisy_env.air_motion(k, 0.05);
    CHECK(a.gust_body_fps == quiet_env.air_motion(k, 0.05).gust_body_fps);
    CHECK(a.gust_body_fps == air_only.air_motion(k, 0.05).gust_body_fps);
    noisy_env.avionics_inputs(k, 0.05);
    quiet_env.avionics_inputs(k, 0.05);
  }
}

TEST_CASE("the environment reports WINDC's mean wind in the report's terms") {
  EnvironmentConfig c;
  c.airfield.runway_heading_mag_rad = 270 * kRadPerDeg;
  c.wind = WindConfig::fixed(30, 300 * kRadPerDeg);
  Environment env(c);
  const AirMotion a = env.air_motion(on_glide_path(0), 0.025);
  CHECK(env.mean_wind().speed_fps == 30);                                   // VOS
  CHECK(env.mean_wind().to_mag_rad / kRadPerDeg == Approx(120));             // PSIWND
  CHECK(env.mean_wind().from_runway_rad / kRadPerDeg == Approx(30));         // AMWP
  CHECK(a.wind_fps.x() == Approx(-30 * std::cos(30 * kRadPerDeg)));         // headwind component
  CHECK(a.wind_fps.y() == Approx(-30 * std::sin(30 * kRadPerDeg)));         // from the right
  CHECK(a.gust_body_fps.isZero());                                          // ITURB off
}

TEST_CASE("non-finite aircraft states and bad steps are clear errors") {
  Environment env(stormy(Seed{1}));
  Kinematics k = on_glide_path(0);
  k.position_ft.z() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(env.air_motion(k, 0.025), Catch::Contains("not finite"));
  CHECK_THROWS_AS(env.avionics_inputs(k, 0.05), sharp::Error);
  k = on_glide_path(0);
  k.true_airspeed_fps = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(env.air_motion(k, 0.025), sharp::Error);
  k = on_glide_path(0);
  CHECK_THROWS_WITH(env.air_motion(k, 0.0), Catch::Contains("dt_s"));
  CHECK_THROWS_AS(env.avionics_inputs(k, -1), sharp::Error);
  EnvironmentConfig bad = stormy(Seed{1});
  bad.airfield.mls.azimuth.coverage.range_max_ft = 0;
  CHECK_THROWS_AS(Environment(bad), sharp::Error);
}

// nav-wind: a navaid outage clears every receiver flag over its window, and only there; the values and
// the noise streams run on, so the signals after it are those of a flight without it.
TEST_CASE("a navaid outage clears the MLS, TACAN and ILS flags over its window only") {
  EnvironmentConfig lost = stormy(Seed{5});
  lost.navaid_outage = NavaidOutage{1.0, 2.0};
  Environment with(lost), without(stormy(Seed{5}));
  int cleared = 0;
  for (int n = 0; n < 60; ++n) {
    const double t = 0.05 * n;
    const AvionicsInputs a = with.avionics_inputs(on_glide_path(t), 0.05);
    const AvionicsInputs b = without.avionics_inputs(on_glide_path(t), 0.05);
    INFO("t " << t);
    REQUIRE(b.mls.azimuth_valid);
    CHECK(a.mls.azimuth_rad == b.mls.azimuth_rad);
    CHECK(a.tacan.range_ft == b.tacan.range_ft);
    const bool out = t >= 1.0 - 1e-9 && t < 2.0 - 1e-9;
    if (!out) {
      CHECK(a.mls.azimuth_valid == b.mls.azimuth_valid);
      CHECK(a.mls.dme_valid == b.mls.dme_valid);
      CHECK(a.tacan.bearing_valid == b.tacan.bearing_valid);
      CHECK(a.ils.localizer_valid == b.ils.localizer_valid);
      continue;
    }
    ++cleared;
    CHECK_FALSE(a.mls.azimuth_valid);
    CHECK_FALSE(a.mls.dme_valid);
    CHECK_FALSE(a.mls.elevation_valid[kEl2]);
    CHECK_FALSE(a.tacan.bearing_valid);
    CHECK_FALSE(a.tacan.range_valid);
    CHECK_FALSE(a.ils.localizer_valid);
    CHECK_FALSE(a.ils.glideslope_valid);
  }
  CHECK(cleared == 20);
}
