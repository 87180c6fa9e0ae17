#pragma once
// The roll attitude hold (ROLATT, Table 3.1's "Roll Autopilot") and the roll and yaw SAS (RYSAS,
// Table 3.1's "SAS (roll and yaw SAS)") in NEWFI form (reconstruction after gnc-notes C8,
// docs/routines.md). ROLATT is hold.hpp's law on the roll cells; with the attitude hold engaged
// (IAPEN):
//   IDZG(3) = LIMIT(IPHCOM - IZG(3), IPHIRL(1))  the step of the rate-limited command IZG(3),
//                                                which INTEGG integrates and limits to +-IYG(3)
//   E       = IZG(3) - IPHI                      the attitude error
//   IDZG(4) = RND(E * IKPHII)                    the increment of the integral IZG(4) (limit IYG(4))
//   IDLAAP  = (IKPHI * E)/1000 + IZG(4)          the autopilot's aileron command, deg x 360
// and otherwise the command and the integrator follow the attitude. With the SAS engaged (ISASEN):
//   DA      = IDLAAP - (IKPHDB * LIMIT(IPHDOT, 30 deg/s))/1000    the aileron command, deg x 360
//   IDLACS  = LIMIT(DA rescaled to 0.04893 deg per count, 2047)
//   Y       = IPSDOT - IWASH(1)/4                the washed-out yaw rate (IWASH(1) is kept at 4 times
//   IWASH(1)= IWASH(1) + (Y * 0.05 s)/ITWASH(1)   the rate's scale: the low-passed rate)
//   IDLRCS  = LIMIT(((IKR * LIMIT(Y, 30 deg/s))/1000 - (IKARI * DA)/1000 - IDLRAP) rescaled to 0.01728 deg per count,
//             2047)                        IDLRAP: the heading modes' rudder term (positive nose right)
// and otherwise IDLACS = IDLRCS = 0 with the washout following the yaw rate. Aileron is positive
// right wing down, rudder positive trailing edge left (nose left): the damper opposes the yaw rate,
// the interconnect the aileron's adverse yaw.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/hold.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/pitch.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kRolatt{"ROLATT"};
inline constexpr fixed::Routine kRysas{"RYSAS"};

template <fixed::policy P>
void rolatt(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kRolatt};
  attitude_hold<P>(stl, kRollHold);
}

// The yaw rate washout's time step: one 50 ms frame, at ITWASH's 1000 per s times the 4 by which
// IWASH(1)'s scale exceeds the rate's, so the quotient by ITWASH(1) is at IWASH(1)'s scale.
template <class Policy>
constexpr auto washout_step() {
  return fixed::Scaled<std::ratio<4000>, fixed::unit::s, Policy>::template from_counts<200>();
}

template <fixed::policy P>
void rysas(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kRysas};
  const auto ISASEN = fixed::bind<P>(cell::ISASEN, stl);
  const auto IPSDOT = fixed::bind<P>(cell::IPSDOT, stl);
  auto IDLACS = fixed::bind<P>(cell::IDLACS, stl);
  auto IDLRCS = fixed::bind<P>(cell::IDLRCS, stl);
  auto IWASHR = fixed::bind<P>(cell::IWASHR, stl);
  using Wash = fixed::value_t<decltype(IWASHR)>;

  if (ISASEN == 0_c) {
    IDLACS = 0_c;
    IDLRCS = 0_c;
    // THE WASHOUT FOLLOWS THE YAW RATE
    IWASHR = fixed::rescale<typename Wash::scale>(IPSDOT);
    return;
  }
  const auto IPHDOT = fixed::bind<P>(cell::IPHDOT, stl);
  const auto IKPHDB = fixed::bind<P>(cell::IKPHDB, stl);
  const auto IDLAAP = fixed::bind<P>(cell::IDLAAP, stl);
  const auto ITWSHR = fixed::bind<P>(cell::ITWSHR, stl);
  const auto IKR = fixed::bind<P>(cell::IKR, stl);
  const auto IKARI = fixed::bind<P>(cell::IKARI, stl);
  const auto IDLRAP = fixed::bind<P>(cell::IDLRAP, stl);
  using Rate = fixed::value_t<decltype(IPSDOT)>;

  // ROLL SAS
  const auto roll_rate = limited(IPHDOT.read(), fixed::value_t<decltype(IPHDOT)>::template from_counts<10800>());
  const auto aileron = IDLAAP - as_angle((roll_rate * IKPHDB) / 1000_c);
  IDLACS = servo_command<fixed::value_t<decltype(IDLACS)>>(aileron);
  // YAW DAMPER: THE WASHED-OUT YAW RATE, AND THE AILERON-RUDDER INTERCONNECT
  const auto washed = IPSDOT - fixed::rescale<typename Rate::scale>(IWASHR);
  IWASHR = (washed * washout_step<P>()) / ITWSHR + IWASHR;
  const auto interconnect = (aileron * IKARI) / 1000_c;
  // LIMITED TO 30 DEG/S BEFORE THE GAIN: THE QUOTIENT STAYS IN A WORD IN A DEPARTURE (IKR UP TO 12 S)
  const auto damped = limited(washed, Rate::template from_counts<10800>());
  const auto rudder = as_angle((damped * IKR) / 1000_c) - interconnect - IDLRAP;
  IDLRCS = servo_command<fixed::value_t<decltype(IDLRCS)>>(rudder);
}

SHARP_NEWFI_EXTERN(rolatt);
SHARP_NEWFI_EXTERN(rysas);

}  // namespace sharp::avionics_fixed
