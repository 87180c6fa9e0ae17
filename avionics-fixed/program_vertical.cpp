// The vertical modes' registration (docs/autopilot-vertical.md): ALTSEL, ALTHLD, FPAHLD, FPASEL and
// GOARND in their three forms, their place in STLEXC's frame, and their gains as BLOCK DATA.
#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-fixed/vertical.hpp"
#include "avionics-float/vertical.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;

constexpr Files kVertical{"avionics-float/vertical.cpp", "avionics-fixed/vertical.hpp", "avionics-1819/vertical.s"};

// IPMODE drawn over the modes next to the law's number, so that both branches run.
CellRange mode_near(double number) { return cells(cell::IPMODE, number - 1, number + 1); }

// What each law draws, within the ranges that keep its products and sums inside the word
// (docs/autopilot-vertical.md, "Scaling"). The height band is well inside IZCG's 32767 ft.
constexpr CellRange kAltitude = cells(cell::IZCG, 0, 5000);
constexpr CellRange kRate = cells(cell::IHDTCM, -30, 30);
constexpr CellRange kCommandLimit = cells(cell::ITHCML, 5, 20);
constexpr CellRange kCommand = cells(cell::ITHCOM, -20, 20);
constexpr CellRange kUnprotected = cells(cell::IVPCMD, -20, 20);  // the speed protection's, read to synchronise

// The FPA laws' inputs: the FPA from h-dot and the ground speed (including speeds below the 40 ft/s
// floor), the gains and the command limit.
std::vector<CellRange> fpa_inputs(double mode) {
  return {cells(cell::IAPEN, kDiscrete, 0), mode_near(mode), kRate, cells(cell::IVGND, 0, 250),
          cells(cell::IKGAMA, 0, 2), cells(cell::IGAMAI, 0, 0.02), kCommandLimit};
}

// Float against fixed. One frame: each divide by 1000 truncates a fixed term (and IVGND's quotient the
// FPA), up to a count per term. Over a run: a law's integral sums increments rounded to the count
// where the float one sums exact ones, a random walk of 3 sqrt(N/12) counts after N frames (40 for two
// minutes, as program.cpp's attitude integrals); the command adds it, and the references
// synchronised to the command while not engaged copy it.
constexpr std::string_view kDrift =
    "a truncated term per divide in a frame; over a run the law's integral of rounded increments drifts as a "
    "random walk, 3 sqrt(N/12) counts after N frames (40 for two minutes), and the command and the references "
    "synchronised to it carry it";
constexpr double kDriftLsb = 40;
constexpr std::string_view kRounded = "RND rounds the fixed increment to the count; the float one is exact";

// The command and a law's own cells, with the drift tolerance.
std::vector<harness::Tolerance> drifting(std::initializer_list<std::string_view> cells) {
  std::vector<harness::Tolerance> t{{"ITHCOM", kDriftLsb, kDrift, 0, {}, kOpenInLockstep}};
  for (std::string_view c : cells) t.push_back({c, kDriftLsb, kDrift, 0, {}, kOpenInLockstep});
  return t;
}

harness::RoutineSpec althld() {
  harness::RoutineSpec r = spec("ALTHLD", "Altitude hold (mode 6): pitch command from the baro altitude error, "
                                "its rate and its integral",
                                &fl::althld, SHARP_FIXED_FORM(fx::althld), kVertical);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), mode_near(6), cells(cell::IALCAP, kDiscrete, 0),
              cells(cell::IALTSA, 0, 5000),     kAltitude,    kRate,
              cells(cell::IKALTO, 0, 0.2),      cells(cell::IKAH1, 0, 1), cells(cell::IKGALT, 0, 0.0003),
              kCommandLimit,                    kUnprotected,
              // The backside: flaps on both sides of the threshold, the speed modes and others, the
              // speed error and rate TASS left, the gains up to twice the BLOCK DATA's.
              cells(cell::IDLFLP, 0, 40),       cells(cell::IBKFLP, 20, 45), cells(cell::IATENG, 2, 5),
              cells(cell::IVCERR, -20, 20),     cells(cell::IASDOT, -0.2, 0.2), cells(cell::IKBV, 0, 1),
              cells(cell::IKBVD, 0, 60),        cells(cell::IKBVI, 0, 0.005), cells(cell::ITHRTE, -15, 15),
              cells(cell::IKBX, 0, 0.3),        cells(cell::IKBH, 0, 3)};
  r.state = {kCommand, cells(cell::IALTRF, 0, 5000), cells(cell::IALTHR, -20, 20), cells(cell::IALTIN, -10, 10),
             cells(cell::IBKSID, kDiscrete, 0)};
  // Its path errors, where TASS's backside throttle reads them.
  r.outputs = {cells(cell::IBKHE), cells(cell::IBKHDE)};
  r.tolerances = drifting({"IALTHR", "IALTIN"});
  return r;
}

