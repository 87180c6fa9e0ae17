// The 4D autopilot (docs/ap4d.md): AP4DLT, AP4DVT and AP4DSP's signs, gains and limits; the three
// forms on random vectors (fixed and listing to the bit on the whole block, float within the declared
// tolerances); and the full-auto rows of MODEIL and APEXEC, frame by frame in the three forms.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "avionics-fixed/program_ap4d.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kSet = -1;
constexpr double kGravity = 32.174, kDegPerRad = 57.29577951308232;

const stoland::Area& area() {
  static const stoland::Area a = stoland::ap4d_area();
  return a;
}

const harness::RoutineSpec& spec_of(std::string_view name) {
  for (const harness::RoutineSpec& r : area().routines)
    if (r.name == name) return r;
  for (const harness::RoutineSpec& r : program().routines)
    if (r.name == name) return r;
  FAIL("no routine " << name);
  throw;
}

// BLOCK DATA with the area's gains (whether or not program() holds the area yet).
Block with_gains() {
  Block b = block_data();
  for (const auto& [number, value] : area().block_data) set(b, number, value);
  return b;
}

// One routine in its three forms on `b`: the listing equal to the fixed form in every cell, the float
// form within the declared tolerance of each cell it writes; b becomes the fixed form's result.
void run(Emulated& emulated, std::string_view name, Block& b) {
  const harness::RoutineSpec& r = spec_of(name);
  const Block fixed = run_fixed(r, b);
  const Block listing = emulated.run(r, b);
  const std::vector<double> floating = run_float(r, b);
  for (int c = 1; c <= static_cast<int>(b.size()); ++c) {
    INFO(name << " cell " << c << ": fixed " << counts(fixed, c) << ", listing " << counts(listing, c));
    CHECK(word_of(fixed, c) == word_of(listing, c));
  }
  for (const int c : written_cells(r)) {
    double lsb = 0;  // counts; a float form that is exact in the word differs by half a count at most
    for (const harness::Tolerance& t : r.tolerances)
      if (const common::CellSpec* s = cell::table().find(t.cell); s != nullptr && s->cell == c) lsb = t.lsb;
    Block one{};
    set_counts(one, c, 1);
    INFO(name << " cell " << c << " float " << floating[static_cast<std::size_t>(c) - 1] << " fixed "
              << physical(fixed, c));
    REQUIRE(std::abs(floating[static_cast<std::size_t>(c) - 1] - physical(fixed, c)) <= (lsb + 1) * physical(one, c));
  }
  b = fixed;
}

void frame(Emulated& emulated, Block& b) {
  for (std::string_view name : {"ENGAGE", "MODEIL", "APEXEC"}) run(emulated, name, b);
}

int button(int mode) { return cell::ID.first() + mode; }

// Engaged and ON, without EBLOCK's default presses: attitude hold, IAS hold.
Block engaged(Emulated& emulated) {
  Block b = with_gains();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IDS07.number, kSet);
  set(b, cell::IDS06.number, kSet);
  set(b, cell::IDS08.number, kSet);
  set(b, button(6), 0);
  set(b, button(9), 0);
  frame(emulated, b);
  frame(emulated, b);
  return b;
}

// The guidance valid: a 5-waypoint trajectory computed, G4DBEG on waypoint 2's segment, a navaid fix.
void guidance_valid(Block& b) {
  set(b, cell::IWPVAL.number, kSet);
  set(b, cell::IWPERR.number, 0);
  set(b, cell::INWP.number, 5);
  set(b, cell::IG4WP.number, 2);
  set(b, cell::IDRFLG.number, 0);
}

double at(const Block& b, const auto& c) { return physical(b, c.number); }

}  // namespace

