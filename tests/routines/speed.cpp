// The autothrottle (TASS, TASH) and FLAPS in their three forms: synchronisation when not engaged,
// transient-free engagement, the reference's rate limit, Fig. 5.3's integrator switch, IAS select,
// go-around power, the throttle stops and the D/A range, and the flap hold, schedule, hysteresis and
// go-around setting. Every run checks the fixed form against the 1819A listing word for word.
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kSet = -1;
constexpr double kKt = 100;  // IASREF = IZC(18) holds the reference's counts at 100 per kt
const int kReference = cell::IASREF.number;
const int kReferenceStep = cell::IDZC.first() + 17;

// Level flight at `kt`, the filter and reference at rest there, the autothrottle in `mode`.
Block cruise(double kt, double mode) {
  Block b = block_data();
  set(b, cell::ICAS.number, kt);
  set(b, cell::IASFLT.number, kt);
  set(b, cell::IASPSP.number, kt);
  set(b, kReference, kt * kKt);
  set(b, cell::IATENG.number, mode);
  return b;
}

// INTEGC then TASS, as STLEXC runs them: the reference moves by what TASS wrote the frame before.
Block speed_frame(Emulated& emulated, const Block& in) {
  return run(emulated, "TASS", run(emulated, "INTEGC", in).fixed).fixed;
}

}  // namespace

TEST_CASE("TASS off: the filter, the reference, the setpoint and the integral follow the airspeed") {
  Emulated emulated;
  Block in = cruise(70, 0);
  set(in, cell::ICAS.number, 75);
  set(in, cell::IATINT.number, 3);
  set(in, cell::IATRC.number, 4);
  const Ran r = run(emulated, "TASS", in);
  CHECK(r.at(cell::IASFLT.number) == 75);
  CHECK(r.at(kReference) == 75 * kKt);
  CHECK(r.at(kReferenceStep) == 0);
  CHECK(r.at(cell::IASPSP.number) == 75);
  CHECK(r.at(cell::IATINT.number) == 0);
  CHECK(r.at(cell::IATRC.number) == 0);
  CHECK(r.float_at(kReference) == 75 * kKt);
}

TEST_CASE("TASS: engaging IAS hold after a frame off commands no step; the command starts from 0") {
  Emulated emulated;
  Block in = cruise(72, 0);
  set(in, cell::IACCXB.number, 0.002);  // a small acceleration, level
  Block b = speed_frame(emulated, in);
  set(b, cell::IATENG.number, 3);
  set(b, cell::ICAS.number, 72.01);
  const Ran r = run(emulated, "TASS", run(emulated, "INTEGC", b).fixed);
  CHECK(r.at(kReferenceStep) == 0);
  CHECK(r.at(cell::IVCERR.number) == Approx(-0.01));
  // Only the rate damping of the small acceleration: 0.002 g x 19.06 kt/s x 6 = 0.23 deg/s.
  CHECK(std::abs(r.at(cell::IATRC.number)) < 0.3);
  CHECK(r.float_at(cell::IATRC.number) == Approx(r.at(cell::IATRC.number)).margin(0.1));
}

TEST_CASE("TASS: the reference moves to a new IASPSP at 1 kt/s, through INTEGC") {
  Emulated emulated;
  Block b = cruise(72, 3);
  set(b, cell::IASPSP.number, 80);  // the deck's SET IASPSP=80
  for (int frame = 0; frame < 41; ++frame) b = speed_frame(emulated, b);
  // 40 frames of steps (the first frame's step lands in the next): 2 s at 1 kt/s.
  CHECK(physical(b, kReference) == Approx(74 * kKt));
  CHECK(physical(b, kReferenceStep) == Approx(0.05 * 10 * kKt));
  for (int frame = 0; frame < 200; ++frame) b = speed_frame(emulated, b);
  CHECK(physical(b, kReference) == Approx(80 * kKt));
  CHECK(physical(b, kReferenceStep) == 0);
  CHECK(physical(b, cell::IASPSP.number) == 80);
}

