#pragma once
// The vertical autopilot modes in NEWFI form (reconstruction after gnc-notes C8, C9 and A4,
// docs/autopilot-vertical.md): altitude hold ALTHLD (mode 6), altitude select ALTSEL (7), flight-path
// angle hold FPAHLD (8) and select FPASEL (10), go-around pitch GOARND (16). Each commands the pitch
// attitude ITHCOM that PITATT follows, as
//   ITHCOM = LIMIT(P + THETA_REF + I, ITHCML)
// with P its proportional term and I its integral. A law is engaged when the autopilot is (IAPEN)
// and IPMODE has its number. Not engaged it writes no ITHCOM: its integral is 0 and THETA_REF is
// ITHCOM - P of the present values, so engaging continues the command without a jump (gnc-notes C12,
// the Sperry coupler's synchronising mode of A4).
//   ALTHLD  E = LIMIT(IALTRF - IZCG, 250 ft),  P = IKALTO E - IKAH1 IHDTCM,  I += IKGALT E at 16 times
//           the resolution (IALTIN, limited to 10 deg), I/16 in the command
//           (not engaged, IALTRF follows IZCG, or is IALTSA once ALTSEL has captured it: IALCAP)
//           THE BACKSIDE (IBKSID set while IDLFLP >= IBKFLP and IATENG is 3, IAS hold): the elevator
//           on the speed, P = IKBVD IASDOT/10000 - IKBV IVCERR/1000 + IKBH (the P above)/1000,
//           I += IKBX ITHRTE/1000 - RND(IKBVI IVCERR) (the throttle's crossfeed, the speed integral);
//           TASS's throttle holds the path errors IBKHE = E, IBKHDE = IHDTCM that the altitude term
//           writes. On a change of arrangement THETA_REF = ITHCOM - the new P and I = 0, so the command
//           continues.
//   ALTSEL  D = LIMIT(IALTSA - IZCG, 1000 ft),  the h-dot command IHHCMD steps by at most IHDSTP a
//           frame toward LIMIT(IKCAP D, IVSLIM): the climb or descent at a limited vertical speed,
//           then the asymptotic capture D/K_cap; IALFLG is latched when |D| <= K_cap |IHDTCM| and
//           IALCAP set within IALBND of IALTSA. P = IKAH1 (IHHCMD - IHDTCM), I += IKHDI (same)
//   FPA     GAMMA = IHDTCM / MAX(IVGND, 40 ft/s) in rad at 20626 counts, taken as deg x 360
//           P = IKGAMA (GAMMA_C - GAMMA), I += IGAMAI (same); GAMMA_C is IFPREF (FPAHLD, the
//           present FPA when engaged), IGACMD stepping toward IFPADS at IFPARL (FPASEL)
//   GOARND  ITHCOM steps toward ITHGA at ITHRTL while IHDTCM < 0; once the sink is arrested
//           (IGACLB latched) the FPA law on IGAGC, stepping from the present FPA toward IGAMGA.
//   SPEED PROTECTION, at the end of GOARND (the last law of the vertical frame), for all five:
//           IVPRTH steps by at most ITHRTL a frame toward LIMIT(IKVPR LIMIT(MAX(IVPROT - ICAS, 0), 20 kt), 2 ITHCML),
//           0 while no vertical mode is engaged; IVPCMD = ITHCOM, then ITHCOM = LIMIT(ITHCOM - IVPRTH,
//           ITHCML). The laws synchronise (and GOARND steps) on the unprotected command IVPCMD.

#include <ratio>
#include <type_traits>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

