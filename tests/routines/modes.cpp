// The mode logic (docs/autopilot-modes.md): MODEIL's STANDBY/ON sequence, presses and priority,
// APEXEC's arm and engage, interlocks, go-around, altitude capture reversion, a deck's IATENG, and
// INPUT's IMDSWT presses engaged. Every frame runs each routine in its three forms: the fixed form
// and the listing to the bit, the float form equal in every cell the routine writes.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kSet = -1;
constexpr double kOn = -1, kStandby = 1;

// The button of mode n.
int button(int mode) { return cell::ID.first() + mode; }

// One routine in its three forms on `b`; b becomes the fixed form's result.
void run(Emulated& emulated, std::string_view name, Block& b) {
  const harness::RoutineSpec& r = program().routine(name);
  const Block fixed = run_fixed(r, b);
  const Block listing = emulated.run(r, b);
  const std::vector<double> floating = run_float(r, b);
  for (int c = 1; c <= static_cast<int>(b.size()); ++c) {
    INFO(name << " cell " << c);
    REQUIRE(word_of(fixed, c) == word_of(listing, c));
  }
  for (const int c : written_cells(r)) {
    INFO(name << " cell " << c);
    REQUIRE(floating[static_cast<std::size_t>(c) - 1] == physical(fixed, c));
  }
  b = fixed;
}

// One frame of the mode logic: ENGAGE (IAPEN from the switches), MODEIL, APEXEC.
void frame(Emulated& emulated, Block& b) {
  for (std::string_view name : {"ENGAGE", "MODEIL", "APEXEC"}) run(emulated, name, b);
}

// BLOCK DATA in operate, with the SAS, auto and autothrottle switches set.
Block switched_on() {
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IDS07.number, kSet);
  set(b, cell::IDS06.number, kSet);
  set(b, cell::IDS08.number, kSet);
  return b;
}

// Switched on, without EBLOCK's default presses, and past the STANDBY/ON frames: flying attitude
// hold with the autothrottle in IAS hold.
Block on_without_defaults(Emulated& emulated) {
  Block b = switched_on();
  set(b, button(6), 0);
  set(b, button(9), 0);
  frame(emulated, b);
  frame(emulated, b);
  return b;
}

struct Modes {
  double pitch, roll, throttle;
};
Modes modes(const Block& b) {
  return {physical(b, cell::IPMODE.number), physical(b, cell::IRMODE.number), physical(b, cell::IATENG.number)};
}

}  // namespace

TEST_CASE("MODEIL: off in I.C. (presses wait), STANDBY in the first operate frame, ON in the next", "[modes]") {
  Emulated emulated;
  Block b = switched_on();
  set(b, cell::IMODE.number, -1);
  for (int i = 0; i < 3; ++i) frame(emulated, b);
  CHECK(physical(b, cell::IONSTB.number) == 0);
  CHECK(physical(b, button(6)) == kSet);  // EBLOCK's altitude hold press waits
  CHECK(physical(b, cell::IPARM.number) == 0);
  CHECK(modes(b).pitch == 0);
  CHECK(modes(b).throttle == 0);

  set(b, cell::IMODE.number, 1);
  frame(emulated, b);
  CHECK(physical(b, cell::IONSTB.number) == kStandby);
  CHECK(physical(b, button(0)) == kSet);  // the program presses STANDBY/ON
  CHECK(physical(b, button(6)) == kSet);
  CHECK(modes(b).pitch == 0);
  CHECK(modes(b).throttle == 0);

  frame(emulated, b);
  CHECK(physical(b, cell::IONSTB.number) == kOn);
  CHECK(physical(b, button(0)) == 0);

  set(b, cell::IMODE.number, -1);  // back to I.C.: off, and STANDBY again in the next operate frame
  frame(emulated, b);
  CHECK(physical(b, cell::IONSTB.number) == 0);
  CHECK(modes(b).pitch == 0);
  set(b, cell::IMODE.number, 1);
  frame(emulated, b);
  CHECK(physical(b, cell::IONSTB.number) == kStandby);
}

