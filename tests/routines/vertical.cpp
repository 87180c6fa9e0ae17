// The vertical modes (docs/autopilot-vertical.md) in their three forms: each law synchronises while
// not engaged so that engaging continues ITHCOM, commands the pitch the right way, and ALTSEL's
// capture flags; every frame the fixed block and the listing's are identical to the bit.
#include <cmath>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kSet = -1;

// One frame of a routine in the three forms; the fixed and 1819A blocks must be identical, the float
// form within a few counts of ITHCOM.
Block frame(Emulated& emulated, std::string_view routine, const Block& in) {
  const harness::RoutineSpec& r = program().routine(routine);
  const Block fixed = run_fixed(r, in);
  const Block listing = emulated.run(r, in);
  for (int c = 1; c <= static_cast<int>(in.size()); ++c) {
    INFO(routine << " cell " << c);
    REQUIRE(word_of(fixed, c) == word_of(listing, c));
  }
  const std::vector<double> floating = run_float(r, in);
  CHECK(floating[static_cast<std::size_t>(cell::ITHCOM.number) - 1] ==
        Approx(physical(fixed, cell::ITHCOM.number)).margin(4.0 / 360));
  return fixed;
}

// Level flight at 2160 ft, 121.6 ft/s, the autopilot engaged in `mode`, ITHCOM the trim's -4.94 deg.
Block level_flight(double mode) {
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IPMODE.number, mode);
  set(b, cell::IZCG.number, 2160);
  set(b, cell::IHDTCM.number, 0);
  set(b, cell::IVGND.number, 121.6);
  set(b, cell::ITHCOM.number, -4.94);
  set(b, cell::IVPCMD.number, -4.94);  // the frame's last routine, GOARND's speed protection, keeps it
  set(b, cell::ICAS.number, 72);       // above the speed protection's IVPROT
  return b;
}

// The largest first step of a rate-limited command: ALTSEL's h-dot command moves by IHDSTP (0.05 ft/s x
// 1.0 deg per ft/s), FPASEL's and GOARND's FPA command by IFPARL over a frame (0.025 deg x 1.2).
constexpr double kFirstStep = 0.05;

// A frame not engaged (IPMODE 0) then one engaged: ITHCOM moves by at most the law's first step.
void engages_without_a_jump(std::string_view routine, double mode, double climb_rate, double step) {
  Emulated emulated;
  Block b = level_flight(0);
  set(b, cell::IHDTCM.number, climb_rate);
  b = frame(emulated, routine, b);
  const double before = physical(b, cell::ITHCOM.number);
  set(b, cell::IPMODE.number, mode);
  b = frame(emulated, routine, b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(before).margin(step + 1.0 / 360));
}

}  // namespace

TEST_CASE("Vertical modes: engaging continues the present pitch command") {
  for (double rate : {-6.0, 0.0, 4.5}) {
    INFO("h-dot " << rate);
    engages_without_a_jump("ALTHLD", 6, rate, 0);
    engages_without_a_jump("ALTSEL", 7, rate, kFirstStep);
    engages_without_a_jump("FPAHLD", 8, rate, 0);
    engages_without_a_jump("FPASEL", 10, rate, kFirstStep);
  }
  engages_without_a_jump("GOARND", 16, 2.0, kFirstStep);  // climbing already: straight to the FPA climb
}

