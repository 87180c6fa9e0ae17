#include "avionics-float/guidance.hpp"

#include <algorithm>
#include <type_traits>
#include <vector>

#include "avionics-fixed/guidance.hpp"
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

// A slice a frame as the NEWFI form (avionics-fixed/guidance.hpp): the exact geometry of the whole
// list, of which the frame writes its waypoints; in a run the earlier slices wrote the same values.
void wpintz(FloatBlock c) {
  if (at(c, cell::IMODE) <= 0) return;   // the I.C. mode: the trajectory is set up, not yet flown
  if (at(c, cell::IWPVAL) != 0) return;  // computed
  const int n = std::min(static_cast<int>(at(c, cell::INWP)), harness::kMaxWaypoints);
  if (n < 2) return;  // no list: nothing to compute, nothing set
  int done = static_cast<int>(at(c, cell::IWPNXT));
  if (done < 0 || done >= n) done = 0;  // a list shortened under way starts again
  if (done == 0) at(c, cell::IWPERR) = 0;
  const int last = std::min(done + avionics_fixed::kWaypointsPerFrame, n);
  const harness::Trajectory t = harness::trajectory(waypoints(c, n), element(c, cell::IWPTI, 1));
  // The first fault: a waypoint where the one before it is, found where the list starts, or else
  // the first in the order of the waypoints, this slice's or an earlier one's.
  const bool found = t.fault == harness::WaypointFault::same_place || t.fault_waypoint <= last;
  if (at(c, cell::IWPERR) == 0 && t.fault_waypoint != 0 && found)
    at(c, cell::IWPERR) = t.fault_waypoint;
  for (int i = done + 1; i <= last; ++i) {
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
  if (last < n) {
    at(c, cell::IWPNXT) = last;
    return;
  }
  at(c, cell::IWPNXT) = 0;
  at(c, cell::IWPVAL) = kSet;
}

}  // namespace sharp::avionics_float
