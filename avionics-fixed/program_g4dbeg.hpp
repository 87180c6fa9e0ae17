#pragma once
// The registration of G4DBEG, the 4D guidance (program_g4dbeg.cpp, docs/guidance.md "G4DBEG"): its
// spec with cells and tolerances. Its listing is avionics-1819/g4dbeg.s (bank 5); the guidance area
// (program_guidance.cpp) puts it in the frame after WPINTZ.
#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec g4dbeg_routine();

// G4DBEG's closed-loop bounds: its errors carry the navigation estimate's float-against-fixed
// difference one for one, so each is one call's tolerance plus COMFIL's derived bound on the position
// or height it reads (program_navfilter.cpp), in the error's counts; the speed command adds the along-
// track bound times K_s. Called once both are registered.
void derive_loop_tolerances(harness::RoutineSpec& g4dbeg, const harness::RoutineSpec& comfil);

}  // namespace sharp::stoland
