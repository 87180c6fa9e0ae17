#pragma once
// The ILS routines VHFILS and SBILS of Table 3.2 in NEWFI form (reconstruction after gnc-notes C2 and
// C3; docs/navigation.md, "ILS").
//
// VHFILS: the receivers' DDMs to angles, and the ILS validity.
//   LOCAN = LOCDM x LOCK            (the localizer's planar azimuth, + right; LOCK = half sector / 0.155)
//   GSANG = GPANG + GSDM x GSK      (the elevation from the glide-slope antenna; GSK = 0.12 GPANG / 0.0875)
//   ILSOK = LOCVL and GSVL and |LOCDM| <= LOCLM and |GSDM| <= GSLM
// each product of a DDM at 2**16 and an angle per DDM at 360 per deg shifted 16.
//
// SBILS, with ILSOK: the localizer and the DME (the MLS DME, collocated with the localizer at
// XMAZ, YMAZ, HMAZ) give the horizontal position on the last height, the glide slope the new height
// (gnc-notes C2's split-site steps, one pass a frame, the iteration carried by the frames):
//   ILHOR = SQRT(DMMLS**2 - ((HILS - HMAZ)/16)**2)               counts of 1/4 ft
//   ILSIN, ILCOS = SINCOS(LOCAN)                                   2**15 per unit
//   XILS = XMAZ - ILHOR ILCOS,  YILS = YMAZ + ILHOR ILSIN         (planar: tan LOCAN = right / forward)
//   ILTGS = TANGNT(GSANG),  ILGHR = SQRT((XILG - XILS)**2 + (YILG - YILS)**2)
//   HILS = HILG + ILGHR ILTGS                                     4 per ft (shifted 12)
// Without ILSOK the fix keeps its last values.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kVhfils{"VHFILS"};
inline constexpr fixed::Routine kSbils{"SBILS"};

namespace detail {

// A DDM at 2**16 times an angle per DDM at 360 per deg, shifted 16: an angle at 360 per deg.
template <fixed::policy P, class Ddm, class Gain>
auto ddm_angle(const Ddm& ddm, const Gain& per_ddm) {
  return fixed::relabel<std::ratio<360>, fixed::unit::deg>(fixed::narrow(fixed::shift_right<16>(ddm * per_ddm)));
}

template <fixed::policy P, class Ddm, class Limit>
bool within(const Ddm& ddm, const Limit& limit) {
  return !(limit < abs(ddm));
}

}  // namespace detail

template <fixed::policy P>
void vhfils(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kVhfils};
  const auto loc = fixed::bind<P>(cell::ILOCDM, stl).read();
  const auto gs = fixed::bind<P>(cell::IGSDM, stl).read();
  fixed::bind<P>(cell::ILOCAN, stl) = detail::ddm_angle<P>(loc, fixed::bind<P>(cell::ILOCK, stl).read());
  fixed::bind<P>(cell::IGSANG, stl) =
      fixed::bind<P>(cell::IGPANG, stl) + detail::ddm_angle<P>(gs, fixed::bind<P>(cell::IGSK, stl).read());
  auto IILSOK = fixed::bind<P>(cell::IILSOK, stl);
  const bool usable = !(fixed::bind<P>(cell::ILOCVL, stl) == 0_c) && !(fixed::bind<P>(cell::IGSVL, stl) == 0_c) &&
                      detail::within<P>(loc, fixed::bind<P>(cell::ILOCLM, stl).read()) &&
                      detail::within<P>(gs, fixed::bind<P>(cell::IGSLM, stl).read());
  if (usable)
    IILSOK = set_discrete<fixed::value_t<decltype(IILSOK)>>();
  else
    IILSOK = 0_c;
}

template <fixed::policy P>
void sbils(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Distance = detail::Distance<P>;
  const fixed::RoutineScope<P> routine{kSbils};
  if (fixed::bind<P>(cell::IILSOK, stl) == 0_c) return;
  const auto range = fixed::bind<P>(cell::IDMMLS, stl).read();
  const Distance rise = detail::as_distance<P>(fixed::bind<P>(cell::IHILS, stl) - fixed::bind<P>(cell::IHMAZ, stl));
  auto IILHOR = fixed::bind<P>(cell::IILHOR, stl);
  IILHOR = detail::square_root<Distance>(range * range - rise * rise);
  const auto [sine, cosine] = detail::sincos<P>(fixed::bind<P>(cell::ILOCAN, stl).read());
  auto IILSIN = fixed::bind<P>(cell::IILSIN, stl);
  auto IILCOS = fixed::bind<P>(cell::IILCOS, stl);
  IILSIN = sine;
  IILCOS = cosine;
  const auto horizontal = IILHOR.read();
  const auto forward = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<15>(horizontal * IILCOS.read())));
  const auto right = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<15>(horizontal * IILSIN.read())));
  auto IXILS = fixed::bind<P>(cell::IXILS, stl);
  auto IYILS = fixed::bind<P>(cell::IYILS, stl);
  IXILS = fixed::bind<P>(cell::IXMAZ, stl) - Distance(forward);
  IYILS = fixed::bind<P>(cell::IYMAZ, stl) + Distance(right);
  auto IILTGS = fixed::bind<P>(cell::IILTGS, stl);
  IILTGS = detail::tangent<P>(fixed::bind<P>(cell::IGSANG, stl).read());
  const auto dx = fixed::bind<P>(cell::IXILG, stl) - IXILS;
  const auto dy = fixed::bind<P>(cell::IYILG, stl) - IYILS;
  auto IILGHR = fixed::bind<P>(cell::IILGHR, stl);
  IILGHR = detail::square_root<Distance>(dx * dx + dy * dy);
  // (1/4 per ft) x 2**16, by 2**12: 4 per ft.
  const auto climb = fixed::relabel<std::ratio<4>, fixed::unit::ft>(
      fixed::narrow(fixed::shift_right<12>(IILGHR.read() * IILTGS.read())));
  fixed::bind<P>(cell::IHILS, stl) = fixed::bind<P>(cell::IHILG, stl) + climb;
}

SHARP_NEWFI_EXTERN(vhfils);
SHARP_NEWFI_EXTERN(sbils);

}  // namespace sharp::avionics_fixed
