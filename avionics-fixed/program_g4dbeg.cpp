// G4DBEG (issue 8 item 2, docs/guidance.md "G4DBEG") registered in its float and fixed forms with its
// cells and the float-against-fixed tolerances and their reasons.
#include "avionics-fixed/program_g4dbeg.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "aircraft/units.hpp"

#include "avionics-fixed/g4dbeg.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/g4dbeg.hpp"
#include "avionics-fixed/stl.hpp"
#include "harness/cells.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

// In the guidance area after WPINTZ (program_guidance.cpp); STLEXC calls the listing through G4DBP.
constexpr Files kG4dbeg{"avionics-float/g4dbeg.cpp", "avionics-fixed/g4dbeg.hpp", "avionics-1819/g4dbeg.s"};

// Float against fixed, measured by tests/routines/g4dbeg.cpp on 3000 random states about the shipped
// trajectory (the fixed WPINTZ's words for both forms: the trajectory's own differences are
// program_guidance.cpp's) and along it; each bound is the largest seen with a margin.
constexpr std::string_view kCross =
    "the legs' unit vectors at 2**15 (WPINTZ's leg()) times up to 500 ft, the arcs' rounded root: 1.03 counts seen";
constexpr std::string_view kStation =
    "the arcs' R x angle / 20626 truncated (twice) and the swept angle's ATAN2 (0.006 deg) times R: 1.28 counts seen";
constexpr std::string_view kHeight =
    "h_ref's product and quotient truncated, and the station's error times the slope: 1.31 counts seen";
constexpr std::string_view kCourse = "the swept angle's ATAN2 (WPINTZ's series, 2.3 counts at most): 1.97 counts seen";
constexpr std::string_view kBank = "V**2 / 8 / R truncated, 40218 for 40217.5 and the ATAN2: 2.38 counts seen (V to 250 ft/s)";
constexpr std::string_view kPhantom =
    "the schedule's time IG4TIM / 2 truncated to IWPTI's 0.1 s (up to 6 ft at 72 kt), the fraction at 2**15 and "
    "the advance's V x frames / 2**5: 7.8 counts seen";
constexpr std::string_view kAlong = "IG4SRF's and IG4SAC's errors: 8.1 counts seen";
constexpr std::string_view kReferenceSpeed = "the fraction at 2**15 times the speed change, truncated: 1.01 counts seen";
constexpr std::string_view kSpeed =
    "IG4DS's 8 ft times K_s (0.99 counts per ft) and the gain's product truncated: 5.6 counts seen";
constexpr std::string_view kTime = "IG4DS's error over V_ref and the quotient truncated: 1.49 counts seen";
constexpr std::string_view kTimeLoop =
    "one call's, plus the along-track error's closed-loop bound (IG4DS) over the slowest ground speed, the "
    "registration's 90 ft/s";
constexpr double kSlowestFps = 90;  // IVGNAV's interval
constexpr std::string_view kHorizontalLoop =
    "one call's, plus the navigation position's closed-loop bound (COMFIL's IXNAV, IYNAV, the larger)";
constexpr std::string_view kHeightLoop = "one call's, plus the navigation height's closed-loop bound (COMFIL's IHNAV)";
constexpr std::string_view kSpeedLoop = "one call's, plus the along-track error's closed-loop bound (IG4DS) times K_s";

// The cells a function of inputs the two forms compute each their own way (COMFIL's position and
// ground speed, WPINTZ's centres, courses, stations and times): the first-order sensitivities, each
// the largest over the registration's intervals, times the inputs' differences at the frame
// (harness::Tolerance::carried). Bounds from the inputs' own closed-loop bounds (IVGNAV's 10 ft/s:
// 6.4 deg of bank) would pass a slip in the float form; these follow what the inputs do differ by.
constexpr double kSteepestBankDeg = 30;  // gnc-notes C6's phi_max, 25-30 deg: R >= V**2 / (g tan phi_max)
constexpr double kDegPerRad = 180 / std::numbers::pi;
constexpr std::string_view kCourseCarried =
    "on an arc the course is the entry's IWPCI plus the swept angle atan2 about the centre: d(course) <= "
    "d(IWPCI) + (|d(position)| + |d(centre)|) / D per axis, D the distance from the centre (the radius less "
    "the cross-track error) taken >= 90**2 / (g tan 30 deg) = 436 ft, a 30-deg bank's radius (gnc-notes C6's "
    "steepest) at IVGNAV's slowest 90 ft/s";
constexpr std::string_view kBankCarried =
    "atan(V**2 / g R): d(phi) = sin(2 phi) / V dV <= sin(60 deg) / 90 ft/s rad per ft/s of IVGNAV "
    "(C6's steepest bank, IVGNAV's slowest)";
constexpr std::string_view kPhantomCarried =
    "the phantom at f = (t - T(k-1)) / (T(k) - T(k-1)) between WPINTZ's stations L and times T: "
    "dS <= max |dL| + V_ref max |dT| (dS/df over the interval's time is the phantom's speed IG4VR)";
constexpr std::string_view kReferenceCarried = "the phantom's station IG4SPH advanced at IG4VR one for one";

