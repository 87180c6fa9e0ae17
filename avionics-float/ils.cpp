#include "avionics-float/ils.hpp"

#include <algorithm>
#include <cmath>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

// TANGNT's limit, as SBLGSN's.
constexpr double kTangentLimitDeg = 45;

}  // namespace

void vhfils(FloatBlock c) {
  const double loc = at(c, cell::ILOCDM), gs = at(c, cell::IGSDM);
  at(c, cell::ILOCAN) = loc * at(c, cell::ILOCK);
  at(c, cell::IGSANG) = at(c, cell::IGPANG) + gs * at(c, cell::IGSK);
  const bool usable = at(c, cell::ILOCVL) != 0 && at(c, cell::IGSVL) != 0 &&
                      std::abs(loc) <= at(c, cell::ILOCLM) && std::abs(gs) <= at(c, cell::IGSLM);
  at(c, cell::IILSOK) = usable ? kSet : 0;
}

void sbils(FloatBlock c) {
  if (at(c, cell::IILSOK) == 0) return;
  const double range = at(c, cell::IDMMLS), rise = at(c, cell::IHILS) - at(c, cell::IHMAZ);
  const double horizontal = std::sqrt(std::max(0.0, range * range - rise * rise));
  at(c, cell::IILHOR) = horizontal;
  const double azimuth = at(c, cell::ILOCAN) / kDegPerRad;
  at(c, cell::IILSIN) = std::sin(azimuth);
  at(c, cell::IILCOS) = std::cos(azimuth);
  at(c, cell::IXILS) = at(c, cell::IXMAZ) - horizontal * at(c, cell::IILCOS);
  at(c, cell::IYILS) = at(c, cell::IYMAZ) + horizontal * at(c, cell::IILSIN);
  at(c, cell::IILTGS) = std::tan(limited(at(c, cell::IGSANG), kTangentLimitDeg) / kDegPerRad);
  const double to_antenna =
      std::hypot(at(c, cell::IXILG) - at(c, cell::IXILS), at(c, cell::IYILG) - at(c, cell::IYILS));
  at(c, cell::IILGHR) = to_antenna;
  at(c, cell::IHILS) = at(c, cell::IHILG) + to_antenna * at(c, cell::IILTGS);
}

}  // namespace sharp::avionics_float
