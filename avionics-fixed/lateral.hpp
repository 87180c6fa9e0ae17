#pragma once
// The lateral outer loops of the roll autopilot (Table 3.1's "Roll Autopilot"; reconstruction after
// gnc-notes C8 and C12, docs/autopilot-lateral.md) in NEWFI form: heading hold HDGHLD (IRMODE 9, and
// the go-around's lateral law in IRMODE 16) and heading select HDGSEL (IRMODE 11). Both command the
// roll attitude hold ROLATT through IPHCOM with the one heading law, on their own reference R:
//   E      = R - IPSIA, wrapped the short way round to -180 <= E < 180 deg     -> IEPSY
//   IPHCOM = LIMIT((IKPSI * LIMIT(E, 90 deg))/1000 - (IKPSDT * LIMIT(IPSDOT, 30 deg/s))/1000, IPHHDL)
//   IDLRAP = (IKPSR * (N - LIMIT(E - N, IPSRLM)))/1000, N = LIMIT(E, IPSRLM)
//            the rudder term (nose right), which RYSAS adds: K_psir E within the window IPSRLM,
//            fading to 0 at twice it and 0 beyond, so that a commanded turn is flown by the bank
// The heading is IPSIA (B-1's heading, 0..360 deg); the yaw rate term leads the roll-out of a turn.
// HDGHLD holds IDHOLD, which follows IPSIA whenever it is not engaged; in go-around it commands
// wings level (IPHCOM = 0, IDHOLD still following) until |IPHI| <= 2 deg, latches IGALVL and then
// holds the heading reached. HDGSEL holds the pilot's IHDGSR and, not engaged, writes nothing.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kHdghld{"HDGHLD"};
inline constexpr fixed::Routine kHdgsel{"HDGSEL"};

using Heading = stl::quantity_t<stl::IPSIA>;
using LateralMode = stl::quantity_t<stl::IRMODE>;

// The lateral mode numbers of IRMODE (B-3's ID(n+1) is mode n).
template <class P>
constexpr auto heading_hold_mode() {
  return LateralMode::with_policy<P>::template from_counts<9>();
}
template <class P>
constexpr auto heading_select_mode() {
  return LateralMode::with_policy<P>::template from_counts<11>();
}
template <class P>
constexpr auto go_around_mode() {
  return LateralMode::with_policy<P>::template from_counts<16>();
}

// R - PSI the short way round, -180 <= E < 180 deg. R and PSI are 0..360 deg, so R - PSI stays
// within a word (+-129600 counts) and one turn added or taken brings it into the half turn.
template <class H>
constexpr H heading_error(const H& reference, const H& heading) {
  const H half = H::template from_counts<64800>();
  const H minus_half = H::template from_counts<-64800>();
  const H turn = H::template from_counts<129600>();
  const H error = reference - heading;
  if (error >= half) return error - turn;  // CMAL'LTHALF, JPALP
  if (error >= minus_half) return error;   // CMAL'LTMHLF, JPALP
  return error + turn;
}

// The heading law on the reference: IEPSY and IPHCOM. The error is limited to 90 deg before the
// gain (any error beyond IPHHDL/IKPSI saturates the bank anyway) so the product stays in a word.
template <fixed::policy P, class Reference>
void heading_law(fixed::CellBlock stl, const Reference& reference) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto IPSIA = fixed::bind<P>(cell::IPSIA, stl);
  const auto IPSDOT = fixed::bind<P>(cell::IPSDOT, stl);
  const auto IKPSI = fixed::bind<P>(cell::IKPSI, stl);
  const auto IKPSDT = fixed::bind<P>(cell::IKPSDT, stl);
  const auto IPHHDL = fixed::bind<P>(cell::IPHHDL, stl);
  auto IEPSY = fixed::bind<P>(cell::IEPSY, stl);
  const auto IKPSR = fixed::bind<P>(cell::IKPSR, stl);
  const auto IPSRLM = fixed::bind<P>(cell::IPSRLM, stl);
  auto IPHCOM = fixed::bind<P>(cell::IPHCOM, stl);
  auto IDLRAP = fixed::bind<P>(cell::IDLRAP, stl);
  using H = fixed::value_t<decltype(IEPSY)>;

  const H error = heading_error(fixed::read(reference), IPSIA.read());
  IEPSY = error;
  const auto bounded = limited(error, H::template from_counts<32400>());
  using Rate = fixed::value_t<decltype(IPSDOT)>;
  const auto rate = limited(IPSDOT.read(), Rate::template from_counts<10800>());
  const auto command = (bounded * IKPSI) / 1000_c - as_angle((rate * IKPSDT) / 1000_c);
  IPHCOM = limited(command, IPHHDL.read());
  // THE RUDDER TERM: K E WITHIN THE WINDOW B, FADING TO 0 AT 2B, 0 BEYOND (A TURN IS THE BANK'S)
  const auto near = limited(error, IPSRLM.read());
  const auto far = limited(error - near, IPSRLM.read());
  IDLRAP = ((near - far) * IKPSR) / 1000_c;
}

// Go-around: wings level first, the reference still following; then the heading reached is held.
template <fixed::policy P>
void go_around_heading(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IDHOLD = fixed::bind<P>(cell::IDHOLD, stl);
  auto IGALVL = fixed::bind<P>(cell::IGALVL, stl);
  if (IGALVL != 0_c) {
    heading_law<P>(stl, IDHOLD);
    return;
  }
  IDHOLD = fixed::bind<P>(cell::IPSIA, stl).read();
  fixed::bind<P>(cell::IPHCOM, stl) = 0_c;
  fixed::bind<P>(cell::IDLRAP, stl) = 0_c;
  const auto IPHI = fixed::bind<P>(cell::IPHI, stl);
  using Roll = fixed::value_t<decltype(IPHI)>;
  if (abs(IPHI.read()) < Roll::template from_counts<721>())
    IGALVL = set_discrete<fixed::value_t<decltype(IGALVL)>>();
}

template <fixed::policy P>
void hdghld(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kHdghld};
  const auto IAPEN = fixed::bind<P>(cell::IAPEN, stl);
  const auto IRMODE = fixed::bind<P>(cell::IRMODE, stl);
  auto IDHOLD = fixed::bind<P>(cell::IDHOLD, stl);
  const bool engaged = IAPEN != 0_c;
  if (engaged && IRMODE.read() == go_around_mode<P>()) {
    go_around_heading<P>(stl);
    return;
  }
  fixed::bind<P>(cell::IGALVL, stl) = 0_c;
  if (engaged && IRMODE.read() == heading_hold_mode<P>()) {
    heading_law<P>(stl, IDHOLD);
    return;
  }
  // NOT ENGAGED: THE REFERENCE FOLLOWS THE HEADING, THE RUDDER TERM IS OFF (HDGSEL, NEXT, SETS IT
  // WHEN IT IS ENGAGED)
  IDHOLD = fixed::bind<P>(cell::IPSIA, stl).read();
  fixed::bind<P>(cell::IDLRAP, stl) = 0_c;
}

template <fixed::policy P>
void hdgsel(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kHdgsel};
  const auto IAPEN = fixed::bind<P>(cell::IAPEN, stl);
  const auto IRMODE = fixed::bind<P>(cell::IRMODE, stl);
  if (IAPEN == 0_c || IRMODE.read() != heading_select_mode<P>()) return;
  heading_law<P>(stl, fixed::bind<P>(cell::IHDGSR, stl));
}

SHARP_NEWFI_EXTERN(hdghld);
SHARP_NEWFI_EXTERN(hdgsel);

}  // namespace sharp::avionics_fixed
