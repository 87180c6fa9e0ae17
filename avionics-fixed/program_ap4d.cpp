// AP4DVT, AP4DLT and AP4DSP (issue 8 items 2 and 4, docs/ap4d.md) registered in their three forms with
// their cells, the float-against-fixed tolerances and their reasons, and the gains as BLOCK DATA.
#include "avionics-fixed/program_ap4d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "avionics-fixed/ap4d.hpp"
#include "avionics-fixed/program_g4dbeg.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/ap4d.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;

constexpr Files kAp4d{"avionics-float/ap4d.cpp", "avionics-fixed/ap4d.hpp", "avionics-1819/ap4d.s"};

// The mode words drawn over 0..2, so that mode 1 (4D) and its neighbours run.
constexpr double kNearFullAuto = 2;

// Float against fixed (docs/ap4d.md, "Tolerances").
constexpr std::string_view kCrossRate =
    "SINCOS's series at 2**15 (a count of the ratio) times a velocity of up to 250 ft/s at 64 per ft/s, and the "
    "truncating shift: 2 counts";
constexpr std::string_view kBank =
    "IG4EYD's 2 counts times IKG4YD (up to 0.4 deg/(ft/s), 2.3 counts per count) and the two truncated divides by "
    "1000: 7 counts (0.02 deg)";
constexpr std::string_view kDrift =
    "the FPA law's truncated divides and the correction's quotient, a count each; over a run the integral of "
    "rounded increments drifts as a random walk, 3 sqrt(N/12) counts after N frames (40 for two minutes), and "
    "the command and the references synchronised to it carry it (program_vertical.cpp's FPA laws)";
constexpr double kDriftLsb = 40;
constexpr std::string_view kReferenceRate = "the reference's rate V_g IWPGI / 20626 truncated: a count";

harness::RoutineSpec ap4dvt() {
  harness::RoutineSpec r =
      spec("AP4DVT",
           "4D vertical (IPMODE 1): the FPA law on the segment's flight-path angle IWPGI(IG4WP) less K_h IG4EH / V_g, "
           "stepping at IFPARL; on the backside the elevator on the 4D speed, TASS's throttle on the path",
           &fl::ap4dvt, SHARP_FIXED_FORM(fx::ap4dvt), kAp4d);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IPMODE, 0, kNearFullAuto),
              cells(cell::IHDTCM, -30, 30),     cells(cell::IVGND, 0, 250),
              cells(cell::IG4EH, -300, 300),    cells(cell::IKG4H, 0, 0.25),
              cells(cell::IG4GLM, 0, 5),        cells(cell::IG4WP, 1, 30),
              cells(cell::IWPGI, -8, 8),        cells(cell::IFPARL, 0, 2),
              cells(cell::IKGAMA, 0, 2),        cells(cell::IGAMAI, 0, 0.02),
              cells(cell::ITHCML, 5, 20),       cells(cell::IVPCMD, -20, 20),
              // The backside: flaps on both sides of the threshold, the speed modes and others, the speed
              // error and rate TASS left, the gains up to twice the BLOCK DATA's.
              cells(cell::IDLFLP, 0, 40),       cells(cell::IBKFLP, 20, 45),
              cells(cell::IATENG, 2, 5),        cells(cell::IVCERR, -20, 20),
              cells(cell::IASDOT, -0.2, 0.2),   cells(cell::IKBV, 0, 1),
              cells(cell::IKBVD, 0, 60),        cells(cell::IKBVI, 0, 0.005),
              cells(cell::ITHRTE, -15, 15),     cells(cell::IKBX, 0, 0.3),
              cells(cell::IKBPH, 0, 1),         cells(cell::IKALTO, 0, 0.2),
              cells(cell::IKAH1, 0, 1)};
  r.state = {cells(cell::ITHCOM, -20, 20),  cells(cell::IG4GC, -10, 10),   cells(cell::IG4THR, -20, 20),
             cells(cell::IG4INT, -10, 10),  cells(cell::IG4BKS, kDiscrete, 0), cells(cell::IG4BKI, -10, 10),
             cells(cell::IBKSID, kDiscrete, 0), cells(cell::IBKHE, -250, 250), cells(cell::IBKHDE, -40, 40)};
  for (std::string_view c : {"ITHCOM", "IG4GC", "IG4THR", "IG4INT", "IG4BKI"})
    r.tolerances.push_back({c, kDriftLsb, kDrift, 0, {}, kOpenInLockstep});
  r.tolerances.push_back({"IBKHDE", 1, kReferenceRate});
  return r;
}

