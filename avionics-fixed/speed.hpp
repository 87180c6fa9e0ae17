#pragma once
// The autothrottle (TASS, the speed law of Fig. 5.3; TASH, the servo loop of Fig. 5.4) and the flap
// routine FLAPS in NEWFI form (reconstruction after gnc-notes C9-C11 and A4, docs/autothrottle.md).
//
// TASS, every frame: the complementary filter of the airspeed
//   E       = ICAS x 4 - IASFLT                         kt x 400
//   IASDOT  = IACCXB x 10 - ITHETA x 10000/20626 + (E x IKVF)/10000     V-hat-dot in g x 10000
//             (g sin(theta) ~ theta in rad, in g)
//   IASFLT  = RND(IASDOT x 9994) + IASFLT               V-hat += V-hat-dot x 50 ms, kt x 400
// then by the autothrottle mode IATENG: 16 go-around, IATRC = IATGAR (full rate to the stop);
// 3 IAS hold (target IASPSP) or 4 IAS select (target IASDSP, IASPSP follows the reference):
//   V'C     = TARGET - IASREF                            the speed command not yet passed
//   IDZC(18)= LIMIT(V'C, IASRTL) x 10                    INTEGC moves IASREF = IZC(18) by it / 10
//   VCERR   = IASREF - ICAS
//   switch  = |V'C| < IVCSW  .OR. IASDOT, VCERR non-zero of opposite signs   (Fig. 5.3)
//   IATINT  = LIMIT(RND(VCERR x IKATI) + IATINT, IATIL)       only with the switch closed
//   IATRC   = LIMIT((VCERR x IKATP)/4000 + IATINT/100 - (IASDOT x IKATD)/20984, IATRTL)
//   or, on the backside (IBKSID set by ALTHLD or AP4DVT: the elevator holds the speed), the throttle on
//   the path: IATRC = LIMIT((IBKHE x IKBTH)/1000 - (IBKHDE x IKBTD)/1000, IATRTL), the law's errors
// and otherwise (off) the filter follows ICAS and IATRC = 0. Off and in go-around the reference,
// the setpoint and the integral synchronise to the present airspeed, so engaging is transient-free.
//
// TASH: IDLTQC = IATRC limited to the D/A range, or 0 when the throttle sits at the stop it drives
// toward (IDS411 clear: at the maximum; IDS45 clear: at the minimum).
//
// FLAPS: the command IDLFCS = IFLPVL. Autopilot not engaged (IAPEN clear): IFLPVL follows the flap
// position IDLFLP (hold from engagement on). In go-around (IPMODE 16) with a positive climb
// (IHDTCM > 0) a setting above IFLGA becomes IFLGA, and the schedule is deselected (hold).
// Schedule selected (IFLPSN set): the stage IFLAP1 steps toward IASREF's one with a hysteresis
// of IFLHYS about the breakpoints IFLSPD, and IFLPVL = IFLANG(IFLAP1); otherwise the stage follows
// IASREF without hysteresis, so selecting the schedule starts from the present speed's stage.

#include <ratio>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/pitch.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kTass{"TASS"};
inline constexpr fixed::Routine kTash{"TASH"};
inline constexpr fixed::Routine kFlaps{"FLAPS"};

// The mode numbers of IATENG and IPMODE (ID(n+1) is mode n, Appendix B-3; 16 the go-around).
inline constexpr int kIasHold = 3;
inline constexpr int kIasSelect = 4;
inline constexpr int kGoAround = 16;
// The flap schedule's stages: IFLANG(1..4), between the breakpoints IFLSPD(1..3).
inline constexpr int kFlapStages = 4;

