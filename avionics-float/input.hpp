#pragma once
// INPUT in float form: the iteration number, the touchdown cut-off and the Monte Carlo mode switches.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void input(harness::FloatBlock c);

}  // namespace sharp::avionics_float
