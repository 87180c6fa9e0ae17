#pragma once
// The 4D autopilot's registration (program_ap4d.cpp, docs/ap4d.md): AP4DVT, AP4DLT and AP4DSP in
// their three forms, their place in STLEXC's frame and their BLOCK DATA (gnc-notes C7's gains).
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

// Called after the approach's FLARE (the last vertical command), before the lateral modes, PITATT,
// ROLATT and TASS, which fly what it commands; it reads G4DBEG's errors.
Area ap4d_area();

}  // namespace sharp::stoland