TEST_CASE("defaults (section 4.3 (8)): with no discrete set, altitude hold, heading hold and IAS hold", "[modes]") {
  Emulated emulated;
  Block b = switched_on();
  frame(emulated, b);
  frame(emulated, b);
  CHECK(modes(b).pitch == 6);
  CHECK(modes(b).roll == 9);
  CHECK(modes(b).throttle == 3);
  CHECK(physical(b, button(6)) == 0);  // the presses are taken
  CHECK(physical(b, button(9)) == 0);
  for (int i = 0; i < 20; ++i) frame(emulated, b);
  CHECK(modes(b).pitch == 6);
  CHECK(modes(b).roll == 9);
  CHECK(modes(b).throttle == 3);

  SECTION("without the autothrottle switch, no autothrottle") {
    Block off = switched_on();
    set(off, cell::IDS08.number, 0);
    for (int i = 0; i < 3; ++i) frame(emulated, off);
    CHECK(modes(off).pitch == 6);
    CHECK(modes(off).roll == 9);
    CHECK(modes(off).throttle == 0);
  }
  SECTION("a deck clearing cell 1307 and setting 1309 flies FPA hold (Table 4.3)") {
    Block deck = switched_on();
    set(deck, 1307, 0);
    set(deck, 1309, kSet);
    for (int i = 0; i < 3; ++i) frame(emulated, deck);
    CHECK(modes(deck).pitch == 8);
    CHECK(modes(deck).roll == 9);
  }
}

TEST_CASE("each mode button engages its mode on its axis, and the press is taken", "[modes]") {
  Emulated emulated;
  const Block on = on_without_defaults(emulated);
  CHECK(modes(on).pitch == 0);
  CHECK(modes(on).roll == 0);
  CHECK(modes(on).throttle == 3);
  struct Press {
    int mode;
    Modes expected;
  };
  for (const Press& p : std::vector<Press>{{3, {0, 0, 3}},
                                           {4, {0, 0, 4}},
                                           {6, {6, 0, 3}},
                                           {7, {7, 0, 3}},
                                           {8, {8, 0, 3}},
                                           {9, {0, 9, 3}},
                                           {10, {10, 0, 3}},
                                           {11, {0, 11, 3}}}) {
    INFO("mode " << p.mode);
    Block b = on;
    set(b, button(p.mode), kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == p.expected.pitch);
    CHECK(modes(b).roll == p.expected.roll);
    CHECK(modes(b).throttle == p.expected.throttle);
    CHECK(physical(b, button(p.mode)) == 0);
    frame(emulated, b);  // and stays engaged
    CHECK(modes(b).pitch == p.expected.pitch);
    CHECK(modes(b).roll == p.expected.roll);
    CHECK(modes(b).throttle == p.expected.throttle);
  }
}

TEST_CASE("two presses on one axis in a frame: the higher mode wins; a new press replaces the mode", "[modes]") {
  Emulated emulated;
  Block b = on_without_defaults(emulated);
  set(b, button(6), kSet);
  set(b, button(8), kSet);
  set(b, button(9), kSet);
  set(b, button(11), kSet);
  set(b, button(3), kSet);
  set(b, button(4), kSet);
  frame(emulated, b);
  CHECK(modes(b).pitch == 8);
  CHECK(modes(b).roll == 11);
  CHECK(modes(b).throttle == 4);
  for (int mode : {3, 4, 6, 8, 9, 11}) CHECK(physical(b, button(mode)) == 0);

  set(b, button(7), kSet);  // altitude select replaces FPA hold
  set(b, button(9), kSet);  // heading hold replaces heading select
  set(b, button(3), kSet);  // IAS hold replaces IAS select
  frame(emulated, b);
  CHECK(modes(b).pitch == 7);
  CHECK(modes(b).roll == 9);
  CHECK(modes(b).throttle == 3);
}

TEST_CASE("the guidance modes' presses are kept for the issues that engage them; the MLS button engages the glide slope", "[modes]") {
  Emulated emulated;
  Block b = on_without_defaults(emulated);
  for (int mode : {1, 2, 5, 12, 13, 14, 15}) set(b, button(mode), kSet);
  frame(emulated, b);
  frame(emulated, b);
  for (int mode : {2, 5, 12, 13, 15}) CHECK(physical(b, button(mode)) == kSet);
  CHECK(physical(b, button(14)) == 0);  // taken: docs/approach.md
  CHECK(physical(b, button(1)) == 0);   // FULL AUTO taken, its arms wait for the guidance: docs/ap4d.md
  CHECK(physical(b, cell::IRARM.number) == 1);
  CHECK(physical(b, cell::IATARM.number) == 1);
  CHECK(modes(b).pitch == 14);
  CHECK(modes(b).roll == 0);
  CHECK(modes(b).throttle == 3);
}

