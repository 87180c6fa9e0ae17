// The lateral modes HDGHLD and HDGSEL (docs/autopilot-lateral.md) in their three forms: the heading
// error wrapped the short way round at 0/360 and at +-180 deg, the turn toward the selection, the
// bank limit and the yaw rate term, the synchronisation of the reference when not engaged (so
// engaging is transient-free), and the go-around's wings level before its heading hold.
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
constexpr double kHeadingHold = 9, kHeadingSelect = 11, kGoAround = 16;

// One frame of the routine in its three forms: the listing must leave the fixed form's words, the
// float form its values within two counts (the law's two truncated quotients).
class Lateral {
 public:
  Block frame(std::string_view routine, const Block& in) {
    const harness::RoutineSpec& r = program().routine(routine);
    const Block fixed = run_fixed(r, in);
    const Block listing = emulated_.run(r, in);
    for (int c = 1; c <= static_cast<int>(in.size()); ++c) {
      INFO(routine << " cell " << c);
      REQUIRE(word_of(fixed, c) == word_of(listing, c));
    }
    const std::vector<double> floating = run_float(r, in);
    for (int c : written_cells(r)) {
      INFO(routine << " cell " << c);
      CHECK(floating[static_cast<std::size_t>(c) - 1] == Approx(physical(fixed, c)).margin(2.0 / 360 + 1e-9));
    }
    return fixed;
  }

 private:
  Emulated emulated_;
};

// Engaged in the mode with BLOCK DATA's gains, at the heading, no yaw rate, wings level.
Block engaged(double mode, double heading) {
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IRMODE.number, mode);
  set(b, cell::IPSIA.number, heading);
  return b;
}

Block holding(double reference, double heading) {
  Block b = engaged(kHeadingHold, heading);
  set(b, cell::IDHOLD.number, reference);
  return b;
}

Block selecting(double selected, double heading) {
  Block b = engaged(kHeadingSelect, heading);
  set(b, cell::IHDGSR.number, selected);
  return b;
}

double gain() { return physical(block_data(), cell::IKPSI.number); }
double bank_limit() { return physical(block_data(), cell::IPHHDL.number); }

}  // namespace

TEST_CASE("HDGHLD: the error wraps at 0/360, the short way round", "[lateral]") {
  Lateral forms;
  // Holding 359 deg at 1 deg: 2 deg to the left, not 358 to the right.
  Block out = forms.frame("HDGHLD", holding(359, 1));
  CHECK(physical(out, cell::IEPSY.number) == Approx(-2));
  CHECK(physical(out, cell::IPHCOM.number) == Approx(-2 * gain()).margin(1.0 / 360));
  // And the other way.
  out = forms.frame("HDGHLD", holding(1, 359));
  CHECK(physical(out, cell::IEPSY.number) == Approx(2));
  CHECK(physical(out, cell::IPHCOM.number) == Approx(2 * gain()).margin(1.0 / 360));
  // At the reference itself, nothing.
  out = forms.frame("HDGHLD", holding(0, 0));
  CHECK(counts(out, cell::IEPSY.number) == 0);
  CHECK(counts(out, cell::IPHCOM.number) == 0);
}

TEST_CASE("HDGSEL: the turn is toward the selection the short way round, -180 <= E < 180", "[lateral]") {
  Lateral forms;
  const auto error = [&](double selected, double heading) {
    return physical(forms.frame("HDGSEL", selecting(selected, heading)), cell::IEPSY.number);
  };
  CHECK(error(90, 0) == Approx(90));     // right
  CHECK(error(270, 0) == Approx(-90));   // left, not 270 right
  CHECK(error(10, 350) == Approx(20));   // right across north
  CHECK(error(350, 10) == Approx(-20));  // left across north
  CHECK(error(90, 269) == Approx(-179)); // just short of half a turn: left
  CHECK(error(90, 271) == Approx(179));  // just beyond: right
  CHECK(error(90, 270) == Approx(-180)); // the tie turns left, in every form
  CHECK(error(270, 90) == Approx(-180));
  // A large selection banks to the limit, on the side of the turn.
  CHECK(physical(forms.frame("HDGSEL", selecting(90, 0)), cell::IPHCOM.number) == Approx(bank_limit()));
  CHECK(physical(forms.frame("HDGSEL", selecting(270, 0)), cell::IPHCOM.number) == Approx(-bank_limit()));
  CHECK(physical(forms.frame("HDGSEL", selecting(90, 271)), cell::IPHCOM.number) == Approx(bank_limit()));
}

