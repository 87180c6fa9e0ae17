#pragma once
// ROLATT (roll attitude hold) and RYSAS (roll and yaw SAS) in float form: avionics-fixed/roll.hpp's
// law in physical units (degrees, seconds, rad/s for the B-1 rates).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void rolatt(harness::FloatBlock c);
void rysas(harness::FloatBlock c);

}  // namespace sharp::avionics_float