namespace vertical {

using Angle = stl::quantity_t<stl::ITHCOM>;
using Altitude = stl::quantity_t<stl::IZCG>;
using AltitudeRate = stl::quantity_t<stl::IHDTCM>;
using Mode = stl::quantity_t<stl::IPMODE>;

// The table names no unit deg/ft, deg/(ft/s) or 1/s: those gains are held as unit 1 at the scale that
// makes their product the result's counts, and the product (of unit From) is taken as unit To here,
// once per term, its scale unchanged.
template <class To, class From, class X>
constexpr auto regard_as(const X& x) {
  using T = fixed::value_t<X>;
  static_assert(std::is_same_v<typename T::unit, From>, "the product of the gain has the unit expected");
  return fixed::relabel<typename T::scale, To>(x);
}

// 20626 counts per rad, the radian at 360 per deg to 23 ppm (20626.48): the same word.
template <class X>
constexpr auto radians_as_angle(const X& x) {
  using T = fixed::value_t<X>;
  static_assert(std::is_same_v<typename T::unit, fixed::unit::one> &&
                    std::ratio_equal_v<typename T::scale, std::ratio<20626>>,
                "an angle from a ratio is a ratio at 20626 per rad");
  return fixed::relabel<std::ratio<360>, fixed::unit::deg>(x);
}

template <fixed::policy P, int Number>
bool engaged(fixed::CellBlock stl) {
  using namespace fixed::literals;
  if (fixed::bind<P>(stl::IAPEN, stl) == 0_c) return false;
  return fixed::bind<P>(stl::IPMODE, stl) == Mode::with_policy<P>::template from_counts<Number>();
}

// The command the engaged law gave before the speed protection took IVPRTH from it (IVPCMD, the last
// frame's): what a law synchronises to, so that a change of vertical mode at low speed does not take
// the reduction twice, whether the law runs before or after the engaged one.
template <fixed::policy P>
Angle::with_policy<P> unprotected_command(fixed::CellBlock stl) {
  return fixed::bind<P>(stl::IVPCMD, stl).read();
}

template <fixed::policy P>
bool any_engaged(fixed::CellBlock stl) {
  return engaged<P, 6>(stl) || engaged<P, 7>(stl) || engaged<P, 8>(stl) || engaged<P, 10>(stl) ||
         engaged<P, 16>(stl);
}

// Below IVPROT the pitch command gives up IKVPR deg per kt of the deficit, so that the aircraft trades
// height for speed instead of stalling; the reduction moves at ITHRTL, so engaging does not jump.
template <fixed::policy P>
void speed_protection(fixed::CellBlock stl) {
  using namespace fixed::literals;
  auto IVPRTH = fixed::bind<P>(stl::IVPRTH, stl);
  auto ITHCOM = fixed::bind<P>(stl::ITHCOM, stl);
  fixed::bind<P>(stl::IVPCMD, stl) = ITHCOM.read();
  if (!any_engaged<P>(stl)) {
    IVPRTH = 0_c;
    return;
  }
  const auto limit = fixed::bind<P>(stl::ITHCML, stl).read();
  const auto deficit = fixed::bind<P>(stl::IVPROT, stl) - fixed::bind<P>(stl::ICAS, stl);
  using Speed = fixed::value_t<std::remove_cvref_t<decltype(deficit)>>;
  constexpr Speed kShortfallLimit = Speed::template from_counts<2000>();  // 20 kt: the product stays in the word
  const Speed shortfall = deficit < 0_c ? Speed::template from_counts<0>() : Speed{deficit};
  const auto reduction = (limited(shortfall, kShortfallLimit) * fixed::bind<P>(stl::IKVPR, stl)) / 1000_c;
  // Up to twice ITHCML: from a law's +ITHCML to -ITHCML.
  const auto target = limited(regard_as<fixed::unit::deg, fixed::unit::kt>(reduction), limit + limit);
  IVPRTH = limited(target - IVPRTH, per_frame(fixed::bind<P>(stl::ITHRTL, stl))) + IVPRTH;
  ITHCOM = limited(ITHCOM - IVPRTH, limit);
}

template <fixed::policy P>
auto set(const auto& discrete) {
  return set_discrete<fixed::value_t<std::remove_cvref_t<decltype(discrete)>>>();
}

// GAMMA = IHDTCM x 20626 / MAX(IVGND, 40 ft/s): the small angle of the path, tan gamma = h-dot / V_g.
template <fixed::policy P>
Angle::with_policy<P> flight_path_angle(fixed::CellBlock stl) {
  using namespace fixed::literals;
  using Speed = fixed::value_t<decltype(fixed::bind<P>(stl::IVGND, stl))>;
  constexpr Speed kLowest = Speed::template from_counts<4000>();  // 40 ft/s
  const auto IVGND = fixed::bind<P>(stl::IVGND, stl);
  const auto IHDTCM = fixed::bind<P>(stl::IHDTCM, stl);
  const Speed speed = IVGND < kLowest ? kLowest : IVGND.read();
  return radians_as_angle((IHDTCM * 20626_c) / speed);
}

template <fixed::policy P>
struct PitchCommand {
  Angle::with_policy<P> command, increment;
};

// The FPA law: P = IKGAMA (GAMMA_C - GAMMA)/1000, the increment RND(IGAMAI (GAMMA_C - GAMMA)).
template <fixed::policy P>
PitchCommand<P> fpa_law(fixed::CellBlock stl, const Angle::with_policy<P>& gamma_command,
                        const Angle::with_policy<P>& gamma, const Angle::with_policy<P>& reference,
                        const Angle::with_policy<P>& integral) {
  using namespace fixed::literals;
  const auto error = gamma_command - gamma;
  const auto increment = fixed::round_upper(error * fixed::bind<P>(stl::IGAMAI, stl));
  const auto command = ((error * fixed::bind<P>(stl::IKGAMA, stl)) / 1000_c + reference) + integral;
  return {limited(command, fixed::bind<P>(stl::ITHCML, stl).read()), increment};
}

// The altitude laws' P: IKALTO IBKHE/1000 - IKAH1 IBKHDE/1000, on the path errors of the cells.
template <fixed::policy P>
Angle::with_policy<P> path_term(fixed::CellBlock stl) {
  using namespace fixed::literals;
  using fixed::unit::deg;
  const auto height = regard_as<deg, fixed::unit::ft>((fixed::bind<P>(stl::IBKHE, stl) * fixed::bind<P>(stl::IKALTO, stl)) / 1000_c);
  const auto rate = regard_as<deg, fixed::unit::ft_per_s>(
      (fixed::bind<P>(stl::IBKHDE, stl) * fixed::bind<P>(stl::IKAH1, stl)) / 1000_c);
  return height - rate;
}

// ALTHLD's P with its E: the path errors from its reference, IBKHE = LIMIT(IALTRF - IZCG, 250 ft) and
// IBKHDE = IHDTCM, written where TASS's backside throttle reads them.
template <fixed::policy P>
struct AltitudeTerm {
  Altitude::with_policy<P> error;
  Angle::with_policy<P> term;
};

template <fixed::policy P>
AltitudeTerm<P> altitude_term(fixed::CellBlock stl) {
  constexpr auto kErrorLimit = Altitude::with_policy<P>::template from_counts<1000>();  // 250 ft
  auto IBKHE = fixed::bind<P>(stl::IBKHE, stl);
  IBKHE = limited(fixed::bind<P>(stl::IALTRF, stl) - fixed::bind<P>(stl::IZCG, stl), kErrorLimit);
  fixed::bind<P>(stl::IBKHDE, stl) = fixed::bind<P>(stl::IHDTCM, stl).read();
  return {IBKHE.read(), path_term<P>(stl)};
}

// The backside (gnc-notes C9): from the flap threshold IBKFLP on, with the autothrottle in IAS hold
// (IATENG 3), the altitude hold's elevator holds the speed and TASS's throttle the altitude. IAS select
// flies its speed change on the frontside (the autothrottle); the backside takes over when it holds.
template <fixed::policy P>
bool backside(fixed::CellBlock stl) {
  using SpeedMode = stl::quantity_t<stl::IATENG>::with_policy<P>;
  const bool holding = fixed::bind<P>(stl::IATENG, stl) == SpeedMode::template from_counts<3>();
  return holding && fixed::bind<P>(stl::IDLFLP, stl) >= fixed::bind<P>(stl::IBKFLP, stl).read();
}

// The backside's P: IKBVD IASDOT/10000 - IKBV IVCERR/1000 + `share`: less pitch for a speed below the
// reference (IVCERR, TASS's of the last frame), more for a speed rising, and the share of the path
// term the law keeps on the elevator, which acts on the gusts faster than the throttle.
template <fixed::policy P>
Angle::with_policy<P> backside_term(fixed::CellBlock stl, const Angle::with_policy<P>& share) {
  using namespace fixed::literals;
  using fixed::unit::deg;
  const auto error = regard_as<deg, fixed::unit::kt>(
      (fixed::bind<P>(stl::IVCERR, stl) * fixed::bind<P>(stl::IKBV, stl)) / 1000_c);
  const auto rate = regard_as<deg, fixed::unit::g>(
      (fixed::bind<P>(stl::IASDOT, stl) * fixed::bind<P>(stl::IKBVD, stl)) / 10000_c);
  return (rate - error) + share;
}

// ALTHLD's: the share IKBH/1000 of its altitude term.
template <fixed::policy P>
Angle::with_policy<P> backside_term(fixed::CellBlock stl) {
  using namespace fixed::literals;
  return backside_term<P>(stl, (altitude_term<P>(stl).term * fixed::bind<P>(stl::IKBH, stl)) / 1000_c);
}

// The backside of the path laws (AP4DVT, PAMLS; gnc-notes C9): from the flap threshold IBKFLP on, with
// the autothrottle holding a speed (IAS hold 3, or IAS select 4: the 4D speed in full auto).
template <fixed::policy P>
bool path_backside(fixed::CellBlock stl) {
  using SpeedMode = stl::quantity_t<stl::IATENG>::with_policy<P>;
  const auto IATENG = fixed::bind<P>(stl::IATENG, stl);
  const bool speed = IATENG == SpeedMode::template from_counts<3>() || IATENG == SpeedMode::template from_counts<4>();
  return speed && fixed::bind<P>(stl::IDLFLP, stl) >= fixed::bind<P>(stl::IBKFLP, stl).read();
}

// A path law's backside P: the share IKBPH/1000 of its own P `term` on the elevator.
template <fixed::policy P>
Angle::with_policy<P> path_backside_term(fixed::CellBlock stl, const Angle::with_policy<P>& term) {
  using namespace fixed::literals;
  return backside_term<P>(stl, (term * fixed::bind<P>(stl::IKBPH, stl)) / 1000_c);
}

// The backside's integral (at 16 times ITHCOM's resolution, 5760 per deg): the throttle's crossfeed
// IKBX ITHRTE/1000 less RND(IKBVI IVCERR), limited to 10 deg. The throttle's rate at 288 per deg/s is
// its motion over the frame (0.05 s) at 5760 per deg.
template <fixed::policy P, class Integral>
Integral backside_integral(fixed::CellBlock stl, const Integral& integral) {
  constexpr auto kIntegralLimit = Integral::template from_counts<57600>();  // 10 deg
  const auto crossfeed = fixed::relabel<typename Integral::scale, fixed::unit::deg>(
      (fixed::bind<P>(stl::ITHRTE, stl) * fixed::bind<P>(stl::IKBX, stl)) / fixed::Constant<1000>{});
  const auto increment = regard_as<fixed::unit::deg, fixed::unit::kt>(
      fixed::round_upper(fixed::bind<P>(stl::IVCERR, stl) * fixed::bind<P>(stl::IKBVI, stl)));
  return limited((crossfeed + integral) - increment, kIntegralLimit);
}

// ALTHLD's P in the arrangement `back`.
template <fixed::policy P>
Angle::with_policy<P> althld_term(fixed::CellBlock stl, bool back) {
  return back ? backside_term<P>(stl) : altitude_term<P>(stl).term;
}

}  // namespace vertical

