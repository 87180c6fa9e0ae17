#pragma once
// MODEIL and APEXEC in float form (docs/autopilot-modes.md): the mode select panel's presses become
// the arm words; APEXEC engages them into the mode words IPMODE, IRMODE and IATENG.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void modeil(harness::FloatBlock c);
void apexec(harness::FloatBlock c);

}  // namespace sharp::avionics_float