namespace detail {

template <int N, class X>
constexpr auto constant_like(const X&) {
  return fixed::value_t<X>::template from_counts<N>();
}

// The complementary filter of the airspeed (gnc-notes C10): V-hat-dot, then V-hat.
template <fixed::policy P>
void speed_filter(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto ICAS = fixed::bind<P>(cell::ICAS, stl);
  auto IASFLT = fixed::bind<P>(cell::IASFLT, stl);
  auto IASDOT = fixed::bind<P>(cell::IASDOT, stl);
  const auto error = fixed::rescale<std::ratio<400>>(ICAS) - IASFLT;
  const auto correction =
      fixed::relabel<std::ratio<10000>, fixed::unit::g>((error * fixed::bind<P>(cell::IKVF, stl)) / 10000_c);
  // g sin(theta) in g is sin(theta), taken as theta in rad: 360 x 57.2958 counts per rad, divided
  // straight into IASDOT's 10000 per g so that its truncation is one count, not ten.
  const auto gravity =
      fixed::relabel<std::ratio<10000>, fixed::unit::g>((fixed::bind<P>(cell::ITHETA, stl) * 10000_c) / 20626_c);
  IASDOT = fixed::rescale<std::ratio<10000>>(fixed::bind<P>(cell::IACCXB, stl)) - gravity + correction;
  // 50 ms of 19.0626 kt/s per g, at 400 per kt and 10000 per g: x 0.0381252 = 9994 / 2^18.
  IASFLT = fixed::relabel<std::ratio<400>, fixed::unit::kt>(fixed::round_upper(IASDOT * 9994_c)) + IASFLT;
}

// Not engaged in a speed mode: the reference, the setpoint and the integral follow the airspeed.
template <fixed::policy P>
void speed_synchronise(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  const auto ICAS = fixed::bind<P>(cell::ICAS, stl);
  auto IASREF = fixed::bind<P>(cell::IASREF, stl);
  using Reference = fixed::value_t<decltype(IASREF)>;
  IASREF = fixed::relabel<typename Reference::scale, typename Reference::unit>(ICAS.read());
  fixed::bind_array<P>(cell::IDZC, stl)(18) = fixed::Constant<0>{};
  fixed::bind<P>(cell::IASPSP, stl) = ICAS.read();
  fixed::bind<P>(cell::IVCERR, stl) = fixed::Constant<0>{};
  fixed::bind<P>(cell::IATINT, stl) = fixed::Constant<0>{};
  fixed::bind<P>(cell::IATSW, stl) = fixed::Constant<0>{};
}

// Fig. 5.3's switch: (1) |V'C| < IVCSW, or (2)/(3) the acceleration opposes the speed error.
template <class Pending, class Threshold, class Rate, class Error>
bool integrator_switch(const Pending& pending, const Threshold& threshold, const Rate& rate, const Error& error) {
  using namespace fixed::literals;
  if (abs(pending) < threshold) return true;
  if (rate == 0_c) return false;
  if (error == 0_c) return false;
  if (rate < 0_c) return error > 0_c;
  return error < 0_c;
}

// The backside (IBKSID, set by ALTHLD or AP4DVT: the elevator holds the speed): the throttle rate on
// the path errors that law wrote, IATRC = LIMIT((IBKHE x IKBTH)/1000 - (IBKHDE x IKBTD)/1000, IATRTL),
// the speed integral held at 0 (the elevator's integral takes its place).
template <fixed::policy P>
void backside_throttle(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Command = stl::quantity_t<cell::IATRC>::with_policy<P>;
  fixed::bind<P>(cell::IATSW, stl) = fixed::Constant<0>{};
  fixed::bind<P>(cell::IATINT, stl) = fixed::Constant<0>{};
  const auto height = fixed::relabel<typename Command::scale, typename Command::unit>(
      (fixed::bind<P>(cell::IBKHE, stl) * fixed::bind<P>(cell::IKBTH, stl)) / 1000_c);
  const auto rate = fixed::relabel<typename Command::scale, typename Command::unit>(
      (fixed::bind<P>(cell::IBKHDE, stl) * fixed::bind<P>(cell::IKBTD, stl)) / 1000_c);
  fixed::bind<P>(cell::IATRC, stl) = limited(height - rate, fixed::bind<P>(cell::IATRTL, stl).read());
}

// The speed law engaged: the reference rate-limited to its target, the switched integral, the
// throttle rate command.
template <fixed::policy P>
void speed_law(fixed::CellBlock stl, bool select) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto ICAS = fixed::bind<P>(cell::ICAS, stl);
  const auto IASREF = fixed::bind<P>(cell::IASREF, stl);
  auto IASPSP = fixed::bind<P>(cell::IASPSP, stl);
  auto IVCERR = fixed::bind<P>(cell::IVCERR, stl);
  auto IATINT = fixed::bind<P>(cell::IATINT, stl);
  auto IATSW = fixed::bind<P>(cell::IATSW, stl);
  using Speed = fixed::value_t<decltype(ICAS)>;
  using Increment = fixed::value_t<decltype(fixed::bind_array<P>(cell::IDZC, stl)(18))>;
  using Rate = fixed::value_t<decltype(IATINT)>;
  using Command = stl::quantity_t<cell::IATRC>::with_policy<P>;

