// PAMLS and FLARE (issue 8 item 3, docs/approach.md) registered in their three forms with their
// cells, the float-against-fixed tolerances and their reasons, and the approach's BLOCK DATA.
#include "avionics-fixed/program_approach.hpp"

#include <string_view>

#include "avionics-fixed/approach.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/approach.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;

constexpr Files kApproach{"avionics-float/approach.cpp", "avionics-fixed/approach.hpp", "avionics-1819/approach.s"};

// Float against fixed. The h-dot law's integral sums increments rounded to the count where the float
// one sums exact ones: the vertical laws' random walk, 40 counts for two minutes
// (program_vertical.cpp), which the command and the references synchronised to it carry: all of them
// open in lockstep, as ITHCOM is (the follower's copies integrate the flyer's residual error).
constexpr std::string_view kDrift =
    "the h-dot law's integral of rounded increments drifts as a random walk, 3 sqrt(N/12) counts after N frames "
    "(40 for two minutes); the command and the references synchronised to it carry it, plus the P term's "
    "truncated divide";
constexpr double kDriftLsb = 40;
constexpr std::string_view kDeviation =
    "the product's divide by 1289 (for 1289.16: 1.3e-4 of the value, 0.05 count at the 400-count limit) "
    "truncated: a count";
constexpr std::string_view kRate =
    "IGSDEV's count (and 1289's 1.3e-4) times IKGSC2, up to 0.5/s: 12.5 counts; the two truncated divides (by 20626, "
    "for 20626.48, and by 1000): 2 more; 16 counts";
constexpr std::string_view kFlareRate = "the divide by 1000 truncated: a count";

// The approach's draws keep the products inside the word (docs/approach.md, "Scaling").
constexpr CellRange kCommandLimit = cells(cell::ITHCML, 5, 20);
constexpr CellRange kRateNow = cells(cell::IHDTCM, -30, 30);

std::vector<CellRange> rate_law_inputs() {
  return {cells(cell::IAPEN, kDiscrete, 0), kRateNow, cells(cell::IKAH1, 0, 1), cells(cell::IKGSI, 0, 0.01),
          kCommandLimit, cells(cell::IVPCMD, -20, 20)};
}

harness::RoutineSpec pamls() {
  harness::RoutineSpec r = spec("PAMLS",
                                "Glide slope (IPMODE 14): the below-600-ft check, arm, capture within IGSCBD, track "
                                "of BETAGS's deviation on an h-dot command, beam cut-off, flare height",
                                &fl::pamls, SHARP_FIXED_FORM(fx::pamls), kApproach);
  r.inputs = rate_law_inputs();
  const std::vector<CellRange> more = {
      cells(cell::IPMODE, 13, 15),       cells(cell::IELMLS, 0, 12),       cells(cell::IGSREF, 3, 9),
      cells(cell::IXMEL, -500, 500),     cells(cell::IXNAV, -30000, 2000), cells(cell::IGSRMN, 500, 2000),
      cells(cell::IVGND, 0, 250),        cells(cell::IKGSC2, 0, 0.5),      cells(cell::IHCG, 0, 1000),
      cells(cell::IZ, -10, 0),           cells(cell::IGSMNH, 0, 700),      cells(cell::IGSCUT, 0, 200),
      cells(cell::IGSCBD, 0, 1),         cells(cell::IHFLAR, 0, 60),       cells(cell::IDS14, kDiscrete, 0)};
  r.inputs.insert(r.inputs.end(), more.begin(), more.end());
  r.outputs = {cells(cell::IBTAGS), cells(cell::IGSDEV), cells(cell::IGSOFF), cells(cell::IEXFLR)};
  r.state = {cells(cell::ITHCOM, -20, 20),          cells(cell::IGSARM, kDiscrete, 0), cells(cell::IGSCPD, kDiscrete, 0),
             cells(cell::IHDGS, -30, 30),           cells(cell::IGSTHR, -20, 20),      cells(cell::IGSITT, -10, 10)};
  r.tolerances = {{"IGSDEV", 1, kDeviation}, {"IHDGS", 16, kRate}};
  for (std::string_view c : {"ITHCOM", "IGSTHR", "IGSITT"}) r.tolerances.push_back({c, kDriftLsb, kDrift, 0, {}, kOpenInLockstep});
  return r;
}

harness::RoutineSpec flare() {
  harness::RoutineSpec r = spec("FLARE",
                                "Exponential flare (IPMODE 17): h-dot command -IKFLAR (wheel height - IHFLOF) on "
                                "the h-dot law",
                                &fl::flare, SHARP_FIXED_FORM(fx::flare), kApproach);
  r.inputs = rate_law_inputs();
  const std::vector<CellRange> more = {cells(cell::IPMODE, 16, 18), cells(cell::IHCG, -20, 400),
                                       cells(cell::IZ, -10, 0),     cells(cell::IHFLOF, -20, 0),
                                       cells(cell::IKFLAR, 0, 1),   cells(cell::IFLFF, 0, 5),
                                       cells(cell::IFLFFR, 0, 0.5)};
  r.inputs.insert(r.inputs.end(), more.begin(), more.end());
  r.outputs = {cells(cell::IFLRCM)};
  r.state = {cells(cell::ITHCOM, -20, 20), cells(cell::IFLTHR, -20, 20), cells(cell::IFLINT, -10, 10),
             cells(cell::IFLFFC, 0, 5)};
  r.tolerances = {{"IFLRCM", 1, kFlareRate}};
  for (std::string_view c : {"ITHCOM", "IFLTHR", "IFLINT"}) r.tolerances.push_back({c, kDriftLsb, kDrift, 0, {}, kOpenInLockstep});
  return r;
}

// The approach's gains and heights (docs/approach.md), in physical units; the per-frame one over 50 ms.
std::vector<std::pair<int, double>> approach_block_data() {
  return {
      // GLIDE SLOPE: -6 DEG ON EL2, ARMED ABOVE 600 FT, CAPTURED WITHIN 0.15 DEG, 5 S ON THE DEVIATION
      {cell::IGSREF.number, 6.0},    // deg: the runway's STOL path (docs/environment.md)
      {cell::IGSMNH.number, 600.0},  // ft: section 4.3 (9); 0 is LIB.GLID's PAMLS
      {cell::IGSCBD.number, 0.15},   // deg: gnc-notes C9
      {cell::IGSRMN.number, 1000.0}, // ft: gnc-notes C9's R_min
      {cell::IKGSC2.number, 0.2},    // 1/s: gnc-notes C9's K_d
      {cell::IGSCUT.number, 100.0},  // ft of IHCG: the beam cut off, the descent rate held
      {cell::IKGSI.number, 0.005},   // deg per ft/s per frame (0.1 per s), as ALTSEL's
      // FLARE: TAU 4 S TO 8 FT BELOW THE WHEELS (2 FT/S AT CONTACT), FROM 41 FT
      {cell::IKFLAR.number, 0.25},   // 1/s
      {cell::IHFLOF.number, -8.0},   // ft
      {cell::IHFLAR.number, 41.0},   // ft of wheel height: tau x 12.2 ft/s + h_0
      // THE PITCH FEED-FORWARD: 2 DEG RAMPED OVER 1 S (GNC-NOTES C9)
      {cell::IFLFF.number, 2.0},     // deg
      {cell::IFLFFR.number, 0.1},    // deg per frame
  };
}

}  // namespace

Area approach_area() { return {{pamls(), flare()}, {"PAMLS", "FLARE"}, approach_block_data()}; }

}  // namespace sharp::stoland
