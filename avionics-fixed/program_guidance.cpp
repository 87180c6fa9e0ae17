// WPINTZ (issue 8 item 1, docs/guidance.md) registered in its three forms with its cells and the
// float-against-fixed tolerances and their reasons.
#include "avionics-fixed/program_guidance.hpp"

#include <string_view>

#include "avionics-fixed/guidance.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/guidance.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

// Not in program() (program_guidance.hpp): the listing takes 2.2 ms a waypoint, so a list of more than
// about 16 takes the first operate frame past 50 ms (24 alone, a call's limit); and the equivalence test
// runs every registered routine on draws of up to 30 and the float form against the fixed one, which
// these fault-heavy draws cannot hold. tests/routines/guidance.cpp checks the listing to the bit.
constexpr Files kGuidance{"avionics-float/guidance.cpp", "avionics-fixed/guidance.hpp", "avionics-1819/guidance.s"};

// The equivalence draws: waypoints within 3000 ft of the origin, so that 29 legs stay within IWPLI's
// 131071 ft and every leg within SQRT's domain (46340 ft). Random courses turn beyond 170 deg somewhere
// in most lists, which exercises the faults as much as the geometry; near a fault's threshold the float
// and fixed forms may fall on either side, so the float-against-fixed bounds are measured on flyable
// lists (tests/routines/guidance.cpp).
constexpr double kArea = 3000;

// Float against fixed, measured on 3000 flyable random lists (tests/routines/guidance.cpp: legs of
// 1500..4000 ft, turns to 150 deg, 2..30 waypoints); each bound is the largest seen with a margin.
constexpr std::string_view kCourse =
    "the ratio at 2**16 truncated (0.3 count), the series (1E-5 rad, 0.2 count), x 20626 for 20626.48 "
    "(0.4 count at 45 deg) and the final shift truncated (1 count): 2.3 counts seen";
constexpr std::string_view kTangentDistance =
    "R |CROSS| / (1 + DOT) from unit vectors truncated at 2**15 (3E-5 each), steep in the turn (tan's "
    "slope 1/cos**2): 4.6 ft seen at 150 deg";
constexpr std::string_view kCentre =
    "the tangent distance's error along the leg and the unit vectors' truncation times R: 5.8 ft seen";
constexpr std::string_view kPathLength =
    "every leg's rounded root, two tangent distances and the arcs' truncations, summed along the list: "
    "39 ft seen at the 29th waypoint";
constexpr std::string_view kPathAngle =
    "RUN's error (tangent distances, arcs) over the segment and the ratio and series truncated: 14.6 counts "
    "(0.04 deg) seen";
constexpr std::string_view kTime =
    "RUN's error at the segment's speed and each quotient truncated toward zero, summed along the list: "
    "18 counts (1.8 s) seen at the 30th waypoint";

}  // namespace

harness::RoutineSpec wpintz_routine() {
  harness::RoutineSpec r = spec("WPINTZ",
                                "Reference trajectory precomputation: courses, turn tangent points and centres, "
                                "along-path distance, flight-path angles and schedule of the waypoint list",
                                &fl::wpintz, SHARP_FIXED_FORM(fx::wpintz), kGuidance);
  r.inputs = {cells(cell::IMODE, -1, 1),        cells(cell::INWP, 0, 30),
              cells(cell::IWPXI, -kArea, kArea),      cells(cell::IWPYI, -kArea, kArea),
              cells(cell::IWPZI, 0, 300),             cells(cell::IWPRI, 50, 150),
              cells(cell::IWPVMX, 0, 150),            cells(cell::IWPVMN, 50, 80)};
  r.outputs = {cells(cell::IWPERR), cells(cell::IWPCI),  cells(cell::IWPDI), cells(cell::IWPXRI),
               cells(cell::IWPYRI), cells(cell::IWPLI), cells(cell::IWPGI)};
  r.state = {cells(cell::IWPVAL, kDiscrete, 0), cells(cell::IWPVI, 60, 150), cells(cell::IWPTI, 0, 100)};
  r.tolerances = {{"IWPCI", 3, kCourse},  {"IWPDI", 6, kTangentDistance}, {"IWPXRI", 8, kCentre},
                  {"IWPYRI", 8, kCentre}, {"IWPLI", 60, kPathLength},     {"IWPGI", 20, kPathAngle},
                  {"IWPTI", 25, kTime}};
  return r;
}

}  // namespace sharp::stoland
