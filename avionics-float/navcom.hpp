#pragma once
// AUTONV, FRMTO, MODOFF, NAVOFF and TESXAN in float form: avionics-fixed/navcom.hpp's logic in physical units
// (deg, frames).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void autonv(harness::FloatBlock c);
void frmto(harness::FloatBlock c);
void modoff(harness::FloatBlock c);
void navoff(harness::FloatBlock c);
void tesxan(harness::FloatBlock c);

}  // namespace sharp::avionics_float