inline constexpr fixed::Routine kAlthld{"ALTHLD"};
inline constexpr fixed::Routine kAltsel{"ALTSEL"};
inline constexpr fixed::Routine kFpahld{"FPAHLD"};
inline constexpr fixed::Routine kFpasel{"FPASEL"};
inline constexpr fixed::Routine kGoarnd{"GOARND"};

template <fixed::policy P>
void althld(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAlthld};
  auto ITHCOM = fixed::bind<P>(cell::ITHCOM, stl);
  auto IALTHR = fixed::bind<P>(cell::IALTHR, stl);
  auto IALTIN = fixed::bind<P>(cell::IALTIN, stl);
  auto IBKSID = fixed::bind<P>(cell::IBKSID, stl);
  if (!vertical::engaged<P, 6>(stl)) {
    // NOT ENGAGED: THE REFERENCE IS THE PRESENT ALTITUDE, OR THE ONE ALTITUDE SELECT CAPTURED
    IBKSID = 0_c;
    auto IALTRF = fixed::bind<P>(cell::IALTRF, stl);
    IALTRF = fixed::bind<P>(cell::IALCAP, stl) == 0_c ? fixed::bind<P>(cell::IZCG, stl).read()
                                                       : fixed::bind<P>(cell::IALTSA, stl).read();
    IALTHR = vertical::unprotected_command<P>(stl) - vertical::altitude_term<P>(stl).term;
    IALTIN = 0_c;
    return;
  }
  const bool back = vertical::backside<P>(stl);
  if (back != (IBKSID != 0_c)) {
    // THE ARRANGEMENT CHANGES: THE NEW ONE CONTINUES THE PRESENT COMMAND
    if (back)
      IBKSID = vertical::set<P>(IBKSID);
    else
      IBKSID = 0_c;
    IALTHR = vertical::unprotected_command<P>(stl) - vertical::althld_term<P>(stl, back);
    IALTIN = 0_c;
  }
  if (back) {
    // THE BACKSIDE: THE ELEVATOR ON THE SPEED, ITS INTEGRAL AND THE THROTTLE'S CROSSFEED IN ALTIN
    IALTIN = vertical::backside_integral<P>(stl, IALTIN.read());
    ITHCOM = limited((vertical::backside_term<P>(stl) + IALTHR) + fixed::shift_right<4>(IALTIN),
                     fixed::bind<P>(cell::ITHCML, stl).read());
    return;
  }
  using Integral = fixed::value_t<decltype(IALTIN)>;
  constexpr auto kIntegralLimit = Integral::template from_counts<57600>();  // 10 deg
  const auto altitude = vertical::altitude_term<P>(stl);
  const auto increment = vertical::regard_as<fixed::unit::deg, fixed::unit::ft>(
      fixed::round_upper(altitude.error * fixed::bind<P>(cell::IKGALT, stl)));
  IALTIN = limited(increment + IALTIN, kIntegralLimit);
  ITHCOM = limited((altitude.term + IALTHR) + fixed::shift_right<4>(IALTIN), fixed::bind<P>(cell::ITHCML, stl).read());
}

