#pragma once
// The registration of DIRCOS, INERAC, COMFIL and INERGM (program_navfilter.cpp, docs/navigation.md
// "The navigation filters"): their specs with cells and tolerances, and their BLOCK DATA (COMFIL's
// gains by source, gates and fade), for the navigation area.
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec dircos_routine();
harness::RoutineSpec inerac_routine();
harness::RoutineSpec comfil_routine();
harness::RoutineSpec inergm_routine();
std::vector<std::pair<int, double>> navfilter_block_data();

// COMFIL's gains for a triple pole at -omega (gnc-notes C4): K1 K2 K3 in IKNAV's counts.
struct FilterGains {
  double k1, k2, k3;
};
FilterGains filter_gains(double omega_rad_s);

}  // namespace sharp::stoland
