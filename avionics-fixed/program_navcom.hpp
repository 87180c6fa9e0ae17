#pragma once
// The registration of AUTONV, FRMTO, MODOFF, NAVOFF and TESXAN (program_navcom.cpp, docs/navigation.md "The
// rest of NAVCOM"): their specs with cells and tolerances, and their BLOCK DATA, for the navigation area.
#include <initializer_list>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

harness::RoutineSpec autonv_routine();
harness::RoutineSpec frmto_routine();
harness::RoutineSpec modoff_routine();
harness::RoutineSpec navoff_routine();
harness::RoutineSpec tesxan_routine();
// The float form's frame of the other elevation function at TESXAN's switch point, for these cells of
// TESXAN's and SBLGSN's.
std::vector<harness::Exception> tesxan_switch_exceptions(std::initializer_list<std::string_view> names);
std::vector<std::pair<int, double>> navcom_block_data();

}  // namespace sharp::stoland
