#pragma once
// DIRCOS, INERAC, COMFIL and INERGM in float form: avionics-fixed/navfilter.hpp's laws in physical
// units (ft, ft/s, ft/s**2, deg), with the exact trigonometry, square root and arctangent and no
// residues below a count (the float cells INAVR and IDNVR stay 0).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void dircos(harness::FloatBlock c);
void inerac(harness::FloatBlock c);
void comfil(harness::FloatBlock c);
void inergm(harness::FloatBlock c);

}  // namespace sharp::avionics_float
