#include "harness/waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aircraft/units.hpp"

namespace sharp::harness {

namespace {

constexpr double kDegPerRad = 180 / std::numbers::pi;

struct Leg {
  double ux = 1, uy = 0, length = 0;
};

Leg leg(const Waypoint& from, const Waypoint& to) {
  const double dx = to.x_ft - from.x_ft, dy = to.y_ft - from.y_ft;
  const double length = std::hypot(dx, dy);
  if (length == 0) return {};
  return {dx / length, dy / length, length};
}

double wrapped(double deg) {
  if (deg > 180) return deg - 360;
  if (deg < -180) return deg + 360;
  return deg;
}

class Builder {
 public:
  Builder(const std::vector<Waypoint>& w, Trajectory& t) : w_(w), t_(t) {}

  void fault(int waypoint, WaypointFault kind) {
    if (t_.fault_waypoint != 0) return;
    t_.fault_waypoint = waypoint;
    t_.fault = kind;
  }

  // The turn at waypoint i (1-based) between the legs i-1 -> i and i -> i+1.
  void turn(int i) {
    WaypointGeometry& g = point(i);
    const Waypoint& p = w_[static_cast<std::size_t>(i - 1)];
    g.centre_x_ft = p.x_ft;
    g.centre_y_ft = p.y_ft;
    if (i == 1 || i == static_cast<int>(w_.size())) return;
    const double delta = wrapped(g.course_deg - point(i - 1).course_deg);
    if (std::abs(delta) > kMaxTurnDeg) return fault(i, WaypointFault::reversal);
    const Leg in = leg(w_[static_cast<std::size_t>(i - 2)], p);
    const double side = delta < 0 ? -1 : 1;  // a right turn's centre is right of the inbound leg
    g.turn_deg = delta;
    g.tangent_ft = p.radius_ft * std::tan(std::abs(delta) / kDegPerRad / 2);
    g.centre_x_ft = p.x_ft - g.tangent_ft * in.ux - side * p.radius_ft * in.uy;
    g.centre_y_ft = p.y_ft - g.tangent_ft * in.uy + side * p.radius_ft * in.ux;
    g.arc_ft = p.radius_ft * std::abs(delta) / kDegPerRad;
  }

  // Along-path distance, flight-path angle and time of the segment arriving at waypoint i >= 2.
  void segment(int i) {
    WaypointGeometry& g = point(i);
    const WaypointGeometry& prior = point(i - 1);
    const Waypoint& p = w_[static_cast<std::size_t>(i - 1)];
    const Waypoint& q = w_[static_cast<std::size_t>(i - 2)];
    g.straight_ft = leg(q, p).length - prior.tangent_ft - g.tangent_ft;
    if (g.straight_ft < 0) fault(i, WaypointFault::legs_too_short);
    const double run = g.straight_ft + (prior.arc_ft + g.arc_ft) / 2;
    g.along_ft = prior.along_ft + run;
    const double rise = p.h_ft - q.h_ft;
    if (run <= 0 || std::abs(rise) >= run) {
      fault(i, WaypointFault::too_steep);
      g.gamma_deg = run > 0 ? std::copysign(kMaxPathAngleDeg, rise) : 0;
    } else {
      g.gamma_deg = std::atan(rise / run) * kDegPerRad;
    }
    // Constant acceleration between the waypoints: the mean of the two speeds.
    const double speeds = (prior.speed_kt + g.speed_kt) * aircraft::kFpsPerKt;
    if (speeds <= 0) fault(i, WaypointFault::no_speed);
    g.time_s = prior.time_s + (speeds > 0 ? 2 * run / speeds : 0);
  }

  WaypointGeometry& point(int i) { return t_.points[static_cast<std::size_t>(i - 1)]; }

 private:
  const std::vector<Waypoint>& w_;
  Trajectory& t_;
};

}  // namespace

Trajectory trajectory(const std::vector<Waypoint>& w, double start_s) {
  Trajectory t;
  const int n = std::min(static_cast<int>(w.size()), kMaxWaypoints);
  if (n < 2) return t;
  t.points.resize(static_cast<std::size_t>(n));
  Builder b(w, t);
  for (int i = 1; i <= n; ++i) {
    const Waypoint& p = w[static_cast<std::size_t>(i - 1)];
    double v = std::max(p.speed_kt, p.vmin_kt);
    if (p.vmax_kt > 0) v = std::min(v, p.vmax_kt);
    b.point(i).speed_kt = v;
    if (i == n) continue;
    const Leg l = leg(p, w[static_cast<std::size_t>(i)]);
    if (l.length == 0) b.fault(i + 1, WaypointFault::same_place);
    b.point(i).course_deg = std::atan2(l.uy, l.ux) * kDegPerRad;
  }
  b.point(n).course_deg = b.point(n - 1).course_deg;
  b.point(1).time_s = start_s;
  for (int i = 1; i <= n; ++i) {
    b.turn(i);
    if (i >= 2) b.segment(i);
  }
  b.point(1).gamma_deg = b.point(2).gamma_deg;
  return t;
}

}  // namespace sharp::harness
