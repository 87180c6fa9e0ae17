#pragma once
// LATINT (Fig. 2.3) in float form: the FORTRAN's statements in physical units (degrees; ILATD2 the
// gain itself, the /1000 being its scale).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void latint(harness::FloatBlock c);

}  // namespace sharp::avionics_float
