#pragma once
// ENGAGE: which of the attitude-hold loops run this frame (reconstruction, docs/routines.md; the
// report's APEXEC "checks for pitch arm, pitch engage, roll arm, and roll engage flags"). The SAS is
// engaged (ISASEN = -1) in the operate mode (IMODE > 0) with the SAS switch IDS07 set; the attitude
// holds (IAPEN = -1) when the auto switch IDS06 is set as well. Otherwise the flags are 0.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

// IMODE > 0: the operate mode. Zero and the I.C. mode's negative values are not (JPALZ, JPALNG).
template <class Mode>
bool operating(const Mode& imode) {
  using namespace fixed::literals;
  return imode > 0_c;
}

inline constexpr fixed::Routine kEngage{"ENGAGE"};

template <fixed::policy P>
void engage(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kEngage};
  auto ISASEN = fixed::bind<P>(cell::ISASEN, stl);
  auto IAPEN = fixed::bind<P>(cell::IAPEN, stl);
  const auto IMODE = fixed::bind<P>(cell::IMODE, stl);
  const auto IDS07 = fixed::bind<P>(cell::IDS07, stl);
  const auto IDS06 = fixed::bind<P>(cell::IDS06, stl);
  using Flag = fixed::value_t<decltype(ISASEN)>;

  ISASEN = 0_c;
  IAPEN = 0_c;
  if (!operating(IMODE.read()) || IDS07 == 0_c) return;
  ISASEN = set_discrete<Flag>();
  if (IDS06 == 0_c) return;
  IAPEN = set_discrete<Flag>();
}

SHARP_NEWFI_EXTERN(engage);

}  // namespace sharp::avionics_fixed
