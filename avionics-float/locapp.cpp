#include "avionics-float/locapp.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"
#include "avionics-float/latint.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

constexpr double kLateralMls = 14;          // IRMODE (docs/approach.md)
constexpr double kDeviationLimitFt = 1000;  // the fixed products' limits
constexpr double kRateLimitFps = 50;
constexpr double kClosingLimitFps = 100;
constexpr double kHeadingLimitDeg = 15;
// C9's intercept test: 2 g tan(phi_cap) for phi_cap 20.06 deg (the fixed form's divide by 94 of
// counts), the roll-in lead tau_phi and the band a parallel approach captures in.
constexpr double kTwoGTanPhiFps2 = 23.5, kRollInLeadS = 2, kCaptureBandFt = 20;

bool engaged(FloatBlock c) { return at(c, cell::IAPEN) != 0 && at(c, cell::IRMODE) == kLateralMls; }

double wheel_height(FloatBlock c) { return at(c, cell::IHCG) + at(c, cell::IZ); }

void deviation(FloatBlock c) {
  if (at(c, cell::INAVIN) != 0) {
    at(c, cell::ILCDEV) = at(c, cell::IYNAV);
    at(c, cell::ILCVLD) = kSet;
    at(c, cell::IHRNAV) = kSet;
    return;
  }
  at(c, cell::IHRNAV) = 0;
  if (at(c, cell::IMLSOK) == 0) {
    at(c, cell::ILCVLD) = 0;
    return;
  }
  at(c, cell::ILCDEV) = at(c, cell::IYMAZ) + at(c, cell::IDMMLS) * at(c, cell::ITANAZ);
  at(c, cell::ILCVLD) = kSet;
}

bool intercepted(FloatBlock c) {
  const double error = at(c, cell::ILCDEV), rate = at(c, cell::IYDNAV);
  const double closing = std::min(error >= 0 ? -rate : rate, kClosingLimitFps);
  double reach = kCaptureBandFt;
  if (closing > 0) reach += closing * closing / kTwoGTanPhiFps2 + kRollInLeadS * closing;
  return std::abs(error) <= reach;
}

}  // namespace

void loct(FloatBlock c) {
  double& command = at(c, cell::IPHCOM);
  if (at(c, cell::ILCVLD) == 0) {
    command = 0;
    at(c, cell::IDZG5) = 0;
    return;
  }
  const double error = limited(at(c, cell::ILCDEV), kDeviationLimitFt);
  const double rate = limited(at(c, cell::IYDNAV), kRateLimitFps);
  command = -error * at(c, cell::IKLCY) - rate * at(c, cell::IKLCYD);
  // LATINT takes its increment in IAL, the FORTRAN's register; the listing's call leaves the cell alone.
  double& register_model = at(c, cell::IAL);
  const double kept = register_model;
  register_model = -error * at(c, cell::ILATD1);
  latint(c);
  register_model = kept;
  const bool low = wheel_height(c) <= at(c, cell::IHLCPL);
  command = limited(command, low ? at(c, cell::ILCPHL) : at(c, cell::IPHHDL));
}

void decrab(FloatBlock c) {
  // The runway heading less the heading the short way round (the fixed form's half-open wrap but
  // for an exact half turn, which the 15 deg limit makes the same command).
  const double error = std::remainder(at(c, cell::IRWHDG) - at(c, cell::IPSIA), 360.0);
  at(c, cell::IDLRAP) = limited(error, kHeadingLimitDeg) * at(c, cell::IKRDCB);
}

void rmls(FloatBlock c) {
  deviation(c);
  if (!engaged(c)) {
    at(c, cell::IDCRAB) = 0;
    at(c, cell::IZG5) = 0;
    at(c, cell::IDZG5) = 0;
    if (at(c, cell::IAPEN) == 0) {
      at(c, cell::ILCPFG) = 0;
      return;
    }
    if (at(c, cell::ILCARM) == 0 || at(c, cell::ILCVLD) == 0 || !intercepted(c)) return;
    at(c, cell::ILCPFG) = kSet;
    at(c, cell::ILCARM) = 0;
    return;
  }
  loct(c);
  if (wheel_height(c) <= at(c, cell::IHDCRB)) at(c, cell::IDCRAB) = kSet;
  if (at(c, cell::IDCRAB) == 0) {
    at(c, cell::IDLRAP) = 0;
    return;
  }
  decrab(c);
}

}  // namespace sharp::avionics_float
