#pragma once
// CLOCK in float form: the 100 ms flag IFLAG and the one-second flag IFLAG1 from the frame counters
// ICLOK2 (2 frames) and ICLOK1 (20 frames).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void clock(harness::FloatBlock c);

}  // namespace sharp::avionics_float
