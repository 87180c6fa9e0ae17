#pragma once
// The pitch attitude hold (PITATT, Table 3.1's "Pitch Autopilot") and the pitch SAS (PITSAS) in
// NEWFI form (reconstruction after gnc-notes C8, docs/routines.md). PITATT is hold.hpp's law on the
// pitch cells; with the attitude hold engaged (IAPEN):
//   IDZG(1) = LIMIT(ITHCOM - IZG(1), ITHRTL)     the step of the rate-limited command IZG(1),
//                                                which INTEGG integrates and limits to +-IYG(1)
//   E       = ITHETA - IZG(1)                    the attitude error
//   IDZG(2) = RND(E * IKTHTI)                    the increment of the integral IZG(2) (limit IYG(2))
//   IDELAP  = (IKTHT * E)/1000 + IZG(2)          the autopilot's elevator command, deg x 360
// and otherwise the command and the integrator follow the attitude (ITHCOM = IZG(1) = ITHETA, the
// steps, the integral and IDELAP 0), so engaging is transient-free. With the SAS engaged (ISASEN):
//   IDELCS  = LIMIT(((IKQ * ITHDOT)/1000 + IDELAP) rescaled to 0.01654 deg per count, 2047)
// and otherwise 0. Elevator is positive trailing edge down, so a nose-high error and a nose-up rate
// both command positive elevator.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/hold.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

// The 12-bit D/A range of the B-1 servo commands: +-2047 counts (gnc-notes Part B).
template <class Command>
constexpr Command da_limit() {
  return Command::template from_counts<2047>();
}

// A command formed at 360 per deg, in the servo command's scale and limited to its D/A range.
template <class Command, class Angle>
Command servo_command(const Angle& command) {
  return limited(fixed::rescale<typename Command::scale>(command), da_limit<Command>());
}

inline constexpr fixed::Routine kPitatt{"PITATT"};
inline constexpr fixed::Routine kPitsas{"PITSAS"};

template <fixed::policy P>
void pitatt(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kPitatt};
  attitude_hold<P>(stl, kPitchHold);
}

template <fixed::policy P>
void pitsas(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kPitsas};
  const auto ISASEN = fixed::bind<P>(cell::ISASEN, stl);
  auto IDELCS = fixed::bind<P>(cell::IDELCS, stl);
  if (ISASEN == 0_c) {
    IDELCS = 0_c;
    return;
  }
  const auto ITHDOT = fixed::bind<P>(cell::ITHDOT, stl);
  const auto IKQ = fixed::bind<P>(cell::IKQ, stl);
  const auto IDELAP = fixed::bind<P>(cell::IDELAP, stl);
  const auto command = as_angle((ITHDOT * IKQ) / 1000_c) + IDELAP;
  IDELCS = servo_command<fixed::value_t<decltype(IDELCS)>>(command);
}

SHARP_NEWFI_EXTERN(pitatt);
SHARP_NEWFI_EXTERN(pitsas);

}  // namespace sharp::avionics_fixed