template <fixed::policy P>
void altsel(fixed::CellBlock stl) {
  using namespace fixed::literals;
  using fixed::unit::deg;
  using fixed::unit::ft_per_s;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAltsel};
  auto ITHCOM = fixed::bind<P>(cell::ITHCOM, stl);
  auto IHHCMD = fixed::bind<P>(cell::IHHCMD, stl);
  auto IALFLG = fixed::bind<P>(cell::IALFLG, stl);
  auto IALCAP = fixed::bind<P>(cell::IALCAP, stl);
  auto IALSTR = fixed::bind<P>(cell::IALSTR, stl);
  auto IZALS = fixed::bind<P>(cell::IZALS, stl);
  auto IDZALS = fixed::bind<P>(cell::IDZALS, stl);
  const auto IHDTCM = fixed::bind<P>(cell::IHDTCM, stl);
  if (!vertical::engaged<P, 7>(stl)) {
    // NOT ENGAGED: THE H-DOT COMMAND FOLLOWS H-DOT, NOTHING CAPTURED
    IHHCMD = IHDTCM;
    IALFLG = 0_c;
    IALCAP = 0_c;
    IALSTR = vertical::unprotected_command<P>(stl);
    IZALS = 0_c;
    IDZALS = 0_c;
    return;
  }
  constexpr auto kDistanceLimit = vertical::Altitude::with_policy<P>::template from_counts<4000>();  // 1000 ft
  const auto distance =
      limited(fixed::bind<P>(cell::IALTSA, stl) - fixed::bind<P>(cell::IZCG, stl), kDistanceLimit);
  const auto asymptotic =
      vertical::regard_as<ft_per_s, fixed::unit::ft>((distance * fixed::bind<P>(cell::IKCAP, stl)) / 1000_c);
  if (abs(IHDTCM.read()) >= abs(asymptotic)) IALFLG = vertical::set<P>(IALFLG);  // |D| <= K_cap |H-DOT|
  if (IALFLG != 0_c && fixed::bind<P>(cell::IALBND, stl) >= abs(distance)) IALCAP = vertical::set<P>(IALCAP);
  const auto target = limited(asymptotic, fixed::bind<P>(cell::IVSLIM, stl).read());
  IHHCMD = limited(target - IHHCMD, fixed::bind<P>(cell::IHDSTP, stl).read()) + IHHCMD;
  const auto rate_error = IHHCMD - IHDTCM;
  IDZALS = vertical::regard_as<deg, ft_per_s>(fixed::round_upper(rate_error * fixed::bind<P>(cell::IKHDI, stl)));
  const auto term = vertical::regard_as<deg, ft_per_s>((rate_error * fixed::bind<P>(cell::IKAH1, stl)) / 1000_c);
  ITHCOM = limited((term + IALSTR) + IZALS, fixed::bind<P>(cell::ITHCML, stl).read());
}

