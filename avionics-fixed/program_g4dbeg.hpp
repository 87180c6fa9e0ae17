#pragma once
// The registration of G4DBEG, the 4D guidance (program_g4dbeg.cpp, docs/guidance.md "G4DBEG"): its
// spec with cells and tolerances. Not in stoland::program() yet: it has no 1819A listing (as WPINTZ);
// tests/routines/g4dbeg.cpp runs it.
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec g4dbeg_routine();

}  // namespace sharp::stoland
