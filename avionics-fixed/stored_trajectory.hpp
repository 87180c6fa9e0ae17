#pragma once
// The reference trajectory compiled into the program (the report's EBLOCK must have held one: the
// Example 4 and 5 decks select a waypoint to capture and load no waypoints), docs/guidance.md
// "Capture" and docs/decks.md "Examples 4 and 5". The deck converter writes it into a deck's scenario
// that flies the 4D guidance without waypoints of its own (tests/deck/examples.cpp checks it as a
// [[waypoint]] list and against section 4.2's rule for both decks).

#include <vector>

#include "harness/waypoints.hpp"

namespace sharp::stoland {

// Waypoint 1 is scheduled at 0 s.
std::vector<harness::Waypoint> stored_trajectory();

}  // namespace sharp::stoland
