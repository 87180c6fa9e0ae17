#pragma once
// The registration of G4DBEG, the 4D guidance (program_g4dbeg.cpp, docs/guidance.md "G4DBEG"): its
// spec with cells and tolerances. Its listing is avionics-1819/g4dbeg.s (bank 5); the guidance area
// (program_guidance.cpp) puts it in the frame after WPINTZ.
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec g4dbeg_routine();

}  // namespace sharp::stoland