TEST_CASE("interlocks: no mode without the autopilot engaged; armed modes wait for it", "[modes]") {
  Emulated emulated;
  Block b = on_without_defaults(emulated);
  set(b, cell::IDS06.number, 0);  // the autopilot off
  frame(emulated, b);
  CHECK(physical(b, cell::IAPEN.number) == 0);
  CHECK(modes(b).throttle == 0);
  set(b, button(7), kSet);
  set(b, button(11), kSet);
  set(b, button(4), kSet);
  set(b, cell::IDS214.number, kSet);
  for (int i = 0; i < 3; ++i) frame(emulated, b);
  CHECK(modes(b).pitch == 0);
  CHECK(modes(b).roll == 0);
  CHECK(modes(b).throttle == 0);
  CHECK(physical(b, cell::IPARM.number) == 7);  // armed
  CHECK(physical(b, cell::IRARM.number) == 11);
  CHECK(physical(b, cell::IATARM.number) == 4);
  CHECK(physical(b, cell::IGAARM.number) == 0);  // a go-around press is dropped

  set(b, cell::IDS06.number, kSet);
  frame(emulated, b);
  CHECK(modes(b).pitch == 7);
  CHECK(modes(b).roll == 11);
  CHECK(modes(b).throttle == 4);
  CHECK(physical(b, cell::IPARM.number) == 0);

  SECTION("the SAS switch off disengages the autopilot too; re-engaged, attitude hold and IAS hold") {
    set(b, cell::IDS07.number, 0);
    frame(emulated, b);
    CHECK(modes(b).pitch == 0);
    CHECK(modes(b).roll == 0);
    CHECK(modes(b).throttle == 0);
    set(b, cell::IDS07.number, kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == 0);
    CHECK(modes(b).roll == 0);
    CHECK(modes(b).throttle == 3);
  }
  SECTION("the autothrottle switch: off, no autothrottle and the speed press waits") {
    set(b, cell::IDS08.number, 0);
    set(b, button(3), kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == 7);
    CHECK(modes(b).throttle == 0);
    CHECK(physical(b, cell::IATARM.number) == 3);
    set(b, cell::IDS08.number, kSet);
    frame(emulated, b);
    CHECK(modes(b).throttle == 3);
  }
}

TEST_CASE("go-around: overrides every axis until a vertical mode is pressed", "[modes]") {
  Emulated emulated;
  Block b = switched_on();
  set(b, button(6), 0);
  set(b, button(8), kSet);  // the approach in FPA hold and heading hold
  frame(emulated, b);
  frame(emulated, b);
  REQUIRE(modes(b).pitch == 8);
  set(b, cell::IDS214.number, kSet);
  frame(emulated, b);
  CHECK(modes(b).pitch == 16);
  CHECK(modes(b).roll == 16);
  CHECK(modes(b).throttle == 16);
  CHECK(physical(b, cell::IDS214.number) == 0);
  CHECK(physical(b, cell::IGAARM.number) == 0);
  set(b, button(3), kSet);  // a speed press waits for the go-around's end
  for (int i = 0; i < 10; ++i) frame(emulated, b);
  CHECK(modes(b).pitch == 16);
  CHECK(modes(b).throttle == 16);
  CHECK(physical(b, cell::IATARM.number) == 3);

  SECTION("a lateral press during the go-around replaces wings level") {
    set(b, button(11), kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == 16);
    CHECK(modes(b).roll == 11);
    CHECK(modes(b).throttle == 16);
  }
  SECTION("a vertical press ends it: heading hold, and the autothrottle's armed mode or IAS hold") {
    set(b, button(6), kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == 6);
    CHECK(modes(b).roll == 9);
    CHECK(modes(b).throttle == 3);
  }
  SECTION("a go-around and a vertical press in one frame: the go-around wins") {
    set(b, button(6), kSet);
    set(b, cell::IDS214.number, kSet);
    frame(emulated, b);
    CHECK(modes(b).pitch == 16);
    CHECK(modes(b).roll == 16);
  }
  SECTION("without the autothrottle switch the go-around has no power command") {
    set(b, cell::IDS08.number, 0);
    frame(emulated, b);
    CHECK(modes(b).pitch == 16);
    CHECK(modes(b).throttle == 0);
  }
}

TEST_CASE("altitude select reverts to altitude hold on capture; a new press starts uncaptured", "[modes]") {
  Emulated emulated;
  Block b = on_without_defaults(emulated);
  set(b, button(7), kSet);
  frame(emulated, b);
  CHECK(modes(b).pitch == 7);
  frame(emulated, b);
  CHECK(modes(b).pitch == 7);
  set(b, cell::IALCAP.number, kSet);  // ALTSEL captured
  frame(emulated, b);
  CHECK(modes(b).pitch == 6);
  CHECK(physical(b, cell::IALCAP.number) == kSet);  // ALTHLD holds the selected altitude
  frame(emulated, b);
  CHECK(modes(b).pitch == 6);
  set(b, button(7), kSet);
  frame(emulated, b);
  CHECK(modes(b).pitch == 7);
  CHECK(physical(b, cell::IALCAP.number) == 0);
}