harness::RoutineSpec altsel() {
  harness::RoutineSpec r = spec("ALTSEL", "Altitude select (mode 7): limited vertical speed toward IALTSA, "
                                "asymptotic capture, IALCAP within the band",
                                &fl::altsel, SHARP_FIXED_FORM(fx::altsel), kVertical);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), mode_near(7), cells(cell::IALTSA, 0, 5000), kAltitude, kRate,
              cells(cell::IKCAP, 0, 0.5),       cells(cell::IALBND, 0, 50), cells(cell::IVSLIM, 0, 20),
              cells(cell::IHDSTP, 0, 0.2),      cells(cell::IKAH1, 0, 1),   cells(cell::IKHDI, 0, 0.005),
              kCommandLimit,                    kUnprotected};
  r.outputs = {cells(cell::IDZALS), cells(cell::IALCAP)};
  r.state = {kCommand, cells(cell::IHHCMD, -30, 30), cells(cell::IALFLG, kDiscrete, 0),
             cells(cell::IALSTR, -20, 20), cells(cell::IZALS, -10, 10)};
  r.tolerances = drifting({"IALSTR", "IZALS", "IHHCMD"});
  r.tolerances.push_back({"IDZALS", 1, kRounded});
  return r;
}

harness::RoutineSpec fpahld() {
  harness::RoutineSpec r = spec("FPAHLD", "Flight-path angle hold (mode 8): PI on the FPA error about the "
                                "FPA at engagement",
                                &fl::fpahld, SHARP_FIXED_FORM(fx::fpahld), kVertical);
  r.inputs = fpa_inputs(8);
  r.inputs.push_back(kUnprotected);
  r.outputs = {cells(cell::IDZFPH)};
  r.state = {kCommand, cells(cell::IFPREF, -10, 10), cells(cell::IFPHTR, -20, 20), cells(cell::IZFPH, -10, 10)};
  r.tolerances = drifting({"IFPHTR", "IFPREF", "IZFPH"});
  r.tolerances.push_back({"IDZFPH", 1, kRounded});
  return r;
}

harness::RoutineSpec fpasel() {
  harness::RoutineSpec r = spec("FPASEL", "Flight-path angle select (mode 10): the FPA law on a command "
                                "stepping toward IFPADS at IFPARL",
                                &fl::fpasel, SHARP_FIXED_FORM(fx::fpasel), kVertical);
  r.inputs = fpa_inputs(10);
  r.inputs.push_back(kUnprotected);
  r.inputs.push_back(cells(cell::IFPADS, -10, 10));
  r.inputs.push_back(cells(cell::IFPARL, 0, 2));
  r.outputs = {cells(cell::IDZFPS)};
  r.state = {kCommand, cells(cell::IGACMD, -10, 10), cells(cell::IFPSTR, -20, 20), cells(cell::IZFPS, -10, 10)};
  r.tolerances = drifting({"IFPSTR", "IGACMD", "IZFPS"});
  r.tolerances.push_back({"IDZFPS", 1, kRounded});
  return r;
}

