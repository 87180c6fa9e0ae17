#include "avionics-float/vertical.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace vertical {

double flight_path_angle(FloatBlock c) {
  return at(c, stl::IHDTCM) / std::max(at(c, stl::IVGND), kLowestSpeed) * kDegPerRad;
}

PitchCommand fpa_law(FloatBlock c, double gamma_command, double gamma, double reference, double integral) {
  const double error = gamma_command - gamma;
  const double command = error * at(c, stl::IKGAMA) + reference + integral;
  return {limited(command, at(c, stl::ITHCML)), error * at(c, stl::IGAMAI)};
}

double toward(double command, double target, double step) { return command + limited(target - command, step); }

double path_term(FloatBlock c) {
  return at(c, stl::IBKHE) * at(c, stl::IKALTO) - at(c, stl::IBKHDE) * at(c, stl::IKAH1);
}

double backside_term(FloatBlock c, double share) {
  return at(c, stl::IASDOT) * at(c, stl::IKBVD) - at(c, stl::IVCERR) * at(c, stl::IKBV) + share;
}

double backside_increment(FloatBlock c) {
  return at(c, stl::ITHRTE) * kFrameSeconds * at(c, stl::IKBX) - at(c, stl::IVCERR) * at(c, stl::IKBVI);
}

bool path_backside(FloatBlock c) {
  const double speed = at(c, stl::IATENG);
  return (speed == 3 || speed == 4) && at(c, stl::IBKFLP) <= at(c, stl::IDLFLP);
}

double path_backside_term(FloatBlock c, double term) { return backside_term(c, term * at(c, stl::IKBPH)); }

}  // namespace vertical

namespace {

namespace cell = stl;
using vertical::flight_path_angle;
using vertical::fpa_law;
using vertical::PitchCommand;
using vertical::toward;

bool engaged(FloatBlock c, double mode) { return at(c, cell::IAPEN) != 0 && at(c, cell::IPMODE) == mode; }

struct AltitudeTerm {
  double error, term;
};

// ALTHLD's P and E: the path errors from its reference, where TASS's backside throttle reads them.
AltitudeTerm altitude_term(FloatBlock c) {
  at(c, cell::IBKHE) = limited(at(c, cell::IALTRF) - at(c, cell::IZCG), 250.0);
  at(c, cell::IBKHDE) = at(c, cell::IHDTCM);
  return {at(c, cell::IBKHE), vertical::path_term(c)};
}

// The command before the speed protection took IVPRTH from it, the last frame's (the laws synchronise to it).
double unprotected_command(FloatBlock c) { return at(c, cell::IVPCMD); }

bool any_engaged(FloatBlock c) {
  return engaged(c, 6) || engaged(c, 7) || engaged(c, 8) || engaged(c, 10) || engaged(c, 16);
}

// The backside (gnc-notes C9): from the flap threshold IBKFLP on, with the autothrottle in IAS hold,
// the altitude hold's elevator holds the speed and TASS's throttle the altitude. IAS select flies its
// speed change on the frontside (the autothrottle), and the backside takes over when it holds.
bool backside(FloatBlock c) { return at(c, cell::IBKFLP) <= at(c, cell::IDLFLP) && at(c, cell::IATENG) == 3; }

// The backside's P: less pitch for a speed below the reference, more for a speed rising, and the share
// IKBH of the altitude term.
double backside_term(FloatBlock c) { return vertical::backside_term(c, altitude_term(c).term * at(c, cell::IKBH)); }

double althld_term(FloatBlock c, bool back) { return back ? backside_term(c) : altitude_term(c).term; }

}  // namespace

void althld(FloatBlock c) {
  if (!engaged(c, 6)) {
    at(c, cell::IALTRF) = at(c, cell::IALCAP) == 0 ? at(c, cell::IZCG) : at(c, cell::IALTSA);
    at(c, cell::IALTHR) = unprotected_command(c) - altitude_term(c).term;
    at(c, cell::IALTIN) = 0;
    at(c, cell::IBKSID) = 0;
    return;
  }
  const bool back = backside(c);
  if (back != (at(c, cell::IBKSID) != 0)) {
    // THE ARRANGEMENT CHANGES: THE NEW ONE CONTINUES THE PRESENT COMMAND
    at(c, cell::IBKSID) = back ? kSet : 0;
    at(c, cell::IALTHR) = unprotected_command(c) - althld_term(c, back);
    at(c, cell::IALTIN) = 0;
  }
  const AltitudeTerm altitude = altitude_term(c);
  const double increment = back ? vertical::backside_increment(c) : altitude.error * at(c, cell::IKGALT);
  at(c, cell::IALTIN) = limited(increment + at(c, cell::IALTIN), vertical::kAltitudeIntegralLimit);
  at(c, cell::ITHCOM) =
      limited(althld_term(c, back) + at(c, cell::IALTHR) + at(c, cell::IALTIN), at(c, cell::ITHCML));
}

