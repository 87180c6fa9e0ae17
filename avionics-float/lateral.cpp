#include "avionics-float/lateral.hpp"

#include <cmath>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {
namespace {

constexpr double kLateralHeadingHold = 9, kLateralHeadingSelect = 11, kLateralGoAround = 16;
constexpr double kErrorLimitDeg = 90;     // before the gain, as the fixed form bounds its product
constexpr double kRateLimitDegPerS = 30;  // the yaw rate's, likewise (the fixed form's 10800 counts)
constexpr double kWingsLevelDeg = 2;

// R - PSI the short way round, -180 <= E < 180 deg, for R and PSI in 0..360 deg.
double heading_error(double reference, double heading) {
  const double error = reference - heading;
  if (error >= 180) return error - 360;
  if (error >= -180) return error;
  return error + 360;
}

void heading_law(FloatBlock c, double reference) {
  namespace cell = stl;
  const double error = heading_error(reference, at(c, cell::IPSIA));
  at(c, cell::IEPSY) = error;
  const double rate = limited(at(c, cell::IPSDOT), kRateLimitDegPerS / kDegPerRad);
  const double command =
      limited(error, kErrorLimitDeg) * at(c, cell::IKPSI) - rate * at(c, cell::IKPSDT) * kDegPerRad;
  at(c, cell::IPHCOM) = limited(command, at(c, cell::IPHHDL));
  // THE RUDDER TERM: K E WITHIN THE WINDOW B, FADING TO 0 AT 2B, 0 BEYOND (A TURN IS THE BANK'S)
  const double window = at(c, cell::IPSRLM);
  const double near = limited(error, window);
  const double far = limited(error - near, window);
  at(c, cell::IDLRAP) = (near - far) * at(c, cell::IKPSR);
}

void go_around_heading(FloatBlock c) {
  namespace cell = stl;
  if (at(c, cell::IGALVL) != 0) {
    heading_law(c, at(c, cell::IDHOLD));
    return;
  }
  at(c, cell::IDHOLD) = at(c, cell::IPSIA);
  at(c, cell::IPHCOM) = 0;
  at(c, cell::IDLRAP) = 0;
  if (std::abs(at(c, cell::IPHI)) <= kWingsLevelDeg) at(c, cell::IGALVL) = kSet;
}

}  // namespace

void hdghld(FloatBlock c) {
  namespace cell = stl;
  const bool engaged = at(c, cell::IAPEN) != 0;
  const double mode = at(c, cell::IRMODE);
  if (engaged && mode == kLateralGoAround) {
    go_around_heading(c);
    return;
  }
  at(c, cell::IGALVL) = 0;
  if (engaged && mode == kLateralHeadingHold) {
    heading_law(c, at(c, cell::IDHOLD));
    return;
  }
  // NOT ENGAGED: THE REFERENCE FOLLOWS THE HEADING, THE RUDDER TERM IS OFF (HDGSEL, NEXT, SETS IT
  // WHEN IT IS ENGAGED)
  at(c, cell::IDHOLD) = at(c, cell::IPSIA);
  at(c, cell::IDLRAP) = 0;
}

void hdgsel(FloatBlock c) {
  namespace cell = stl;
  if (at(c, cell::IAPEN) == 0 || at(c, cell::IRMODE) != kLateralHeadingSelect) return;
  heading_law(c, at(c, cell::IHDGSR));
}

}  // namespace sharp::avionics_float
