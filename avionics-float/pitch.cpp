#include "avionics-float/pitch.hpp"

#include "avionics-float/block.hpp"
#include "avionics-float/hold.hpp"

namespace sharp::avionics_float {

void pitatt(FloatBlock c) { attitude_hold(c, avionics_fixed::kPitchHold); }

void pitsas(FloatBlock c) {
  namespace cell = stl;
  if (at(c, cell::ISASEN) == 0) {
    at(c, cell::IDELCS) = 0;
    return;
  }
  const double command = at(c, cell::ITHDOT) * at(c, cell::IKQ) * kDegPerRad + at(c, cell::IDELAP);
  at(c, cell::IDELCS) = servo_command<cell::IDELCS>(command);
}

}  // namespace sharp::avionics_float
