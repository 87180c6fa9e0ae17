#pragma once
// INTEGG, INTEGN (unity gain) and INTEGC (1/10 gain) in float form: Z(i) = Z(i) + DZ(i) (DZC(i)/10
// for INTEGC, without the fixed form's truncation), limited to +-Y(i) where Y(i) is not zero.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void integg(harness::FloatBlock c);
void integn(harness::FloatBlock c);
void integc(harness::FloatBlock c);

}  // namespace sharp::avionics_float
