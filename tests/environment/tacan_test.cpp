// VORTC: TACAN bearing and range geometry, validity, the Appendix B-2 noise parameters, and the
// section 5.2 regression (one TACAN antenna location for the aircraft and the avionics sides).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "aircraft/environment/environment.hpp"
#include "aircraft/environment/tacan.hpp"
#include "statistics.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::random::Seed;
namespace st = sharp::test;

namespace {

TacanErrors exact() {
  TacanErrors e;
  e.vakgrd_deg = 0;
  e.inois4 = e.inois5 = false;
  return e;
}

// What the avionics' TACAN navigation does with the signals: horizontal range from slant range and
// height, then the runway position from the station along the bearing.
Eigen::Vector2d tacan_fix(const TacanSite& site, double runway_heading_rad, const TacanSignals& s,
                          double height_ft) {
  const double dh = height_ft + site.position_ft.z();
  const double horizontal = std::sqrt(s.range_ft * s.range_ft - dh * dh);
  const double angle = s.bearing_rad - runway_heading_rad;
  return {site.position_ft.x() + horizontal * std::cos(angle),
          site.position_ft.y() + horizontal * std::sin(angle)};
}

const Eigen::Vector3d kTacanRegion{-13970, -22600, -2100};  // Table 4.5 initial position

}  // namespace

TEST_CASE("TACAN bearing and slant range against hand-computed geometry") {
  TacanSite site;
  site.position_ft = {1000, -2000, -15};
  Vortc tacan(site, 30 * kRadPerDeg, exact(), Seed{1});
  const TacanSignals s = tacan.generate(kTacanRegion, 0.05);
  CHECK(s.bearing_rad / kRadPerDeg == Approx(263.99413155480556).epsilon(1e-12));
  CHECK(s.range_ft == Approx(25550.11007804076).epsilon(1e-12));
  CHECK(s.bearing_valid);
  CHECK(s.range_valid);
  // Along runway x from the station: the runway heading; to its right: 90 deg more; bearings wrap.
  CHECK(view_from(site, 30 * kRadPerDeg, {9000, -2000, -500}).bearing_rad / kRadPerDeg == Approx(30));
  CHECK(view_from(site, 30 * kRadPerDeg, {1000, 5000, -500}).bearing_rad / kRadPerDeg == Approx(120));
  CHECK(view_from(site, 300 * kRadPerDeg, {1000, 5000, -500}).bearing_rad / kRadPerDeg == Approx(30));
}

TEST_CASE("TACAN validity: cone of confusion, range limit and radio horizon") {
  TacanSite site;
  site.position_ft = {0, 0, -15};
  const TacanView over = view_from(site, 0, {100, 0, -5000});
  CHECK(over.range_valid);
  CHECK_FALSE(over.bearing_valid);  // 89 deg above the station
  CHECK(view_from(site, 0, {5000, 0, -5000}).bearing_valid);  // 45 deg

  // Radio horizon for 100 ft and 15 ft: 1.23 (10 + 3.87) = 17.1 nmi.
  CHECK(view_from(site, 0, {16 * kFtPerNmi, 0, -100}).range_valid);
  CHECK_FALSE(view_from(site, 0, {18 * kFtPerNmi, 0, -100}).range_valid);
  site.radio_horizon = false;
  CHECK(view_from(site, 0, {18 * kFtPerNmi, 0, -100}).range_valid);
  CHECK_FALSE(view_from(site, 0, {101 * kFtPerNmi, 0, -30000}).range_valid);
}

TEST_CASE("TACAN noise: SIGC/OMEGAL on bearing, DMEB/OMEGAS on range, switched by INOIS4/5") {
  TacanSite site;
  site.position_ft = {1000, -2000, -15};
  TacanErrors e = exact();
  e.sigc_deg = 0.3;
  e.omegal_rps = 0.5;
  e.dmeb_ft = 120;
  e.omegas_rps = 1.0;
  e.inois4 = e.inois5 = true;
  Vortc tacan(site, 0, e, Seed{4});
  const TacanView truth = view_from(site, 0, kTacanRegion);
  std::vector<double> bearing, range;
  for (int i = 0; i < 100000; ++i) {
    const TacanSignals s = tacan.generate(kTacanRegion, 0.05);
    bearing.push_back(wrap_pi(s.bearing_rad - truth.bearing_rad) / kRadPerDeg);
    range.push_back(s.range_ft - truth.range_ft);
  }
  // 5,000 s: 2,500 bearing and 5,000 range correlation times.
  CHECK(std::sqrt(st::variance(bearing)) == Approx(0.3).epsilon(0.05));
  CHECK(std::sqrt(st::variance(range)) == Approx(120).epsilon(0.04));
  CHECK(st::autocorrelation(bearing, 40) == Approx(std::exp(-1.0)).margin(0.04));  // 2 s
  CHECK(st::autocorrelation(range, 20) == Approx(std::exp(-1.0)).margin(0.04));    // 1 s

  e.inois5 = false;
  Vortc bearing_only(site, 0, e, Seed{4});
  for (int i = 0; i < 10; ++i) CHECK(bearing_only.generate(kTacanRegion, 0.05).range_ft == truth.range_ft);
}

