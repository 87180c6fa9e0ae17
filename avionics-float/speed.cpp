#include "avionics-float/speed.hpp"

#include <cmath>

#include "avionics-fixed/speed.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;
using avionics_fixed::kFlapStages;

// One g of along-path acceleration in kt/s: 32.174 ft/s^2 over 1.68781 ft/s per kt.
constexpr double kKtPerSecondPerG = 32.174 / 1.68781;

void speed_filter(FloatBlock c) {
  const double error = at(c, cell::ICAS) - at(c, cell::IASFLT);
  const double correction = error * at(c, cell::IKVF) / kKtPerSecondPerG;
  const double gravity = at(c, cell::ITHETA) / kDegPerRad;  // sin(theta) ~ theta
  at(c, cell::IASDOT) = at(c, cell::IACCXB) - gravity + correction;
  at(c, cell::IASFLT) += at(c, cell::IASDOT) * kKtPerSecondPerG * kFrameSeconds;
}

// IASREF = IZC(18) and IDZC(18) are cells of unit counts: their values are the counts of the
// reference at 100 per kt, and INTEGC adds a tenth of IDZC(18).
constexpr double kReferenceCounts = 100;

void speed_synchronise(FloatBlock c) {
  at(c, cell::IASREF) = at(c, cell::ICAS) * kReferenceCounts;
  element(c, cell::IDZC, 18) = 0;
  at(c, cell::IASPSP) = at(c, cell::ICAS);
  at(c, cell::IVCERR) = 0;
  at(c, cell::IATINT) = 0;
  at(c, cell::IATSW) = 0;
}

bool integrator_switch(double pending, double threshold, double rate, double error) {
  if (std::abs(pending) < threshold) return true;
  return (rate < 0 && error > 0) || (rate > 0 && error < 0);
}

// The backside (IBKSID, set by ALTHLD or AP4DVT): the elevator holds the speed, the throttle rate the
// path errors that law wrote (IBKHE, IBKHDE); the speed integral is not needed.
void backside_throttle(FloatBlock c) {
  at(c, cell::IATSW) = 0;
  at(c, cell::IATINT) = 0;
  const double command = at(c, cell::IBKHE) * at(c, cell::IKBTH) - at(c, cell::IBKHDE) * at(c, cell::IKBTD);
  at(c, cell::IATRC) = limited(command, at(c, cell::IATRTL));
}

void speed_law(FloatBlock c, bool select) {
  const double reference = at(c, cell::IASREF) / kReferenceCounts;
  if (select) at(c, cell::IASPSP) = reference;
  const double target = select ? at(c, cell::IASDSP) : at(c, cell::IASPSP);
  const double pending = target - reference;
  element(c, cell::IDZC, 18) = limited(pending, at(c, cell::IASRTL)) * 10 * kReferenceCounts;
  const double error = reference - at(c, cell::ICAS);
  at(c, cell::IVCERR) = error;
  if (at(c, cell::IBKSID) != 0) {
    backside_throttle(c);
    return;
  }
  const double rate = at(c, cell::IASDOT);
  if (integrator_switch(pending, at(c, cell::IVCSW), rate, error)) {
    at(c, cell::IATSW) = kSet;
    at(c, cell::IATINT) = limited(error * at(c, cell::IKATI) * kFrameSeconds + at(c, cell::IATINT), at(c, cell::IATIL));
  } else {
    at(c, cell::IATSW) = 0;
  }
  const double command = at(c, cell::IATINT) + error * at(c, cell::IKATP) -
                         rate * kKtPerSecondPerG * at(c, cell::IKATD);
  at(c, cell::IATRC) = limited(command, at(c, cell::IATRTL));
}

}  // namespace

void tass(FloatBlock c) {
  speed_filter(c);
  const double mode = at(c, cell::IATENG);
  if (mode == avionics_fixed::kGoAround) {
    at(c, cell::IATRC) = at(c, cell::IATGAR);
    speed_synchronise(c);
    return;
  }
  if (mode != avionics_fixed::kIasHold && mode != avionics_fixed::kIasSelect) {
    at(c, cell::IASFLT) = at(c, cell::ICAS);
    at(c, cell::IATRC) = 0;
    speed_synchronise(c);
    return;
  }
  speed_law(c, mode == avionics_fixed::kIasSelect);
}

void tash(FloatBlock c) {
  const double rate = at(c, cell::IATRC);
  const bool stopped = rate < 0 ? at(c, cell::IDS45) == 0 : rate > 0 && at(c, cell::IDS411) == 0;
  at(c, cell::IDLTQC) = stopped ? 0 : servo_command<cell::IDLTQC>(rate);
}

namespace {

void flap_stage_follows(FloatBlock c, double reference) {
  double stage = 1;
  for (int k = 1; k < kFlapStages; ++k)
    if (reference < element(c, cell::IFLSPD, k)) stage = k + 1;
  at(c, cell::IFLAP1) = stage;
}

void flap_stage_steps(FloatBlock c, double reference) {
  const int s = static_cast<int>(at(c, cell::IFLAP1));
  const double hysteresis = at(c, cell::IFLHYS);
  if (s < kFlapStages && reference < element(c, cell::IFLSPD, s) - hysteresis)
    at(c, cell::IFLAP1) = s + 1;
  else if (s > 1 && element(c, cell::IFLSPD, s - 1) + hysteresis < reference)
    at(c, cell::IFLAP1) = s - 1;
}

}  // namespace

void flaps(FloatBlock c) {
  const double reference = at(c, cell::IASREF) / kReferenceCounts;
  if (at(c, cell::IAPEN) == 0) {
    at(c, cell::IFLPVL) = at(c, cell::IDLFLP);
  } else {
    if (at(c, cell::IPMODE) == avionics_fixed::kGoAround && at(c, cell::IHDTCM) > 0 &&
        at(c, cell::IFLGA) < at(c, cell::IFLPVL)) {
      at(c, cell::IFLPSN) = 0;
      at(c, cell::IFLPVL) = at(c, cell::IFLGA);
    }
    if (at(c, cell::IFLPSN) != 0) {
      flap_stage_steps(c, reference);
      at(c, cell::IFLPVL) = element(c, cell::IFLANG, static_cast<int>(at(c, cell::IFLAP1)));
      at(c, cell::IDLFCS) = at(c, cell::IFLPVL);
      return;
    }
  }
  flap_stage_follows(c, reference);
  at(c, cell::IDLFCS) = at(c, cell::IFLPVL);
}

}  // namespace sharp::avionics_float
