#include "avionics-float/approach.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

constexpr double kGlideslope = 14, kFlare = 17;  // IPMODE (docs/approach.md)
constexpr double kErrorLimitDeg = 3;             // BETAGS in the deviation's product (the fixed word's limit)
constexpr double kFlareHeightLimitFt = 250;      // the flare's height term (the fixed quotient's limit)
constexpr double kDeviationLimitFt = 100;        // IGSDEV (the fixed h-dot law's word)

bool engaged(FloatBlock c, double mode) { return at(c, cell::IAPEN) != 0 && at(c, cell::IPMODE) == mode; }

// The h-dot law's P: IKAH1 (HCMD - IHDTCM), deg.
double rate_term(FloatBlock c, double command) { return (command - at(c, cell::IHDTCM)) * at(c, cell::IKAH1); }

void synchronise(FloatBlock c, double command, double& reference, double& integral) {
  reference = at(c, cell::IVPCMD) - rate_term(c, command);
  integral = 0;
}

void rate_law(FloatBlock c, double command, double reference, double& integral) {
  const double limit = at(c, cell::ITHCML);
  integral = limited(integral + (command - at(c, cell::IHDTCM)) * at(c, cell::IKGSI), limit);
  at(c, cell::ITHCOM) = limited(rate_term(c, command) + reference + integral, limit);
}

void glideslope_error(FloatBlock c) {
  const double beta = at(c, cell::IELMLS) - at(c, cell::IGSREF);
  at(c, cell::IBTAGS) = beta;
  const double range = std::max(at(c, cell::IXMEL) - at(c, cell::IXNAV), at(c, cell::IGSRMN));
  at(c, cell::IGSDEV) = limited(range * limited(beta, kErrorLimitDeg) / kDegPerRad, kDeviationLimitFt);
}

// The path's sink at the ground speed (the small angle's tangent) less the deviation's correction.
double glideslope_rate(FloatBlock c) {
  return -at(c, cell::IVGND) * at(c, cell::IGSREF) / kDegPerRad - at(c, cell::IGSDEV) * at(c, cell::IKGSC2);
}

double wheel_height(FloatBlock c) { return at(c, cell::IHCG) + at(c, cell::IZ); }

}  // namespace

void pamls(FloatBlock c) {
  glideslope_error(c);
  double& command = at(c, cell::IHDGS);
  if (!engaged(c, kGlideslope)) {
    at(c, cell::IGSARM) = 0;
    at(c, cell::IGSCPD) = 0;
    at(c, cell::IGSOFF) = 0;
    at(c, cell::IEXFLR) = 0;
    command = at(c, cell::IHDTCM);
    synchronise(c, command, at(c, cell::IGSTHR), at(c, cell::IGSITT));
    return;
  }
  const double height = at(c, cell::IHCG);
  if (at(c, cell::IGSARM) == 0 && at(c, cell::IGSCPD) == 0) {
    if (height < at(c, cell::IGSMNH)) {  // section 4.3 (9): below 600 ft the mode is turned off
      at(c, cell::IGSOFF) = kSet;
      return;
    }
    at(c, cell::IGSARM) = kSet;
  }
  const bool valid = at(c, cell::IDS14) != 0;
  if (at(c, cell::IGSCPD) == 0) {
    if (!valid || std::abs(at(c, cell::IBTAGS)) > at(c, cell::IGSCBD)) {
      rate_law(c, command, at(c, cell::IGSTHR), at(c, cell::IGSITT));
      return;
    }
    at(c, cell::IGSCPD) = kSet;
    at(c, cell::IGSARM) = 0;
  }
  if (valid && height > at(c, cell::IGSCUT)) command = glideslope_rate(c);
  if (wheel_height(c) <= at(c, cell::IHFLAR)) at(c, cell::IEXFLR) = kSet;
  rate_law(c, command, at(c, cell::IGSTHR), at(c, cell::IGSITT));
}

void flare(FloatBlock c) {
  const double above = limited(wheel_height(c) - at(c, cell::IHFLOF), kFlareHeightLimitFt);
  at(c, cell::IFLRCM) = -above * at(c, cell::IKFLAR);
  double& feed_forward = at(c, cell::IFLFFC);
  if (!engaged(c, kFlare)) {
    synchronise(c, at(c, cell::IFLRCM), at(c, cell::IFLTHR), at(c, cell::IFLINT));
    feed_forward = 0;
    return;
  }
  feed_forward = limited(feed_forward + at(c, cell::IFLFFR), at(c, cell::IFLFF));
  rate_law(c, at(c, cell::IFLRCM), at(c, cell::IFLTHR) + feed_forward, at(c, cell::IFLINT));
}

}  // namespace sharp::avionics_float
