#include "avionics-float/navigation.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-fixed/navigation.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

// TANGNT's limit: the angle at most 45 deg either way.
constexpr double kTangentLimitDeg = 45;

double tangent(double angle_deg) { return std::tan(limited(angle_deg, kTangentLimitDeg) / kDegPerRad); }

bool mls_usable(FloatBlock c) { return at(c, cell::IAZVAL) != 0 && at(c, cell::IDMVAL) != 0; }

// A, D and B of the quadratic; whether EL2 is used.
bool quadratic_terms(FloatBlock c) {
  const bool elevation = at(c, cell::IELSVL) != 0;
  const double ta = tangent(at(c, cell::IAZMLS));
  const double te = elevation ? tangent(at(c, cell::IELSEL)) : 0;
  at(c, cell::ITANAZ) = ta;
  at(c, cell::ITANEL) = te;
  at(c, cell::ISBA) = 1 + ta * ta + te * te;
  const double d = elevation
                       ? at(c, cell::IHELS) - at(c, cell::IHMAZ) + te * (at(c, cell::IXELS) - at(c, cell::IXMAZ))
                       : at(c, cell::IHMLS) - at(c, cell::IHMAZ);
  at(c, cell::ISBD) = d;
  at(c, cell::ISBB) = d * te;
  return elevation;
}

}  // namespace

void sblgsn(FloatBlock c) {
  if (!mls_usable(c)) return;
  const bool elevation = quadratic_terms(c);
  const double a = at(c, cell::ISBA), b = at(c, cell::ISBB), d = at(c, cell::ISBD);
  const double r = at(c, cell::IDMMLS);
  const double root = std::sqrt(std::max(0.0, b * b - a * (d * d - r * r)));
  at(c, cell::ISBS) = root;
  const double xr = (b - root) / a;  // X_R, the approach-side root
  at(c, cell::IXMLS) = at(c, cell::IXMAZ) + xr;
  at(c, cell::IYMLS) = at(c, cell::IYMAZ) - xr * at(c, cell::ITANAZ);
  at(c, cell::IDS14) = elevation ? kSet : 0;
  if (!elevation) return;
  const double horizontal =
      std::hypot(at(c, cell::IXELS) - at(c, cell::IXMLS), at(c, cell::IYELS) - at(c, cell::IYMLS));
  at(c, cell::IHMLS) = at(c, cell::IHELS) + horizontal * at(c, cell::ITANEL);
}

void station_fix(FloatBlock c, const StationCells& s) {
  double beta = at(c, s.bearing) - at(c, cell::IRWHDG);
  if (beta > 180) beta -= 360;
  if (beta < -180) beta += 360;
  at(c, s.sine) = std::sin(beta / kDegPerRad);
  at(c, s.cosine) = std::cos(beta / kDegPerRad);
  const double range = at(c, s.range), rise = at(c, cell::IHCG) - at(c, s.h_station);
  const double horizontal = std::sqrt(std::max(0.0, range * range - rise * rise));
  at(c, s.horizontal) = horizontal;
  at(c, s.x_fix) = at(c, s.x_station) + horizontal * at(c, s.cosine);
  at(c, s.y_fix) = at(c, s.y_station) + horizontal * at(c, s.sine);
}

void tacan(FloatBlock c) {
  if (at(c, cell::IDS12) != 0 || at(c, cell::IDS13) != 0) return;
  station_fix(c, {cell::ITCBRG, cell::ITCRNG, cell::IXTAC, cell::IYTAC, cell::IHTAC, cell::ITCSIN, cell::ITCCOS,
                  cell::ITCHOR, cell::IXTCN, cell::IYTCN});
}

// navrest: MLSTRY and TACTRY, routines of their own that VLDNAV calls.
void mlstry(FloatBlock c) {
  const bool mls = mls_usable(c);
  at(c, cell::IMLSOK) = mls ? kSet : 0;
  const double frames = at(c, cell::IMLSTM);
  at(c, cell::IMLSTM) = mls ? (frames < at(c, cell::IMLSDL) ? frames + 1 : frames) : 0;
}

void tactry(FloatBlock c) { at(c, cell::ITACOK) = at(c, cell::IDS12) == 0 && at(c, cell::IDS13) == 0 ? kSet : 0; }

void vldnav(FloatBlock c) {
  mlstry(c);
  tactry(c);
  const bool mls = at(c, cell::IMLSOK) != 0;
  const bool tacan = at(c, cell::ITACOK) != 0;
  const double delay = at(c, cell::IMLSDL);
  at(c, cell::IDRFLG) = 0;
  // nav-ils: the ILS when IILSSL selects it and VHFILS found it usable (avionics-float/ils.cpp).
  if (at(c, cell::IILSSL) != 0 && at(c, cell::IILSOK) != 0) {
    at(c, cell::INAVSL) = avionics_fixed::kIls;
  } else if (mls && at(c, cell::IMLSTM) >= delay) {
    at(c, cell::INAVSL) = avionics_fixed::kMls;
  } else if (tacan) {
    at(c, cell::INAVSL) = avionics_fixed::kTacan;
  } else if (at(c, cell::IVOROK) != 0) {  // vor: VORTRY's VOR/DME (avionics-float/vor.cpp)
    at(c, cell::INAVSL) = avionics_fixed::kVorDme;
  } else {
    at(c, cell::INAVSL) = avionics_fixed::kDeadReckoning;
    at(c, cell::IDRFLG) = kSet;
  }
}

}  // namespace sharp::avionics_float
