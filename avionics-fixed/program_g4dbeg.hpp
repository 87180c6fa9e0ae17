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

// The tolerance a routine declares for a cell (sharp::Error when it declares none), and its bound in
// the closed loop (the larger of one call's and the loop's) in counts of another cell, rounded up.
const harness::Tolerance& tolerance(const harness::RoutineSpec& r, std::string_view cell);
double in_counts(const harness::Tolerance& from, std::string_view cell);

}  // namespace sharp::stoland