TEST_CASE("TASS: Fig. 5.3's switch integrates near the command or when the acceleration opposes the error") {
  Emulated emulated;
  struct Case {
    double target, cas, accel_g;
    bool closed;
  };
  // Pending command 10 kt (beyond 4.8 kt): open unless the speed runs away from the reference.
  for (const Case& k : std::vector<Case>{{82, 70, 0.01, false},
                                         {82, 70, -0.01, true},
                                         {82, 74, 0.0, false},
                                         {72, 70, 0.01, true},
                                         {62, 74, -0.01, false},
                                         {62, 74, 0.01, true}}) {
    Block in = cruise(72, 3);
    set(in, cell::ICAS.number, k.cas);
    set(in, cell::IASFLT.number, k.cas);
    set(in, cell::IASPSP.number, k.target);
    set(in, cell::IACCXB.number, k.accel_g);
    set(in, cell::IATINT.number, 1);
    set(in, cell::IKATI.number, 0.05);
    const Ran r = run(emulated, "TASS", in);
    INFO(k.target << " " << k.cas << " " << k.accel_g);
    CHECK(r.at(cell::IATSW.number) == (k.closed ? kSet : 0));
    CHECK(r.float_at(cell::IATSW.number) == r.at(cell::IATSW.number));
    const double gained = r.at(cell::IATINT.number) - 1;
    if (k.closed) {
      // VCERR x 0.05 (deg/s)/(kt s) x 50 ms
      CHECK(gained == Approx((72 - k.cas) * 0.05 * 0.05).margin(0.001));
    } else {
      CHECK(gained == 0);
    }
  }
}

TEST_CASE("TASS: the command is error, integral and rate, limited to 10 deg/s") {
  Emulated emulated;
  Block in = cruise(72, 3);
  set(in, cell::ICAS.number, 71);
  set(in, cell::IASFLT.number, 71);
  set(in, cell::IATINT.number, 0.5);
  set(in, cell::IACCXB.number, 0.005);
  set(in, cell::IKATD.number, 3);
  set(in, cell::IKATI.number, 0.05);
  const Ran r = run(emulated, "TASS", in);
  // 1 kt x 0.8 + 0.5 + switched-in increment - 0.005 g x 19.0626 x 3
  const double expected = 0.8 + 0.5 + 0.0025 - 0.005 * 19.0626 * 3;
  CHECK(r.at(cell::IATRC.number) == Approx(expected).margin(0.08));
  CHECK(r.float_at(cell::IATRC.number) == Approx(expected).margin(0.01));
  set(in, cell::ICAS.number, 52);
  set(in, cell::IASFLT.number, 52);
  CHECK(run(emulated, "TASS", in).at(cell::IATRC.number) == 10);
}

TEST_CASE("TASS IAS select: the reference goes to IASDSP; IAS hold then holds the present reference") {
  Emulated emulated;
  Block b = cruise(72, 4);
  set(b, cell::IASDSP.number, 80);
  for (int frame = 0; frame < 61; ++frame) b = speed_frame(emulated, b);
  CHECK(physical(b, kReference) == Approx(75 * kKt));
  CHECK(physical(b, cell::IASPSP.number) == Approx(physical(b, kReference) / kKt));  // this frame's
  set(b, cell::IATENG.number, 3);
  for (int frame = 0; frame < 10; ++frame) b = speed_frame(emulated, b);
  CHECK(physical(b, kReference) == Approx(75 * kKt).margin(6));
}

TEST_CASE("TASS backside (IBKSID): the throttle rate on the law's path errors, the speed integral held at 0") {
  Emulated emulated;
  Block in = cruise(72, 3);
  set(in, cell::IBKSID.number, kSet);
  set(in, cell::IBKHE.number, 10);  // 10 ft low (ALTHLD's IALTRF - IZCG, or AP4DVT's -IG4EH): 0.3 (deg/s)/ft x 10 ft
  set(in, cell::IBKHDE.number, 0);
  set(in, cell::IATINT.number, 1.0);
  set(in, cell::ICAS.number, 70);  // 2 kt slow: the elevator's job, not the throttle's
  Block b = speed_frame(emulated, in);
  CHECK(physical(b, cell::IATRC.number) == Approx(3.0).margin(0.05));
  CHECK(physical(b, cell::IATINT.number) == 0);
  CHECK(physical(b, cell::IATSW.number) == 0);
  CHECK(physical(b, cell::IVCERR.number) == Approx(2.0));  // for the elevator's speed term
  // Climbing 2 ft/s faster than the reference's rate: 1 (deg/s)/(ft/s) less; far off, limited to 10 deg/s.
  set(b, cell::IBKHE.number, 0);
  set(b, cell::IBKHDE.number, 2.0);
  b = speed_frame(emulated, b);
  CHECK(physical(b, cell::IATRC.number) == Approx(-2.0).margin(0.05));
  set(b, cell::IBKHE.number, -250);
  b = speed_frame(emulated, b);
  CHECK(physical(b, cell::IATRC.number) == -10.0);
}

