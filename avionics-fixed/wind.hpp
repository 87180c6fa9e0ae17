#pragma once
// The air-data velocity AIRACC, the wind estimate WIND and the approach wind ILSWND in NEWFI form
// (Table 3.2's names; reconstruction after gnc-notes C4's air-data/wind branch, docs/navigation.md
// "AIRACC, WIND, ILSWND"). Velocities and winds at 64 per ft/s in runway axes, as IXDNAV.
//
// AIRACC: TAS and the climb rate at 64 per ft/s (ITAS x 35396/2**15, IHDTCM x 20972/2**15), the
// horizontal air speed VHAIR = SQRT(TAS**2 - HDOT**2) (V_TAS cos(gamma_a) of gnc-notes C4 with the air
// mass's vertical motion neglected), SINCOS of the heading from the runway axis IPSI (sideslip
// neglected), VXAIR = VHAIR cos PSI, VYAIR = VHAIR sin PSI (2**15, shifted 15).
//
// WIND, while a navaid is selected (INAVSL not 0; frozen in dead reckoning), COMFIL has initialised
// (INAVIN) and INAVFD frames have passed since its last switch (INAVSW): per axis the first-order
// lag w' = (v_nav - v_air - w)/tau_w, one frame's step being
//   S = (XDNAV - VXAIR - WNDX) + WNDXR,  Q = S / WNDTC (truncated),  WNDXR = S - Q WNDTC,  WNDX += Q,
// so that the remainder below a count is carried and the lag has no dead band; WNDTM counts the
// updated frames to WNDDL, and WNDVL is set once it has reached it.
//
// ILSWND: with WNDVL set, HDWND = -WNDX (headwind on the approach course, the runway axis), CRWND =
// WNDY, and the crab angle WCRAB = -CRWND/VHAIR rad (small-angle asin, x 20626 to 360 per deg) while
// VHAIR is at least 50 ft/s (else 0); with WNDVL clear all three are 0.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kAiracc{"AIRACC"};
inline constexpr fixed::Routine kWind{"WIND"};
inline constexpr fixed::Routine kIlswnd{"ILSWND"};

namespace detail {

template <fixed::policy P>
using AirSpeed = stl::quantity_t<stl::IVHAIR>::with_policy<P>;  // 64 per ft/s

// One axis of WIND's lag: the velocity residual with the carried remainder, divided by the time
// constant in frames.
template <fixed::policy P, class V, class A, class W, class R, class T>
void wind_lag(const V& nav, const A& air, W& wind, R& remainder, const T& frames) {
  using Speed = AirSpeed<P>;
  const Speed s = ((nav.read() - air.read()) - wind.read()) + remainder.read();
  const Speed q = fixed::relabel<typename Speed::scale, typename Speed::unit>(fixed::widen(s) / frames);
  remainder = s - fixed::relabel<typename Speed::scale, typename Speed::unit>(fixed::narrow(q * frames));
  wind = wind.read() + q;
}

}  // namespace detail

template <fixed::policy P>
void airacc(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Speed = detail::AirSpeed<P>;
  const fixed::RoutineScope<P> routine{kAiracc};
  // 100 per kt x 1.68781 ft/s per kt to 64 per ft/s: x 1.08020 = 35396 / 2**15; 100 to 64 per ft/s: 20972 / 2**15.
  const Speed climb = fixed::relabel<typename Speed::scale, typename Speed::unit>(
      fixed::narrow(fixed::shift_right<15>(fixed::bind<P>(cell::IHDTCM, stl) * 20972_c)));
  const Speed tas = fixed::relabel<typename Speed::scale, typename Speed::unit>(
      fixed::narrow(fixed::shift_right<15>(fixed::bind<P>(cell::ITAS, stl) * 35396_c)));
  auto IVHAIR = fixed::bind<P>(cell::IVHAIR, stl);
  IVHAIR = detail::square_root<Speed>(tas * tas - climb * climb);
  const auto [sine, cosine] = detail::sincos<P>(fixed::bind<P>(cell::IPSI, stl).read());
  auto IAIRSN = fixed::bind<P>(cell::IAIRSN, stl);
  auto IAIRCS = fixed::bind<P>(cell::IAIRCS, stl);
  IAIRSN = sine;
  IAIRCS = cosine;
  fixed::bind<P>(cell::IVXAIR, stl) = fixed::relabel<typename Speed::scale, typename Speed::unit>(
      fixed::narrow(fixed::shift_right<15>(IVHAIR.read() * IAIRCS.read())));
  fixed::bind<P>(cell::IVYAIR, stl) = fixed::relabel<typename Speed::scale, typename Speed::unit>(
      fixed::narrow(fixed::shift_right<15>(IVHAIR.read() * IAIRSN.read())));
}

