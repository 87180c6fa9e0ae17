#pragma once
// The attitude hold law that PITATT and ROLATT share (docs/routines.md), in NEWFI form, over the
// cells of one axis. Engaged (IAPEN):
//   STEP      = LIMIT(COMMAND - LIMITED, RATE_LIMIT)  the step of the rate-limited command LIMITED,
//                                                    which INTEGG integrates and limits
//   E         = ATTITUDE - LIMITED (pitch: nose high is trailing edge down)
//             or LIMITED - ATTITUDE (roll: a bank short of the command is right wing down)
//   INCREMENT = RND(E * INTEGRAL_GAIN)               the integral's, which INTEGG adds to INTEGRAL
//   OUTPUT    = (GAIN * E)/1000 + INTEGRAL           the surface command, deg x 360
// Not engaged, the commands follow the attitude and the rest is 0, so engaging is transient-free.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

using Angle = stl::quantity_t<stl::ITHETA>;
using RateLimit = stl::quantity_t<stl::ITHRTL>;
using IntegralGain = stl::quantity_t<stl::IKTHTI>;
using AttitudeGain = stl::quantity_t<stl::IKTHT>;

struct AttitudeHoldCells {
  const fixed::Cell<Angle>& attitude;
  const fixed::Cell<Angle>& command;
  const fixed::Cell<Angle>& limited;  // an element of IZG
  const fixed::Cell<Angle>& step;     // its IDZG
  const fixed::Cell<Angle>& integral;
  const fixed::Cell<Angle>& increment;
  const fixed::Cell<Angle>& output;
  const fixed::Cell<RateLimit>& rate_limit;
  const fixed::Cell<IntegralGain>& integral_gain;
  const fixed::Cell<AttitudeGain>& gain;
  bool error_is_attitude_minus_command;
};

// PITATT's cells (the rate-limited command and the integral are IZG(1) and IZG(2)) and ROLATT's
// (IZG(3) and IZG(4)).
inline constexpr AttitudeHoldCells kPitchHold{
    sharp::stl::ITHETA, sharp::stl::ITHCOM, sharp::stl::ITHCMR, sharp::stl::IDTHCM, sharp::stl::IZTHI,
    sharp::stl::IDZTHI, sharp::stl::IDELAP, sharp::stl::ITHRTL, sharp::stl::IKTHTI, sharp::stl::IKTHT, true};

inline constexpr AttitudeHoldCells kRollHold{
    sharp::stl::IPHI, sharp::stl::IPHCOM, sharp::stl::IPHCMR, sharp::stl::IDPHCM, sharp::stl::IZPHI,
    sharp::stl::IDZPHI, sharp::stl::IDLAAP, sharp::stl::IPHRTL, sharp::stl::IKPHII, sharp::stl::IKPHI, false};

template <fixed::policy P>
void attitude_hold(fixed::CellBlock stl, const AttitudeHoldCells& cells) {
  using namespace fixed::literals;
  const auto IAPEN = fixed::bind<P>(sharp::stl::IAPEN, stl);
  const auto attitude = fixed::bind<P>(cells.attitude, stl);
  auto command = fixed::bind<P>(cells.command, stl);
  auto limited_command = fixed::bind<P>(cells.limited, stl);
  auto step = fixed::bind<P>(cells.step, stl);
  auto integral = fixed::bind<P>(cells.integral, stl);
  auto increment = fixed::bind<P>(cells.increment, stl);
  auto output = fixed::bind<P>(cells.output, stl);

  if (IAPEN == 0_c) {
    // NOT ENGAGED: THE COMMANDS FOLLOW THE ATTITUDE
    command = attitude;
    limited_command = attitude;
    step = 0_c;
    integral = 0_c;
    increment = 0_c;
    output = 0_c;
    return;
  }
  step = limited(command - limited_command, per_frame(fixed::bind<P>(cells.rate_limit, stl)));
  const auto error =
      cells.error_is_attitude_minus_command ? attitude - limited_command : limited_command - attitude;
  increment = fixed::round_upper(error * fixed::bind<P>(cells.integral_gain, stl));
  output = (error * fixed::bind<P>(cells.gain, stl)) / 1000_c + integral;
}

}  // namespace sharp::avionics_fixed
