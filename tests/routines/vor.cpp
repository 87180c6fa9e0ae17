// The VOR/DME navigation (VORTAC, VORTRY, VORDME and VLDNAV's fourth navaid; docs/navigation.md,
// "VOR/DME: VORDME, VORTAC, VORTRY") in its three forms: the fix against the geometry of the
// aircraft side's station, VORTAC's choice of range, VORTRY's validity, the selection order MLS >
// TACAN > VOR/DME > dead reckoning, the aircraft side's error levels and per-navaid outages (and their
// scenario keys), and examples/navigation/vor-dme.toml flown in the closed loop. Every routine run
// checks the fixed form against the 1819A listing word for word.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/environment.hpp"
#include "aircraft/environment/streams.hpp"
#include "aircraft/environment/tacan.hpp"
#include "aircraft/units.hpp"
#include "avionics-fixed/navigation.hpp"
#include "harness/navaid_errors.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;

// The VOR/DME's signals at a receiver (x, y, h up), noise-free, with both flags as the geometry gives.
void receive_vor(Block& b, const env::Airfield& field, double x, double y, double h) {
  const env::TacanView v = env::view_from(field.vor, field.runway_heading_mag_rad, {x, y, -h});
  set(b, cell::IVRBRG.number, v.bearing_rad * kDegPerRad);
  set(b, cell::IVDRNG.number, v.range_ft);
  set(b, cell::IDS02.number, v.bearing_valid ? kSet : 0);
  set(b, cell::IDS01.number, v.range_valid ? kSet : 0);
  set(b, cell::IHCG.number, h);
}

// VORTAC, VORTRY, VORDME as STLEXC runs them.
Ran vor_frame(Emulated& emulated, Block b) {
  b = run(emulated, "VORTAC", b).fixed;
  b = run(emulated, "VORTRY", b).fixed;
  return run(emulated, "VORDME", b);
}

const harness::ConfigRun& config(const harness::RunResult& r, std::string_view name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const auto& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

std::size_t column(const harness::RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

double flown(const harness::ConfigRun& c, std::size_t frame, std::string_view name) {
  const auto it = std::find_if(harness::kTrajectory.begin(), harness::kTrajectory.end(),
                               [&](const auto& v) { return v.name == name; });
  REQUIRE(it != harness::kTrajectory.end());
  return c.trajectory[frame * harness::kTrajectory.size() + static_cast<std::size_t>(it - harness::kTrajectory.begin())];
}

// The number of (frame, cell) words that differ between two configurations.
std::size_t differing_words(const harness::RunResult& r, const harness::ConfigRun& a, const harness::ConfigRun& b) {
  std::size_t n = 0;
  const std::size_t columns = r.cells.size();
  for (std::size_t k = 0; k < std::min(a.frames, b.frames); ++k)
    for (std::size_t j = 0; j < columns; ++j)
      if (a.bits[k * columns + j] != b.bits[k * columns + j]) {
        if (n == 0) UNSCOPED_INFO("first difference: " << r.cell_names[j] << " at frame " << k);
        ++n;
      }
  return n;
}

harness::Scenario vor_dme_example() {
  return harness::load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/navigation/vor-dme.toml");
}

}  // namespace

TEST_CASE("VORDME's station is the aircraft side's, and its fix lands on the aircraft", "[vor]") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  Block b = block_data();
  const Eigen::Vector3d& station = field.vor.position_ft;
  CHECK(physical(b, cell::IXVOR.number) == Approx(station.x()).margin(4));
  CHECK(physical(b, cell::IYVOR.number) == Approx(station.y()).margin(4));
  CHECK(physical(b, cell::IHVOR.number) == Approx(-station.z()).margin(0.25));
  CHECK(physical(b, cell::IVRTAC.number) == (field.vortac() ? kSet : 0));
  set(b, cell::IVRTAC.number, 0);  // the station's own DME
  double worst_fixed = 0, worst_float = 0;
  int fixes = 0;
  // Around the station on every side, out to 15 nmi: the radial through all four quadrants.
  for (double x : {-90000.0, -30000.0, -6000.0, 0.0, 5000.0, 40000.0})
    for (double y : {-60000.0, -8000.0, -2000.0, 3000.0, 50000.0}) {
      receive_vor(b, field, x, y, 1500);
      if (physical(b, cell::IDS02.number) == 0) continue;  // the cone of confusion
      const double range = physical(b, cell::IVDRNG.number);
      const Ran r = vor_frame(emulated, b);
      REQUIRE(r.at(cell::IVOROK.number) == kSet);
      const double fixed_error = std::hypot(r.at(cell::IXVDM.number) - x, r.at(cell::IYVDM.number) - y);
      const double float_error = std::hypot(r.float_at(cell::IXVDM.number) - x, r.float_at(cell::IYVDM.number) - y);
      INFO("at " << x << ", " << y << ": fixed " << fixed_error << " ft, float " << float_error << " ft");
      // TACAN's bounds: the words' resolution (1/360 deg, 4 ft) and the 16 ft counts of the squares.
      CHECK(fixed_error < 30 + range * (0.5 / 360 / kDegPerRad));
      CHECK(float_error < 5 + range * (0.5 / 360 / kDegPerRad));
      worst_fixed = std::max(worst_fixed, fixed_error);
      worst_float = std::max(worst_float, float_error);
      ++fixes;
    }
  INFO("worst fixed " << worst_fixed << " ft, float " << worst_float << " ft over " << fixes << " fixes");
  CHECK(fixes >= 25);
  CHECK(worst_fixed > 0);
}

