#include "avionics-float/ap4d.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"
#include "avionics-float/vertical.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;
using fourd::kFullAuto;

// The error limits that keep the fixed form's products in the word (avionics-fixed/ap4d.hpp).
constexpr double kCrossTrackLimit = 2000;  // ft
constexpr double kCrossRateLimit = 200;    // ft/s
constexpr double kHeightLimit = 200;       // ft
constexpr int kWaypoints = 30;

bool autopilot(FloatBlock c) { return at(c, cell::IAPEN) != 0; }

double half_turn(double deg) {
  if (deg > 180) return deg - 360;
  if (deg < -180) return deg + 360;
  return deg;
}

// The guidance is valid: a trajectory without a fault, G4DBEG on a segment, a navaid fix.
bool ready(FloatBlock c) {
  return at(c, cell::IWPVAL) != 0 && at(c, cell::IWPERR) == 0 && at(c, cell::IG4WP) != 0 && at(c, cell::IDRFLG) == 0;
}

bool below_handover(FloatBlock c) { return at(c, cell::IHCG) < at(c, cell::IG4GSH); }

// The glide slope can take over from 4D: the last segment, a valid elevation within the band, or
// outside it below IG4GSH, captured, before PAMLS's below-600-ft check would refuse it (docs/ap4d.md).
bool glideslope_ready(FloatBlock c) {
  return at(c, cell::IG4WP) == at(c, cell::INWP) && at(c, cell::IDS14) != 0 &&
         (std::abs(at(c, cell::IBTAGS)) <= at(c, cell::IGSCBD) || below_handover(c));
}

}  // namespace

void ap4dlt(FloatBlock c) {
  if (!autopilot(c) || at(c, cell::IRMODE) != kFullAuto) return;
  const double course = half_turn(at(c, cell::IG4PSR)) / kDegPerRad;
  // V_g sin(track - course), the velocity across the reference course.
  const double rate = at(c, cell::IYDNAV) * std::cos(course) - at(c, cell::IXDNAV) * std::sin(course);
  at(c, cell::IG4EYD) = rate;
  const double bank = at(c, cell::IG4PHR) - at(c, cell::IKG4Y) * limited(at(c, cell::IG4EY), kCrossTrackLimit) -
                      at(c, cell::IKG4YD) * limited(rate, kCrossRateLimit);
  at(c, cell::IPHCOM) = limited(bank, at(c, cell::IPHHDL));
}

// FPASEL's synchronisation: the command continues, from the present FPA.
void resynchronise(FloatBlock c, double gamma) {
  at(c, cell::IG4GC) = gamma;
  at(c, cell::IG4THR) = at(c, cell::IVPCMD);
  at(c, cell::IG4INT) = 0;
}

// G4DBEG's path errors where the altitude laws' P and TASS's backside throttle read them: the height
// error and the altitude rate against the segment's V_g tan gamma_ref (the small angle).
void path_errors(FloatBlock c, double speed, double slope_deg) {
  at(c, cell::IBKHE) = limited(-at(c, cell::IG4EH), 250.0);
  at(c, cell::IBKHDE) = at(c, cell::IHDTCM) - speed * slope_deg / kDegPerRad;
}

