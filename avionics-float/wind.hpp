#pragma once
// AIRACC (the air-mass velocity in runway axes), WIND (the wind estimate, frozen in dead reckoning) and
// ILSWND (the wind on the approach course) in float form: avionics-fixed/wind.hpp's laws in physical
// units (ft/s, deg), with the exact square root, sine and cosine and no remainder to carry.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void airacc(harness::FloatBlock c);
void wind(harness::FloatBlock c);
void ilswnd(harness::FloatBlock c);

}  // namespace sharp::avionics_float
