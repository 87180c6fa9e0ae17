#include "avionics-float/guidance.hpp"

#include <algorithm>
#include <type_traits>
#include <vector>

#include "avionics-float/block.hpp"
#include "harness/waypoints.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

// The reader's limit (harness/waypoints.hpp, which cannot see the STL table) is the arrays' length.
static_assert(harness::kMaxWaypoints == std::remove_cvref_t<decltype(cell::IWPXI)>::size);

std::vector<harness::Waypoint> waypoints(FloatBlock c, int n) {
  std::vector<harness::Waypoint> w(static_cast<std::size_t>(n));
  for (int i = 1; i <= n; ++i)
    w[static_cast<std::size_t>(i - 1)] = {element(c, cell::IWPXI, i),  element(c, cell::IWPYI, i),
                                          element(c, cell::IWPZI, i),  element(c, cell::IWPRI, i),
                                          element(c, cell::IWPVI, i),  element(c, cell::IWPVMN, i),
                                          element(c, cell::IWPVMX, i)};
  return w;
}

}  // namespace

void wpintz(FloatBlock c) {
  if (at(c, cell::IMODE) <= 0) return;   // the I.C. mode: the trajectory is set up, not yet flown
  if (at(c, cell::IWPVAL) != 0) return;  // once, at the start of operate
  at(c, cell::IWPVAL) = kSet;
  at(c, cell::IWPERR) = 0;
  const int n = std::min(static_cast<int>(at(c, cell::INWP)), harness::kMaxWaypoints);
  if (n < 2) return;
  const harness::Trajectory t = harness::trajectory(waypoints(c, n), element(c, cell::IWPTI, 1));
  at(c, cell::IWPERR) = t.fault_waypoint;
  for (int i = 1; i <= n; ++i) {
    const harness::WaypointGeometry& g = t.points[static_cast<std::size_t>(i - 1)];
    element(c, cell::IWPVI, i) = g.speed_kt;
    element(c, cell::IWPCI, i) = g.course_deg;
    element(c, cell::IWPDI, i) = g.tangent_ft;
    element(c, cell::IWPXRI, i) = g.centre_x_ft;
    element(c, cell::IWPYRI, i) = g.centre_y_ft;
    element(c, cell::IWPLI, i) = g.along_ft;
    element(c, cell::IWPGI, i) = g.gamma_deg;
    element(c, cell::IWPTI, i) = g.time_s;
  }
}

}  // namespace sharp::avionics_float