  const auto reference = fixed::relabel<typename Speed::scale, typename Speed::unit>(IASREF.read());
  if (select) IASPSP = reference;  // IAS HOLD THEN HOLDS THE PRESENT REFERENCE
  const Speed target = select ? fixed::bind<P>(cell::IASDSP, stl).read() : IASPSP.read();
  const auto pending = target - reference;
  const auto step = fixed::narrow(limited(pending, fixed::bind<P>(cell::IASRTL, stl).read()) * 10_c);
  fixed::bind_array<P>(cell::IDZC, stl)(18) =
      fixed::relabel<typename Increment::scale, typename Increment::unit>(step);
  IVCERR = reference - ICAS;
  if (!(fixed::bind<P>(cell::IBKSID, stl) == 0_c)) {
    backside_throttle<P>(stl);
    return;
  }

  const auto IASDOT = fixed::bind<P>(cell::IASDOT, stl);
  if (integrator_switch(pending, fixed::bind<P>(cell::IVCSW, stl).read(), IASDOT.read(), IVCERR.read())) {
    IATSW = set_discrete<fixed::value_t<decltype(IATSW)>>();
    const auto increment = fixed::relabel<typename Rate::scale, typename Rate::unit>(
        fixed::round_upper(IVCERR * fixed::bind<P>(cell::IKATI, stl)));
    IATINT = limited(increment + IATINT, fixed::bind<P>(cell::IATIL, stl).read());
  } else {
    IATSW = 0_c;
  }
  const auto proportional = fixed::relabel<typename Command::scale, typename Command::unit>(
      (IVCERR * fixed::bind<P>(cell::IKATP, stl)) / 4000_c);
  const auto damping = fixed::relabel<typename Command::scale, typename Command::unit>(
      (IASDOT * fixed::bind<P>(cell::IKATD, stl)) / 20984_c);
  const auto command = fixed::rescale<typename Command::scale>(IATINT) + proportional - damping;
  fixed::bind<P>(cell::IATRC, stl) = limited(command, fixed::bind<P>(cell::IATRTL, stl).read());
}

}  // namespace detail

template <fixed::policy P>
void tass(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kTass};
  detail::speed_filter<P>(stl);
  const auto mode = fixed::bind<P>(cell::IATENG, stl).read();
  auto IATRC = fixed::bind<P>(cell::IATRC, stl);
  if (mode == detail::constant_like<kGoAround>(mode)) {
    // GO-AROUND: FULL RATE TO THE MAXIMUM STOP
    IATRC = fixed::bind<P>(cell::IATGAR, stl).read();
    detail::speed_synchronise<P>(stl);
    return;
  }
  if (!(mode == detail::constant_like<kIasHold>(mode)) && !(mode == detail::constant_like<kIasSelect>(mode))) {
    // OFF: THE FILTER FOLLOWS THE AIRSPEED
    fixed::bind<P>(cell::IASFLT, stl) = fixed::rescale<std::ratio<400>>(fixed::bind<P>(cell::ICAS, stl).read());
    IATRC = fixed::Constant<0>{};
    detail::speed_synchronise<P>(stl);
    return;
  }
  detail::speed_law<P>(stl, mode == detail::constant_like<kIasSelect>(mode));
}

template <fixed::policy P>
void tash(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kTash};
  const auto rate = fixed::bind<P>(cell::IATRC, stl).read();
  auto IDLTQC = fixed::bind<P>(cell::IDLTQC, stl);
  using Command = fixed::value_t<decltype(IDLTQC)>;
  if (!(rate == 0_c)) {
    const bool stopped = rate < 0_c ? fixed::bind<P>(cell::IDS45, stl) == 0_c : fixed::bind<P>(cell::IDS411, stl) == 0_c;
    if (stopped) {
      IDLTQC = 0_c;
      return;
    }
  }
  IDLTQC = limited(rate, da_limit<Command>());
}