template <fixed::policy P>
void wind(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kWind};
  if (fixed::bind<P>(cell::INAVSL, stl) == 0_c) return;  // dead reckoning: the estimate frozen
  if (fixed::bind<P>(cell::INAVIN, stl) == 0_c) return;  // no navigation velocity before COMFIL starts
  // Nor while COMFIL's velocity settles after a switch: for INAVFD frames, its transient reduction's.
  if (fixed::bind<P>(cell::INAVSW, stl).read() < fixed::bind<P>(cell::INAVFD, stl).read()) return;
  const auto frames = fixed::bind<P>(cell::IWNDTC, stl).read();
  auto IWNDX = fixed::bind<P>(cell::IWNDX, stl);
  auto IWNDXR = fixed::bind<P>(cell::IWNDXR, stl);
  detail::wind_lag<P>(fixed::bind<P>(cell::IXDNAV, stl), fixed::bind<P>(cell::IVXAIR, stl), IWNDX, IWNDXR, frames);
  auto IWNDY = fixed::bind<P>(cell::IWNDY, stl);
  auto IWNDYR = fixed::bind<P>(cell::IWNDYR, stl);
  detail::wind_lag<P>(fixed::bind<P>(cell::IYDNAV, stl), fixed::bind<P>(cell::IVYAIR, stl), IWNDY, IWNDYR, frames);
  auto IWNDTM = fixed::bind<P>(cell::IWNDTM, stl);
  using Frames = fixed::value_t<decltype(IWNDTM)>;
  const auto delay = fixed::bind<P>(cell::IWNDDL, stl).read();
  if (IWNDTM.read() < delay) IWNDTM = IWNDTM.read() + Frames::template from_counts<1>();
  if (IWNDTM.read() < delay) return;
  auto IWNDVL = fixed::bind<P>(cell::IWNDVL, stl);
  IWNDVL = set_discrete<fixed::value_t<decltype(IWNDVL)>>();
}

template <fixed::policy P>
void ilswnd(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Speed = detail::AirSpeed<P>;
  const fixed::RoutineScope<P> routine{kIlswnd};
  auto IHDWND = fixed::bind<P>(cell::IHDWND, stl);
  auto ICRWND = fixed::bind<P>(cell::ICRWND, stl);
  auto IWCRAB = fixed::bind<P>(cell::IWCRAB, stl);
  if (fixed::bind<P>(cell::IWNDVL, stl) == 0_c) {
    IHDWND = 0_c;
    ICRWND = 0_c;
    IWCRAB = 0_c;
    return;
  }
  IHDWND = -fixed::bind<P>(cell::IWNDX, stl).read();
  ICRWND = fixed::bind<P>(cell::IWNDY, stl).read();
  const auto IVHAIR = fixed::bind<P>(cell::IVHAIR, stl);
  if (IVHAIR.read() < Speed::template from_counts<50 * 64>()) {
    IWCRAB = 0_c;
    return;
  }
  // 20626 counts of 360 per deg in a rad (TANGNT's and SINCOS's constant).
  using Crab = fixed::value_t<decltype(IWCRAB)>;
  IWCRAB = fixed::relabel<typename Crab::scale, typename Crab::unit>((-ICRWND.read() * 20626_c) / IVHAIR.read());
}

SHARP_NEWFI_EXTERN(airacc);
SHARP_NEWFI_EXTERN(wind);
SHARP_NEWFI_EXTERN(ilswnd);

}  // namespace sharp::avionics_fixed
