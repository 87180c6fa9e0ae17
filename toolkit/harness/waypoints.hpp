#pragma once
// The reference trajectory's geometry in physical units (docs/guidance.md): what WPINTZ's float form
// computes from the waypoint arrays, and what the scenario reader checks a [[waypoint]] list with
// before it sets them, so that a list the routine would fault on is refused at its line.

#include <vector>

namespace sharp::harness {

inline constexpr int kMaxWaypoints = 30;         // Appendix B-3: IWPXI(30) ...
inline constexpr double kMaxTurnDeg = 170;        // beyond: a reversal, no tangent points
inline constexpr double kMaxPathAngleDeg = 45;    // the steepest segment computed

struct Waypoint {
  double x_ft = 0, y_ft = 0, h_ft = 0, radius_ft = 0, speed_kt = 0, vmin_kt = 0, vmax_kt = 0;  // vmax 0: none
};

// What WPINTZ derives per waypoint (1-based waypoint i is element i - 1).
struct WaypointGeometry {
  double speed_kt = 0;      // limited to [vmin, vmax]
  double course_deg = 0;    // of the leg leaving it (the last: the leg arriving)
  double turn_deg = 0;      // + right; 0 at the ends
  double tangent_ft = 0;    // R tan(|turn|/2)
  double centre_x_ft = 0, centre_y_ft = 0;  // the waypoint where there is no turn
  double arc_ft = 0;        // R |turn|
  double straight_ft = 0;   // the straight part of the leg arriving (0 at the first)
  double along_ft = 0;      // along-path distance from waypoint 1 to the turn's midpoint
  double gamma_deg = 0;     // of the segment arriving (the first: the second's)
  double time_s = 0;        // scheduled, from the start time at waypoint 1
};

enum class WaypointFault { none, same_place, reversal, legs_too_short, too_steep, no_speed };

struct Trajectory {
  std::vector<WaypointGeometry> points;
  int fault_waypoint = 0;  // the first waypoint of a fault, 1-based; 0 none
  WaypointFault fault = WaypointFault::none;
};

// The geometry of 2..30 waypoints (fewer: no points); start_s is the time at waypoint 1.
Trajectory trajectory(const std::vector<Waypoint>& waypoints, double start_s);

}  // namespace sharp::harness