TEST_CASE("AP4DLT: right of track or moving right banks left, by C7's gains, within IPHHDL", "[ap4d]") {
  Emulated emulated;
  Block b = with_gains();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IRMODE.number, 1);
  set(b, cell::IG4PSR.number, 90);  // the course east: along it x' = y
  set(b, cell::IXDNAV.number, 0);
  set(b, cell::IYDNAV.number, 120);
  set(b, cell::IG4EY.number, 100);
  set(b, cell::IG4PHR.number, 0);
  const double ky = 0.01 / kGravity * kDegPerRad, kyd = 0.16 / kGravity * kDegPerRad;
  run(emulated, "AP4DLT", b);
  CHECK(std::abs(at(b, cell::IG4EYD)) < 0.05);
  CHECK(at(b, cell::IPHCOM) == Approx(-ky * 100).margin(0.02));  // 100 ft right: 1.78 deg left

  set(b, cell::IG4EY.number, 0);
  set(b, cell::IXDNAV.number, 10);  // drifting right of the course at 10 ft/s
  run(emulated, "AP4DLT", b);
  CHECK(at(b, cell::IG4EYD) == Approx(-10).margin(0.05));  // course 90: +x is to the left
  CHECK(at(b, cell::IPHCOM) == Approx(kyd * 10).margin(0.02));

  set(b, cell::IG4PSR.number, 0);  // the course north, the same velocity: 120 ft/s to the right
  set(b, cell::IXDNAV.number, 10);
  set(b, cell::IYDNAV.number, 5);
  set(b, cell::IG4PHR.number, 10);  // an arc's reference bank adds
  run(emulated, "AP4DLT", b);
  CHECK(at(b, cell::IG4EYD) == Approx(5).margin(0.05));
  CHECK(at(b, cell::IPHCOM) == Approx(10 - kyd * 5).margin(0.02));

  SECTION("the limit") {
    set(b, cell::IG4EY.number, 3000);  // limited to 2000 ft: 35.6 deg, beyond the reference bank of 10
    run(emulated, "AP4DLT", b);
    CHECK(at(b, cell::IPHCOM) == Approx(-at(b, cell::IPHHDL)).margin(0.01));
    set(b, cell::IG4EY.number, -3000);
    run(emulated, "AP4DLT", b);
    CHECK(at(b, cell::IPHCOM) == Approx(at(b, cell::IPHHDL)).margin(0.01));
  }
  SECTION("a course beyond 180 deg is the same course") {
    set(b, cell::IG4PSR.number, 360 - 0.5);
    run(emulated, "AP4DLT", b);
    const double beyond = at(b, cell::IG4EYD);
    set(b, cell::IG4PSR.number, -0.5);
    run(emulated, "AP4DLT", b);
    CHECK(at(b, cell::IG4EYD) == Approx(beyond).margin(0.02));
  }
  SECTION("not engaged it writes nothing") {
    set(b, cell::IRMODE.number, 9);
    set(b, cell::IPHCOM.number, 3);
    const Block before = b;
    run(emulated, "AP4DLT", b);
    CHECK(b == before);
  }
}

TEST_CASE("AP4DVT: above the path descends, by K_h e_h / V_g, limited, at IFPARL; synchronised off", "[ap4d]") {
  Emulated emulated;
  Block b = with_gains();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IPMODE.number, 0);
  set(b, cell::IVGND.number, 120);
  set(b, cell::IHDTCM.number, 0);  // level
  set(b, cell::IVPCMD.number, 2);  // the command of the law flying before
  set(b, cell::IG4WP.number, 3);
  set(b, cell::IWPGI.first() + 2, -2);  // IWPGI(3)
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4GC) == 0);
  CHECK(at(b, cell::IG4THR) == Approx(2).margin(0.003));
  CHECK(at(b, cell::IG4INT) == 0);

  set(b, cell::IPMODE.number, 1);
  set(b, cell::IG4EH.number, 10);  // 10 ft above: 0.2 x 10 / 120 rad = 0.955 deg steeper
  const double step = at(b, cell::IFPARL) * 0.05;
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4GC) == Approx(-step).margin(0.003));  // from the present FPA at IFPARL
  CHECK(at(b, cell::ITHCOM) < 2);                            // pitch down: descend
  for (int i = 0; i < 200; ++i) run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4GC) == Approx(-2 - 0.2 * 10 / 120 * kDegPerRad).margin(0.01));

  set(b, cell::IG4EH.number, -10);  // below: shallower
  for (int i = 0; i < 200; ++i) run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4GC) == Approx(-2 + 0.2 * 10 / 120 * kDegPerRad).margin(0.01));

  set(b, cell::IG4EH.number, 150);  // far above: the correction's limit
  for (int i = 0; i < 300; ++i) run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4GC) == Approx(-2 - at(b, cell::IG4GLM)).margin(0.01));
  CHECK(at(b, cell::IG4INT) < 0);  // flying level against -5 deg: the integral pitches down
}

