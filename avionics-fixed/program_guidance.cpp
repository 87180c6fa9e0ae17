// WPINTZ (issue 8 item 1, docs/guidance.md) registered in its three forms with its cells, its
// equivalence draws and the float-against-fixed tolerances and their reasons, and the guidance area
// STLEXC calls after the navigation.
#include "avionics-fixed/program_guidance.hpp"

#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "avionics-fixed/guidance.hpp"
#include "avionics-fixed/program_g4dbeg.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/guidance.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kGuidance{"avionics-float/guidance.cpp", "avionics-fixed/guidance.hpp", "avionics-1819/guidance.s"};

// The equivalence draws: flyable lists, the ones WPINTZ accepts (a fault's threshold falls either side
// between the forms, so the float-against-fixed bounds hold on these only; tests/routines/guidance.cpp
// draws faulty lists for the fixed form against the listing). Waypoint i within 250 ft of the i-th
// corner of a path of 4000 ft legs on the courses 175, 95, 175, -105 deg over and over: turns of 80 deg
// left, right, right, left, the first leg across the +-180 deg seam in part of the draws, each leg
// holding its two tangent distances at radii up to 1200 ft (turns to 97 deg), the whole path within
// IWPLI's 131071 ft. A call computes the first slice of the list.
constexpr double kLegFt = 4000, kCornerFt = 250;
constexpr std::array<double, 4> kCoursesDeg{175, 95, 175, -105};

// An element's name, "IWPXI(3)", kept for the spec's string_views (a deque's elements never move).
std::string_view element_name(std::string_view array, int i) {
  static std::deque<std::string> names;
  names.push_back(fmt::format("{}({})", array, i));
  return names.back();
}

std::vector<harness::CellRange> waypoint_draws() {
  std::vector<harness::CellRange> out;
  double x = 32000, y = -4000;
  for (int i = 1; i <= fx::detail::kMaxWaypoints; ++i) {
    out.push_back({element_name(cell::IWPXI.name, i), cell::IWPXI.first() + i - 1, 1, x - kCornerFt, x + kCornerFt});
    out.push_back({element_name(cell::IWPYI.name, i), cell::IWPYI.first() + i - 1, 1, y - kCornerFt, y + kCornerFt});
    const double course = kCoursesDeg[static_cast<std::size_t>(i - 1) % kCoursesDeg.size()] * std::numbers::pi / 180;
    x += kLegFt * std::cos(course);
    y += kLegFt * std::sin(course);
  }
  return out;
}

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
  // Radii from a reader's 981 ft at 80 kt; heights within 300 ft (11 deg at most on the shortest run).
  r.inputs = {cells(cell::IMODE, -1, 1),      cells(cell::INWP, 0, 30),     cells(cell::IWPZI, 1000, 1300),
              cells(cell::IWPRI, 1000, 1200), cells(cell::IWPVMX, 70, 100), cells(cell::IWPVMN, 55, 70)};
  const std::vector<harness::CellRange> waypoints = waypoint_draws();
  r.inputs.insert(r.inputs.end(), waypoints.begin(), waypoints.end());
  r.outputs = {cells(cell::IWPERR), cells(cell::IWPCI),  cells(cell::IWPDI), cells(cell::IWPXRI),
               cells(cell::IWPYRI), cells(cell::IWPLI), cells(cell::IWPGI)};
  // IWPNXT as BLOCK DATA leaves it (0): the draws start a list, whose slices after the first follow
  // from the cells the first left (tests/routines/guidance.cpp runs whole lists).
  r.state = {cells(cell::IWPVAL, kDiscrete, 0), cells(cell::IWPNXT), cells(cell::IWPVI, 60, 80),
             cells(cell::IWPTI, 0, 100)};
  // A tolerance names one cell (harness::find_cell): each array's every element.
  const auto every_element = [&r](std::string_view array, double lsb, std::string_view why) {
    for (int i = 1; i <= fx::detail::kMaxWaypoints; ++i) r.tolerances.push_back({element_name(array, i), lsb, why});
  };
  every_element(cell::IWPCI.name, 3, kCourse);
  every_element(cell::IWPDI.name, 6, kTangentDistance);
  every_element(cell::IWPXRI.name, 8, kCentre);
  every_element(cell::IWPYRI.name, 8, kCentre);
  every_element(cell::IWPLI.name, 60, kPathLength);
  every_element(cell::IWPGI.name, 20, kPathAngle);
  every_element(cell::IWPTI.name, 25, kTime);
  return r;
}

Area guidance_area() { return {{wpintz_routine(), g4dbeg_routine()}, {"WPINTZ", "G4DBEG"}, {}}; }

}  // namespace sharp::stoland
