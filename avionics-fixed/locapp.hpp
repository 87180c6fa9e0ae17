#pragma once
// The lateral MLS approach in NEWFI form (issue 8 item 3; reconstruction after Fig. 2.3's "LATINT ...
// IS CALLED BY LOCT, WHICH IN TURN IS CALLED BY RMLS", section 5.2 (8)'s DECRAB, gnc-notes C7, C9 and
// C12; docs/approach.md "Lateral approach: RMLS, LOCT, DECRAB").
//   RMLS    the executive of the lateral MLS mode (IRMODE 14), every frame: the deviation ILCDEV
//           (+ right of the centre line) from the navigation estimate IYNAV while the filter is
//           initialised (IHRNAV set), else IYMAZ + IDMMLS ITANAZ while the MLS fix is usable, else
//           not valid (ILCVLD 0, ILCDEV held). Not engaged: the integrator IZG5 and the decrab phase
//           cleared; armed (ILCARM, APEXEC sets it on the MLS button) the heading mode flies the
//           intercept and RMLS tests C9's capture,
//             |e_y| <= c^2/(2 g tan 20 deg) + (2 s) c + 20 ft,  c the closing rate (0 when opening),
//           which sets ILCPFG (APEXEC engages 14 the next frame). Engaged: LOCT; the decrab phase
//           IDCRAB latched at the wheel height IHDCRB; in it DECRAB, else no rudder term.
//   LOCT    IPHCOM = -(IKLCY e)/1000 - (IKLCYD e_dot)/1000, then LATINT with AL = -(ILATD1 e)/1000
//           (the integrator's increment; LATINT adds (IZG5 ILATD2)/1000 and integrates only while
//           |IPHCOM| <= 5 deg and IHRNAV), then the bank limit IPHHDL, ILCPHL below the wheel height
//           IHLCPL. e is limited to 1000 ft and e_dot (IYDNAV) to 50 ft/s so the products stay in the
//           word. Not valid: wings level (gnc-notes C12).
//   DECRAB  IDLRAP = (IKRDCB LIMIT(IRWHDG - IPSIA, 15 deg))/1000: the rudder (nose right) that
//           yaws the heading to the runway's while LOCT's bank holds the centre line.

#include "avionics-fixed/approach.hpp"
#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/lateral.hpp"
#include "avionics-fixed/latint.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-fixed/vertical.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kRmls{"RMLS"};
inline constexpr fixed::Routine kLoct{"LOCT"};
inline constexpr fixed::Routine kDecrab{"DECRAB"};

namespace locapp {

using Deviation = stl::quantity_t<stl::ILCDEV>;
using CrossRate = stl::quantity_t<stl::IYDNAV>;

template <fixed::policy P>
bool engaged(fixed::CellBlock stl) {
  using namespace fixed::literals;
  using Number = fixed::value_t<decltype(fixed::bind<P>(stl::IRMODE, stl))>;
  return fixed::bind<P>(stl::IAPEN, stl) != 0_c &&
         fixed::bind<P>(stl::IRMODE, stl).read() == Number::template from_counts<mode::kLateralMls>();
}

// ILCDEV, ILCVLD and IHRNAV: the navigation estimate, else the MLS azimuth at the DME range (planar:
// tan AZ = right / forward, the slant range taken for the forward distance), else not valid.
template <fixed::policy P>
void deviation(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto ILCDEV = fixed::bind<P>(cell::ILCDEV, stl);
  auto ILCVLD = fixed::bind<P>(cell::ILCVLD, stl);
  auto IHRNAV = fixed::bind<P>(cell::IHRNAV, stl);
  if (fixed::bind<P>(cell::INAVIN, stl) != 0_c) {
    ILCDEV = fixed::bind<P>(cell::IYNAV, stl).read();
    ILCVLD = vertical::set<P>(ILCVLD);
    IHRNAV = vertical::set<P>(IHRNAV);
    return;
  }
  IHRNAV = 0_c;
  if (fixed::bind<P>(cell::IMLSOK, stl) == 0_c) {
    ILCVLD = 0_c;  // NO SOURCE: THE DEVIATION HELD, NOT VALID
    return;
  }
  using D = fixed::value_t<decltype(ILCDEV)>;
  ILCDEV = fixed::bind<P>(cell::IYMAZ, stl) +
           fixed::relabel<typename D::scale, typename D::unit>(
               (fixed::bind<P>(cell::IDMMLS, stl) * fixed::bind<P>(cell::ITANAZ, stl)) / 65536_c);
  ILCVLD = vertical::set<P>(ILCVLD);
}

// C9's intercept test on the closing rate c (the small-angle form: V_g sin(dpsi) = c, R_cap (1 - cos
// dpsi) = c^2 / (2 g tan phi_cap)): |e| <= (c^2/4096)/94 + c/128 + 5 counts of 4 ft, c in counts of
// 1/64 ft/s limited to 100 ft/s, the powers of two by the listing's shifts.
template <fixed::policy P>
bool intercepted(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using D = typename Deviation::with_policy<P>;
  using R = typename CrossRate::with_policy<P>;
  const D error = fixed::bind<P>(cell::ILCDEV, stl).read();
  const R rate = fixed::bind<P>(cell::IYDNAV, stl).read();
  const R closing = limited(error >= 0_c ? R{-rate} : rate, R::template from_counts<6400>());
  D reach = D::template from_counts<5>();  // 20 FT: THE BAND A PARALLEL APPROACH CAPTURES IN
  if (closing > 0_c) {
    const auto square = fixed::shift_right<12>(closing * closing);  // (FT/S)**2, RSHA'12
    reach = reach + fixed::relabel<typename D::scale, typename D::unit>(square / 94_c) +
            fixed::relabel<typename D::scale, typename D::unit>(fixed::shift_right<7>(closing));  // RSHAL'7
  }
  return abs(error) <= reach;
}

}  // namespace locapp