TEST_CASE("Vertical modes: not engaged, no ITHCOM; the references follow the present values") {
  Emulated emulated;
  Block b = level_flight(0);
  set(b, cell::IZCG.number, 2500);
  set(b, cell::IHDTCM.number, -6.0);
  set(b, cell::IALTRF.number, 1000);
  set(b, cell::IALTIN.number, 3.0);
  for (std::string_view r : {"ALTSEL", "ALTHLD", "FPAHLD", "FPASEL", "GOARND"}) b = frame(emulated, r, b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-4.94).margin(1.0 / 360));
  CHECK(physical(b, cell::IALTRF.number) == 2500);
  CHECK(physical(b, cell::IALTIN.number) == 0);
  CHECK(physical(b, cell::IHHCMD.number) == -6.0);
  const double gamma = std::atan(-6.0 / 121.6) * 180 / 3.14159265358979;  // small angle: within 0.02 deg
  CHECK(physical(b, cell::IFPREF.number) == Approx(gamma).margin(0.02));
  CHECK(physical(b, cell::IGACMD.number) == Approx(gamma).margin(0.02));
  CHECK(physical(b, cell::IGACLB.number) == 0);
  // Once altitude select has captured, altitude hold's reference is the selected altitude.
  set(b, cell::IALCAP.number, kSet);
  set(b, cell::IALTSA.number, 2510);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::IALTRF.number) == 2510);
}

TEST_CASE("ALTHLD: below the reference, or sinking, the pitch command rises; the integral follows") {
  Emulated emulated;
  Block b = level_flight(6);
  set(b, cell::IALTRF.number, 2160);
  set(b, cell::IALTHR.number, -4.94);
  set(b, cell::IZCG.number, 2150);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-4.94 + 10 * 0.15).margin(2.0 / 360));
  // 10 ft low adds 0.002 deg a frame: 11.5 counts of the integral's 1/5760 deg (docs/autopilot-vertical.md)
  CHECK(physical(b, cell::IALTIN.number) == Approx(10 * 0.0002).margin(0.5 / 5760));
  set(b, cell::IZCG.number, 2160);
  set(b, cell::IHDTCM.number, -2.0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-4.94 + 2 * 1.0).margin(2.0 / 360));
  // 300 ft low: the error is limited to 250 ft (37.5 deg), the command to ITHCML (15 deg).
  set(b, cell::IZCG.number, 1860);
  set(b, cell::IHDTCM.number, 0);
  set(b, cell::IALTHR.number, -30.0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::ITHCOM.number) ==
        Approx(-30.0 + 250 * 0.15 + physical(b, cell::IALTIN.number)).margin(2.0 / 360));
  set(b, cell::IALTHR.number, -4.94);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::ITHCOM.number) == 15.0);
}

TEST_CASE("ALTSEL: climbs toward IALTSA at the limited rate, flags the capture, then IALCAP in the band") {
  Emulated emulated;
  Block b = level_flight(7);
  set(b, cell::IALTSA.number, 2660);
  set(b, cell::IALSTR.number, -4.94);
  b = frame(emulated, "ALTSEL", b);
  CHECK(physical(b, cell::IHHCMD.number) == Approx(0.05));  // one step of the 1 ft/s^2 limit
  CHECK(physical(b, cell::ITHCOM.number) > -4.94);
  CHECK(physical(b, cell::IALFLG.number) == 0);
  for (int i = 0; i < 200; ++i) b = frame(emulated, "ALTSEL", b);
  CHECK(physical(b, cell::IHHCMD.number) == Approx(8.0));  // the vertical speed limit
  // At 8 ft/s, 40 ft short: 40 ft <= 6 s x 8 ft/s, the capture test passes, not yet the band.
  set(b, cell::IHDTCM.number, 8.0);
  set(b, cell::IZCG.number, 2620);
  b = frame(emulated, "ALTSEL", b);
  CHECK(physical(b, cell::IALFLG.number) == kSet);
  CHECK(physical(b, cell::IALCAP.number) == 0);
  CHECK(physical(b, cell::IHHCMD.number) == Approx(8.0 - 0.05));  // toward 40/6 ft/s
  set(b, cell::IZCG.number, 2645);
  b = frame(emulated, "ALTSEL", b);
  CHECK(physical(b, cell::IALCAP.number) == kSet);
  // Disengaged, the flags clear.
  set(b, cell::IPMODE.number, 6);
  b = frame(emulated, "ALTSEL", b);
  CHECK(physical(b, cell::IALCAP.number) == 0);
  CHECK(physical(b, cell::IALFLG.number) == 0);
}

