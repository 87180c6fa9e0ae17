#include "avionics-float/wind.hpp"

#include <algorithm>
#include <cmath>

#include "aircraft/units.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

// ILSWND computes the crab angle only above this horizontal air speed (ft/s).
constexpr double kCrabMinimumSpeed = 50;

// One axis of the lag w' = (v_nav - v_air - w)/tau_w, one frame's step (tau_w in frames). The
// carried remainder, an input, enters the step as the fixed form's does; the float form leaves none.
void lag(FloatBlock c, const auto& nav, const auto& air, const auto& wind, const auto& remainder, double frames) {
  at(c, wind) += (at(c, nav) - at(c, air) - at(c, wind) + at(c, remainder)) / frames;
  at(c, remainder) = 0;
}

}  // namespace

void airacc(FloatBlock c) {
  const double tas = at(c, cell::ITAS) * aircraft::kFpsPerKt;
  const double climb = at(c, cell::IHDTCM);
  const double horizontal = std::sqrt(std::max(0.0, tas * tas - climb * climb));
  at(c, cell::IVHAIR) = horizontal;
  const double psi = at(c, cell::IPSI) / kDegPerRad;
  at(c, cell::IAIRSN) = std::sin(psi);
  at(c, cell::IAIRCS) = std::cos(psi);
  at(c, cell::IVXAIR) = horizontal * std::cos(psi);
  at(c, cell::IVYAIR) = horizontal * std::sin(psi);
}

void wind(FloatBlock c) {
  if (at(c, cell::INAVSL) == 0) return;  // dead reckoning: the estimate frozen
  if (at(c, cell::INAVIN) == 0) return;  // no navigation velocity before COMFIL starts
  if (at(c, cell::INAVSW) < at(c, cell::INAVFD)) return;  // COMFIL's velocity settling after a switch
  const double frames = at(c, cell::IWNDTC);
  lag(c, cell::IXDNAV, cell::IVXAIR, cell::IWNDX, cell::IWNDXR, frames);
  lag(c, cell::IYDNAV, cell::IVYAIR, cell::IWNDY, cell::IWNDYR, frames);
  const double delay = at(c, cell::IWNDDL);
  if (at(c, cell::IWNDTM) < delay) at(c, cell::IWNDTM) += 1;
  if (at(c, cell::IWNDTM) >= delay) at(c, cell::IWNDVL) = kSet;
}

void ilswnd(FloatBlock c) {
  if (at(c, cell::IWNDVL) == 0) {
    at(c, cell::IHDWND) = 0;
    at(c, cell::ICRWND) = 0;
    at(c, cell::IWCRAB) = 0;
    return;
  }
  at(c, cell::IHDWND) = -at(c, cell::IWNDX);
  at(c, cell::ICRWND) = at(c, cell::IWNDY);
  const double speed = at(c, cell::IVHAIR);
  at(c, cell::IWCRAB) = speed < kCrabMinimumSpeed ? 0 : -at(c, cell::ICRWND) / speed * kDegPerRad;
}

}  // namespace sharp::avionics_float