TEST_CASE("TACAN biases: GBIAS fixed, VAKGRD drawn once per run, DMBIAS fixed") {
  TacanSite site;
  site.position_ft = {1000, -2000, -15};
  const TacanView truth = view_from(site, 0, kTacanRegion);
  TacanErrors e = exact();
  e.gbias_deg = 0.25;
  e.dmbias_ft = -80;
  Vortc fixed(site, 0, e, Seed{1});
  const TacanSignals s = fixed.generate(kTacanRegion, 0.05);
  CHECK(s.bearing_rad == Approx(truth.bearing_rad + 0.25 * kRadPerDeg).epsilon(1e-14));
  CHECK(s.range_ft == Approx(truth.range_ft - 80).epsilon(1e-14));

  e.gbias_deg = 0;
  e.vakgrd_deg = 0.5;
  std::vector<double> station_error;
  for (std::uint64_t run = 0; run < 600; ++run) {
    Vortc t(site, 0, e, sharp::random::derive(Seed{1975}, run));
    const double first = t.generate(kTacanRegion, 0.05).bearing_rad;
    CHECK(t.generate(kTacanRegion, 0.05).bearing_rad == first);  // constant within a run
    station_error.push_back(wrap_pi(first - truth.bearing_rad) / kRadPerDeg);
  }
  CHECK(std::sqrt(st::variance(station_error)) == Approx(0.5).epsilon(0.12));
  CHECK(std::abs(st::mean(station_error)) < 0.07);
}

TEST_CASE("DT12 is the interval between TACAN noise updates") {
  TacanSite site;
  TacanErrors e = exact();
  e.inois4 = true;
  e.dt12_s = 0.2;
  Vortc t(site, 0, e, Seed{6});
  const Eigen::Vector3d p{-20000, 3000, -1500};
  std::vector<double> b;
  for (int i = 0; i < 40; ++i) b.push_back(t.generate(p, 0.05).bearing_rad);
  int changes = 0;
  for (std::size_t i = 1; i < b.size(); ++i) changes += b[i] != b[i - 1];
  CHECK(changes == 10);  // every fourth 50-ms cycle
}

TEST_CASE("section 5.2 regression: one TACAN antenna location serves the aircraft and the avionics") {
  EnvironmentConfig c;
  c.tacan = exact();
  c.airfield.runway_heading_mag_rad = 62 * kRadPerDeg;
  c.airfield.tacan.position_ft = {1750, -3300, -25};
  Environment env(c);
  sharp::aircraft::Kinematics k;
  for (const Eigen::Vector3d& p : {kTacanRegion, Eigen::Vector3d{-40000, 12000, -3000},
                                  Eigen::Vector3d{-6036, -12, -632}}) {
    k.position_ft = p;
    const AvionicsInputs in = env.avionics_inputs(k, 0.05);
    // The avionics read the station from the environment's own Airfield: the fix is exact.
    const Eigen::Vector2d fix = tacan_fix(env.airfield().tacan, env.airfield().runway_heading_mag_rad,
                                          in.tacan, k.height_ft());
    CHECK(fix.x() == Approx(p.x()).margin(1e-6));
    CHECK(fix.y() == Approx(p.y()).margin(1e-6));
    // A second, separately written copy of the site 40 ft off (the 8400 / 1819A mismatch) is off by
    // about that much: the reason there is one definition.
    TacanSite copy = env.airfield().tacan;
    copy.position_ft.x() += 40;
    const Eigen::Vector2d wrong =
        tacan_fix(copy, env.airfield().runway_heading_mag_rad, in.tacan, k.height_ft());
    CHECK((wrong - p.head<2>()).norm() == Approx(40).margin(1e-6));
  }
}

TEST_CASE("bad TACAN inputs are clear errors") {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  TacanErrors e;
  e.dmeb_ft = -1;
  CHECK_THROWS_WITH(Vortc(TacanSite{}, 0, e, Seed{}), Catch::Contains("DMEB"));
  e = TacanErrors{};
  e.dt12_s = 0;
  CHECK_THROWS_WITH(Vortc(TacanSite{}, 0, e, Seed{}), Catch::Contains("DT12"));
  e = TacanErrors{};
  e.omegal_rps = nan;
  CHECK_THROWS_WITH(Vortc(TacanSite{}, 0, e, Seed{}), Catch::Contains("OMEGAL"));
  e = TacanErrors{};
  e.vakgrd_deg = -0.5;
  CHECK_THROWS_WITH(Vortc(TacanSite{}, 0, e, Seed{}), Catch::Contains("VAKGRD"));
  Airfield f = stoland_airfield();
  f.tacan.position_ft.y() = nan;
  CHECK_THROWS_WITH(f.validate(), Catch::Contains("TACAN station"));
}