TEST_CASE("TASS go-around: full rate, the reference and integral follow the airspeed") {
  Emulated emulated;
  Block in = cruise(72, 16);
  set(in, cell::ICAS.number, 70);
  set(in, cell::IATINT.number, 2);
  const Ran r = run(emulated, "TASS", in);
  CHECK(r.at(cell::IATRC.number) == 20);
  CHECK(r.at(kReference) == 70 * kKt);
  CHECK(r.at(cell::IATINT.number) == 0);
  CHECK(r.float_at(cell::IATRC.number) == 20);
}

TEST_CASE("TASH: the command to the D/A, zero at the stop it drives toward") {
  Emulated emulated;
  struct Case {
    double rate, not_min, not_max, out;
  };
  for (const Case& k : std::vector<Case>{{5, kSet, kSet, 5},
                                         {5, kSet, 0, 0},
                                         {5, 0, kSet, 5},
                                         {-5, 0, kSet, 0},
                                         {-5, kSet, 0, -5},
                                         {100, kSet, kSet, 2047 * 0.04},
                                         {-100, kSet, kSet, -2047 * 0.04},
                                         {0, 0, 0, 0}}) {
    Block in = block_data();
    set(in, cell::IATRC.number, k.rate);
    set(in, cell::IDS45.number, k.not_min);
    set(in, cell::IDS411.number, k.not_max);
    const Ran r = run(emulated, "TASH", in);
    INFO(k.rate << " " << k.not_min << " " << k.not_max);
    CHECK(r.at(cell::IDLTQC.number) == Approx(k.out));
    CHECK(r.float_at(cell::IDLTQC.number) == Approx(k.out));
  }
}

TEST_CASE("FLAPS hold: the command follows the flaps until engaged, then holds the position") {
  Emulated emulated;
  Block b = block_data();
  set(b, kReference, 72 * kKt);
  set(b, cell::IDLFLP.number, 40);
  b = run(emulated, "FLAPS", b).fixed;
  CHECK(physical(b, cell::IDLFCS.number) == 40);
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IDLFLP.number, 38);  // the flaps blown back: the command stays
  const Ran r = run(emulated, "FLAPS", b);
  CHECK(r.at(cell::IDLFCS.number) == 40);
  CHECK(r.float_at(cell::IDLFCS.number) == 40);
  CHECK(r.at(cell::IFLAP1.number) == 4);
}

TEST_CASE("FLAPS schedule: the C11 stages against IASREF, one step a frame, 5 kt of hysteresis") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, kReference, 72 * kKt);
  set(b, cell::IDLFLP.number, 40);
  b = run(emulated, "FLAPS", b).fixed;  // hold: the stage follows the speed
  set(b, cell::IFLPSN.number, kSet);
  const auto at_speed = [&](double kt) {
    set(b, kReference, kt * kKt);
    b = run(emulated, "FLAPS", b).fixed;
    return physical(b, cell::IDLFCS.number);
  };
  CHECK(at_speed(72) == 40);
  CHECK(at_speed(94) == 40);  // within the hysteresis of 90 kt
  CHECK(at_speed(95.5) == 25);
  CHECK(at_speed(88) == 25);  // back below 90 but not below 85
  CHECK(at_speed(84) == 40);
  CHECK(at_speed(150) == 25);  // one stage a frame
  CHECK(at_speed(150) == 15);
  CHECK(at_speed(150) == 0);
  CHECK(at_speed(150) == 0);
  CHECK(at_speed(137) == 0);  // not below 135
  CHECK(at_speed(134) == 15);
}

TEST_CASE("FLAPS go-around: 40 -> 25 deg once climbing, then held with the schedule deselected") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, kReference, 72 * kKt);
  set(b, cell::IDLFLP.number, 40);
  set(b, cell::IFLPVL.number, 40);
  set(b, cell::IPMODE.number, 16);
  set(b, cell::IHDTCM.number, -3);  // still sinking
  b = run(emulated, "FLAPS", b).fixed;
  CHECK(physical(b, cell::IDLFCS.number) == 40);
  set(b, cell::IHDTCM.number, 2);
  const Ran r = run(emulated, "FLAPS", b);
  CHECK(r.at(cell::IDLFCS.number) == 25);
  CHECK(r.float_at(cell::IDLFCS.number) == 25);
  b = r.fixed;
  set(b, cell::IPMODE.number, 6);
  set(b, cell::IHDTCM.number, -1);
  CHECK(run(emulated, "FLAPS", b).at(cell::IDLFCS.number) == 25);
}