TEST_CASE("a deck's IATENG = 3 at statement 440 sticks (section 4.3 (10)); off, it is 0", "[modes]") {
  Emulated emulated;
  Block b = on_without_defaults(emulated);
  set(b, button(4), kSet);
  frame(emulated, b);
  REQUIRE(modes(b).throttle == 4);
  set(b, cell::IATENG.number, 3);
  for (int i = 0; i < 5; ++i) frame(emulated, b);
  CHECK(modes(b).throttle == 3);
  set(b, cell::IATENG.number, 4);
  frame(emulated, b);
  CHECK(modes(b).throttle == 4);
  set(b, cell::IDS08.number, 0);
  set(b, cell::IATENG.number, 3);
  frame(emulated, b);
  CHECK(modes(b).throttle == 0);
}

TEST_CASE("IMDSWT: INPUT presses the button at the iteration and MODEIL, APEXEC engage it", "[modes]") {
  Emulated emulated;
  Block b = switched_on();
  set(b, cell::IHCG.number, 600);
  const int switches = cell::IMDSWT.first();
  set(b, switches, 8), set(b, switches + 1, 10);      // FPA hold at iteration 10
  set(b, switches + 2, 11), set(b, switches + 3, 1);  // heading select in the STANDBY frame: waits
  for (int iteration = 1; iteration <= 12; ++iteration) {
    INFO("iteration " << iteration);
    for (std::string_view name : {"INPUT", "ENGAGE", "MODEIL", "APEXEC"}) run(emulated, name, b);
    CHECK(modes(b).pitch == (iteration == 1 ? 0 : iteration >= 10 ? 8 : 6));
    CHECK(modes(b).roll == (iteration == 1 ? 0 : 11));
  }
}

TEST_CASE("in flight (examples/autopilot/modes-sequence.toml): the mode words, 1819A equal to fixed", "[modes]") {
  harness::Scenario scenario = harness::load_scenario(SHARP_SOURCE_DIR "/examples/autopilot/modes-sequence.toml");
  scenario.mode = harness::CompareMode::lockstep;  // the words of every form from the same inputs
  scenario.duration_s = 101;                       // the sequence's last check is at 100 s
  const harness::RunResult result = harness::run(program(), scenario);
  const std::vector<harness::ConfigRun>& runs = result.compared_cells();
  const auto column = [&](int number) {
    const auto it = std::find(result.cells.begin(), result.cells.end(), number);
    REQUIRE(it != result.cells.end());
    return static_cast<std::size_t>(it - result.cells.begin());
  };
  const std::size_t columns = result.cells.size();
  const harness::ConfigRun* fixed = nullptr;
  for (const harness::ConfigRun& r : runs) {
    if (r.name == "fixed") fixed = &r;
    INFO(r.name);
    REQUIRE(r.stop.empty());
  }
  REQUIRE(fixed != nullptr);
  const auto word_at = [&](double t, int number) {
    const auto frame = static_cast<std::size_t>(std::lround(t / result.frame_s));
    return fixed->at(frame, column(number), columns);
  };
  struct Expected {
    double t, pitch, roll, throttle;
  };
  for (const Expected& e : std::vector<Expected>{{1, 6, 9, 3},      // the defaults
                                                 {15, 8, 9, 3},     // FPA hold, pressed at 10 s
                                                 {21, 7, 9, 3},     // altitude select, pressed at 20 s
                                                 {71, 16, 16, 16},  // the go-around button at 70 s
                                                 {84, 16, 16, 16},
                                                 {86, 6, 9, 3},      // altitude hold pressed at 85 s
                                                 {100, 6, 9, 3}}) {  // IATENG = 3 written at 95 s
    INFO("t = " << e.t << " s");
    CHECK(word_at(e.t, cell::IPMODE.number) == e.pitch);
    CHECK(word_at(e.t, cell::IRMODE.number) == e.roll);
    CHECK(word_at(e.t, cell::IATENG.number) == e.throttle);
  }
  // Fixed and 1819A agree to the bit in every mode cell over the whole run, and float equals them.
  for (const int number : {cell::IPMODE.number, cell::IRMODE.number, cell::IATENG.number, cell::IONSTB.number,
                           cell::IPARM.number, cell::IRARM.number, cell::IATARM.number, cell::IGAARM.number}) {
    const std::size_t c = column(number);
    for (const harness::ConfigRun& r : runs) {
      INFO(r.name << " cell " << number);
      REQUIRE(r.frames == fixed->frames);
      for (std::size_t f = 0; f < r.frames; ++f) REQUIRE(r.at(f, c, columns) == fixed->at(f, c, columns));
    }
  }
}
