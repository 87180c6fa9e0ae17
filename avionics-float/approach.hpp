#pragma once
// PAMLS (glide-slope arm, capture and track, IPMODE 14) and FLARE (the exponential flare, IPMODE 17)
// in float form: avionics-fixed/approach.hpp's laws in physical units (deg, ft, ft/s), with the exact
// radian and products (docs/approach.md).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void pamls(harness::FloatBlock c);
void flare(harness::FloatBlock c);

}  // namespace sharp::avionics_float
