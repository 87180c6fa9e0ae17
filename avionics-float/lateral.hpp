#pragma once
// HDGHLD (heading hold, and the go-around's lateral law) and HDGSEL (heading select) in float form:
// avionics-fixed/lateral.hpp's law in physical units (degrees, seconds, rad/s for IPSDOT).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void hdghld(harness::FloatBlock c);
void hdgsel(harness::FloatBlock c);

}  // namespace sharp::avionics_float
