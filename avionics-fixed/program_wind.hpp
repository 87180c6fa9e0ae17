#pragma once
// The registration of AIRACC, WIND and ILSWND (program_wind.cpp, docs/navigation.md "AIRACC, WIND,
// ILSWND"): their specs with cells and tolerances, and their BLOCK DATA, for the navigation area.
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec airacc_routine();
harness::RoutineSpec wind_routine();
harness::RoutineSpec ilswnd_routine();
std::vector<std::pair<int, double>> wind_block_data();

}  // namespace sharp::stoland
