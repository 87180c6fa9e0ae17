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

// COMFIL's and INERGM's closed-loop tolerances (docs/navigation.md, "COMFIL in the closed loop"): each
// filter state's peak gain from its fix, times the float-against-fixed tolerance the area's fix
// routines declare for that fix; WIND's and ILSWND's through WIND's lag (IWNDTC in `block_data`). `area`
// is the navigation area's routines, COMFIL, INERGM, WIND and ILSWND among them.
void derive_loop_tolerances(std::vector<harness::RoutineSpec>& area,
                            const std::vector<std::pair<int, double>>& block_data);

// The peak gains of COMFIL's Euler steps for a triple pole at -omega: the L1 norm of each state's
// response to a unit impulse in the fix (position ft/ft, velocity ft/s per ft, bias ft/s**2 per ft,
// residual ft/ft), and of WIND's lag of the velocity over `wind_lag_frames` (ft/s per ft).
struct PeakGains {
  double position, velocity, bias, residual, wind;
};
PeakGains peak_gains(double omega_rad_s, double wind_lag_frames);

// COMFIL's gains for a triple pole at -omega (gnc-notes C4): K1 K2 K3 in IKNAV's counts.
struct FilterGains {
  double k1, k2, k3;
};
FilterGains filter_gains(double omega_rad_s);

}  // namespace sharp::stoland