// The backside (docs/ap4d.md, "The backside"): at flaps 40 with the 4D speed engaged the elevator holds
// the speed and TASS's throttle flies G4DBEG's path errors, which AP4DVT writes.
TEST_CASE("AP4DVT backside: the elevator on the 4D speed, the path errors for the throttle; switches continue ITHCOM",
          "[ap4d]") {
  Emulated emulated;
  Block b = with_gains();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IPMODE.number, 1);
  set(b, cell::IATENG.number, 4);  // the 4D speed (IAS select)
  set(b, cell::IDLFLP.number, 40);
  set(b, cell::IVGND.number, 120);
  set(b, cell::IHDTCM.number, -8);
  set(b, cell::IVPCMD.number, 2);  // the command of the frame before
  set(b, cell::IG4WP.number, 3);
  set(b, cell::IWPGI.first() + 2, -4);  // IWPGI(3): the segment's -4 deg
  set(b, cell::IG4EH.number, 20);       // 20 ft above the path
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4BKS) == kSet);
  CHECK(at(b, cell::IBKSID) == kSet);  // for TASS
  CHECK(at(b, cell::IBKHE) == -20);    // the path 20 ft below: less power
  // The altitude rate against the segment's: -8 - 120 tan(-4 deg) to the small angle, 0.38 ft/s.
  CHECK(at(b, cell::IBKHDE) == Approx(-8 + 120 * 4 / kDegPerRad).margin(0.02));
  CHECK(at(b, cell::ITHCOM) == Approx(2).margin(2.0 / 360));  // no jump at the switch
  // Slow (the reference 4 kt above the speed): less pitch, by IKBV, and the integral pitches down.
  set(b, cell::IVCERR.number, 4);
  run(emulated, "AP4DVT", b);
  const double slow = at(b, cell::ITHCOM);
  CHECK(slow == Approx(2 - 4 * at(b, cell::IKBV)).margin(0.05));
  for (int i = 0; i < 100; ++i) run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4BKI) < 0);
  CHECK(at(b, cell::ITHCOM) < slow);
  // Below the flap threshold: the frontside's FPA law, from the present command and FPA.
  const double before = at(b, cell::ITHCOM);
  set(b, cell::IVPCMD.number, before);
  set(b, cell::IDLFLP.number, 15);
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4BKS) == 0);
  CHECK(at(b, cell::IG4BKI) == 0);
  CHECK(at(b, cell::IG4THR) == Approx(before).margin(1.0 / 360));
  CHECK(at(b, cell::IG4GC) == Approx(-8 / 120.0 * kDegPerRad).margin(0.05 + at(b, cell::IFPARL) * 0.05));
  // Not engaged: nothing of the backside is left.
  set(b, cell::IDLFLP.number, 40);
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4BKS) == kSet);
  set(b, cell::IPMODE.number, 14);
  run(emulated, "AP4DVT", b);
  CHECK(at(b, cell::IG4BKS) == 0);
  CHECK(at(b, cell::IG4BKI) == 0);
}

TEST_CASE("AP4DSP: the 4D speed sets IAS select's knob to IG4VC; otherwise the knob is the pilot's", "[ap4d]") {
  Emulated emulated;
  Block b = with_gains();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IATENG.number, 4);
  set(b, cell::IPMODE.number, 1);
  set(b, cell::IASDSP.number, 72);
  set(b, cell::IG4VC.number, 75.5);  // behind the phantom: faster
  run(emulated, "AP4DSP", b);
  CHECK(at(b, cell::IASDSP) == Approx(75.5).margin(0.005));
  set(b, cell::IPMODE.number, 14);  // the glide slope, the lateral still 4D
  set(b, cell::IRMODE.number, 1);
  set(b, cell::IG4VC.number, 70);
  run(emulated, "AP4DSP", b);
  CHECK(at(b, cell::IASDSP) == Approx(70).margin(0.005));
  for (const double mode : {3.0, 0.0, 16.0}) {
    set(b, cell::IATENG.number, mode);
    set(b, cell::IG4VC.number, 60);
    run(emulated, "AP4DSP", b);
    CHECK(at(b, cell::IASDSP) == Approx(70).margin(0.005));
  }
  set(b, cell::IATENG.number, 4);
  set(b, cell::IRMODE.number, 9);  // no axis in 4D: IAS select of the pilot's knob
  run(emulated, "AP4DSP", b);
  CHECK(at(b, cell::IASDSP) == Approx(70).margin(0.005));
}

