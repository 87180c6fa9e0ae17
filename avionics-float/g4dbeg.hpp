#pragma once
// G4DBEG, the 4D guidance (issue 8 item 2, docs/guidance.md "G4DBEG"), in float form:
// avionics-fixed/g4dbeg.hpp's laws with the exact geometry (atan2, hypot, atan) and K_s = 1/60 1/s,
// in ft, kt, s and deg.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void g4dbeg(harness::FloatBlock c);

}  // namespace sharp::avionics_float
