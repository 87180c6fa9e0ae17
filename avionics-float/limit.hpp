#pragma once
// LIMIT in float form: IAL limited to +-IAU.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void limit(harness::FloatBlock c);

}  // namespace sharp::avionics_float