void altsel(FloatBlock c) {
  const double hdot = at(c, cell::IHDTCM);
  if (!engaged(c, 7)) {
    at(c, cell::IHHCMD) = hdot;
    at(c, cell::IALFLG) = 0;
    at(c, cell::IALCAP) = 0;
    at(c, cell::IALSTR) = unprotected_command(c);
    at(c, cell::IZALS) = 0;
    at(c, cell::IDZALS) = 0;
    return;
  }
  const double distance = limited(at(c, cell::IALTSA) - at(c, cell::IZCG), 1000.0);
  const double asymptotic = distance * at(c, cell::IKCAP);
  if (std::abs(hdot) >= std::abs(asymptotic)) at(c, cell::IALFLG) = kSet;
  if (at(c, cell::IALFLG) != 0 && at(c, cell::IALBND) >= std::abs(distance)) at(c, cell::IALCAP) = kSet;
  const double target = limited(asymptotic, at(c, cell::IVSLIM));
  at(c, cell::IHHCMD) = toward(at(c, cell::IHHCMD), target, at(c, cell::IHDSTP));
  const double rate_error = at(c, cell::IHHCMD) - hdot;
  at(c, cell::IDZALS) = rate_error * at(c, cell::IKHDI);
  at(c, cell::ITHCOM) = limited(rate_error * at(c, cell::IKAH1) + at(c, cell::IALSTR) + at(c, cell::IZALS),
                                at(c, cell::ITHCML));
}

void fpahld(FloatBlock c) {
  const double gamma = flight_path_angle(c);
  if (!engaged(c, 8)) {
    at(c, cell::IFPREF) = gamma;
    at(c, cell::IFPHTR) = unprotected_command(c);
    at(c, cell::IZFPH) = 0;
    at(c, cell::IDZFPH) = 0;
    return;
  }
  const PitchCommand law = fpa_law(c, at(c, cell::IFPREF), gamma, at(c, cell::IFPHTR), at(c, cell::IZFPH));
  at(c, cell::ITHCOM) = law.command;
  at(c, cell::IDZFPH) = law.increment;
}

void fpasel(FloatBlock c) {
  const double gamma = flight_path_angle(c);
  if (!engaged(c, 10)) {
    at(c, cell::IGACMD) = gamma;
    at(c, cell::IFPSTR) = unprotected_command(c);
    at(c, cell::IZFPS) = 0;
    at(c, cell::IDZFPS) = 0;
    return;
  }
  at(c, cell::IGACMD) = toward(at(c, cell::IGACMD), at(c, cell::IFPADS), at(c, cell::IFPARL) * kFrameSeconds);
  const PitchCommand law = fpa_law(c, at(c, cell::IGACMD), gamma, at(c, cell::IFPSTR), at(c, cell::IZFPS));
  at(c, cell::ITHCOM) = law.command;
  at(c, cell::IDZFPS) = law.increment;
}

namespace {

// Below IVPROT the pitch command gives up IKVPR deg per kt of the deficit; the reduction moves at ITHRTL.
void speed_protection(FloatBlock c) {
  at(c, cell::IVPCMD) = at(c, cell::ITHCOM);
  if (!any_engaged(c)) {
    at(c, cell::IVPRTH) = 0;
    return;
  }
  const double limit = at(c, cell::ITHCML);
  const double deficit = limited(std::max(at(c, cell::IVPROT) - at(c, cell::ICAS), 0.0), 20.0);
  const double target = limited(deficit * at(c, cell::IKVPR), 2 * limit);  // from +ITHCML to -ITHCML
  at(c, cell::IVPRTH) = toward(at(c, cell::IVPRTH), target, at(c, cell::ITHRTL) * kFrameSeconds);
  at(c, cell::ITHCOM) = limited(at(c, cell::ITHCOM) - at(c, cell::IVPRTH), limit);
}

void goarnd_law(FloatBlock c) {
  const double gamma = flight_path_angle(c);
  const auto synchronise = [&] {
    at(c, cell::IGAGC) = gamma;
    at(c, cell::IGATHR) = unprotected_command(c);
    at(c, cell::IGAINT) = 0;
  };
  if (!engaged(c, 16)) {
    at(c, cell::IGACLB) = 0;
    synchronise();
    return;
  }
  if (at(c, cell::IGACLB) == 0) {
    if (at(c, cell::IHDTCM) < 0) {
      at(c, cell::ITHCOM) =
          toward(unprotected_command(c), at(c, cell::ITHGA), at(c, cell::ITHRTL) * kFrameSeconds);
      return;
    }
    at(c, cell::IGACLB) = kSet;
    synchronise();
  }
  at(c, cell::IGAGC) = toward(at(c, cell::IGAGC), at(c, cell::IGAMGA), at(c, cell::IFPARL) * kFrameSeconds);
  const PitchCommand law = fpa_law(c, at(c, cell::IGAGC), gamma, at(c, cell::IGATHR), at(c, cell::IGAINT));
  at(c, cell::ITHCOM) = law.command;
  at(c, cell::IGAINT) = limited(law.increment + at(c, cell::IGAINT), at(c, cell::ITHCML));
}

}  // namespace

void goarnd(FloatBlock c) {
  goarnd_law(c);
  speed_protection(c);
}

}  // namespace sharp::avionics_float