harness::RoutineSpec ap4dlt() {
  harness::RoutineSpec r =
      spec("AP4DLT",
           "4D lateral (IRMODE 1): bank command IG4PHR - K_y IG4EY - K_ydot V_g sin(track - IG4PSR), limited to "
           "IPHHDL",
           &fl::ap4dlt, SHARP_FIXED_FORM(fx::ap4dlt), kAp4d);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IRMODE, 0, kNearFullAuto), cells(cell::IG4PSR, -200, 200),
              cells(cell::IXDNAV, -250, 250),   cells(cell::IYDNAV, -250, 250),        cells(cell::IG4EY, -3000, 3000),
              cells(cell::IG4PHR, -25, 25),     cells(cell::IKG4Y, 0, 0.03),           cells(cell::IKG4YD, 0, 0.4),
              cells(cell::IPHHDL, 0, 30)};
  r.state = {cells(cell::IG4EYD, -300, 300), cells(cell::IPHCOM, -30, 30)};
  r.tolerances = {{"IG4EYD", 2, kCrossRate}, {"IPHCOM", 7, kBank}};
  return r;
}

harness::RoutineSpec ap4dsp() {
  harness::RoutineSpec r = spec("AP4DSP",
                                "4D speed (IATENG 4 with an axis in 4D): IAS select's IASDSP set to G4DBEG's speed "
                                "command IG4VC",
                                &fl::ap4dsp, SHARP_FIXED_FORM(fx::ap4dsp), kAp4d);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IATENG, 3, 5), cells(cell::IPMODE, 0, kNearFullAuto),
              cells(cell::IRMODE, 0, kNearFullAuto), cells(cell::IG4VC, 40, 120)};
  r.state = {cells(cell::IASDSP, 40, 120)};
  return r;
}

// gnc-notes C7's gains at omega 0.1 rad/s, zeta 0.8, in physical units.
std::vector<std::pair<int, double>> ap4d_block_data() {
  constexpr double kGravity = 32.174;  // ft/s**2
  constexpr double kOmega = 0.1, kZeta = 0.8;
  constexpr double kDegPerRad = 57.29577951308232;
  return {
      {cell::IKG4Y.number, kOmega * kOmega / kGravity * kDegPerRad},      // 0.0178 deg/ft
      {cell::IKG4YD.number, 2 * kZeta * kOmega / kGravity * kDegPerRad},  // 0.285 deg/(ft/s)
      {cell::IKG4H.number, 0.2},                                          // 1/s
      {cell::IG4GLM.number, 3.0},                                         // deg
      {cell::IKBPH.number, 0.2},                                          // of the law's P: docs/ap4d.md
      {cell::IG4GSH.number, 700.0},                                       // ft: above IGSMNH's 600
  };
}


double block_value(const std::vector<std::pair<int, double>>& block_data, int cell) {
  for (const auto& [number, value] : block_data)
    if (number == cell) return value;
  throw Error(fmt::format("the 4D BLOCK DATA has no cell {}", cell));
}

constexpr std::string_view kCrossRateLoop =
    "one call's, plus COMFIL's closed-loop bound on the velocities it rotates (|dV| <= sqrt 2 times the larger "
    "axis's) and G4DBEG's on the course (V dpsi at the inputs' 250 ft/s)";