template <fixed::policy P>
void fpahld(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kFpahld};
  auto ITHCOM = fixed::bind<P>(cell::ITHCOM, stl);
  auto IFPREF = fixed::bind<P>(cell::IFPREF, stl);
  auto IFPHTR = fixed::bind<P>(cell::IFPHTR, stl);
  auto IZFPH = fixed::bind<P>(cell::IZFPH, stl);
  auto IDZFPH = fixed::bind<P>(cell::IDZFPH, stl);
  const auto gamma = vertical::flight_path_angle<P>(stl);
  if (!vertical::engaged<P, 8>(stl)) {
    // NOT ENGAGED: THE REFERENCE IS THE PRESENT FLIGHT-PATH ANGLE
    IFPREF = gamma;
    IFPHTR = vertical::unprotected_command<P>(stl);
    IZFPH = 0_c;
    IDZFPH = 0_c;
    return;
  }
  const auto law = vertical::fpa_law<P>(stl, IFPREF, gamma, IFPHTR, IZFPH);
  ITHCOM = law.command;
  IDZFPH = law.increment;
}

template <fixed::policy P>
void fpasel(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kFpasel};
  auto ITHCOM = fixed::bind<P>(cell::ITHCOM, stl);
  auto IGACMD = fixed::bind<P>(cell::IGACMD, stl);
  auto IFPSTR = fixed::bind<P>(cell::IFPSTR, stl);
  auto IZFPS = fixed::bind<P>(cell::IZFPS, stl);
  auto IDZFPS = fixed::bind<P>(cell::IDZFPS, stl);
  const auto gamma = vertical::flight_path_angle<P>(stl);
  if (!vertical::engaged<P, 10>(stl)) {
    // NOT ENGAGED: THE COMMAND IS THE PRESENT FLIGHT-PATH ANGLE
    IGACMD = gamma;
    IFPSTR = vertical::unprotected_command<P>(stl);
    IZFPS = 0_c;
    IDZFPS = 0_c;
    return;
  }
  IGACMD = limited(fixed::bind<P>(cell::IFPADS, stl) - IGACMD, per_frame(fixed::bind<P>(cell::IFPARL, stl))) + IGACMD;
  const auto law = vertical::fpa_law<P>(stl, IGACMD, gamma, IFPSTR, IZFPS);
  ITHCOM = law.command;
  IDZFPS = law.increment;
}