TEST_CASE("FPASEL: the FPA command steps toward IFPADS at IFPARL; a steeper path lowers the pitch command") {
  Emulated emulated;
  Block b = level_flight(10);
  set(b, cell::IFPADS.number, -6.0);
  set(b, cell::IFPSTR.number, -4.94);
  b = frame(emulated, "FPASEL", b);
  CHECK(physical(b, cell::IGACMD.number) == Approx(-0.025).margin(0.5 / 360));
  CHECK(physical(b, cell::ITHCOM.number) < -4.94);
  for (int i = 0; i < 300; ++i) b = frame(emulated, "FPASEL", b);
  CHECK(physical(b, cell::IGACMD.number) == -6.0);
}

TEST_CASE("GOARND: pitch up at the command rate while sinking, then the FPA climb once the sink is arrested") {
  Emulated emulated;
  Block b = level_flight(16);
  set(b, cell::IHDTCM.number, -12.0);
  set(b, cell::ITHCOM.number, -8.0);
  set(b, cell::IVPCMD.number, -8.0);
  b = frame(emulated, "GOARND", b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-8.0 + 3.0 * 0.05).margin(0.5 / 360));
  for (int i = 0; i < 200; ++i) b = frame(emulated, "GOARND", b);
  CHECK(physical(b, cell::ITHCOM.number) == 8.0);  // the go-around attitude
  CHECK(physical(b, cell::IGACLB.number) == 0);
  set(b, cell::IHDTCM.number, 0.5);
  b = frame(emulated, "GOARND", b);
  CHECK(physical(b, cell::IGACLB.number) == kSet);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(8.0).margin(kFirstStep));  // continuous at the switch
  for (int i = 0; i < 300; ++i) b = frame(emulated, "GOARND", b);
  CHECK(physical(b, cell::IGAGC.number) == 4.0);  // the climb's FPA
}


TEST_CASE("Speed protection: below IVPROT the vertical modes give up pitch, at ITHRTL, and give it back") {
  // ALTHLD then GOARND (which ends the vertical frame with the protection), level at the reference.
  Emulated emulated;
  Block b = level_flight(0);
  const auto vertical_frame = [&] {
    for (std::string_view r : {"ALTHLD", "FPAHLD", "GOARND"}) b = frame(emulated, r, b);
  };
  vertical_frame();  // synchronised, then altitude hold engaged
  set(b, cell::IPMODE.number, 6);
  vertical_frame();
  const double held = physical(b, cell::ITHCOM.number);
  CHECK(physical(b, cell::IVPRTH.number) == 0);
  // 1 kt below 70 kt: 10 deg/kt x 1 kt = 10 deg less, reached at 3 deg/s (0.15 deg a frame).
  set(b, cell::ICAS.number, 69);
  vertical_frame();
  CHECK(physical(b, cell::IVPRTH.number) == Approx(0.15).margin(0.5 / 360));
  CHECK(physical(b, cell::ITHCOM.number) == Approx(held - 0.15).margin(1.0 / 360));
  for (int i = 0; i < 80; ++i) vertical_frame();
  CHECK(physical(b, cell::IVPRTH.number) == Approx(10.0).margin(1.0 / 360));
  CHECK(physical(b, cell::ITHCOM.number) == Approx(held - 10.0).margin(2.0 / 360));
  // A change of vertical mode at low speed keeps the protected command: FPA hold synchronised to the
  // unprotected one, so the reduction is not taken twice.
  set(b, cell::IPMODE.number, 8);
  const double before = physical(b, cell::ITHCOM.number);
  vertical_frame();
  CHECK(physical(b, cell::ITHCOM.number) == Approx(before).margin(2.0 / 360));
  // Back above the protection speed the reduction returns to 0 at the same rate.
  set(b, cell::ICAS.number, 75);
  for (int i = 0; i < 80; ++i) vertical_frame();
  CHECK(physical(b, cell::IVPRTH.number) == 0);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(held).margin(2.0 / 360));
  // 20 kt and more below: the reduction is at most 2 ITHCML (30 deg), the command at -ITHCML.
  set(b, cell::ICAS.number, 30);
  for (int i = 0; i < 220; ++i) vertical_frame();
  CHECK(physical(b, cell::IVPRTH.number) == Approx(30.0).margin(1.0 / 360));
  CHECK(physical(b, cell::ITHCOM.number) == -15.0);
  // No vertical mode: no reduction, ITHCOM untouched.
  set(b, cell::ITHCOM.number, held);
  set(b, cell::ICAS.number, 60);
  set(b, cell::IPMODE.number, 0);
  b = frame(emulated, "GOARND", b);
  CHECK(physical(b, cell::IVPRTH.number) == 0);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(held).margin(2.0 / 360));
}

