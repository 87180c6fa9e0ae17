#pragma once
// The guidance area's registration (program_guidance.cpp, docs/guidance.md): WPINTZ, the reference
// trajectory's precomputation, with its cells and tolerances, and its place in STLEXC's frame.
#include "avionics-fixed/registration.hpp"
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec wpintz_routine();

// Called after the navigation area, before the mode logic: WPINTZ, a slice of the waypoint list a
// frame in the first operate frames (docs/guidance.md, "In the frame"). No BLOCK DATA: the scenario's
// [[waypoint]] list sets the cells.
Area guidance_area();

}  // namespace sharp::stoland