TEST_CASE("VORDME holds its fix without VORTRY's VOROK", "[vor]") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  for (const int lost : {cell::IDS02.number, cell::IDS01.number}) {
    Block b = block_data();
    set(b, cell::IVRTAC.number, 0);
    receive_vor(b, field, -20000, 3000, 1500);
    set(b, cell::IXVDM.number, -1000);
    set(b, cell::IYVDM.number, 500);
    set(b, lost, 0);
    const Ran r = vor_frame(emulated, b);
    CHECK(r.at(cell::IVOROK.number) == 0);
    CHECK(r.at(cell::IXVDM.number) == -1000);
    CHECK(r.at(cell::IYVDM.number) == 500);
    CHECK(r.float_at(cell::IXVDM.number) == -1000);
  }
}

TEST_CASE("VORTAC takes the TACAN's range at a VORTAC while it is valid, else the DME's", "[vor]") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::ITCRNG.number, 20000);
  set(b, cell::IVDRNG.number, 20600);
  struct Case {
    double vortac, ds13, ds01;
    double range;
    double valid;
  };
  // A VORTAC with the TACAN range valid: the TACAN's, whatever the DME says; else the DME's, valid
  // with IDS01.
  for (const Case c : {Case{kSet, 0, 0, 20000, kSet}, Case{kSet, 0, kSet, 20000, kSet},
                       Case{kSet, kSet, kSet, 20600, kSet}, Case{kSet, kSet, 0, 20600, 0},
                       Case{0, 0, kSet, 20600, kSet}, Case{0, 0, 0, 20600, 0}}) {
    set(b, cell::IVRTAC.number, c.vortac);
    set(b, cell::IDS13.number, c.ds13);
    set(b, cell::IDS01.number, c.ds01);
    const Ran r = run(emulated, "VORTAC", b);
    INFO("VRTAC " << c.vortac << " DS13 " << c.ds13 << " DS01 " << c.ds01);
    CHECK(r.at(cell::IVRRNG.number) == c.range);
    CHECK(r.at(cell::IVRRVL.number) == c.valid);
    CHECK(r.float_at(cell::IVRRNG.number) == c.range);
    CHECK(r.float_at(cell::IVRRVL.number) == c.valid);
  }
}