namespace {

// The backside (docs/autopilot-vertical.md, "The backside"): altitude hold engaged at flaps 40 with the
// autothrottle in IAS hold.
Block backside_flight() {
  Block b = level_flight(6);
  set(b, cell::IDLFLP.number, 40);
  set(b, cell::IATENG.number, 3);
  set(b, cell::IALTRF.number, 2160);
  set(b, cell::IALTHR.number, -4.94);
  return b;
}

}  // namespace

TEST_CASE("ALTHLD backside: the flap threshold and IAS hold select it; switching either way continues ITHCOM") {
  Emulated emulated;
  Block b = backside_flight();
  set(b, cell::IZCG.number, 2150);      // 10 ft low: the frontside's P is 1.5 deg
  set(b, cell::IVCERR.number, 2.0);     // 2 kt slow: the backside's speed term is -0.5 deg
  set(b, cell::IASDOT.number, 0.0);
  set(b, cell::ITHRTE.number, 0.0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::IBKSID.number) == kSet);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-4.94).margin(2.0 / 360));  // no jump at the switch
  // The path errors TASS's throttle flies: the reference 10 ft above, the altitude rate.
  CHECK(physical(b, cell::IBKHE.number) == 10);
  CHECK(physical(b, cell::IBKHDE.number) == physical(b, cell::IHDTCM.number));
  // Now the speed error acts: slower, less pitch; the integral follows it down.
  set(b, cell::IVCERR.number, 4.0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::ITHCOM.number) == Approx(-4.94 - 2 * 0.25).margin(4.0 / 360));
  CHECK(physical(b, cell::IALTIN.number) < 0);
  // The throttle moving up pitches the command up by IKBX per deg moved (the crossfeed).
  const double before = physical(b, cell::IALTIN.number);
  set(b, cell::IVCERR.number, 0.0);
  set(b, cell::ITHRTE.number, 10.0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::IALTIN.number) - before == Approx(0.12 * 10 * 0.05).margin(2.0 / 5760));
  // Flaps below the threshold, or IAS select: the frontside again, from the present command.
  for (const auto& [flaps, mode] : {std::pair{25.0, 3.0}, std::pair{40.0, 4.0}}) {
    INFO("flaps " << flaps << " IATENG " << mode);
    Block f = b;
    set(f, cell::IVPCMD.number, physical(f, cell::ITHCOM.number));
    const double command = physical(f, cell::ITHCOM.number);
    set(f, cell::IDLFLP.number, flaps);
    set(f, cell::IATENG.number, mode);
    set(f, cell::ITHRTE.number, 0.0);
    f = frame(emulated, "ALTHLD", f);
    CHECK(physical(f, cell::IBKSID.number) == 0);
    CHECK(physical(f, cell::ITHCOM.number) == Approx(command).margin(2.0 / 360));
  }
  // Not engaged: the frontside.
  set(b, cell::IPMODE.number, 0);
  b = frame(emulated, "ALTHLD", b);
  CHECK(physical(b, cell::IBKSID.number) == 0);
}
