// AUTONV, FRMTO, MODOFF and NAVOFF (issue 7, docs/navigation.md "The rest of NAVCOM") registered in
// their three forms with their cells, and their BLOCK DATA: the automatic selection on, the course the
// runway's, the dead-reckoning limit 60 s. navigation_area() (program_navigation.cpp) places them in
// the frame after VLDNAV, in this order; the listing calls them through NCREST (navcom.s).
#include "avionics-fixed/program_navcom.hpp"

#include <numbers>
#include <string_view>

#include "aircraft/environment/airfield.hpp"
#include "avionics-fixed/navcom.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/navcom.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kNavcom{"avionics-float/navcom.cpp", "avionics-fixed/navcom.hpp", "avionics-1819/navcom.s"};

constexpr std::string_view kBearingWord =
    "the float form takes the exact bearing and course, the words their rounding to 1/360 deg: a count";

// gnc-notes C12: "fall back to DR for <= 60 s"; 20 frames a second.
constexpr double kDeadReckoningLimitFrames = 60 * 20;

}  // namespace

harness::RoutineSpec autonv_routine() {
  harness::RoutineSpec r = spec("AUTONV",
                                "Automatic navaid selection or the pilot's: the TACAN or VOR/ILS button's navaid "
                                "while usable, once a press has cleared IAUTNV",
                                &fl::autonv, SHARP_FIXED_FORM(fx::autonv), kNavcom);
  r.inputs = {cells(cell::ITACOK, kDiscrete, 0), cells(cell::IILSOK, kDiscrete, 0),
              cells(cell::IVOROK, kDiscrete, 0), cells(cell::INAVSL, 0, 4)};
  r.outputs = {cells(cell::IDRFLG)};
  r.state = {cells(cell::IAUTNV, kDiscrete, 0), cells(cell::INAVPS, 12, 15), cells(cell::ID, kDiscrete, 0)};
  return r;
}

harness::RoutineSpec frmto_routine() {
  harness::RoutineSpec r = spec("FRMTO",
                                "The HSI's TO/FROM flag and course deviation: the TACAN's bearing, else the VOR's "
                                "radial, against the selected course",
                                &fl::frmto, SHARP_FIXED_FORM(fx::frmto), kNavcom);
  r.inputs = {cells(cell::ITACOK, kDiscrete, 0), cells(cell::IVOROK, kDiscrete, 0), cells(cell::ITCBRG, 0, 359.9),
              cells(cell::IVRBRG, 0, 359.9), cells(cell::ICRSEL, 0, 359.9)};
  r.outputs = {cells(cell::ITOFR)};
  r.state = {cells(cell::IDEVCR, -90, 90)};
  r.tolerances = {{"IDEVCR", 1, kBearingWord}};
  return r;
}

harness::RoutineSpec modoff_routine() {
  harness::RoutineSpec r = spec("MODOFF",
                                "Navigation validity loss (gnc-notes C12): IMODOF once dead reckoning has lasted "
                                "IDRLIM frames",
                                &fl::modoff, SHARP_FIXED_FORM(fx::modoff), kNavcom);
  r.inputs = {cells(cell::IDRFLG, kDiscrete, 0), cells(cell::IDRLIM, 0, 1300)};
  r.outputs = {cells(cell::IMODOF)};
  r.state = {cells(cell::IDRTM, 0, 1300)};
  return r;
}

harness::RoutineSpec navoff_routine() {
  harness::RoutineSpec r = spec("NAVOFF",
                                "The navigation reset: at I.C. or with the navigation switched off, COMFIL to "
                                "initialise again and MODOFF's count cleared",
                                &fl::navoff, SHARP_FIXED_FORM(fx::navoff), kNavcom);
  r.inputs = {cells(cell::IMODE, kDiscrete, 1), cells(cell::INAVOF, kDiscrete, 0)};
  r.state = {cells(cell::INAVIN, kDiscrete, 0), cells(cell::IDRTM, 0, 1300), cells(cell::IMODOF, kDiscrete, 0)};
  return r;
}

std::vector<std::pair<int, double>> navcom_block_data() {
  const aircraft::environment::Airfield field = aircraft::environment::stoland_airfield();
  return {
      {cell::IAUTNV.number, -1.0},  // the automatic selection until a navaid button is pressed
      {cell::ICRSEL.number, field.runway_heading_mag_rad * 180 / std::numbers::pi},  // the approach course
      {cell::IDRLIM.number, kDeadReckoningLimitFrames},
  };
}

}  // namespace sharp::stoland
