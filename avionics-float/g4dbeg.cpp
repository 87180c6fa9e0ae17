#include "avionics-float/g4dbeg.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"
#include "harness/waypoints.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

constexpr double kFtPerSecondPerKt = 1.68781;
constexpr double kGravity = 32.174;           // ft/s**2
constexpr double kSpeedGain = 1.0 / 60;       // K_s, 1/s (gnc-notes C7)
constexpr int kPhantomFrames = 200;           // 10 s
constexpr int kSpeedFrames = 4;               // 5 times a second
constexpr double kCaptureLeadFt = 1000;       // section 4.2: 1000 ft behind the segment's start

double half_turn(double deg) {
  if (deg > 180) return deg - 360;
  if (deg < -180) return deg + 360;
  return deg;
}

double turn_angle(FloatBlock c, int i, int n) {
  if (i <= 1 || i >= n) return 0;
  return half_turn(element(c, cell::IWPCI, i) - element(c, cell::IWPCI, i - 1));
}

double arc_of(double radius, double deg) { return radius * deg / kDegPerRad; }

struct OnSegment {
  double cross = 0, station = 0, course = 0, swept = 0, along = 0;  // along: a line's A
  bool past_end = false;
};

OnSegment on_line(FloatBlock c, int i, int n, double x, double y) {
  const double x0 = element(c, cell::IWPXI, i - 1), y0 = element(c, cell::IWPYI, i - 1);
  const double lx = element(c, cell::IWPXI, i) - x0, ly = element(c, cell::IWPYI, i) - y0;
  const double length = std::hypot(lx, ly);
  const double ux = length > 0 ? lx / length : 1, uy = length > 0 ? ly / length : 0;
  const double dx = x - x0, dy = y - y0;
  const double along = dx * ux + dy * uy - element(c, cell::IWPDI, i - 1);
  const double straight = length - element(c, cell::IWPDI, i - 1) - element(c, cell::IWPDI, i);
  OnSegment o;
  o.cross = dy * ux - dx * uy;
  o.along = along;
  o.station = element(c, cell::IWPLI, i - 1) +
              arc_of(element(c, cell::IWPRI, i - 1), std::abs(turn_angle(c, i - 1, n))) / 2 + along;
  o.course = element(c, cell::IWPCI, i - 1);
  o.past_end = i < n && along >= straight;
  return o;
}

OnSegment on_arc(FloatBlock c, int i, int n, double x, double y) {
  const double delta = turn_angle(c, i, n);
  const bool right = delta >= 0;
  const double radius = element(c, cell::IWPRI, i);
  const double rx = x - element(c, cell::IWPXRI, i), ry = y - element(c, cell::IWPYRI, i);
  const double in = element(c, cell::IWPCI, i - 1);
  const double entry = half_turn(right ? in - 90 : in + 90);
  const double angle = half_turn(std::atan2(ry, rx) * kDegPerRad - entry);
  OnSegment o;
  o.swept = right ? angle : -angle;
  const double distance = std::hypot(rx, ry);
  o.cross = right ? radius - distance : distance - radius;
  o.station = element(c, cell::IWPLI, i) - arc_of(radius, std::abs(delta)) / 2 + arc_of(radius, o.swept);
  o.course = half_turn(right ? in + o.swept : in - o.swept);
  o.past_end = delta == 0 || o.swept >= std::abs(delta);
  return o;
}

OnSegment follow(FloatBlock c, int n, double x, double y) {
  int i = std::clamp(static_cast<int>(at(c, cell::IG4WP)), 2, n);
  bool arc = at(c, cell::IG4ARC) != 0 && i < n;
  OnSegment o = arc ? on_arc(c, i, n, x, y) : on_line(c, i, n, x, y);
  while (o.past_end) {
    if (arc) ++i;
    arc = !arc;
    o = arc ? on_arc(c, i, n, x, y) : on_line(c, i, n, x, y);
  }
  at(c, cell::IG4WP) = i;
  at(c, cell::IG4ARC) = arc ? kSet : 0;
  return o;
}

double reference_height(FloatBlock c, int n, double s) {
  if (s <= element(c, cell::IWPLI, 1)) return element(c, cell::IWPZI, 1);
  int k = 2;
  while (k < n && s >= element(c, cell::IWPLI, k)) ++k;
  if (s >= element(c, cell::IWPLI, k)) return element(c, cell::IWPZI, n);
  const double l0 = element(c, cell::IWPLI, k - 1), z0 = element(c, cell::IWPZI, k - 1);
  return z0 + (element(c, cell::IWPZI, k) - z0) * (s - l0) / (element(c, cell::IWPLI, k) - l0);
}

double reference_bank(FloatBlock c, int i, int n) {
  const double radius = element(c, cell::IWPRI, i);
  if (radius <= 0) return 0;
  const double v = at(c, cell::IVGNAV);
  const double bank = std::atan(v * v / (kGravity * radius)) * kDegPerRad;
  return turn_angle(c, i, n) < 0 ? -bank : bank;
}

