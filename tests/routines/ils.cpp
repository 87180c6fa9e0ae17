// The ILS routines (VHFILS, SBILS) in their three forms on the ILS signals the aircraft side's Vhfils
// generates from the one Airfield, with the MLS DME's range: the fix along straight-in approaches
// against the true position without errors, CAT III's fix errors against CAT I's, the validity limits,
// and VLDNAV's ILS selection (IILSSL). Every run checks the fixed form against the 1819A listing word
// for word.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/ils.hpp"
#include "aircraft/environment/mls.hpp"
#include "aircraft/units.hpp"
#include "avionics-fixed/ils.hpp"
#include "avionics-fixed/navigation.hpp"
#include "fixed/fixed.hpp"
#include "avionics-fixed/program.hpp"
#include "harness/avionics.hpp"
#include "harness/navaid_errors.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "harness/util2.hpp"
#include "random/random.hpp"
#include "support/error.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;
constexpr double kCycle = 0.05;

struct Point {
  double x, y, h;
  Eigen::Vector3d runway() const { return {x, y, -h}; }
};

// A -6 deg straight-in approach, `lateral` ft right of the centreline, 20 ft over the GPIP.
std::vector<Point> approach(double from_x, double to_x, double lateral) {
  std::vector<Point> points;
  for (double x = from_x; x <= to_x; x += 500) points.push_back({x, lateral, 20 - x * std::tan(6 / kDegPerRad)});
  return points;
}

// The ILS signals at `p` and the MLS DME's exact range, as UTIL2 hands them over.
void receive(Block& b, env::Vhfils& ils, const env::Airfield& field, const Point& p) {
  const env::IlsSignals s = ils.generate(p.runway(), kCycle);
  const env::AntennaView dme = env::view_from(field.mls.dme, p.runway());
  set(b, cell::ILOCDM.number, s.localizer_ddm);
  set(b, cell::IGSDM.number, s.glideslope_ddm);
  set(b, cell::ILOCVL.number, s.localizer_valid ? kSet : 0);
  set(b, cell::IGSVL.number, s.glideslope_valid ? kSet : 0);
  set(b, cell::IDMMLS.number, dme.range_ft);
  set(b, cell::IDMVAL.number, dme.in_coverage ? kSet : 0);
}

struct Errors {
  double x = 0, y = 0, h = 0;
  void add(double ex, double ey, double eh) {
    x = std::max(x, std::abs(ex));
    y = std::max(y, std::abs(ey));
    h = std::max(h, std::abs(eh));
  }
};

// SBILS's fix on the last height: three frames at one point let it settle as frames along a
// flight would.
constexpr int kSettle = 3;

env::IlsErrors exact() { return env::IlsErrors{}; }

}  // namespace

TEST_CASE("SBILS lands on the true position without ILS errors in every form, the listing to the bit") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  env::Vhfils ils(field.ils, exact(), random::Seed{1});
  Errors fixed_errors, float_errors;
  int fixes = 0;
  for (double lateral : {0.0, -150.0, 150.0}) {
    Block b = block_data();
    std::vector<double> floating;
    for (const Point& p : approach(-30000, -2000, lateral)) {
      receive(b, ils, field, p);
      b = run(emulated, "VHFILS", b).fixed;
      REQUIRE(physical(b, cell::IILSOK.number) == kSet);
      Ran r{};
      for (int i = 0; i < kSettle; ++i) {
        r = run(emulated, "SBILS", b);
        b = r.fixed;
      }
      fixed_errors.add(r.at(cell::IXILS.number) - p.x, r.at(cell::IYILS.number) - p.y, r.at(cell::IHILS.number) - p.h);
      float_errors.add(r.float_at(cell::IXILS.number) - p.x, r.float_at(cell::IYILS.number) - p.y,
                       r.float_at(cell::IHILS.number) - p.h);
      ++fixes;
    }
  }
  INFO(fixes << " fixes; float: x " << float_errors.x << ", y " << float_errors.y << ", h " << float_errors.h
             << " ft; fixed: x " << fixed_errors.x << ", y " << fixed_errors.y << ", h " << fixed_errors.h << " ft");
  // The float form solves on the words: the DME's 4 ft count, the angles' 1/360 deg (1.5 ft at 30000 ft).
  CHECK(float_errors.x < 3);
  CHECK(float_errors.y < 2);
  CHECK(float_errors.h < 2);
  // The fixed form adds SINCOS's and TANGNT's counts and the square roots' 4 ft counts.
  CHECK(fixed_errors.x < 8);
  CHECK(fixed_errors.y < 6);
  CHECK(fixed_errors.h < 4);
  CHECK(fixed_errors.x > 0);
}

