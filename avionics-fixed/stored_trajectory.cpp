#include "avionics-fixed/stored_trajectory.hpp"

namespace sharp::stoland {

// The two decks' starts, (-13970, -22600) at 2100 ft and (-15000, -11100) at 2150 ft, lie on one line
// of course 95.1 deg (the second 23 ft off the line through the first): a base leg to the centreline.
// The trajectory flies it, turns left onto the centreline and descends on the -6 deg final as
// examples/guidance/full-auto-tacan.toml. Along the base, waypoint 2 is 1500 ft ahead of Example 5's
// start and waypoint 3 6500 ft ahead of it, so section 4.2's rule holds for both captures: Example 5
// (ICP 3) is 1500 ft behind the start of the line arriving at 3, Example 4 (ICP 4) 18046 ft behind
// the start of the line arriving at 4; it holds too if "the next segment" is the one after the
// waypoint captured (Example 5: 6500 ft behind 3 against 1000 + 4644; Example 4: 22690 ft behind 4
// against 1000 + 15971). The descent starts at waypoint 2 (3.2 deg to the turn's midpoint, where the
// -6 deg path is at 1637 ft: 15576 ft of path from the glide-path intercept point times tan 6 deg).
std::vector<harness::Waypoint> stored_trajectory() {
  //       x_ft     y_ft     h_ft  radius  kt  vmin vmax
  return {{-13970, -22600, 2100, 0, 72, 70, 80},     // 1: Example 4's start
          {-15134, -9606, 2150, 1500, 72, 70, 80},   // 2: 1500 ft ahead of Example 5's start (no turn)
          {-15580, -4626, 1873, 1500, 72, 70, 80},   // 3: on the descent (no turn)
          {-15994, 0, 1637, 1500, 72, 70, 80},       // 4: the base meets the centreline; left onto final
          {-23, 0, 0, 0, 72, 70, 80}};               // 5: the glide-path intercept point
}

}  // namespace sharp::stoland