namespace vertical {

template <fixed::policy P>
void goarnd_law(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto ITHCOM = fixed::bind<P>(cell::ITHCOM, stl);
  auto IGACLB = fixed::bind<P>(cell::IGACLB, stl);
  auto IGAGC = fixed::bind<P>(cell::IGAGC, stl);
  auto IGATHR = fixed::bind<P>(cell::IGATHR, stl);
  auto IGAINT = fixed::bind<P>(cell::IGAINT, stl);
  const auto gamma = vertical::flight_path_angle<P>(stl);
  const auto synchronise = [&] {
    IGAGC = gamma;
    IGATHR = vertical::unprotected_command<P>(stl);
    IGAINT = 0_c;
  };
  if (!vertical::engaged<P, 16>(stl)) {
    // NOT ENGAGED: NO CLIMB YET, THE CLIMB'S COMMANDS FOLLOW THE PRESENT ONES
    IGACLB = 0_c;
    synchronise();
    return;
  }
  if (IGACLB == 0_c) {
    if (fixed::bind<P>(cell::IHDTCM, stl) < 0_c) {
      // STILL SINKING: PITCH UP TO THE GO-AROUND ATTITUDE AT THE COMMAND RATE
      const auto unprotected = vertical::unprotected_command<P>(stl);
      ITHCOM = limited(fixed::bind<P>(cell::ITHGA, stl) - unprotected, per_frame(fixed::bind<P>(cell::ITHRTL, stl))) +
               unprotected;
      return;
    }
    IGACLB = vertical::set<P>(IGACLB);  // THE SINK IS ARRESTED: CLIMB ON THE FLIGHT-PATH ANGLE
    synchronise();
  }
  IGAGC = limited(fixed::bind<P>(cell::IGAMGA, stl) - IGAGC, per_frame(fixed::bind<P>(cell::IFPARL, stl))) + IGAGC;
  const auto law = vertical::fpa_law<P>(stl, IGAGC, gamma, IGATHR, IGAINT);
  ITHCOM = law.command;
  IGAINT = limited(law.increment + IGAINT, fixed::bind<P>(cell::ITHCML, stl).read());
}

}  // namespace vertical

template <fixed::policy P>
void goarnd(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kGoarnd};
  vertical::goarnd_law<P>(stl);
  vertical::speed_protection<P>(stl);
}

SHARP_NEWFI_EXTERN(althld);
SHARP_NEWFI_EXTERN(altsel);
SHARP_NEWFI_EXTERN(fpahld);
SHARP_NEWFI_EXTERN(fpasel);
SHARP_NEWFI_EXTERN(goarnd);

}  // namespace sharp::avionics_fixed
