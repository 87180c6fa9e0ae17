#include "avionics-float/roll.hpp"

#include "avionics-float/block.hpp"
#include "avionics-float/hold.hpp"

namespace sharp::avionics_float {

void rolatt(FloatBlock c) { attitude_hold(c, avionics_fixed::kRollHold); }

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
  const double aileron = at(c, cell::IDLAAP) - at(c, cell::IPHDOT) * at(c, cell::IKPHDB) * kDegPerRad;
  at(c, cell::IDLACS) = servo_command<cell::IDLACS>(aileron);
  // YAW DAMPER: THE WASHED-OUT YAW RATE, AND THE AILERON-RUDDER INTERCONNECT
  const double washed = yaw_rate - at(c, cell::IWASHR);
  at(c, cell::IWASHR) = washed * kFrameSeconds / at(c, cell::ITWSHR) + at(c, cell::IWASHR);
  const double rudder = washed * at(c, cell::IKR) * kDegPerRad - aileron * at(c, cell::IKARI);
  at(c, cell::IDLRCS) = servo_command<cell::IDLRCS>(rudder);
}

}  // namespace sharp::avionics_float
