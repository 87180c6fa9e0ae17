#pragma once
// The attitude hold law of PITATT and ROLATT (avionics-fixed/hold.hpp) in float form, over one
// axis's cells.

#include "avionics-fixed/hold.hpp"
#include "harness/routine.hpp"

namespace sharp::avionics_float {

void attitude_hold(harness::FloatBlock c, const avionics_fixed::AttitudeHoldCells& cells);

}  // namespace sharp::avionics_float