OnSegment path_following(FloatBlock c, int n) {
  const OnSegment o = follow(c, n, at(c, cell::IXNAV), at(c, cell::IYNAV));
  at(c, cell::IG4EY) = o.cross;
  at(c, cell::IG4SAC) = o.station;
  at(c, cell::IG4PSR) = o.course;
  at(c, cell::IG4EH) = at(c, cell::IHNAV) - reference_height(c, n, o.station);
  at(c, cell::IG4PHR) = at(c, cell::IG4ARC) != 0 ? reference_bank(c, static_cast<int>(at(c, cell::IG4WP)), n) : 0;
  return o;
}

// The first frame of a capture of waypoint w (2..n): the report's rule, that the aircraft starts at
// least 1000 ft behind the start of the line arriving at w (1000 ft plus its length behind w), and
// the schedule's clock where the phantom is at the aircraft's station at waypoint w-1's speed.
bool capture(FloatBlock c, int w, const OnSegment& o) {
  const bool on_it = at(c, cell::IG4WP) == w && at(c, cell::IG4ARC) == 0;
  const bool behind = on_it && o.along + element(c, cell::IWPDI, w - 1) <= -kCaptureLeadFt;
  const double v = element(c, cell::IWPVI, w - 1) * kFtPerSecondPerKt;
  if (v > 0) at(c, cell::IG4TIM) = element(c, cell::IWPTI, w - 1) - (element(c, cell::IWPLI, w - 1) - o.station) / v;
  return behind;
}

// The phantom on the schedule: constant acceleration between waypoints, as WPINTZ times it.
void phantom(FloatBlock c, int n) {
  const double t = at(c, cell::IG4TIM);
  if (t < element(c, cell::IWPTI, 1)) {
    at(c, cell::IG4SPH) = element(c, cell::IWPLI, 1);
    at(c, cell::IG4VR) = element(c, cell::IWPVI, 1);
    return;
  }
  int k = 2;
  while (k < n && t >= element(c, cell::IWPTI, k)) ++k;
  if (t >= element(c, cell::IWPTI, k)) {
    at(c, cell::IG4SPH) = element(c, cell::IWPLI, n);
    at(c, cell::IG4VR) = element(c, cell::IWPVI, n);
    return;
  }
  const double t0 = element(c, cell::IWPTI, k - 1), v1 = element(c, cell::IWPVI, k - 1), v2 = element(c, cell::IWPVI, k);
  const double f = (t - t0) / (element(c, cell::IWPTI, k) - t0);
  const double l0 = element(c, cell::IWPLI, k - 1);
  at(c, cell::IG4SPH) = l0 + (element(c, cell::IWPLI, k) - l0) * f * (2 * v1 + (v2 - v1) * f) / (v1 + v2);
  at(c, cell::IG4VR) = v1 + (v2 - v1) * f;
}

void speed_command(FloatBlock c) {
  const double v = at(c, cell::IG4VR);
  at(c, cell::IG4SRF) = at(c, cell::IG4SPH) + v * kFtPerSecondPerKt * at(c, cell::IG4CNT) * kFrameSeconds;
  at(c, cell::IG4DS) = at(c, cell::IG4SAC) - at(c, cell::IG4SRF);
  double command = v - kSpeedGain * at(c, cell::IG4DS) / kFtPerSecondPerKt;
  const int i = static_cast<int>(at(c, cell::IG4WP));
  const double low = element(c, cell::IWPVMN, i), high = element(c, cell::IWPVMX, i);
  command = std::max(command, low);
  if (high != 0) command = std::min(command, high);
  at(c, cell::IG4VC) = command;
}

void arrival(FloatBlock c, int n) {
  const double v = at(c, cell::IG4VR);
  if (v <= 0) return;
  at(c, cell::IG4DT) = at(c, cell::IG4DS) / (v * kFtPerSecondPerKt);
  at(c, cell::IG4ETA) = element(c, cell::IWPTI, static_cast<int>(at(c, cell::IG4WP))) - at(c, cell::IG4DT);
  at(c, cell::IG4ETL) = element(c, cell::IWPTI, n) - at(c, cell::IG4DT);
}

}  // namespace

void g4dbeg(FloatBlock c) {
  if (at(c, cell::IMODE) <= 0) return;
  if (at(c, cell::IWPVAL) == 0 || at(c, cell::IWPERR) != 0) return;
  const int n = std::min(static_cast<int>(at(c, cell::INWP)), harness::kMaxWaypoints);
  if (n < 2) return;
  const bool first = at(c, cell::IG4WP) == 0;  // the first frame of the 4D guidance
  const int asked = static_cast<int>(at(c, cell::ICP));
  const bool captured = asked >= 2 && asked <= n;
  if (first) {
    at(c, cell::IG4WP) = captured ? asked : 2;
    at(c, cell::IG4ARC) = 0;
    at(c, cell::IG4TIM) = element(c, cell::IWPTI, 1);
    at(c, cell::IG4CNT) = 0;
  }
  const OnSegment o = path_following(c, n);
  if (first) at(c, cell::IG4CPF) = asked != 0 && !(captured && capture(c, asked, o)) ? kSet : 0;
  const int frames = static_cast<int>(at(c, cell::IG4CNT));
  if (frames == 0) phantom(c, n);
  if (frames % kSpeedFrames == 0) speed_command(c);
  if (frames == 0) arrival(c, n);
  at(c, cell::IG4TIM) += kFrameSeconds;
  at(c, cell::IG4CNT) = frames + 1 < kPhantomFrames ? frames + 1 : 0;
}

}  // namespace sharp::avionics_float
