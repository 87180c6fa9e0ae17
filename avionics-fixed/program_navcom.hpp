#pragma once
// The registration of AUTONV, FRMTO, MODOFF and NAVOFF (program_navcom.cpp, docs/navigation.md "The
// rest of NAVCOM"): their specs with cells and tolerances, and their BLOCK DATA, for the navigation area.
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec autonv_routine();
harness::RoutineSpec frmto_routine();
harness::RoutineSpec modoff_routine();
harness::RoutineSpec navoff_routine();
std::vector<std::pair<int, double>> navcom_block_data();

}  // namespace sharp::stoland
