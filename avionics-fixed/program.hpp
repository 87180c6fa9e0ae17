#pragma once
// The STOLAND avionics program of this issue (docs/routines.md): the STL common block, every routine
// registered once with its cells and its three forms, the executive's frame sequence (STLEXC,
// Fig. 3.11), the 1819A listings with the generated STL include, and BLOCK DATA.

#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

// Built once, on first use.
const harness::Program& program();

// BLOCK DATA (the report's EBLOCK): cell number -> default value in physical units: the gains,
// limits and time constants of the attitude holds, the SAS and each autopilot area, and the
// touchdown cut-off height.
std::vector<std::pair<int, double>> block_data();

}  // namespace sharp::stoland
