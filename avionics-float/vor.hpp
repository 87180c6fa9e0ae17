#pragma once
// VORTAC, VORTRY and VORDME in float form: avionics-fixed/vor.hpp's laws in physical units (deg, ft),
// VORDME on TACAN's exact position solution (avionics-float/navigation.hpp, station_fix).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void vortac(harness::FloatBlock c);
void vortry(harness::FloatBlock c);
void vordme(harness::FloatBlock c);

}  // namespace sharp::avionics_float