TEST_CASE("AP4D: the three forms on random vectors, fixed and listing to the bit, float within tolerance", "[ap4d]") {
  Emulated emulated;
  std::mt19937_64 rng(8);
  for (const harness::RoutineSpec& r : area().routines) {
    double least = 1e9, most = 0;
    for (int i = 0; i < 300; ++i) {
      Block b = random_vector(r, rng);
      INFO(r.name << " vector " << i);
      run(emulated, r.name, b);
      least = std::min(least, emulated.last().micros);
      most = std::max(most, emulated.last().micros);
    }
    WARN(r.name << ": " << least << " to " << most << " us a call (the emulator, 1219 timings)");
    CHECK(most < 1500);  // 3 % of the 50 ms frame
  }
}

TEST_CASE("full auto: ID(2) arms mode 1 on three axes, engaged once the guidance is valid", "[ap4d][modes]") {
  Emulated emulated;
  Block b = engaged(emulated);
  set(b, button(1), kSet);
  frame(emulated, b);
  CHECK(at(b, cell::ID) == 0);  // ID(1) stays clear
  CHECK(physical(b, button(1)) == 0);
  CHECK(at(b, cell::IPARM) == 1);
  CHECK(at(b, cell::IRARM) == 1);
  CHECK(at(b, cell::IATARM) == 1);
  CHECK(at(b, cell::IPMODE) == 0);  // no guidance: armed, attitude hold and IAS hold fly on
  CHECK(at(b, cell::IRMODE) == 0);
  CHECK(at(b, cell::IATENG) == 3);
  for (int i = 0; i < 5; ++i) frame(emulated, b);
  CHECK(at(b, cell::IPARM) == 1);

  SECTION("each condition of the guidance holds the arms") {
    for (int missing = 0; missing < 4; ++missing) {
      Block g = b;
      guidance_valid(g);
      if (missing == 0) set(g, cell::IWPVAL.number, 0);
      if (missing == 1) set(g, cell::IWPERR.number, 3);
      if (missing == 2) set(g, cell::IG4WP.number, 0);
      if (missing == 3) set(g, cell::IDRFLG.number, kSet);
      frame(emulated, g);
      INFO("condition " << missing);
      CHECK(at(g, cell::IPMODE) == 0);
      CHECK(at(g, cell::IRMODE) == 0);
      CHECK(at(g, cell::IATENG) == 3);
    }
  }

  guidance_valid(b);
  frame(emulated, b);
  CHECK(at(b, cell::IPMODE) == 1);
  CHECK(at(b, cell::IRMODE) == 1);
  CHECK(at(b, cell::IATENG) == 4);  // the 4D speed: IAS select on G4DBEG's IG4VC
  CHECK(at(b, cell::IPARM) == 0);
  CHECK(at(b, cell::IRARM) == 0);
  CHECK(at(b, cell::IATARM) == 0);

  SECTION("the MLS button in 4D arms the glide slope behind it; it engages on the last segment") {
    set(b, cell::IHCG.number, 1500);  // above IG4GSH: the handover waits for the band
    set(b, button(14), kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 1);
    CHECK(at(b, cell::IG4GSA) == kSet);
    set(b, cell::IDS14.number, kSet);
    set(b, cell::IBTAGS.number, 0.05);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 1);  // not the last segment yet
    set(b, cell::IG4WP.number, 5);
    set(b, cell::IBTAGS.number, 0.3);  // outside the band
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 1);
    set(b, cell::IDS14.number, 0);
    set(b, cell::IBTAGS.number, 0.05);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 1);  // no valid elevation
    set(b, cell::IDS14.number, kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 14);
    CHECK(at(b, cell::IG4GSA) == 0);
    CHECK(at(b, cell::IRMODE) == 1);
    CHECK(at(b, cell::IATENG) == 4);
  }

  SECTION("below IG4GSH the glide slope behind 4D engages on the last segment outside the band too") {
    set(b, button(14), kSet);
    frame(emulated, b);
    set(b, cell::IG4WP.number, 5);
    set(b, cell::IDS14.number, kSet);
    set(b, cell::IBTAGS.number, 0.3);  // outside the band
    set(b, cell::IHCG.number, 701);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 1);
    SECTION("IG4GSH 0 waits for the band at any height") {
      set(b, cell::IG4GSH.number, 0);
      set(b, cell::IHCG.number, 300);
      frame(emulated, b);
      CHECK(at(b, cell::IPMODE) == 1);
    }
    SECTION("below it") {
      set(b, cell::IHCG.number, 699);
      frame(emulated, b);
      CHECK(at(b, cell::IPMODE) == 14);
      CHECK(at(b, cell::IG4GSA) == 0);
      CHECK(at(b, cell::IGSCPD) == kSet);  // captured: PAMLS's check and its band are passed
    }
  }
  SECTION("another vertical mode leaves 4D and drops the glide slope behind it; the 4D speed stays") {
    set(b, button(14), kSet);
    frame(emulated, b);
    set(b, button(6), kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 6);
    CHECK(at(b, cell::IG4GSA) == 0);
    CHECK(at(b, cell::IRMODE) == 1);
    CHECK(at(b, cell::IATENG) == 4);
  }
  SECTION("the go-around overrides 4D") {
    set(b, button(14), kSet);
    frame(emulated, b);
    set(b, cell::IDS214.number, kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 16);
    CHECK(at(b, cell::IRMODE) == 16);
    CHECK(at(b, cell::IATENG) == 16);
    CHECK(at(b, cell::IG4GSA) == 0);
  }
  SECTION("IAS hold pressed in 4D ends the 4D speed") {
    set(b, button(3), kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IATENG) == 3);
    CHECK(at(b, cell::IPMODE) == 1);
  }
}