TEST_CASE("VORTRY: the VOR/DME is usable with the VOR valid and a range", "[vor]") {
  Emulated emulated;
  Block b = block_data();
  for (const double vor : {kSet, 0.0})
    for (const double range : {kSet, 0.0}) {
      set(b, cell::IDS02.number, vor);
      set(b, cell::IVRRVL.number, range);
      const Ran r = run(emulated, "VORTRY", b);
      const double expected = vor != 0 && range != 0 ? kSet : 0;
      CHECK(r.at(cell::IVOROK.number) == expected);
      CHECK(r.float_at(cell::IVOROK.number) == expected);
    }
}

TEST_CASE("VLDNAV's order: MLS, then TACAN, then the VOR/DME, then dead reckoning", "[vor]") {
  Emulated emulated;
  struct Case {
    bool mls, tacan, vor;
    int navaid;
  };
  for (const Case c : {Case{true, true, true, avionics_fixed::kMls}, Case{true, false, true, avionics_fixed::kMls},
                       Case{false, true, true, avionics_fixed::kTacan}, Case{false, false, true, avionics_fixed::kVorDme},
                       Case{false, false, false, avionics_fixed::kDeadReckoning},
                       Case{false, true, false, avionics_fixed::kTacan}}) {
    Block b = block_data();
    set(b, cell::IAZVAL.number, c.mls ? kSet : 0);
    set(b, cell::IDMVAL.number, c.mls ? kSet : 0);
    set(b, cell::IMLSTM.number, physical(b, cell::IMLSDL.number));  // usable for its 2 s
    set(b, cell::IDS12.number, c.tacan ? 0 : kSet);
    set(b, cell::IDS13.number, c.tacan ? 0 : kSet);
    set(b, cell::IVOROK.number, c.vor ? kSet : 0);
    const Ran r = run(emulated, "VLDNAV", b);
    INFO("MLS " << c.mls << " TACAN " << c.tacan << " VOR/DME " << c.vor);
    CHECK(r.at(cell::INAVSL.number) == c.navaid);
    CHECK(r.float_at(cell::INAVSL.number) == c.navaid);
    const double dead_reckoning = c.navaid == avionics_fixed::kDeadReckoning ? kSet : 0;
    CHECK(r.at(cell::IDRFLG.number) == dead_reckoning);
    CHECK(r.float_at(cell::IDRFLG.number) == dead_reckoning);
  }
  // The ILS, when the crew selects it, still comes first (nav-ils).
  Block b = block_data();
  set(b, cell::IILSSL.number, kSet);
  set(b, cell::IILSOK.number, kSet);
  set(b, cell::IVOROK.number, kSet);
  CHECK(run(emulated, "VLDNAV", b).at(cell::INAVSL.number) == avionics_fixed::kIls);
}

TEST_CASE("the VOR/DME's error levels on the aircraft side: the radial 1.4 deg and the DME 0.2 nmi at 2 sigma",
          "[vor]") {
  // Over 400 runs, the radial's and the DME's errors at one point after 60 s (past the bends'
  // correlation times): their sigmas are the modelled 0.71 deg and 600 ft.
  const env::Airfield field = env::stoland_airfield();
  const Eigen::Vector3d at{-20000, 3000, -1500};
  const env::TacanView truth = env::view_from(field.vor, field.runway_heading_mag_rad, at);
  double bearing_sq = 0, range_sq = 0;
  constexpr int kRuns = 400;
  for (int seed = 1; seed <= kRuns; ++seed) {
    env::Vortc vor(field.vor, field.runway_heading_mag_rad, env::vor_dme_errors(), random::Seed{static_cast<std::uint64_t>(seed)},
                   {"VOR/DME", env::streams::kVorBearing, env::streams::kVorRange});
    env::TacanSignals s;
    for (int k = 0; k < 1200; ++k) s = vor.generate(at, 0.05);
    const double e = std::remainder(s.bearing_rad - truth.bearing_rad, 2 * std::numbers::pi) * kDegPerRad;
    bearing_sq += e * e;
    range_sq += (s.range_ft - truth.range_ft) * (s.range_ft - truth.range_ft);
  }
  const double bearing_sigma = std::sqrt(bearing_sq / kRuns), range_sigma = std::sqrt(range_sq / kRuns);
  INFO("radial sigma " << bearing_sigma << " deg, DME sigma " << range_sigma << " ft");
  CHECK(bearing_sigma == Approx(std::hypot(0.5, 0.5)).epsilon(0.12));
  CHECK(range_sigma == Approx(600).epsilon(0.12));
}

