#pragma once
// The registration of WPINTZ, the reference trajectory's precomputation (program_guidance.cpp,
// docs/guidance.md): its spec with cells and tolerances. Not in stoland::program(): its listing
// (avionics-1819/guidance.s) takes 2.2 ms a waypoint, past a 50 ms call beyond 24 of the 30
// (docs/guidance.md, "The 1819A listing"); tests/routines/guidance.cpp runs it.
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec wpintz_routine();

}  // namespace sharp::stoland
