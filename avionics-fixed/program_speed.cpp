// The speed area of the autopilot (docs/autothrottle.md): the autothrottle's speed law TASS
// (Fig. 5.3), its servo loop TASH (Fig. 5.4) and the flap routine FLAPS, registered in their three
// forms, their place in STLEXC's frame (after RYSAS) and their gains as BLOCK DATA.
#include <string_view>
#include <vector>

#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/speed.hpp"
#include "avionics-float/speed.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;

constexpr Files kSpeed{"avionics-float/speed.cpp", "avionics-fixed/speed.hpp", "avionics-1819/speed.s"};

// One element of an array of the common block.
template <class Array>
CellRange element(std::string_view name, const Array& array, int index, double low = 0, double high = 0) {
  return {name, array.first() + index - 1, 1, low, high};
}

// The fixed form truncates g sin(theta), divided straight into IASDOT's 10000 per g, and the
// filter's correction: a count each; over a lockstep run IASFLT's drift adds through k_V.
constexpr std::string_view kGravityTruncation =
    "the fixed form truncates g sin(theta) at IASDOT's 10000 per g and the filter's correction (1.8 counts on one "
    "frame); IASFLT's drift adds through k_V over a lockstep run: 8.1 counts seen (examples/attitude-hold.toml)";
// In the closed loop: IASFLT's declared 40 counts (0.4 kt) times k_V = 0.5/s are 0.2 kt/s, 0.01049 g.
constexpr std::string_view kFilterDriftThroughGain =
    "the truncations (1.8 counts) and IASFLT's declared drift, 40 counts (0.4 kt), through k_V = 0.5/s: 0.2 kt/s, "
    "105 counts (14 seen)";
constexpr std::string_view kCommandTruncation =
    "IASDOT's truncation (2 counts) through the rate gain (<= 0.25 count per count), and the truncated quotients of the three terms: 3 counts seen";

constexpr std::string_view kFilterDrift =
    "a filter state: its step's RND and IASDOT's truncation (0.5 count a frame) settle over k_V's 2 s (40 frames)";
constexpr std::string_view kSwitchedIntegralDrift =
    "an integral of rounded increments (3 sqrt(N/12) counts) whose switch, closed by the sign of IASDOT, can "
    "close a frame apart where the two forms' IASDOT straddle 0: 150 counts seen in two minutes";

// IATENG from 2 to 5: IAS hold and select, and off on both sides; go-around is a behaviour test.
harness::RoutineSpec tass() {
  harness::RoutineSpec r =
      spec("TASS",
           "Autothrottle speed law (Fig. 5.3): complementary-filtered airspeed, rate-limited reference, "
           "switched integral, throttle rate command",
           &fl::tass, SHARP_FIXED_FORM(fx::tass), kSpeed);
  r.inputs = {cells(cell::IATENG, 2, 5),      cells(cell::ICAS, 60, 150),    cells(cell::IACCXB, -0.2, 0.2),
              cells(cell::ITHETA, -15, 15),   cells(cell::IASDSP, 60, 150),  cells(cell::IKVF, 0, 1),
              cells(cell::IKATP, 0, 2),       cells(cell::IKATD, 0, 5),      cells(cell::IKATI, 0, 0.2),
              cells(cell::IATIL, 0, 10),      cells(cell::IATRTL, 0, 20),    cells(cell::IATGAR, 0, 30),
              cells(cell::IASRTL, 0, 0.1),    cells(cell::IVCSW, 0, 10),
              // The backside (IBKSID, ALTHLD's or AP4DVT's): the throttle on the path errors that law wrote.
              cells(cell::IBKSID, kDiscrete, 0), cells(cell::IBKHE, -250, 250), cells(cell::IBKHDE, -40, 40),
              cells(cell::IKBTH, 0, 2),          cells(cell::IKBTD, 0, 5)};
  r.outputs = {cells(cell::IASDOT), element("IDZC(18)", cell::IDZC, 18), cells(cell::IVCERR),
               cells(cell::IATSW), cells(cell::IATRC)};
  // IASREF = IZC(18) holds the reference's counts at 100 per kt.
  r.state = {cells(cell::IASFLT, 60, 150), cells(cell::IASPSP, 60, 150), cells(cell::IASREF, 6000, 15000),
             cells(cell::IATINT, -10, 10)};
  r.tolerances = {{"IASDOT", 10, kGravityTruncation, 107, kFilterDriftThroughGain},
                  {"IASFLT", 40, kFilterDrift},
                  {"IATINT", 200, kSwitchedIntegralDrift, 0, {}, kOpenInLockstep},
                  {"IATRC", 6, kCommandTruncation}};
  return r;
}

