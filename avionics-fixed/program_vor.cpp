// VORTAC, VORTRY and VORDME (issue 7 item 1, docs/navigation.md "VOR/DME: VORDME, VORTAC, VORTRY")
// registered in their three forms with their cells and the float-against-fixed tolerances with their
// reasons, and the VOR/DME station as BLOCK DATA, taken from the one Airfield the aircraft side's
// VOR/DME signals are generated from. navigation_area() (program_navigation.cpp) places them in the
// frame after TACAN.
#include "avionics-fixed/program_vor.hpp"

#include <numbers>
#include <string_view>

#include "aircraft/environment/airfield.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/vor.hpp"
#include "avionics-float/vor.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kVor{"avionics-float/vor.cpp", "avionics-fixed/vor.hpp", "avionics-1819/vor.s"};

// VORDME is TACAN's solution on other cells: TACAN's reasons and counts (program_navigation.cpp).
constexpr std::string_view kTrigTruncation =
    "SINCOS truncates x, s and each factor's product and quotient (a count of 2**-15 each): up to 3 counts";
constexpr std::string_view kRangeTruncation =
    "the squares in 16 ft counts (the range and the rise truncated by up to 16 ft, the root rounded): up to 5 "
    "counts of 4 ft in the horizontal range; with UTIL2's real signals in the closed loop the float form has the "
    "exact range, the word its rounding: a count more";
constexpr std::string_view kPositionTruncation =
    "the horizontal range's 5 counts and SINCOS's 3 counts of 2**-15 over 180000 ft (4 ft): 5.5 counts seen for "
    "TACAN; a count more for the range word's rounding in the closed loop";
constexpr std::string_view kRangeWord =
    "a copy of ITCRNG or IVDRNG: in the closed loop the float form has the exact range, the word its rounding";

}  // namespace

harness::RoutineSpec vortac_routine() {
  harness::RoutineSpec r = spec("VORTAC",
                                "The range the VOR radial is paired with: the TACAN's at a VORTAC while it is "
                                "valid, else the VOR/DME's DME",
                                &fl::vortac, SHARP_FIXED_FORM(fx::vortac), kVor);
  r.inputs = {cells(cell::IVRTAC, kDiscrete, 0), cells(cell::IDS13, kDiscrete, 0), cells(cell::IDS01, kDiscrete, 0),
              cells(cell::ITCRNG, 3000, 180000), cells(cell::IVDRNG, 3000, 180000)};
  r.outputs = {cells(cell::IVRRNG), cells(cell::IVRRVL)};
  r.tolerances = {{"IVRRNG", 1, kRangeWord}};
  return r;
}

harness::RoutineSpec vortry_routine() {
  harness::RoutineSpec r = spec("VORTRY", "VOR/DME validity: the VOR valid (IDS02) and VORTAC's range valid",
                                &fl::vortry, SHARP_FIXED_FORM(fx::vortry), kVor);
  r.inputs = {cells(cell::IDS02, kDiscrete, 0), cells(cell::IVRRVL, kDiscrete, 0)};
  r.outputs = {cells(cell::IVOROK)};
  return r;
}

harness::RoutineSpec vordme_routine() {
  harness::RoutineSpec r = spec("VORDME",
                                "VOR radial and DME slant range to runway x, y: the horizontal range from the "
                                "height above the station, resolved on the radial from the runway axis",
                                &fl::vordme, SHARP_FIXED_FORM(fx::vordme), kVor);
  r.inputs = {cells(cell::IVOROK, kDiscrete, 0), cells(cell::IVRBRG, 0, 359.9), cells(cell::IVRRNG, 3000, 180000),
              cells(cell::IHCG, 0, 3000),         cells(cell::IXVOR),            cells(cell::IYVOR),
              cells(cell::IHVOR),                 cells(cell::IRWHDG)};
  r.outputs = {cells(cell::IVRSIN), cells(cell::IVRCOS), cells(cell::IVRHOR), cells(cell::IXVDM), cells(cell::IYVDM)};
  r.tolerances = {{"IVRSIN", 3, kTrigTruncation},
                  {"IVRCOS", 3, kTrigTruncation},
                  {"IVRHOR", 6, kRangeTruncation},
                  {"IXVDM", 8, kPositionTruncation},
                  {"IYVDM", 8, kPositionTruncation}};
  return r;
}

// The VOR/DME station as VORDME takes it, and whether it is a VORTAC: the aircraft side's.
std::vector<std::pair<int, double>> vor_block_data() {
  const aircraft::environment::Airfield field = aircraft::environment::stoland_airfield();
  return {
      {cell::IXVOR.number, field.vor.position_ft.x()},
      {cell::IYVOR.number, field.vor.position_ft.y()},
      {cell::IHVOR.number, -field.vor.position_ft.z()},
      {cell::IVRTAC.number, field.vortac() ? -1.0 : 0.0},
  };
}

}  // namespace sharp::stoland