void ap4dvt(FloatBlock c) {
  const double gamma = vertical::flight_path_angle(c);
  if (!autopilot(c) || at(c, cell::IPMODE) != kFullAuto) {
    resynchronise(c, gamma);
    at(c, cell::IG4BKS) = 0;
    at(c, cell::IG4BKI) = 0;
    return;
  }
  const double speed = std::max(at(c, cell::IVGND), vertical::kLowestSpeed);
  const int segment = std::clamp(static_cast<int>(at(c, cell::IG4WP)), 1, kWaypoints);
  const double slope = element(c, cell::IWPGI, segment);
  path_errors(c, speed, slope);
  const bool back = vertical::path_backside(c);
  if (back != (at(c, cell::IG4BKS) != 0)) {
    // THE ARRANGEMENT CHANGES: THE NEW ONE CONTINUES THE PRESENT COMMAND
    at(c, cell::IG4BKS) = back ? kSet : 0;
    at(c, cell::IG4BKI) = 0;
    resynchronise(c, gamma);
    if (back) at(c, cell::IG4THR) = at(c, cell::IVPCMD) - vertical::path_backside_term(c, vertical::path_term(c));
  }
  if (back) {
    // THE BACKSIDE: THE ELEVATOR ON THE 4D SPEED, TASS'S THROTTLE ON THE PATH
    at(c, cell::IBKSID) = kSet;
    at(c, cell::IG4GC) = gamma;
    at(c, cell::IG4BKI) = limited(at(c, cell::IG4BKI) + vertical::backside_increment(c), vertical::kAltitudeIntegralLimit);
    const double term = vertical::path_backside_term(c, vertical::path_term(c));
    at(c, cell::ITHCOM) = limited(term + at(c, cell::IG4THR) + at(c, cell::IG4BKI), at(c, cell::ITHCML));
    return;
  }
  const double correction =
      limited(at(c, cell::IKG4H) * limited(at(c, cell::IG4EH), kHeightLimit) / speed * kDegPerRad, at(c, cell::IG4GLM));
  double& command = at(c, cell::IG4GC);
  command = vertical::toward(command, slope - correction, at(c, cell::IFPARL) * kFrameSeconds);
  // FPASEL's law, its integral summed here (the INTEG routines do not carry IG4INT).
  const vertical::PitchCommand law = vertical::fpa_law(c, command, gamma, at(c, cell::IG4THR), at(c, cell::IG4INT));
  at(c, cell::ITHCOM) = law.command;
  at(c, cell::IG4INT) = limited(at(c, cell::IG4INT) + law.increment, at(c, cell::ITHCML));
}

void ap4dsp(FloatBlock c) {
  constexpr double kIasSelect = 4;
  if (!autopilot(c) || at(c, cell::IATENG) != kIasSelect) return;
  if (at(c, cell::IPMODE) != kFullAuto && at(c, cell::IRMODE) != kFullAuto) return;
  at(c, cell::IASDSP) = at(c, cell::IG4VC);
}

namespace fourd {

void take_press(FloatBlock c) {
  double& button = element(c, cell::ID, static_cast<int>(kFullAuto) + 1);
  if (button == 0) return;
  at(c, cell::IPARM) = kFullAuto;
  at(c, cell::IRARM) = kFullAuto;
  at(c, cell::IATARM) = kFullAuto;
  button = 0;
}

void pitch_engage(FloatBlock c, double glideslope) {
  double& arm = at(c, cell::IPARM);
  double& mode = at(c, cell::IPMODE);
  double& behind = at(c, cell::IG4GSA);
  if (arm != 0 && (arm != kFullAuto || ready(c))) {
    if (arm == glideslope && mode == kFullAuto) {
      behind = kSet;
    } else {
      if (arm == kFullAuto && mode == glideslope) behind = kSet;
      mode = arm;
      at(c, cell::IALCAP) = 0;
    }
    arm = 0;
  }
  if (mode != kFullAuto) {
    behind = 0;
  } else if (behind != 0 && glideslope_ready(c)) {
    mode = glideslope;
    behind = 0;
    if (below_handover(c)) at(c, cell::IGSCPD) = kSet;
  }
}

void roll_engage(FloatBlock c) {
  double& arm = at(c, cell::IRARM);
  if (arm == 0 || (arm == kFullAuto && !ready(c))) return;
  at(c, cell::IRMODE) = arm;
  arm = 0;
}

bool speed_engage(FloatBlock c, double select) {
  double& arm = at(c, cell::IATARM);
  if (arm == 0) return false;
  if (arm == kFullAuto) {
    if (at(c, cell::IPMODE) != kFullAuto && at(c, cell::IRMODE) != kFullAuto) return false;
    at(c, cell::IATENG) = select;
  } else {
    at(c, cell::IATENG) = arm;
  }
  arm = 0;
  return true;
}

}  // namespace fourd

}  // namespace sharp::avionics_float
