#pragma once
// SBLGSN (the MLS position solution), TACAN (bearing and range to runway x, y) and VLDNAV (MLSTRY, TACTRY, the navaid selection) in float form:
// avionics-fixed/navigation.hpp's laws in physical units (deg, ft), with the exact tangent and
// square root. The float SBLGSN is the 360 version's rewrite of section 5.2 (3): one form, no scaling.

#include "avionics-fixed/navigation.hpp"
#include "harness/routine.hpp"

namespace sharp::avionics_float {

// The position from one bearing-and-range station (gnc-notes C3), TACAN's and VORDME's: the fixed
// form's detail::station_fix, exact.
using StationCells = avionics_fixed::detail::StationCells;
void station_fix(harness::FloatBlock c, const StationCells& s);

void sblgsn(harness::FloatBlock c);
void tacan(harness::FloatBlock c);
void vldnav(harness::FloatBlock c);  // calls MLSTRY and TACTRY
void mlstry(harness::FloatBlock c);
void tactry(harness::FloatBlock c);

}  // namespace sharp::avionics_float