TEST_CASE("SBILS: a CAT III ILS fixes the aircraft closer than a CAT I one") {
  const env::Airfield field = env::stoland_airfield();
  const Point p{-6036, -12, 632};  // the report's Example 2 state, on the -6 deg path
  const auto rms_errors = [&](env::IlsCategory category) {
    double y2 = 0, h2 = 0;
    constexpr int kRuns = 200;
    for (int seed = 1; seed <= kRuns; ++seed) {
      env::Vhfils ils(field.ils, env::IlsErrors::of_category(category, field.ils),
                      random::Seed{static_cast<std::uint64_t>(seed)});
      Block b = block_data();
      receive(b, ils, field, p);
      avionics_fixed::vhfils<fixed::untraced>(b);
      REQUIRE(physical(b, cell::IILSOK.number) == kSet);
      for (int i = 0; i < kSettle; ++i) avionics_fixed::sbils<fixed::untraced>(b);
      const double ey = physical(b, cell::IYILS.number) - p.y, eh = physical(b, cell::IHILS.number) - p.h;
      y2 += ey * ey;
      h2 += eh * eh;
    }
    return std::pair{std::sqrt(y2 / kRuns), std::sqrt(h2 / kRuns)};
  };
  const auto [y1, h1] = rms_errors(env::IlsCategory::one);
  const auto [y3, h3] = rms_errors(env::IlsCategory::three);
  INFO("CAT I: y " << y1 << " ft, h " << h1 << " ft RMS; CAT III: y " << y3 << " ft, h " << h3 << " ft RMS");
  CHECK(y3 < 0.6 * y1);
  CHECK(h3 < 0.8 * h1);
  CHECK(y1 > 20);  // CAT I's 35 ft alignment at the threshold, 3 times as far out
  CHECK(h1 > 5);
}

TEST_CASE("VHFILS: the ILS is usable with both flags and both DDMs within full scale") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::ILOCVL.number, kSet);
  set(b, cell::IGSVL.number, kSet);
  set(b, cell::ILOCDM.number, 0.1);
  set(b, cell::IGSDM.number, -0.1);
  Ran r = run(emulated, "VHFILS", b);
  CHECK(r.at(cell::IILSOK.number) == kSet);
  // 0.1 DDM of a 3 deg half sector at DDM 0.155; the glide slope's 0.72 deg half sector at 0.0875.
  CHECK(r.at(cell::ILOCAN.number) == Approx(0.1 * 3 / 0.155).margin(0.01));
  CHECK(r.at(cell::IGSANG.number) == Approx(6 - 0.1 * 0.72 / 0.0875).margin(0.01));
  CHECK(r.float_at(cell::ILOCAN.number) == Approx(0.1 * 3 / 0.155).margin(0.01));
  for (auto [ddm_cell, value] : {std::pair{cell::ILOCDM.number, 0.16}, std::pair{cell::ILOCDM.number, -0.16},
                                 std::pair{cell::IGSDM.number, 0.18}, std::pair{cell::IGSDM.number, -0.18}}) {
    Block beyond = b;
    set(beyond, ddm_cell, value);
    r = run(emulated, "VHFILS", beyond);
    CHECK(r.at(cell::IILSOK.number) == 0);
    CHECK(r.float_at(cell::IILSOK.number) == 0);
  }
  for (int flag : {cell::ILOCVL.number, cell::IGSVL.number}) {
    Block lost = b;
    set(lost, flag, 0);
    CHECK(run(emulated, "VHFILS", lost).at(cell::IILSOK.number) == 0);
  }
}

