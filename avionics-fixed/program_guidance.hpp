#pragma once
// The registration of WPINTZ, the reference trajectory's precomputation (program_guidance.cpp,
// docs/guidance.md): its spec with cells and tolerances. Not in stoland::program() yet: it has no
// 1819A listing (docs/guidance.md, "Open items"); tests/routines/guidance.cpp runs it.
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec wpintz_routine();

}  // namespace sharp::stoland
