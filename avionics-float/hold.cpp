#include "avionics-float/hold.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

void attitude_hold(FloatBlock c, const avionics_fixed::AttitudeHoldCells& cells) {
  const double attitude = at(c, cells.attitude);
  if (at(c, stl::IAPEN) == 0) {
    // NOT ENGAGED: THE COMMANDS FOLLOW THE ATTITUDE
    at(c, cells.command) = attitude;
    at(c, cells.limited) = attitude;
    at(c, cells.step) = 0;
    at(c, cells.integral) = 0;
    at(c, cells.increment) = 0;
    at(c, cells.output) = 0;
    return;
  }
  const double command = at(c, cells.limited);
  at(c, cells.step) = limited(at(c, cells.command) - command, at(c, cells.rate_limit) * kFrameSeconds);
  const double error = cells.error_is_attitude_minus_command ? attitude - command : command - attitude;
  at(c, cells.increment) = error * at(c, cells.integral_gain);
  at(c, cells.output) = error * at(c, cells.gain) + at(c, cells.integral);
}

}  // namespace sharp::avionics_float
