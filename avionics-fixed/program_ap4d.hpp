#pragma once
// The 4D autopilot's registration (program_ap4d.cpp, docs/ap4d.md): AP4DVT, AP4DLT and AP4DSP in
// their three forms, their place in STLEXC's frame and their BLOCK DATA (gnc-notes C7's gains).
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

// Called after the approach's FLARE (the last vertical command), before the lateral modes, PITATT,
// ROLATT and TASS, which fly what it commands; it reads G4DBEG's errors.
Area ap4d_area();

// The 4D laws' closed-loop bounds, from COMFIL's and G4DBEG's (program_g4dbeg.hpp): AP4DLT's cross-
// track rate and bank command, AP4DSP's speed select, AP4DVT's path error; and the turn entry and the
// approach capture a frame apart (Tolerance::transitions). Called once all are registered.
void derive_loop_tolerances(harness::Program& p);

}  // namespace sharp::stoland
