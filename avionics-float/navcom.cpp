#include "avionics-float/navcom.hpp"

#include <cmath>

#include "avionics-fixed/navcom.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {
namespace cell = stl;
namespace fx = avionics_fixed;

// A press of mode `mode`'s button, taken: the pilot's navaid, the automatic selection off.
void take_navaid_press(FloatBlock c, int mode) {
  double& button = element(c, cell::ID, mode + 1);
  if (button == 0) return;
  button = 0;
  at(c, cell::INAVPS) = mode;
  at(c, cell::IAUTNV) = 0;
}

// The navaid the pilot's button names, if it is usable: its INAVSL value, else -1.
int pilot_navaid(FloatBlock c) {
  const double mode = at(c, cell::INAVPS);
  if (mode == fx::kTacanMode) return at(c, cell::ITACOK) != 0 ? fx::kTacan : -1;
  if (mode != fx::kVorIlsMode) return -1;
  if (at(c, cell::IILSOK) != 0) return fx::kIls;
  return at(c, cell::IVOROK) != 0 ? fx::kVorDme : -1;
}

}  // namespace

void autonv(FloatBlock c) {
  take_navaid_press(c, fx::kTacanMode);
  take_navaid_press(c, fx::kVorIlsMode);
  if (at(c, cell::IAUTNV) != 0) return;
  const int navaid = pilot_navaid(c);
  if (navaid < 0) return;
  at(c, cell::INAVSL) = navaid;
  at(c, cell::IDRFLG) = 0;
}

void frmto(FloatBlock c) {
  double bearing = 0;
  if (at(c, cell::ITACOK) != 0) {
    bearing = at(c, cell::ITCBRG);
  } else if (at(c, cell::IVOROK) != 0) {
    bearing = at(c, cell::IVRBRG);
  } else {
    at(c, cell::ITOFR) = 0;
    return;
  }
  double d = bearing - at(c, cell::ICRSEL);
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  if (std::abs(d) <= 90) {
    at(c, cell::ITOFR) = -1;
    at(c, cell::IDEVCR) = d;
  } else {
    at(c, cell::ITOFR) = 1;
    at(c, cell::IDEVCR) = d < 0 ? -180 - d : 180 - d;
  }
}

void modoff(FloatBlock c) {
  const double limit = at(c, cell::IDRLIM);
  double& frames = at(c, cell::IDRTM);
  if (at(c, cell::IDRFLG) == 0)
    frames = 0;
  else if (frames < limit)
    frames += 1;
  at(c, cell::IMODOF) = frames < limit ? 0 : kSet;
}

void navoff(FloatBlock c) {
  if (at(c, cell::IMODE) > 0 && at(c, cell::INAVOF) == 0) return;
  at(c, cell::INAVIN) = 0;
  at(c, cell::IDRTM) = 0;
  at(c, cell::IMODOF) = 0;
}

void tesxan(FloatBlock c) {
  const bool flare = at(c, cell::IELSW) != 0 && at(c, cell::IE3VAL) != 0 &&
                     at(c, cell::IXMEL) - at(c, cell::IXMLS) < at(c, cell::IELMRG);
  at(c, cell::IELFN) = flare ? fx::kEl3Function : fx::kEl2Function;
  const fx::detail::ElevationCells& from = flare ? fx::detail::kEl3Cells : fx::detail::kEl2Cells;
  const fx::detail::ElevationCells& to = fx::detail::kSelectedCells;
  at(c, to.angle) = at(c, from.angle);
  at(c, to.valid) = at(c, from.valid);
  at(c, to.x) = at(c, from.x);
  at(c, to.y) = at(c, from.y);
  at(c, to.h) = at(c, from.h);
}

}  // namespace sharp::avionics_float
