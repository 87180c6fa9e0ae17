#pragma once
// ALTHLD, ALTSEL, FPAHLD, FPASEL and GOARND in float form: avionics-fixed/vertical.hpp's laws in
// physical units (degrees, feet, ft/s, the per-frame gains per 50 ms frame).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void althld(harness::FloatBlock c);
void altsel(harness::FloatBlock c);
void fpahld(harness::FloatBlock c);
void fpasel(harness::FloatBlock c);
void goarnd(harness::FloatBlock c);

}  // namespace sharp::avionics_float
