#include "avionics-float/roll.hpp"

#include "avionics-float/block.hpp"
#include "avionics-float/hold.hpp"

namespace sharp::avionics_float {

void rolatt(FloatBlock c) { attitude_hold(c, avionics_fixed::kRollHold); }

namespace {
// The roll rate's and the washed-out yaw rate's limit before the SAS gains, as the fixed form's 10800 counts.
constexpr double kDamperRateLimitDegPerS = 30;
}  // namespace

void rysas(FloatBlock c) {
  namespace cell = stl;
  const double yaw_rate = at(c, cell::IPSDOT);
  if (at(c, cell::ISASEN) == 0) {
    at(c, cell::IDLACS) = 0;
    at(c, cell::IDLRCS) = 0;
    // THE WASHOUT FOLLOWS THE YAW RATE
    at(c, cell::IWASHR) = yaw_rate;
    return;
  }
  // ROLL SAS
  const double aileron = at(c, cell::IDLAAP) -
                         limited(at(c, cell::IPHDOT), kDamperRateLimitDegPerS / kDegPerRad) * at(c, cell::IKPHDB) * kDegPerRad;
  at(c, cell::IDLACS) = servo_command<cell::IDLACS>(aileron);
  // YAW DAMPER: THE WASHED-OUT YAW RATE, AND THE AILERON-RUDDER INTERCONNECT
  const double washed = yaw_rate - at(c, cell::IWASHR);
  at(c, cell::IWASHR) = washed * kFrameSeconds / at(c, cell::ITWSHR) + at(c, cell::IWASHR);
  const double rudder =
      limited(washed, kDamperRateLimitDegPerS / kDegPerRad) * at(c, cell::IKR) * kDegPerRad - aileron * at(c, cell::IKARI) - at(c, cell::IDLRAP);
  at(c, cell::IDLRCS) = servo_command<cell::IDLRCS>(rudder);
}

}  // namespace sharp::avionics_float