constexpr std::string_view kBankLoop =
    "one call's, plus G4DBEG's closed-loop bounds on the reference bank and K_y times the cross-track error's, "
    "and K_ydot times the cross-track rate's";
constexpr std::string_view kCommandedSpeedLoop = "the speed command IG4VC copied: G4DBEG's closed-loop bound on it";
constexpr std::string_view kPathErrorLoop = "-IG4EH limited: G4DBEG's closed-loop bound on the height error";
constexpr std::string_view kTurnEntry =
    "G4DBEG enters the turn (IG4ARC) or the approach modes capture (IRMODE) a frame apart: the bank reference "
    "steps by V**2 / g R there, the command with it, for the frame between the two forms' decisions";
constexpr std::string_view kCapture =
    "RMLS's intercept test on the float form's deviation, a hair from the fixed one's, passes a frame apart: "
    "the roll mode word changes from 4D (1) to lateral MLS (14) a frame later or earlier (the MLS start: the "
    "float form a frame later, at 86.00 s)";
constexpr std::string_view kNextSegment =
    "G4DBEG sequences to the next waypoint (IG4WP) a frame apart: the reference's rate V_g IWPGI steps to the "
    "next segment's slope there (the TACAN start at 209.30 s: 1333 counts for one frame)";
constexpr int kTurnEntryFrames = 1;
constexpr std::string_view kRollFollower =
    "the rate-limited command steps to IPHCOM count for count: it inherits IPHCOM's closed-loop bound";
constexpr std::string_view kRollStep =
    "the step IPHCOM - IZG(3) within the rate limit in each form: at most twice IPHRTL's 10 deg/s (the "
    "registration's interval) over a frame apart";
constexpr std::string_view kSpeedReference =
    "IAS select's reference, filtered and limited toward IASDSP one for one: AP4DSP's closed-loop bound on IASDSP";
constexpr std::string_view kSpeedStep = "the step between the two references, each within AP4DSP's bound: twice it";
constexpr double kRollRateLimitDegPerS = 10;  // ROLATT's IPHRTL interval
constexpr double kFrameS = 0.05;
constexpr double kReferenceCountsPerKt = 100;
constexpr double kFastestFps = 250;  // the velocities' interval (AP4DLT's inputs)

}  // namespace

namespace {

// What the 4D commands' bounds carry into the laws after them: ROLATT's command follower and step on
// IPHCOM, TASS's references on IASDSP; RYSAS's surface commands add ROLATT's integral and TASS's
// throttle command its own, open in lockstep as the integrals are.
void carry_downstream(harness::Program& p, const harness::Tolerance& bank, const harness::Tolerance& speed) {
  harness::RoutineSpec& rolatt = registered(p, "ROLATT");
  set_loop(rolatt, "IPHCMR", in_counts(bank, "IPHCMR"), kRollFollower);
  set_loop(rolatt, "IDPHCM", std::ceil(2 * kRollRateLimitDegPerS * kFrameS / cell_lsb("IDPHCM")), kRollStep);
  harness::RoutineSpec& tass = registered(p, "TASS");
  for (std::string_view cell : {"IASPSP", "IVCERR"}) set_loop(tass, cell, in_counts(speed, cell), kSpeedReference);
  // IASREF = IZC(18) and its step IDZC(18) are counts of the reference at 100 per kt (TASS's registration).
  const double reference = std::ceil(std::max(speed.lsb, speed.loop_lsb) * cell_lsb("IASDSP") * kReferenceCountsPerKt);
  set_loop(tass, "IASREF", reference, kSpeedReference);
  set_loop(tass, "IDZC(18)", 2 * reference, kSpeedStep);
  declared(tass, "IATRC").open_in_lockstep = kOpenInLockstep;
  declared(registered(p, "TASH"), "IDLTQC").open_in_lockstep = kOpenInLockstep;
  harness::RoutineSpec& rysas = registered(p, "RYSAS");
  for (std::string_view cell : {"IDLACS", "IDLRCS"}) declared(rysas, cell).open_in_lockstep = kOpenInLockstep;
}

}  // namespace

