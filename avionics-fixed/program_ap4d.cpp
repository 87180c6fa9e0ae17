// AP4DVT, AP4DLT and AP4DSP (issue 8 items 2 and 4, docs/ap4d.md) registered in their three forms with
// their cells, the float-against-fixed tolerances and their reasons, and the gains as BLOCK DATA.
#include "avionics-fixed/program_ap4d.hpp"

#include <string_view>

#include "avionics-fixed/ap4d.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/ap4d.hpp"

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
  };
}

}  // namespace

Area ap4d_area() { return {{ap4dvt(), ap4dlt(), ap4dsp()}, {"AP4DVT", "AP4DLT", "AP4DSP"}, ap4d_block_data()}; }

}  // namespace sharp::stoland