TEST_CASE("a navaid's own outage clears its flags alone, the VOR/DME's among them", "[vor]") {
  env::EnvironmentConfig c;
  c.outages.tacan = env::NavaidOutage{1.0, 2.0};
  c.outages.vor = env::NavaidOutage{2.0, 3.0};
  env::Environment e(c);
  aircraft::Kinematics k;
  k.position_ft = {-20000, 3000, -1500};
  for (const double t : {0.5, 1.5, 2.5, 3.5}) {
    k.time_s = t;
    const env::AvionicsInputs in = e.avionics_inputs(k, 0.05);
    INFO("t " << t);
    CHECK(in.tacan.range_valid == !(t > 1 && t < 2));
    CHECK(in.vor.bearing_valid == !(t > 2 && t < 3));
    CHECK(in.vor.range_valid == !(t > 2 && t < 3));
    CHECK(in.mls.azimuth_valid);
  }
  // The loss of every navaid takes the VOR/DME too.
  env::EnvironmentConfig all;
  all.navaid_outage = env::NavaidOutage{0.0, 10.0};
  env::Environment lost(all);
  k.time_s = 1;
  const env::AvionicsInputs in = lost.avionics_inputs(k, 0.05);
  CHECK_FALSE(in.vor.bearing_valid);
  CHECK_FALSE(in.vor.range_valid);
}

TEST_CASE("vor-dme.toml: the VOR/DME selected with MLS and TACAN off the air, the listing to the bit",
          "[vor][navigation loop]") {
  const harness::Scenario s = vor_dme_example();
  REQUIRE(s.environment.errors.outages.count("mls") == 1);
  REQUIRE(s.environment.errors.outages.at("tacan")[1] == 40);
  const harness::RunResult r = harness::run(program(), s);
  CHECK(differing_words(r, config(r, "fixed"), config(r, "1819")) == 0);
  CHECK(config(r, "fixed").trajectory == config(r, "1819").trajectory);
  const std::size_t columns = r.cells.size();
  const std::size_t navsl = column(r, cell::INAVSL.number), vorok = column(r, cell::IVOROK.number);
  const std::size_t x = column(r, cell::IXVDM.number), y = column(r, cell::IYVDM.number);
  for (const harness::ConfigRun& c : r.configs) {
    INFO("config " << c.name);
    REQUIRE(c.stop.empty());
    REQUIRE(c.frames == 1200);
    double sx = 0, sy = 0;
    int n = 0;
    for (std::size_t k = 0; k < c.frames; ++k) {
      const double t = static_cast<double>(k) * r.frame_s;
      INFO("t " << t);
      CHECK(c.at(k, vorok, columns) == kSet);
      // The TACAN is back at 40 s; the aircraft's clock, a sum of frames, puts the switch within a frame of it.
      if (std::abs(t - 40) > 0.06)
        CHECK(c.at(k, navsl, columns) == (t < 40 ? avionics_fixed::kVorDme : avionics_fixed::kTacan));
      const double ex = c.at(k, x, columns) - flown(c, k, "x"), ey = c.at(k, y, columns) - flown(c, k, "y");
      sx += ex * ex;
      sy += ey * ey;
      ++n;
    }
    const double rms_x = std::sqrt(sx / n), rms_y = std::sqrt(sy / n);
    INFO("VOR/DME fix RMS error x " << rms_x << " ft, y " << rms_y << " ft");
    // At about 5 nmi from the station: the DME's 600 ft along the radial, the radial's 0.71 deg (370 ft)
    // across it, and seed 1975's draws of the station's alignment: within 4 sigma of each.
    CHECK(rms_x < 2400);
    CHECK(rms_y < 1500);
    CHECK(rms_x + rms_y > 10);  // the errors are on
  }
}

