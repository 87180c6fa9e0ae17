#include "avionics-float/latint.hpp"

#include <cmath>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

void latint(FloatBlock c) {
  namespace cell = stl;
  constexpr double kFiveDegrees = 5;
  at(c, cell::IDZG5) = at(c, cell::IAL);
  // ROLL COMMAND
  at(c, cell::IPHCOM) = at(c, cell::IPHCOM) + at(c, cell::IZG5) * at(c, cell::ILATD2);
  // CHECK IF ROLL COMMAND .GT. 5 DEGREES.
  at(c, cell::IAL) = std::abs(at(c, cell::IPHCOM)) - kFiveDegrees;
  if (at(c, cell::IAL) > 0 || at(c, cell::IHRNAV) == 0) at(c, cell::IDZG5) = 0;
}

}  // namespace sharp::avionics_float
