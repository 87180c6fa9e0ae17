#pragma once
// The lateral MLS approach's registration (program_locapp.cpp, docs/approach.md "Lateral approach"):
// RMLS, LOCT and DECRAB in their three forms, RMLS's place in STLEXC's frame (after the heading
// modes, before ROLATT) and their BLOCK DATA.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

// Called after HDGSEL, before PITATT: the lateral MLS mode (IRMODE 14), which calls LOCT and DECRAB.
Area locapp_area();

// RMLS's closed-loop bound on LATINT's increment IDZG5: its deviation ILCDEV is the navigation's IYNAV
// in the loop, which carries COMFIL's bound. Called once both are registered.
void derive_rmls_loop_tolerances(harness::Program& p);

}  // namespace sharp::stoland