void derive_loop_tolerances(harness::Program& p) {
  const harness::RoutineSpec& comfil = p.routine("COMFIL");
  harness::RoutineSpec* g4dbeg = &registered(p, "G4DBEG");
  harness::RoutineSpec *ap4dlt = &registered(p, "AP4DLT"), *ap4dsp = &registered(p, "AP4DSP");
  harness::RoutineSpec *ap4dvt = &registered(p, "AP4DVT"), *apexec = &registered(p, "APEXEC");
  const std::vector<std::pair<int, double>> gains = ap4d_block_data();
  harness::Tolerance& rate = declared(*ap4dlt, "IG4EYD");
  const double velocity = std::max(in_counts(tolerance(comfil, "IXDNAV"), "IG4EYD"),
                                   in_counts(tolerance(comfil, "IYDNAV"), "IG4EYD"));
  const double course_rad = std::max(tolerance(*g4dbeg, "IG4PSR").lsb, tolerance(*g4dbeg, "IG4PSR").loop_lsb) *
                            cell_lsb("IG4PSR") * std::numbers::pi / 180;
  rate.loop_lsb = rate.lsb + std::ceil(std::numbers::sqrt2 * velocity) + std::ceil(kFastestFps * course_rad / cell_lsb("IG4EYD"));
  rate.loop_why = kCrossRateLoop;
  harness::Tolerance& bank = declared(*ap4dlt, "IPHCOM");
  const double cross_ft = std::max(tolerance(*g4dbeg, "IG4EY").lsb, tolerance(*g4dbeg, "IG4EY").loop_lsb) * cell_lsb("IG4EY");
  bank.loop_lsb = bank.lsb + in_counts(tolerance(*g4dbeg, "IG4PHR"), "IPHCOM") +
                  std::ceil(block_value(gains, cell::IKG4Y.number) * cross_ft / cell_lsb("IPHCOM")) +
                  std::ceil(block_value(gains, cell::IKG4YD.number) * rate.loop_lsb * cell_lsb("IG4EYD") / cell_lsb("IPHCOM"));
  bank.loop_why = kBankLoop;
  bank.transitions = {"IG4ARC", "IRMODE"}, bank.transition_frames = kTurnEntryFrames, bank.transition_why = kTurnEntry;
  harness::Tolerance& reference = declared(*g4dbeg, "IG4PHR");
  reference.transitions = {"IG4ARC"}, reference.transition_frames = kTurnEntryFrames, reference.transition_why = kTurnEntry;
  harness::Tolerance& roll_mode = declared(*apexec, "IRMODE");
  roll_mode.transitions = {"IRMODE"}, roll_mode.transition_frames = kTurnEntryFrames, roll_mode.transition_why = kCapture;
  harness::Tolerance& speed = declared(*ap4dsp, "IASDSP");
  speed.loop_lsb = in_counts(tolerance(*g4dbeg, "IG4VC"), "IASDSP"), speed.loop_why = kCommandedSpeedLoop;
  harness::Tolerance& reference_rate = declared(*ap4dvt, "IBKHDE");
  reference_rate.transitions = {"IG4WP"}, reference_rate.transition_frames = kTurnEntryFrames;
  reference_rate.transition_why = kNextSegment;
  harness::Tolerance& path = declared(*ap4dvt, "IBKHE");
  path.loop_lsb = in_counts(tolerance(*g4dbeg, "IG4EH"), "IBKHE"), path.loop_why = kPathErrorLoop;
  carry_downstream(p, bank, speed);
}

Area ap4d_area() { return {{ap4dvt(), ap4dlt(), ap4dsp()}, {"AP4DVT", "AP4DLT", "AP4DSP"}, ap4d_block_data()}; }

}  // namespace sharp::stoland