TEST_CASE("full auto: the deck's order, MLS (cycle 10) before FULL AUTO (cycle 30), keeps the glide slope armed",
          "[ap4d][modes]") {
  Emulated emulated;
  Block b = engaged(emulated);
  guidance_valid(b);
  set(b, button(14), kSet);
  frame(emulated, b);
  CHECK(at(b, cell::IPMODE) == 14);  // PAMLS engaged, arming (as today)
  set(b, button(1), kSet);
  frame(emulated, b);
  CHECK(at(b, cell::IPMODE) == 1);
  CHECK(at(b, cell::IG4GSA) == kSet);
  CHECK(at(b, cell::IRMODE) == 1);
  CHECK(at(b, cell::IATENG) == 4);

  SECTION("full auto without the autothrottle switch: the axes, no 4D speed") {
    Block off = engaged(emulated);
    set(off, cell::IDS08.number, 0);
    guidance_valid(off);
    set(off, button(1), kSet);
    frame(emulated, off);
    CHECK(at(off, cell::IPMODE) == 1);
    CHECK(at(off, cell::IRMODE) == 1);
    CHECK(at(off, cell::IATENG) == 0);
  }
  SECTION("the autopilot disengaged drops 4D and the glide slope behind it") {
    set(b, cell::IDS06.number, 0);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 0);
    set(b, cell::IDS06.number, kSet);
    frame(emulated, b);
    CHECK(at(b, cell::IPMODE) == 0);
    CHECK(at(b, cell::IG4GSA) == 0);
  }
}