TEST_CASE("the yaw rate term leads the roll-out; the command stays within IPHHDL", "[lateral]") {
  Lateral forms;
  const double kd = physical(block_data(), cell::IKPSDT.number);
  // 5 deg to go, turning right at 2 deg/s: K (5) - KD (2) of bank.
  Block in = selecting(95, 90);
  set(in, cell::IPSDOT.number, 2 / 57.29577951308232);
  const Block out = forms.frame("HDGSEL", in);
  CHECK(physical(out, cell::IPHCOM.number) == Approx(5 * gain() - 2 * kd).margin(2.0 / 360));
  // The limit holds at the largest gain the cells allow without an overflow, both ways.
  for (const double selected : {179.0, 181.0}) {
    Block big = selecting(selected, 0);
    set(big, cell::IKPSI.number, 4.0);
    CHECK(std::abs(physical(forms.frame("HDGSEL", big), cell::IPHCOM.number)) == Approx(bank_limit()));
  }
}

TEST_CASE("not engaged, HDGHLD's reference follows the heading and neither law writes IPHCOM", "[lateral]") {
  Lateral forms;
  for (const double mode : {0.0, kHeadingSelect}) {
    Block in = holding(10, 123.5);
    set(in, cell::IRMODE.number, mode);
    set(in, cell::IPHCOM.number, 7);
    const Block out = forms.frame("HDGHLD", in);
    CHECK(physical(out, cell::IDHOLD.number) == Approx(123.5));
    CHECK(physical(out, cell::IPHCOM.number) == Approx(7));
  }
  Block off = holding(10, 123.5);
  set(off, cell::IAPEN.number, 0);
  CHECK(physical(forms.frame("HDGHLD", off), cell::IDHOLD.number) == Approx(123.5));
  // HDGSEL not engaged leaves every cell as it was.
  for (const double mode : {0.0, kHeadingHold, kGoAround}) {
    Block in = selecting(90, 0);
    set(in, cell::IRMODE.number, mode);
    set(in, cell::IPHCOM.number, 7);
    const Block out = forms.frame("HDGSEL", in);
    for (int c = 1; c <= static_cast<int>(in.size()); ++c) CHECK(word_of(out, c) == word_of(in, c));
  }
}

TEST_CASE("engaging heading hold is transient-free: the first engaged frame holds the present heading",
          "[lateral]") {
  Lateral forms;
  Block b = holding(10, 271.25);
  set(b, cell::IRMODE.number, 0);  // roll attitude hold: the reference follows
  b = forms.frame("HDGHLD", b);
  set(b, cell::IRMODE.number, kHeadingHold);
  b = forms.frame("HDGHLD", b);
  CHECK(counts(b, cell::IEPSY.number) == 0);
  CHECK(counts(b, cell::IPHCOM.number) == 0);
  // The heading then moves 1 deg right of the reference: bank left to come back.
  set(b, cell::IPSIA.number, 272.25);
  b = forms.frame("HDGHLD", b);
  CHECK(physical(b, cell::IDHOLD.number) == Approx(271.25));
  CHECK(physical(b, cell::IPHCOM.number) == Approx(-gain()).margin(1.0 / 360));
}

