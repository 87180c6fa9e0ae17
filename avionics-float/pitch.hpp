#pragma once
// PITATT (pitch attitude hold) and PITSAS (pitch SAS) in float form: avionics-fixed/pitch.hpp's law
// in physical units (degrees, seconds, rad/s for the B-1 rates).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void pitatt(harness::FloatBlock c);
void pitsas(harness::FloatBlock c);

}  // namespace sharp::avionics_float