harness::RoutineSpec tash() {
  harness::RoutineSpec r = spec(
      "TASH", "Autothrottle servo loop (Fig. 5.4): the rate command to the D/A, stopped at the throttle stops",
      &fl::tash, SHARP_FIXED_FORM(fx::tash), kSpeed);
  r.inputs = {cells(cell::IATRC, -100, 100), cells(cell::IDS45, kDiscrete, 0), cells(cell::IDS411, kDiscrete, 0)};
  r.outputs = {cells(cell::IDLTQC)};
  r.tolerances = {{"IDLTQC", 6, kCommandTruncation}};
  return r;
}

harness::RoutineSpec flaps() {
  harness::RoutineSpec r =
      spec("FLAPS",
           "Flap command: hold of the position at engagement, schedule against IASREF with hysteresis, "
           "go-around setting after positive climb",
           &fl::flaps, SHARP_FIXED_FORM(fx::flaps), kSpeed);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IDLFLP, 0, 40),   cells(cell::IPMODE, 15, 17),
              cells(cell::IHDTCM, -5, 5),       cells(cell::IFLGA, 0, 40),    cells(cell::IASREF, 6000, 16000),
              cells(cell::IFLSPD, 80, 150),     cells(cell::IFLHYS, 0, 10),   cells(cell::IFLANG, 0, 40)};
  r.outputs = {cells(cell::IDLFCS)};
  r.state = {cells(cell::IFLPVL, 0, 40), cells(cell::IFLPSN, kDiscrete, 0), cells(cell::IFLAP1, 1, 4)};
  return r;
}

// The gains (gnc-notes C9-C11, tuned on the C-8A model: docs/autothrottle.md).
std::vector<std::pair<int, double>> speed_block_data() {
  std::vector<std::pair<int, double>> d = {
      // SPEED LAW
      {cell::IKVF.number, 0.5},              // 1/s: a 2 s blend of ICAS and the acceleration
      {cell::IKATP.number, 0.8},             // (deg/s)/kt
      {cell::IKATD.number, 6.0},             // (deg/s)/(kt/s), above C10's 2-4: docs/autothrottle.md
      {cell::IKATI.number, 0.005},           // (deg/s)/(kt s)
      {cell::IATIL.number, 2.0},             // deg/s
      {cell::IATRTL.number, 10.0},           // deg/s
      {cell::IATGAR.number, 20.0},           // deg/s
      {cell::IASRTL.number, 0.05},           // kt a frame: 1 kt/s
      {cell::IVCSW.number, 8.1 / 1.68781},   // 8.1 ft/s in kt
      // THE BACKSIDE (IBKSID, ALTHLD'S OR AP4DVT'S): THE THROTTLE RATE ON THE PATH
      {cell::IKBTH.number, 0.3},  // (deg/s)/ft
      {cell::IKBTD.number, 1.0},  // (deg/s)/(ft/s)
      // FLAPS
      {cell::IFLHYS.number, 5.0},  // kt
      {cell::IFLGA.number, 25.0},  // deg
      {cell::IFLAP1.number, 4.0},  // the STOL stage, flaps 40, until FLAPS follows the reference
  };
  constexpr double kBreakpoints[] = {140, 110, 90};  // kt
  for (int k = 0; k < 3; ++k) d.emplace_back(cell::IFLSPD.first() + k, kBreakpoints[k]);
  constexpr double kAngles[] = {0, 15, 25, 40};  // deg
  for (int k = 0; k < 4; ++k) d.emplace_back(cell::IFLANG.first() + k, kAngles[k]);
  return d;
}

}  // namespace

Area speed_area() { return {{tass(), tash(), flaps()}, {"TASS", "TASH", "FLAPS"}, speed_block_data()}; }

}  // namespace sharp::stoland
