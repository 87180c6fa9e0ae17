#pragma once
// VHFILS (the ILS receivers' DDMs to angles, the ILS validity) and SBILS (localizer, glide slope and
// DME to runway x, y, h) in float form: avionics-fixed/ils.hpp's laws in physical units (deg, ft),
// with the exact trigonometry and square root.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void vhfils(harness::FloatBlock c);
void sbils(harness::FloatBlock c);

}  // namespace sharp::avionics_float