TEST_CASE("go-around: wings level until within 2 deg, then the heading reached is held", "[lateral]") {
  Lateral forms;
  Block b = holding(45, 30);
  set(b, cell::IRMODE.number, kGoAround);
  set(b, cell::IPHI.number, 20);
  set(b, cell::IPHCOM.number, 20);
  b = forms.frame("HDGHLD", b);
  CHECK(counts(b, cell::IPHCOM.number) == 0);  // wings level first
  CHECK(physical(b, cell::IDHOLD.number) == Approx(30));
  CHECK(counts(b, cell::IGALVL.number) == 0);
  // Rolling out the heading still changes; the reference follows it.
  set(b, cell::IPSIA.number, 33);
  set(b, cell::IPHI.number, 2.0);
  b = forms.frame("HDGHLD", b);
  CHECK(physical(b, cell::IDHOLD.number) == Approx(33));
  CHECK(counts(b, cell::IGALVL.number) == -1);  // within 2 deg: levelled
  // Now the heading at go-around is held.
  set(b, cell::IPSIA.number, 34);
  set(b, cell::IPHI.number, 5);  // a gust: the latch stays
  b = forms.frame("HDGHLD", b);
  CHECK(physical(b, cell::IDHOLD.number) == Approx(33));
  CHECK(physical(b, cell::IPHCOM.number) == Approx(-gain()).margin(1.0 / 360));
  CHECK(counts(b, cell::IGALVL.number) == -1);
  // Leaving go-around clears the latch.
  set(b, cell::IRMODE.number, kHeadingHold);
  b = forms.frame("HDGHLD", b);
  CHECK(counts(b, cell::IGALVL.number) == 0);
}

TEST_CASE("the rudder term: K_psir E within the window, fading to 0 at twice it, 0 in a turn", "[lateral]") {
  Lateral forms;
  const double k = physical(block_data(), cell::IKPSR.number);
  const double window = physical(block_data(), cell::IPSRLM.number);
  const auto rudder = [&](double error) {
    return physical(forms.frame("HDGHLD", holding(100 + error, 100)), cell::IDLRAP.number);
  };
  CHECK(rudder(0) == 0);
  CHECK(rudder(0.5 * window) == Approx(0.5 * window * k).margin(1.0 / 360));
  CHECK(rudder(-window) == Approx(-window * k).margin(1.0 / 360));
  CHECK(rudder(1.5 * window) == Approx(0.5 * window * k).margin(1.0 / 360));
  CHECK(rudder(-1.5 * window) == Approx(-0.5 * window * k).margin(1.0 / 360));
  CHECK(rudder(2 * window) == 0);
  CHECK(rudder(60) == 0);
  CHECK(rudder(-60) == 0);
  // HDGSEL flies the same term on its selection.
  CHECK(physical(forms.frame("HDGSEL", selecting(101, 100)), cell::IDLRAP.number) == Approx(k).margin(1.0 / 360));
  // Not engaged, and while the go-around levels the wings, the term is off.
  Block off = holding(101, 100);
  set(off, cell::IDLRAP.number, 5);
  set(off, cell::IRMODE.number, 0);
  CHECK(counts(forms.frame("HDGHLD", off), cell::IDLRAP.number) == 0);
  set(off, cell::IRMODE.number, kGoAround);
  set(off, cell::IPHI.number, 10);
  CHECK(counts(forms.frame("HDGHLD", off), cell::IDLRAP.number) == 0);
}

TEST_CASE("RYSAS takes the heading modes' rudder term: positive IDLRAP is rudder trailing edge right",
          "[lateral]") {
  Emulated emulated;
  const harness::RoutineSpec& r = program().routine("RYSAS");
  Block in = block_data();
  set(in, cell::ISASEN.number, kSet);
  set(in, cell::IDLRAP.number, 5);
  const Block fixed = run_fixed(r, in);
  const Block listing = emulated.run(r, in);
  CHECK(word_of(fixed, cell::IDLRCS.number) == word_of(listing, cell::IDLRCS.number));
  CHECK(physical(fixed, cell::IDLRCS.number) == Approx(-5).margin(0.02));
  CHECK(run_float(r, in)[static_cast<std::size_t>(cell::IDLRCS.number) - 1] == Approx(-5).margin(0.02));
}

TEST_CASE("the yaw rate is limited to 30 deg/s before its gain: no quotient leaves a word", "[lateral]") {
  Lateral forms;
  for (const double rate_deg_s : {-364.0, -30.0, 30.0, 364.0}) {
    Block in = holding(100, 100);
    set(in, cell::IKPSDT.number, 3.0);
    set(in, cell::IPHHDL.number, 360.0);
    set(in, cell::IPSDOT.number, rate_deg_s / 57.29577951308232);
    const double expected = rate_deg_s > 0 ? -90.0 : 90.0;  // -K_psidot x 30 deg/s
    CHECK(physical(forms.frame("HDGHLD", in), cell::IPHCOM.number) == Approx(expected).margin(2.0 / 360));
  }
}
