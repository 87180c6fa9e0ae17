// AUTONV, FRMTO, MODOFF and NAVOFF (issue 7, docs/navigation.md "The rest of NAVCOM") registered in
// their three forms with their cells, and their BLOCK DATA: the automatic selection on, the course the
// runway's, the dead-reckoning limit 60 s. navigation_area() (program_navigation.cpp) places them in
// the frame after VLDNAV, in this order; the listing calls them through NCREST (navcom.s). TESXAN, and
// its BLOCK DATA (the EL3 site, the switch on, the margin), comes before SBLGSN.
#include "avionics-fixed/program_navcom.hpp"

#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <numbers>
#include <span>
#include <string_view>
#include <vector>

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

// TESXAN's margin (docs/navigation.md, "TESXAN"): gnc-notes' flare elevation "below about 100 ft". The
// -6 deg path through the EL2 antenna is 100 ft up 951 ft before it, 952 ft to IELMRG's 4 ft count;
// EL2's +-40 deg azimuth loses the centre line 400 ft / tan 40 deg = 477 ft before it, so the switch
// comes while both are valid.
constexpr double kFlareElevationMarginFt = 952;

// In the closed loop each form switches on its own last fix, and the float form's IXMLS is a few counts
// from the fixed one's (SBLGSN's tolerance, 3 counts), so near the switch point the float form may take
// the other function for a frame. The fix at the end of that frame is within a frame's motion of the
// point (at most 2 counts of 4 ft at the approach's 72 kt, 3 at 100 kt) plus those 3 counts.
constexpr std::int32_t kSwitchReachCounts = 6;

bool at_the_switch_point(std::span<const word::Word> after) {
  const auto value = [&](const auto& c) { return after[static_cast<std::size_t>(c.number) - 1].value(); };
  return std::abs(value(cell::IXMEL) - value(cell::IXMLS) - value(cell::IELMRG)) <= kSwitchReachCounts;
}

constexpr std::string_view kSwitchFrame =
    "each form switches elevation function on its own last fix: near the switch point the float form may take "
    "the other function for a frame";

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

harness::RoutineSpec tesxan_routine() {
  harness::RoutineSpec r = spec("TESXAN",
                                "Test x against the antenna: the MLS elevation function SBLGSN takes, EL3 once the "
                                "last fix is less than IELMRG before the EL2 antenna and EL3 is valid, else EL2",
                                &fl::tesxan, SHARP_FIXED_FORM(fx::tesxan), kNavcom);
  // The last fix drawn on both sides of the switch point IXMEL - IELMRG (-952 ft in BLOCK DATA).
  r.inputs = {cells(cell::IELSW, kDiscrete, 0), cells(cell::IE3VAL, kDiscrete, 0), cells(cell::IELVAL, kDiscrete, 0),
              cells(cell::IXMLS, -2500, 500),   cells(cell::IELMRG, 0, 1500),      cells(cell::IELMLS, 0, 15),
              cells(cell::IE3MLS, 0, 10),       cells(cell::IXMEL),                cells(cell::IYMEL),
              cells(cell::IHMEL),               cells(cell::IXME3),                cells(cell::IYME3),
              cells(cell::IHME3)};
  r.outputs = {cells(cell::IELFN), cells(cell::IELSEL), cells(cell::IELSVL),
               cells(cell::IXELS), cells(cell::IYELS),  cells(cell::IHELS)};
  r.exceptions = tesxan_switch_exceptions({"IELFN", "IELSEL", "IXELS", "IYELS", "IHELS"});
  return r;
}

std::vector<harness::Exception> tesxan_switch_exceptions(std::initializer_list<std::string_view> names) {
  std::vector<harness::Exception> exceptions;
  for (std::string_view name : names)
    exceptions.push_back({harness::Form::floating, harness::Form::fixed, name, kSwitchFrame, &at_the_switch_point});
  return exceptions;
}

std::vector<std::pair<int, double>> navcom_block_data() {
  const aircraft::environment::Airfield field = aircraft::environment::stoland_airfield();
  const auto& el2 = field.mls.elevation[aircraft::environment::kEl2].position_ft;
  const auto& el3 = field.mls.elevation[aircraft::environment::kEl3].position_ft;
  return {
      {cell::IAUTNV.number, -1.0},  // the automatic selection until a navaid button is pressed
      {cell::ICRSEL.number, field.runway_heading_mag_rad * 180 / std::numbers::pi},  // the approach course
      {cell::IDRLIM.number, kDeadReckoningLimitFrames},
      // TESXAN: the EL3 site as NAVMLS's; EL3 near the runway; SBLGSN's site EL2's until TESXAN first runs.
      {cell::IXME3.number, el3.x()},
      {cell::IYME3.number, el3.y()},
      {cell::IHME3.number, -el3.z()},
      {cell::IELSW.number, -1.0},
      {cell::IELMRG.number, kFlareElevationMarginFt},
      {cell::IELFN.number, fx::kEl2Function},
      {cell::IXELS.number, el2.x()},
      {cell::IYELS.number, el2.y()},
      {cell::IHELS.number, -el2.z()},
  };
}

}  // namespace sharp::stoland
