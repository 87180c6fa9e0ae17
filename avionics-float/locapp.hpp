#pragma once
// RMLS (the lateral MLS mode, IRMODE 14), LOCT (the localizer/azimuth track, with LATINT) and DECRAB
// in float form: avionics-fixed/locapp.hpp's laws in physical units (deg, ft, ft/s), with the exact
// products (docs/approach.md, "Lateral approach").

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void rmls(harness::FloatBlock c);
void loct(harness::FloatBlock c);
void decrab(harness::FloatBlock c);

}  // namespace sharp::avionics_float