TEST_CASE("SBILS without a usable ILS keeps its fix") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IXILS.number, -5000);
  set(b, cell::IHILS.number, 500);
  set(b, cell::IDMMLS.number, 8000);
  set(b, cell::IGSANG.number, 6);
  const Ran r = run(emulated, "SBILS", b);
  CHECK(r.at(cell::IXILS.number) == Approx(-5000).margin(4));
  CHECK(r.at(cell::IHILS.number) == Approx(500).margin(0.25));
  CHECK(r.float_at(cell::IXILS.number) == Approx(-5000).margin(4));
}

TEST_CASE("VLDNAV selects the ILS while IILSSL asks for it and VHFILS finds it usable") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAZVAL.number, kSet);
  set(b, cell::IDMVAL.number, kSet);
  set(b, cell::IMLSTM.number, physical(b, cell::IMLSDL.number));  // MLS selectable
  set(b, cell::IILSOK.number, kSet);
  CHECK(run(emulated, "VLDNAV", b).at(cell::INAVSL.number) == avionics_fixed::kMls);  // not selected
  set(b, cell::IILSSL.number, kSet);
  Ran r = run(emulated, "VLDNAV", b);
  CHECK(r.at(cell::INAVSL.number) == avionics_fixed::kIls);
  CHECK(r.float_at(cell::INAVSL.number) == avionics_fixed::kIls);
  CHECK(r.at(cell::IDRFLG.number) == 0);
  set(b, cell::IILSOK.number, 0);  // selected but not usable: the MLS again
  CHECK(run(emulated, "VLDNAV", b).at(cell::INAVSL.number) == avionics_fixed::kMls);
}

TEST_CASE("The ILS sites in BLOCK DATA are the aircraft side's antennas") {
  const env::Airfield field = env::stoland_airfield();
  const Block b = block_data();
  const auto& gs = field.ils.glideslope.position_ft;
  CHECK(physical(b, cell::IXILG.number) == Approx(gs.x()).margin(4));
  CHECK(physical(b, cell::IYILG.number) == Approx(gs.y()).margin(4));
  CHECK(physical(b, cell::IHILG.number) == Approx(-gs.z()).margin(0.25));
  CHECK(physical(b, cell::IGPANG.number) == Approx(field.ils.glide_path_rad * kDegPerRad).margin(1.0 / 360));
  // The localizer at the DME whose range SBILS takes.
  CHECK(field.ils.localizer.position_ft.x() == field.mls.dme.position_ft.x());
  CHECK(field.ils.localizer.position_ft.y() == field.mls.dme.position_ft.y());
}

namespace {

struct Flown {
  harness::RunResult result;
  std::size_t column(int cell_number) const {
    const auto at = std::find(result.cells.begin(), result.cells.end(), cell_number);
    REQUIRE(at != result.cells.end());
    return static_cast<std::size_t>(at - result.cells.begin());
  }
};

// The example, in its fixed and 1819A configurations (the float one is `sharp compare`'s).
Flown fly_example(bool ils_from_start) {
  harness::Scenario s = harness::load_scenario(SHARP_SOURCE_DIR "/examples/navigation/mls-vs-ils.toml");
  std::erase_if(s.configs, [](const harness::Configuration& c) { return c.name == "float"; });
  REQUIRE(s.configs.size() == 2);
  if (ils_from_start) {
    s.events.clear();
    for (harness::CellValue& v : s.cells)
      if (v.cell == "IILSSL") v.value = kSet;
  }
  s.tracing = harness::Tracing::off;
  return {harness::run(program(), s)};
}

constexpr std::size_t kHeight = 6, kX = 8, kY = 9;  // harness::kTrajectory's columns

}  // namespace

