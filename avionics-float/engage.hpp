#pragma once
// ENGAGE in float form: ISASEN set in operate with the SAS switch, IAPEN with the auto switch too.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void engage(harness::FloatBlock c);

}  // namespace sharp::avionics_float