TEST_CASE("vor-dme.toml without navaid errors: the VOR/DME fix is the aircraft's position in every form",
          "[vor][navigation loop]") {
  harness::Scenario s = vor_dme_example();
  s.environment.errors.vor = harness::ErrorPreset::none;
  s.environment.errors.tacan = harness::ErrorPreset::none;
  const harness::RunResult r = harness::run(program(), s);
  CHECK(differing_words(r, config(r, "fixed"), config(r, "1819")) == 0);
  const std::size_t columns = r.cells.size();
  const std::size_t x = column(r, cell::IXVDM.number), y = column(r, cell::IYVDM.number);
  for (const harness::ConfigRun& c : r.configs) {
    INFO("config " << c.name);
    double worst = 0;
    for (std::size_t k = 0; k < c.frames; ++k)
      worst = std::max(worst, std::hypot(c.at(k, x, columns) - flown(c, k, "x"), c.at(k, y, columns) - flown(c, k, "y")));
    INFO("worst " << worst << " ft");
    // TACAN's closed-loop bound (tests/routines/navigation_loop.cpp): the words and a frame's motion.
    CHECK(worst < 40);
  }
}

TEST_CASE("the VOR/DME routines' worst 1819A time", "[vor]") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  double worst = 0;
  for (double x = -60000; x <= -1500; x += 500) {
    Block b = block_data();
    receive_vor(b, field, x, 300, 20 - x * std::tan(6 / kDegPerRad));
    set(b, cell::IDS13.number, kSet);  // the TACAN's range lost: the station's DME
    double micros = 0;
    for (std::string_view routine : {"VORTAC", "VORTRY", "VORDME"}) {
      b = emulated.call(routine, b);
      micros += emulated.last().micros;
    }
    worst = std::max(worst, micros);
  }
  INFO("worst VOR/DME time " << worst << " us");
  // TACAN's solution (a square root of up to 17 Newton steps and SINCOS) and the SR switches.
  CHECK(worst > 300);
  CHECK(worst < 2500);
}

TEST_CASE("a navaid's outage_s and the VOR/DME's errors are read, checked and written back", "[vor]") {
  const harness::Scenario s = vor_dme_example();
  const harness::Scenario again = harness::parse_scenario(harness::write_scenario(s), "again.toml");
  CHECK(again.environment.errors.outages == s.environment.errors.outages);
  CHECK(again.environment.errors.outages.at("mls") == std::array<double, 2>{0, 1000});
  const auto with = [](const std::string& table) {
    return harness::parse_scenario("name = \"v\"\n[trim]\nveq_kt = 72.0\nheight_ft = 1500\n" + table, "v.toml");
  };
  const harness::Scenario quiet = with("[environment.vor]\nerrors = \"none\"\nsigc_deg = 0.2\n");
  CHECK(quiet.environment.errors.vor == harness::ErrorPreset::none);
  env::EnvironmentConfig c;
  harness::apply_errors(quiet.environment.errors, c);
  CHECK(c.vor.sigc_deg == 0.2);
  CHECK(c.vor.vakgrd_deg == 0);
  CHECK(c.tacan.vakgrd_deg == env::TacanErrors{}.vakgrd_deg);  // the TACAN's untouched
  CHECK_THROWS_WITH(with("[environment.tacan]\noutage_s = [40.0, 10.0]\n"), Catch::Contains("v.toml:6:12"));
  CHECK_THROWS_WITH(with("[environment.vor]\noutage_s = 3\n"),
                    Catch::Contains("outage_s is [start, end], seconds of operate with 0 <= start < end"));
  CHECK_THROWS_WITH(with("[environment.vor]\nomegal_rps = 0\n"), Catch::Contains("VOR/DME bearing"));
}