namespace detail {

// The stage of the reference airspeed without hysteresis: one past each breakpoint above it.
template <fixed::policy P, class Speed>
void flap_stage_follows(fixed::CellBlock stl, const Speed& reference) {
  namespace cell = sharp::stl;
  auto IFLAP1 = fixed::bind<P>(cell::IFLAP1, stl);
  const auto IFLSPD = fixed::bind_array<P>(cell::IFLSPD, stl);
  IFLAP1 = constant_like<1>(IFLAP1.read());
  using Stage = fixed::value_t<decltype(IFLAP1)>;
  for (int k = 1; k < kFlapStages; ++k)
    if (reference < IFLSPD(k).read()) IFLAP1 = Stage::from_word(*word::Word::from_int(k + 1));
}

// The stage one step toward the reference's, past a breakpoint by more than the hysteresis.
template <fixed::policy P, class Speed>
void flap_stage_steps(fixed::CellBlock stl, const Speed& reference) {
  namespace cell = sharp::stl;
  auto IFLAP1 = fixed::bind<P>(cell::IFLAP1, stl);
  const auto IFLSPD = fixed::bind_array<P>(cell::IFLSPD, stl);
  const auto IFLHYS = fixed::bind<P>(cell::IFLHYS, stl);
  const auto stage = IFLAP1.read();
  const int s = stage.counts();
  const auto one = constant_like<1>(stage);
  if (stage < constant_like<kFlapStages>(stage) && reference < IFLSPD(s) - IFLHYS) {
    IFLAP1 = stage + one;  // EXTEND
  } else if (one < stage && IFLSPD(s - 1) + IFLHYS < reference) {
    IFLAP1 = stage - one;  // RETRACT
  }
}

}  // namespace detail

template <fixed::policy P>
void flaps(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kFlaps};
  auto IFLPVL = fixed::bind<P>(cell::IFLPVL, stl);
  auto IFLPSN = fixed::bind<P>(cell::IFLPSN, stl);
  auto IDLFCS = fixed::bind<P>(cell::IDLFCS, stl);
  const auto IASREF = fixed::bind<P>(cell::IASREF, stl);
  using Speed = stl::quantity_t<cell::IASPSP>::with_policy<P>;
  const auto reference = fixed::relabel<typename Speed::scale, typename Speed::unit>(IASREF.read());

  if (fixed::bind<P>(cell::IAPEN, stl) == 0_c) {
    // NOT ENGAGED: THE COMMAND FOLLOWS THE FLAPS
    IFLPVL = fixed::bind<P>(cell::IDLFLP, stl).read();
  } else {
    // GO-AROUND: THE GO-AROUND SETTING AFTER POSITIVE CLIMB, HELD
    const auto IFLGA = fixed::bind<P>(cell::IFLGA, stl);
    const auto mode = fixed::bind<P>(cell::IPMODE, stl).read();
    if (mode == detail::constant_like<kGoAround>(mode) && fixed::bind<P>(cell::IHDTCM, stl) > 0_c &&
        IFLGA.read() < IFLPVL.read()) {
      IFLPSN = 0_c;
      IFLPVL = IFLGA.read();
    }
    if (!(IFLPSN == 0_c)) {
      // THE SCHEDULE
      detail::flap_stage_steps<P>(stl, reference);
      IFLPVL = fixed::bind_array<P>(cell::IFLANG, stl)(fixed::bind<P>(cell::IFLAP1, stl).read().counts()).read();
      IDLFCS = IFLPVL.read();
      return;
    }
  }
  detail::flap_stage_follows<P>(stl, reference);
  IDLFCS = IFLPVL.read();
}

SHARP_NEWFI_EXTERN(tass);
SHARP_NEWFI_EXTERN(tash);
SHARP_NEWFI_EXTERN(flaps);

}  // namespace sharp::avionics_fixed