namespace {

// The shipped trajectory flown in full auto by the float and fixed forms (G4DBEG is in the frame after
// WPINTZ): the deck's MLS press at cycle 10 and FULL AUTO at cycle 30 (section 4.2), for a minute.
harness::RunResult full_auto_run(harness::ErrorPreset navaids) {
  {
    harness::Scenario s =
        harness::load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/stol-terminal-area.toml");
    s.duration_s = 60;
    s.mode = harness::CompareMode::independent;
    s.configs = {harness::Configuration::uniform(harness::Form::fixed),
                 harness::Configuration::uniform(harness::Form::floating)};
    harness::Event mls;
    mls.cycle = 10;
    mls.time_s = 9 * 0.05;  // operate frame N at (N - 1) frames (scenario.cpp)
    mls.set = {{"ID(15)", kSet, {}}};
    harness::Event full;
    full.cycle = 30;
    full.time_s = 29 * 0.05;
    full.set = {{"ID(2)", kSet, {}}};
    s.events.push_back(mls);
    s.events.push_back(full);
    s.environment.errors.mls = navaids;
    s.environment.errors.tacan = navaids;
    return harness::run(stoland::program(), s);
  }
}

std::size_t column(const harness::RunResult& r, int number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

}  // namespace

TEST_CASE("full auto flies the STOL terminal-area trajectory: WPINTZ, G4DBEG and the 4D laws in the loop",
          "[ap4d][loop]") {
  // Without the navaids' errors the laws' own tracking; with them (the scenario's), the TACAN fix's.
  const bool exact = GENERATE(true, false);
  const harness::RunResult r = full_auto_run(exact ? harness::ErrorPreset::none : harness::ErrorPreset::reconstructed);
  const std::size_t n = r.cells.size();
  const std::size_t pmode = column(r, cell::IPMODE.number), rmode = column(r, cell::IRMODE.number),
                    ateng = column(r, cell::IATENG.number), ey = column(r, cell::IG4EY.number),
                    eh = column(r, cell::IG4EH.number), wp = column(r, cell::IG4WP.number),
                    ds = column(r, cell::IG4DS.number), gsa = column(r, cell::IG4GSA.number),
                    psr = column(r, cell::IG4PSR.number), xnav = column(r, cell::IXNAV.number),
                    ynav = column(r, cell::IYNAV.number), hnav = column(r, cell::IHNAV.number);
  constexpr std::size_t kHeight = 6, kX = 8, kY = 9;  // harness::kTrajectory
  for (const harness::ConfigRun& c : r.configs) {
    INFO(c.name << (exact ? ", exact navaids" : ", navaid errors"));
    REQUIRE(c.frames > 1000);
    std::size_t engaged = c.frames;
    // The errors G4DBEG sees are on the navigation's position; the aircraft's own are those less the
    // navigation error across the reference course (and in height).
    double worst_y = 0, worst_h = 0, worst_true_y = 0, worst_true_h = 0;
    for (std::size_t k = 0; k < c.frames; ++k) {
      if (engaged == c.frames && c.at(k, pmode, n) == 1) engaged = k;
      if (engaged == c.frames) continue;
      CHECK(c.at(k, pmode, n) == 1);  // the glide slope waits behind 4D: not the last segment yet
      CHECK(c.at(k, rmode, n) == 1);
      CHECK(c.at(k, ateng, n) == 4);
      CHECK(c.at(k, gsa, n) == kSet);
      if (k < engaged + 400) continue;  // 20 s to settle from the engagement
      const double* t = &c.trajectory[k * harness::kTrajectory.size()];
      const double course = c.at(k, psr, n) / kDegPerRad;
      const double across =
          (c.at(k, ynav, n) - t[kY]) * std::cos(course) - (c.at(k, xnav, n) - t[kX]) * std::sin(course);
      worst_y = std::max(worst_y, std::abs(c.at(k, ey, n)));
      worst_h = std::max(worst_h, std::abs(c.at(k, eh, n)));
      worst_true_y = std::max(worst_true_y, std::abs(c.at(k, ey, n) - across));
      worst_true_h = std::max(worst_true_h, std::abs(c.at(k, eh, n) - (c.at(k, hnav, n) - t[kHeight])));
    }
    const std::size_t last = c.frames - 1;
    WARN(c.name << (exact ? ", exact navaids" : ", navaid errors") << ": engaged at frame " << engaged
                << "; from 20 s on, G4DBEG's |IG4EY| <= " << worst_y << " ft and |IG4EH| <= " << worst_h
                << " ft; the aircraft's own " << worst_true_y << " ft and " << worst_true_h << " ft; at 60 s waypoint "
                << c.at(last, wp, n) << ", along-track " << c.at(last, ds, n) << " ft");
    CHECK(engaged <= 32);           // the frame after the press: the guidance is valid from the first frames
    CHECK(c.at(last, wp, n) >= 3);  // past the first turn's arc
    if (exact) {
      CHECK(worst_true_y < 150);
      CHECK(worst_true_h < 50);
    }
  }
}