// The gains in physical units: the cell's per the input's.
void carry_inputs(harness::RoutineSpec& r) {
  const double shortest_radius_ft =
      kSlowestFps * kSlowestFps / (aircraft::kGravityFps2 * std::tan(kSteepestBankDeg / kDegPerRad));
  const double course_per_ft = kDegPerRad / shortest_radius_ft;
  harness::Tolerance& course = declared(r, "IG4PSR");
  course.carried = {{"IXNAV", course_per_ft}, {"IYNAV", course_per_ft}, {"IWPXRI", course_per_ft},
                    {"IWPYRI", course_per_ft}, {"IWPCI", 1.0}};
  course.carried_why = kCourseCarried;
  harness::Tolerance& bank = declared(r, "IG4PHR");
  bank.carried = {{"IVGNAV", std::sin(2 * kSteepestBankDeg / kDegPerRad) / kSlowestFps * kDegPerRad}};
  bank.carried_why = kBankCarried;
  harness::Tolerance& phantom = declared(r, "IG4SPH");
  phantom.carried = {{"IWPLI", 1.0}, {"IWPTI", aircraft::kFpsPerKt, "IG4VR"}};
  phantom.carried_why = kPhantomCarried;
  harness::Tolerance& reference = declared(r, "IG4SRF");
  reference.carried = {{"IG4SPH", 1.0}};
  reference.carried_why = kReferenceCarried;
}

void add_loop(harness::RoutineSpec& r, std::string_view cell, double carried, std::string_view why) {
  for (harness::Tolerance& t : r.tolerances)
    if (t.cell == cell) {
      t.loop_lsb = t.lsb + carried;
      t.loop_why = why;
    }
}

}  // namespace

const harness::Tolerance& tolerance(const harness::RoutineSpec& r, std::string_view cell) {
  for (const harness::Tolerance& t : r.tolerances)
    if (t.cell == cell) return t;
  throw Error(fmt::format("{} declares no tolerance for {}", r.name, cell));
}

double in_counts(const harness::Tolerance& from, std::string_view cell) {
  return std::ceil(std::max(from.lsb, from.loop_lsb) * cell_lsb(from.cell) / cell_lsb(cell));
}

harness::RoutineSpec g4dbeg_routine() {
  harness::RoutineSpec r = spec("G4DBEG",
                                "4D guidance: the active segment with sequencing, cross-track, along-path and altitude "
                                "errors, reference course and bank; the phantom every 10 s, the speed command "
                                "5 times a second, the times of arrival",
                                &fl::g4dbeg, SHARP_FIXED_FORM(fx::g4dbeg), kG4dbeg);
  r.inputs = {cells(cell::IMODE, -1, 1),        cells(cell::IWPVAL, kDiscrete, 0),
              cells(cell::IWPERR, 0, 0),        cells(cell::INWP, 2, 30),
              cells(cell::IXNAV, -20000, 0),    cells(cell::IYNAV, -25000, 2000),
              cells(cell::IHNAV, 0, 2500),      cells(cell::IVGNAV, 90, 170),
              cells(cell::IWPXI),  cells(cell::IWPYI),  cells(cell::IWPZI),  cells(cell::IWPRI),
              cells(cell::IWPVI),  cells(cell::IWPTI),  cells(cell::IWPVMN), cells(cell::IWPVMX),
              cells(cell::IWPCI),  cells(cell::IWPDI),  cells(cell::IWPXRI), cells(cell::IWPYRI),
              cells(cell::IWPLI),  cells(cell::ICP, 0, 5)};
  r.outputs = {cells(cell::IG4EY),  cells(cell::IG4SAC), cells(cell::IG4EH),  cells(cell::IG4PSR),
               cells(cell::IG4PHR), cells(cell::IG4SRF), cells(cell::IG4DS),  cells(cell::IG4VC),
               cells(cell::IG4DT),  cells(cell::IG4ETA), cells(cell::IG4ETL)};
  r.state = {cells(cell::IG4WP, 0, 0), cells(cell::IG4ARC, 0, 0), cells(cell::IG4SPH), cells(cell::IG4VR),
             cells(cell::IG4TIM),      cells(cell::IG4CNT, 0, 0), cells(cell::IG4CPF, 0, 0)};
  r.tolerances = {{"IG4EY", 3, kCross},
                  {"IG4SAC", 4, kStation},
                  {"IG4EH", 4, kHeight},
                  {"IG4PSR", 4, kCourse},
                  {"IG4PHR", 4, kBank},
                  {"IG4SPH", 12, kPhantom},
                  {"IG4SRF", 12, kPhantom},
                  {"IG4DS", 12, kAlong},
                  {"IG4VR", 2, kReferenceSpeed},
                  {"IG4VC", 9, kSpeed},
                  {"IG4DT", 3, kTime},
                  {"IG4ETA", 3, kTime},
                  {"IG4ETL", 3, kTime}};
  return r;
}

void derive_loop_tolerances(harness::RoutineSpec& g4dbeg, const harness::RoutineSpec& comfil) {
  const double horizontal = std::max(in_counts(tolerance(comfil, "IXNAV"), "IG4EY"),
                                     in_counts(tolerance(comfil, "IYNAV"), "IG4EY"));
  for (std::string_view cell : {"IG4EY", "IG4SAC", "IG4DS"}) add_loop(g4dbeg, cell, horizontal, kHorizontalLoop);
  carry_inputs(g4dbeg);
  add_loop(g4dbeg, "IG4EH", in_counts(tolerance(comfil, "IHNAV"), "IG4EH"), kHeightLoop);
  const double along = tolerance(g4dbeg, "IG4DS").loop_lsb;
  add_loop(g4dbeg, "IG4VC", std::ceil(along * static_cast<double>(fx::g4::kSpeedGain.value) / 65536.0), kSpeedLoop);
  const double along_ft = along * stl::table().covering(cell::IG4DS.number)->lsb();
  for (std::string_view cell : {"IG4DT", "IG4ETA", "IG4ETL"})
    add_loop(g4dbeg, cell, std::ceil(along_ft / kSlowestFps / cell_lsb(cell)),
             kTimeLoop);
}

}  // namespace sharp::stoland