harness::RoutineSpec goarnd() {
  harness::RoutineSpec r = spec("GOARND", "Go-around pitch (mode 16): pitch up to ITHGA while sinking, then "
                                "climb on the FPA law toward IGAMGA; then the speed protection of all five laws",
                                &fl::goarnd, SHARP_FIXED_FORM(fx::goarnd), kVertical);
  r.inputs = fpa_inputs(16);
  r.inputs.push_back(cells(cell::ITHGA, 0, 10));
  r.inputs.push_back(cells(cell::IGAMGA, 0, 6));
  r.inputs.push_back(cells(cell::IFPARL, 0, 2));
  r.inputs.push_back(cells(cell::ITHRTL, 0, 10));
  // The speed protection: IPMODE over all the vertical modes and between them, speeds on both sides
  // of the protection speed (the deficit limited to 20 kt), gains up to 15 deg/kt (20 x 15 x 360 counts
  // stays in the quotient).
  r.inputs[1] = cells(cell::IPMODE, 5, 17);
  r.inputs.push_back(cells(cell::ICAS, 40, 150));
  r.inputs.push_back(cells(cell::IVPROT, 50, 90));
  r.inputs.push_back(cells(cell::IKVPR, 0, 15));
  r.state = {kCommand,
             cells(cell::IVPRTH, 0, 30),
             kUnprotected,
             cells(cell::IGACLB, kDiscrete, 0),
             cells(cell::IGAGC, -10, 10),
             cells(cell::IGATHR, -20, 20),
             cells(cell::IGAINT, -15, 15)};
  r.tolerances = drifting({"IGATHR", "IGAGC", "IGAINT", "IVPCMD"});
  r.tolerances.push_back({"IVPRTH", 1, "the fixed reduction truncates its divide by 1000 to the count"});
  return r;
}

// The laws' gains (docs/autopilot-vertical.md), in physical units; the per-frame ones over 50 ms.
std::vector<std::pair<int, double>> vertical_block_data() {
  return {
      // ALTITUDE HOLD: 6.7 S FROM ALTITUDE ERROR TO H-DOT, THE INTEGRAL 0.004 DEG/(FT S)
      {cell::IKALTO.number, 0.15},    // deg per ft: docs/autopilot-vertical.md, "Tuning in turbulence"
      {cell::IKAH1.number, 1.0},      // deg per ft/s
      {cell::IKGALT.number, 0.0002},  // deg per ft per frame
      // ALTITUDE SELECT: 8 FT/S AT MOST, CAPTURE ON 1/6 S, 1 FT/S^2, 20 FT BAND
      {cell::IKCAP.number, 1.0 / 6.0},  // 1/s (K_cap 6 s)
      {cell::IVSLIM.number, 8.0},       // ft/s
      {cell::IHDSTP.number, 0.05},      // ft/s per frame
      {cell::IKHDI.number, 0.005},      // deg per ft/s per frame (0.1 per s)
      {cell::IALBND.number, 20.0},      // ft
      {cell::IYALS.number, 10.0},       // deg
      // FLIGHT-PATH ANGLE HOLD AND SELECT
      {cell::IKGAMA.number, 1.2},    // deg pitch per deg FPA
      {cell::IGAMAI.number, 0.01},   // 0.2 per s over the frame
      {cell::IFPARL.number, 0.5},    // deg/s
      {cell::IYFPH.number, 10.0},    // deg
      {cell::IYFPS.number, 10.0},    // deg
      // GO-AROUND
      {cell::ITHGA.number, 8.0},   // deg
      {cell::IGAMGA.number, 4.0},  // deg
      // SPEED PROTECTION (ALL FIVE LAWS): BELOW 70 KT, 10 DEG LESS PITCH PER KT OF DEFICIT
      {cell::IVPROT.number, 70.0},  // kt: 1.08 x the 65 kt flaps-40 stall, docs/autopilot-vertical.md
      {cell::IKVPR.number, 10.0},   // deg per kt
      // THE BACKSIDE OF THE ALTITUDE HOLD FROM FLAPS 30 ON: THE ELEVATOR ON THE SPEED (GNC-NOTES C8, C9)
      {cell::IBKFLP.number, 30.0},             // deg of flap: flaps 40 flies the backside, 0 to 25 the frontside
      {cell::IKBV.number, 0.25},               // deg per kt
      {cell::IKBVD.number, 1.5 * 19.0626},     // deg per g: 1.5 deg per kt/s
      {cell::IKBVI.number, 0.02 * 0.05},       // deg per kt per frame: 0.02 deg/(kt s)
      {cell::IKBX.number, 0.12},               // deg per deg: the trims' d theta / d PCLP at 72 kt
      {cell::IKBH.number, 1.5},                // of the altitude term: docs/autopilot-vertical.md
  };
}

}  // namespace

Area vertical_area() {
  return {{altsel(), althld(), fpahld(), fpasel(), goarnd()},
          {"ALTSEL", "ALTHLD", "FPAHLD", "FPASEL", "GOARND"},
          vertical_block_data()};
}

}  // namespace sharp::stoland
