#pragma once
// VORTAC, VORTRY and VORDME in NEWFI form: the VOR/DME navigation of Table 3.2 (reconstruction after
// gnc-notes C3; docs/navigation.md, "VOR/DME: VORDME, VORTAC, VORTRY"). In the frame they run after
// TACAN, in this order, and VLDNAV selects their fix (INAVSL 4) when neither the MLS nor the TACAN is
// usable.
//
// VORTAC, the range a VOR bearing is paired with. At a VORTAC (VRTAC set: the VOR on the TACAN's
// site) the TACAN's range while it is valid (DS13 clear): the TACAN receiver's DME is the better
// range (120 ft against the DME's 600 ft). Otherwise the VOR/DME's own DME (DS01):
//   VRRNG = TCRNG, VRRVL set         with VRTAC and DS13 clear
//   VRRNG = VDRNG, VRRVL = DS01      else
// The TACAN's bearing (+-1 deg, 2 sigma) is better than the VOR's (+-1.4 deg), and with it and the
// range the TACAN is whole and VLDNAV selects it: the VOR bearing matters when the TACAN's is lost.
//
// VORTRY: VOROK = DS02 (VOR valid) and VRRVL.
//
// VORDME, with VOROK: TACAN's position solution (navigation.hpp, detail::station_fix) on the VOR's
// radial VRBRG and VORTAC's range from the VOR/DME station XVOR, YVOR, HVOR: the horizontal range
// VRHOR = SQRT(VRRNG**2 - (HCG - HVOR)**2) in 16 ft counts, XVDM = XVOR + VRHOR COS BETA, YVDM = YVOR
// + VRHOR SIN BETA with BETA = VRBRG - RWHDG. Without VOROK the fix keeps its last values.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kVortac{"VORTAC"};
inline constexpr fixed::Routine kVortry{"VORTRY"};
inline constexpr fixed::Routine kVordme{"VORDME"};

namespace detail {

// A discrete set (-1) or clear, as the listings' ENTALK'-1 / STRZ.
template <class Discrete>
void set_if(Discrete& flag, bool on) {
  using namespace fixed::literals;
  if (on)
    flag = set_discrete<fixed::value_t<Discrete>>();
  else
    flag = 0_c;
}

}  // namespace detail

template <fixed::policy P>
void vortac(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kVortac};
  auto IVRRNG = fixed::bind<P>(cell::IVRRNG, stl);
  auto IVRRVL = fixed::bind<P>(cell::IVRRVL, stl);
  if (!(fixed::bind<P>(cell::IVRTAC, stl) == 0_c) && fixed::bind<P>(cell::IDS13, stl) == 0_c) {
    IVRRNG = fixed::bind<P>(cell::ITCRNG, stl).read();
    detail::set_if(IVRRVL, true);
  } else {
    IVRRNG = fixed::bind<P>(cell::IVDRNG, stl).read();
    detail::set_if(IVRRVL, !(fixed::bind<P>(cell::IDS01, stl) == 0_c));
  }
}

template <fixed::policy P>
void vortry(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kVortry};
  auto IVOROK = fixed::bind<P>(cell::IVOROK, stl);
  detail::set_if(IVOROK, !(fixed::bind<P>(cell::IDS02, stl) == 0_c) && !(fixed::bind<P>(cell::IVRRVL, stl) == 0_c));
}

template <fixed::policy P>
void vordme(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kVordme};
  if (fixed::bind<P>(cell::IVOROK, stl) == 0_c) return;
  detail::station_fix<P>(stl, {cell::IVRBRG, cell::IVRRNG, cell::IXVOR, cell::IYVOR, cell::IHVOR, cell::IVRSIN,
                               cell::IVRCOS, cell::IVRHOR, cell::IXVDM, cell::IYVDM});
}

SHARP_NEWFI_EXTERN(vortac);
SHARP_NEWFI_EXTERN(vortry);
SHARP_NEWFI_EXTERN(vordme);

}  // namespace sharp::avionics_fixed