TEST_CASE("examples/navigation/mls-vs-ils.toml: VLDNAV takes the ILS at 15 s, its CAT II fix on the aircraft") {
  const Flown f = fly_example(false);
  const std::size_t columns = f.result.cells.size(), variables = harness::kTrajectory.size();
  const std::size_t navsl = f.column(cell::INAVSL.number);
  const std::array<std::size_t, 3> fix{f.column(cell::IXILS.number), f.column(cell::IYILS.number),
                                       f.column(cell::IHILS.number)};
  const std::size_t ymls = f.column(cell::IYMLS.number), hmls = f.column(cell::IHMLS.number);
  const harness::ConfigRun& fixed_run = f.result.configs[0];
  const harness::ConfigRun& emulated_run = f.result.configs[1];
  REQUIRE(fixed_run.frames == 600);
  REQUIRE(emulated_run.frames == fixed_run.frames);
  double x2 = 0, y2 = 0, h2 = 0, x_worst = 0, mls_y2 = 0, mls_h2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < fixed_run.frames; ++k) {
    const double t = static_cast<double>(k) * 0.05;
    const double selected = fixed_run.at(k, navsl, columns);
    if (t < 14.99) CHECK(selected != avionics_fixed::kIls);
    if (t > 15.01) CHECK(selected == avionics_fixed::kIls);
    for (std::size_t c : fix) REQUIRE(fixed_run.bits[k * columns + c] == emulated_run.bits[k * columns + c]);
    if (k < 40) continue;  // SBILS settled on its own height
    // The fix is written in frame k from the signals at the start of frame k (the trajectory's row).
    const double* truth = &fixed_run.trajectory[k * variables];
    const double ex = fixed_run.at(k, fix[0], columns) - truth[kX];
    const double ey = fixed_run.at(k, fix[1], columns) - truth[kY];
    const double eh = fixed_run.at(k, fix[2], columns) - truth[kHeight];
    x_worst = std::max(x_worst, std::abs(ex));
    x2 += ex * ex;
    y2 += ey * ey;
    mls_y2 += std::pow(fixed_run.at(k, ymls, columns) - truth[kY], 2);
    mls_h2 += std::pow(fixed_run.at(k, hmls, columns) - truth[kHeight], 2);
    h2 += eh * eh;
    ++n;
  }
  const double x_rms = std::sqrt(x2 / n), y_rms = std::sqrt(y2 / n), h_rms = std::sqrt(h2 / n);
  INFO("ILS fix, CAT II, seed 1975: x RMS " << x_rms << " ft (worst " << x_worst << " ft), y RMS " << y_rms
                                            << " ft, h RMS " << h_rms << " ft; MLS y RMS " << std::sqrt(mls_y2 / n)
                                            << " ft, h RMS " << std::sqrt(mls_h2 / n) << " ft");
  // CAT II's 25 ft alignment (2 sigma at the threshold) grows to 60 ft at 9000 ft from the localizer;
  // the glide path's 0.075 of 6 deg is 50 ft (2 sigma) at 6000 ft; x is the MLS DME's (MODILS: bias
  // sigma 20 ft, white 20 ft, so 3.5 sigma of white on a 2 sigma bias at worst).
  CHECK(y_rms < 80);
  CHECK(h_rms < 60);
  CHECK(x_rms < 50);
  CHECK(x_worst < 120);
  // The MLS's MODILS angles (0.05 deg azimuth bias sigma against CAT II's 0.24 deg) fix y closer.
  CHECK(std::sqrt(mls_y2 / n) < y_rms);

  const Flown from_start = fly_example(true);
  const harness::ConfigRun& ils_run = from_start.result.configs[0];
  REQUIRE(ils_run.frames == fixed_run.frames);
  for (std::size_t k = 0; k < ils_run.frames; ++k) {
    CHECK(ils_run.at(k, navsl, columns) == avionics_fixed::kIls);
    // The same flight and the same fixes: only the selection differs.
    CHECK(ils_run.trajectory[k * variables + kX] == fixed_run.trajectory[k * variables + kX]);
    CHECK(ils_run.bits[k * columns + fix[2]] == fixed_run.bits[k * columns + fix[2]]);
  }
}

