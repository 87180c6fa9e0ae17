#pragma once
// WPINTZ, the reference trajectory's precomputation (issue 8 item 1, docs/guidance.md), in float
// form: avionics-fixed/guidance.hpp's geometry with the exact atan2, tan and square root, in ft, kt,
// s and deg.

#include "harness/routine.hpp"

namespace sharp::avionics_float {

void wpintz(harness::FloatBlock c);

}  // namespace sharp::avionics_float