// LOCT: the track law on ILCDEV and IYDNAV, the integral through LATINT, the bank limit.
template <fixed::policy P>
void loct(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kLoct};
  auto IPHCOM = fixed::bind<P>(cell::IPHCOM, stl);
  if (fixed::bind<P>(cell::ILCVLD, stl) == 0_c) {
    // NOT VALID: WINGS LEVEL, THE INTEGRATOR STOPPED
    IPHCOM = 0_c;
    fixed::bind<P>(cell::IDZG5, stl) = 0_c;
    return;
  }
  using D = typename locapp::Deviation::with_policy<P>;
  using R = typename locapp::CrossRate::with_policy<P>;
  const auto error = limited(fixed::bind<P>(cell::ILCDEV, stl).read(), D::template from_counts<250>());  // 1000 FT
  const auto rate = limited(fixed::bind<P>(cell::IYDNAV, stl).read(), R::template from_counts<3200>());  // 50 FT/S
  using fixed::unit::deg;
  IPHCOM = -vertical::regard_as<deg, fixed::unit::ft>((error * fixed::bind<P>(cell::IKLCY, stl)) / 1000_c) -
           vertical::regard_as<deg, fixed::unit::ft_per_s>((rate * fixed::bind<P>(cell::IKLCYD, stl)) / 1000_c);
  // LATINT TAKES ITS INCREMENT IN AL: THE FORTRAN'S IAL, WHICH THE LISTING'S CALL LEAVES AS IT WAS
  auto IAL = fixed::bind<P>(cell::IAL, stl);
  const auto register_model = IAL.read();
  IAL = -vertical::regard_as<deg, fixed::unit::ft>((error * fixed::bind<P>(cell::ILATD1, stl)) / 1000_c);
  latint<P>(stl);
  IAL = register_model;
  const bool low = approach::wheel_height<P>(stl) <= fixed::bind<P>(cell::IHLCPL, stl).read();
  IPHCOM = limited(IPHCOM.read(), low ? fixed::bind<P>(cell::ILCPHL, stl).read() : fixed::bind<P>(cell::IPHHDL, stl).read());
}

// DECRAB: the rudder term to the runway heading, the short way round, limited before the gain.
template <fixed::policy P>
void decrab(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kDecrab};
  const auto error = heading_error(fixed::bind<P>(cell::IRWHDG, stl).read(), fixed::bind<P>(cell::IPSIA, stl).read());
  using H = std::remove_cvref_t<decltype(error)>;
  fixed::bind<P>(cell::IDLRAP, stl) =
      (limited(error, H::template from_counts<5400>()) * fixed::bind<P>(cell::IKRDCB, stl)) / 1000_c;  // 15 DEG
}

template <fixed::policy P>
void rmls(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kRmls};
  locapp::deviation<P>(stl);
  auto IDCRAB = fixed::bind<P>(cell::IDCRAB, stl);
  if (!locapp::engaged<P>(stl)) {
    // NOT ENGAGED: THE INTEGRATOR AND THE DECRAB PHASE CLEARED; ARMED, THE CAPTURE TEST
    IDCRAB = 0_c;
    fixed::bind<P>(cell::IZG5, stl) = 0_c;
    fixed::bind<P>(cell::IDZG5, stl) = 0_c;
    auto ILCPFG = fixed::bind<P>(cell::ILCPFG, stl);
    if (fixed::bind<P>(cell::IAPEN, stl) == 0_c) {
      ILCPFG = 0_c;
      return;
    }
    auto ILCARM = fixed::bind<P>(cell::ILCARM, stl);
    if (ILCARM == 0_c || fixed::bind<P>(cell::ILCVLD, stl) == 0_c || !locapp::intercepted<P>(stl)) return;
    ILCPFG = vertical::set<P>(ILCPFG);
    ILCARM = 0_c;
    return;
  }
  loct<P>(stl);
  if (approach::wheel_height<P>(stl) <= fixed::bind<P>(cell::IHDCRB, stl).read()) IDCRAB = vertical::set<P>(IDCRAB);
  if (IDCRAB == 0_c) {
    fixed::bind<P>(cell::IDLRAP, stl) = 0_c;
    return;
  }
  decrab<P>(stl);
}

SHARP_NEWFI_EXTERN(rmls);
SHARP_NEWFI_EXTERN(loct);
SHARP_NEWFI_EXTERN(decrab);

}  // namespace sharp::avionics_fixed