namespace {

constexpr const char* kTrimOnly = R"(
[trim]
veq_kt = 72.15
height_ft = 600
gamma_deg = -6.0
flaps_deg = 40
)";

std::string scenario_error(const std::string& text) {
  try {
    harness::parse_scenario(text, "s.toml");
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("[environment.ils] category: read, written back, and refused with its position") {
  const harness::Scenario plain = harness::parse_scenario(kTrimOnly, "s.toml");
  CHECK(plain.environment.errors.ils == env::IlsCategory::one);
  CHECK(harness::write_scenario(plain).find("environment.ils") == std::string::npos);  // the default
  const harness::Scenario s =
      harness::parse_scenario(std::string(kTrimOnly) + "\n[environment.ils]\ncategory = \"III\"\n", "s.toml");
  CHECK(s.environment.errors.ils == env::IlsCategory::three);
  const harness::Scenario again = harness::parse_scenario(harness::write_scenario(s), "again.toml");
  CHECK(again.environment.errors.ils == env::IlsCategory::three);
  // The category reaches the run's environment: CAT III's alignment.
  env::EnvironmentConfig c;
  harness::apply_errors(s.environment.errors, c);
  REQUIRE(c.ils);
  CHECK(c.ils->localizer.bias.sigma == Approx(5.0 / 3000));
  CHECK(scenario_error(std::string(kTrimOnly) + "\n[environment.ils]\ncategory = \"IV\"\n") ==
        "s.toml:9:12: environment: ILS category must be \"I\", \"II\" or \"III\" (got \"IV\")");
  CHECK(scenario_error(std::string(kTrimOnly) + "\n[environment.ils]\ncat = \"II\"\n") ==
        "s.toml:9:1: unknown key 'cat' in [environment.ils] (known: category)");
}

TEST_CASE("UTIL2 delivers the ILS receivers' DDMs and flags at their scales") {
  harness::Avionics avionics(stoland::program(), harness::Configuration::uniform(harness::Form::fixed), nullptr);
  harness::Util2 util2(stl::table(), {});
  harness::InterfaceSignals s;
  s.ils.localizer_ddm = -0.05;
  s.ils.glideslope_ddm = 0.125;
  s.ils.localizer_valid = true;
  s.ils.glideslope_valid = false;
  s.operate = true;
  util2.send(s, avionics);
  CHECK(avionics.word(cell::ILOCDM.number).value() == -3277);  // 2**16 per unit, rounded
  CHECK(avionics.word(cell::IGSDM.number).value() == 8192);
  CHECK(avionics.word(cell::ILOCVL.number).value() == -1);
  CHECK(avionics.word(cell::IGSVL.number).value() == 0);
}

TEST_CASE("VHFILS and SBILS take a few ms of the 50 ms frame at worst") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  env::Vhfils ils(field.ils, exact(), random::Seed{1});
  double worst = 0;
  Block b = block_data();
  for (const Point& p : approach(-60000, -1000, 150)) {
    receive(b, ils, field, p);
    double micros = 0;
    for (std::string_view routine : {"VHFILS", "SBILS"}) {
      b = emulated.call(routine, b);
      micros += emulated.last().micros;
    }
    worst = std::max(worst, micros);
  }
  INFO("worst ILS time " << worst << " us");
  // Two square roots of up to 17 Newton steps, SINCOS and TANGNT.
  CHECK(worst > 300);
  CHECK(worst < 4000);
}
