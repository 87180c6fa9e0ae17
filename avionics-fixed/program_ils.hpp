#pragma once
// The ILS routines VHFILS and SBILS with their cells and the ILS sites as BLOCK DATA
// (program_ils.cpp), for the navigation area (program_navigation.cpp), which STLEXC calls them in.

#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec vhfils();
harness::RoutineSpec sbils();
// The glide-slope antenna, the sensitivities, the path angle and the fix's DDM limits, from the one
// Airfield (the localizer must sit at the MLS DME's site, whose range SBILS uses).
std::vector<std::pair<int, double>> ils_block_data();

}  // namespace sharp::stoland
