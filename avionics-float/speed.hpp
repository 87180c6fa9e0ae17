#pragma once
// TASS (speed law), TASH (throttle servo loop) and FLAPS in float form: avionics-fixed/speed.hpp's
// laws in physical units (kt, g, deg/s, deg).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void tass(harness::FloatBlock c);
void tash(harness::FloatBlock c);
void flaps(harness::FloatBlock c);

}  // namespace sharp::avionics_float
