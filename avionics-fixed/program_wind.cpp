// AIRACC, WIND and ILSWND (issue 7 item 4, docs/navigation.md "AIRACC, WIND, ILSWND") registered in
// their three forms with their cells, the float-against-fixed tolerances and their reasons, and the
// wind lag's BLOCK DATA. navigation_area() (program_navigation.cpp) places them in the frame.
#include "avionics-fixed/program_wind.hpp"

#include <string_view>

#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/wind.hpp"
#include "avionics-float/wind.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kWind{"avionics-float/wind.cpp", "avionics-fixed/wind.hpp", "avionics-1819/wind.s"};

// gnc-notes C4's tau_w (30-60 s): 40 s, 800 frames; the estimate is valid after two of them.
constexpr double kWindLagFrames = 800;
constexpr double kWindValidFrames = 1600;

constexpr std::string_view kAirSpeedTruncation =
    "TAS and HDOT truncated to 64 per ft/s (x 35396 and 20972 / 2**15: a count each and 35396's 0.06 in 2**15), "
    "the root rounded: up to 2 counts";
constexpr std::string_view kTrigTruncation =
    "SINCOS truncates x, s and each factor's product and quotient (a count of 2**-15 each): up to 3 counts";
constexpr std::string_view kAirVelocityTruncation =
    "VHAIR's counts and SINCOS's 3 counts of 2**-15 over 32000 counts (500 ft/s), the product truncated";
constexpr std::string_view kLagTruncation =
    "the step (S / WNDTC) truncated toward zero: under a count, whose rest the fixed form carries in WNDXR";
constexpr std::string_view kRemainder =
    "the carried remainder below a count of the step: the fixed form's residue, up to WNDTC counts; the float "
    "form has none (its step is exact)";
constexpr std::string_view kCrabTruncation =
    "the quotient truncated toward zero (a count), and 20626 counts per rad for 20626.48: 2.3e-5 of the angle, "
    "0.7 count at 30 deg; 1.7 counts seen";

}  // namespace

harness::RoutineSpec airacc_routine() {
  harness::RoutineSpec r = spec("AIRACC",
                                "Air-mass velocity in runway axes: the horizontal air speed SQRT(TAS**2 - HDOT**2) "
                                "resolved on the heading from the runway axis",
                                &fl::airacc, SHARP_FIXED_FORM(fx::airacc), kWind);
  r.inputs = {cells(cell::ITAS, 40, 250), cells(cell::IHDTCM, -40, 40), cells(cell::IPSI, -180, 180)};
  r.outputs = {cells(cell::IVHAIR), cells(cell::IAIRSN), cells(cell::IAIRCS), cells(cell::IVXAIR),
               cells(cell::IVYAIR)};
  r.tolerances = {{"IVHAIR", 2, kAirSpeedTruncation},
                  {"IAIRSN", 3, kTrigTruncation},
                  {"IAIRCS", 3, kTrigTruncation},
                  {"IVXAIR", 6, kAirVelocityTruncation},
                  {"IVYAIR", 6, kAirVelocityTruncation}};
  return r;
}

harness::RoutineSpec wind_routine() {
  harness::RoutineSpec r = spec("WIND",
                                "Wind estimate: w' = (v_nav - v_air - w)/tau_w per runway axis while a navaid is "
                                "selected, frozen in dead reckoning",
                                &fl::wind, SHARP_FIXED_FORM(fx::wind), kWind);
  r.inputs = {cells(cell::INAVSL, 0, 3),        cells(cell::IXDNAV, -300, 300), cells(cell::IYDNAV, -300, 300),
              cells(cell::IVXAIR, -300, 300),   cells(cell::IVYAIR, -300, 300), cells(cell::IWNDTC, 200, 1600),
              cells(cell::IWNDDL, 0, 2000),    cells(cell::INAVIN, kDiscrete, 0), cells(cell::INAVSW, 0, 200),
              cells(cell::INAVFD, 0, 150)};
  r.state = {cells(cell::IWNDX, -100, 100), cells(cell::IWNDY, -100, 100), cells(cell::IWNDXR, -3, 3),
             cells(cell::IWNDYR, -3, 3),    cells(cell::IWNDTM, 0, 2000),  cells(cell::IWNDVL, kDiscrete, 0)};
  r.tolerances = {{"IWNDX", 1, kLagTruncation},
                  {"IWNDY", 1, kLagTruncation},
                  {"IWNDXR", 1600, kRemainder},
                  {"IWNDYR", 1600, kRemainder}};
  return r;
}

harness::RoutineSpec ilswnd_routine() {
  harness::RoutineSpec r = spec("ILSWND",
                                "Wind on the approach course for guidance: headwind, crosswind and the crab angle "
                                "that holds the course",
                                &fl::ilswnd, SHARP_FIXED_FORM(fx::ilswnd), kWind);
  r.inputs = {cells(cell::IWNDVL, kDiscrete, 0), cells(cell::IWNDX, -100, 100), cells(cell::IWNDY, -100, 100),
              cells(cell::IVHAIR, 0, 400)};
  r.outputs = {cells(cell::IHDWND), cells(cell::ICRWND), cells(cell::IWCRAB)};
  r.tolerances = {{"IWCRAB", 2, kCrabTruncation}};
  return r;
}

std::vector<std::pair<int, double>> wind_block_data() {
  return {{cell::IWNDTC.number, kWindLagFrames}, {cell::IWNDDL.number, kWindValidFrames}};
}

}  // namespace sharp::stoland
