#pragma once
// The registration of VORTAC, VORTRY and VORDME (program_vor.cpp, docs/navigation.md "VOR/DME:
// VORDME, VORTAC, VORTRY"): their specs with cells and tolerances, and the VOR/DME station's BLOCK
// DATA, for the navigation area.
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec vortac_routine();
harness::RoutineSpec vortry_routine();
harness::RoutineSpec vordme_routine();
std::vector<std::pair<int, double>> vor_block_data();

}  // namespace sharp::stoland
