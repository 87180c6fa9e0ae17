#include "avionics-float/navfilter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "aircraft/units.hpp"
#include "avionics-fixed/navfilter.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;
namespace fx = avionics_fixed;

// IKNAV's counts per unit gain (avionics-fixed/navfilter.hpp: the frame and the cells' scales folded in).
constexpr double kPositionGainCounts = 52428.8;  // K1 = 0.05 s x 1024/4 x 2**12 k1
constexpr double kVelocityGainCounts = 52428.8;  // K2 = 0.05 s x 4096/4 x 2**10 k2
constexpr double kBiasGainCounts = 838860.8;     // K3 = 0.05 s x 16384/4 x 2**12 k3
constexpr double kBleed = 1.0 / 32;              // the bias's share bled per frame in dead reckoning
constexpr double kDifferenceLimitFt = fx::kDifferenceLimit * 4.0;
constexpr double kMinimumGroundSpeedFps = 16;
constexpr double kSlopeLimit = 0.5;

double sine(double deg) { return std::sin(deg / kDegPerRad); }
double cosine(double deg) { return std::cos(deg / kDegPerRad); }

struct Gains {
  double k1, k2, k3;
};

Gains gains(FloatBlock c, int first) {
  return {element(c, cell::IKNAV, first) / kPositionGainCounts,
          element(c, cell::IKNAV, first + 1) / kVelocityGainCounts,
          element(c, cell::IKNAV, first + 2) / kBiasGainCounts};
}

// gnc-notes C4's Euler step on one axis.
void filter_axis(FloatBlock c, int axis, double& position, double& velocity, double acceleration, double e,
                 const Gains& k) {
  double& bias = element(c, cell::IBNAV, axis);
  position += kFrameSeconds * (velocity + k.k1 * e);
  velocity += kFrameSeconds * (acceleration + bias + k.k2 * e);
  bias += kFrameSeconds * k.k3 * e;
}

void reckon_axis(FloatBlock c, int axis, double& position, double& velocity, double air, double wind) {
  velocity = air + wind;
  element(c, cell::IDNVR, axis) = 0;
  element(c, cell::INERR, axis) = 0;
  element(c, cell::IBNAV, axis) *= 1 - kBleed;
  position += kFrameSeconds * velocity;
}

double faded(FloatBlock c, double& flag, double e) {
  if (flag == 0) return e;
  if (at(c, cell::INAVSW) >= at(c, cell::INAVFD)) {
    flag = 0;
    return e;
  }
  return e * at(c, cell::INAVSW) / at(c, cell::INAVFD);
}

constexpr double kResidualLimitFt = fx::kResidualLimit / 4.0;

void initialise(FloatBlock c) {
  at(c, cell::IXNAV) = at(c, cell::IXCG);
  at(c, cell::IYNAV) = at(c, cell::IYCG);
  at(c, cell::IHNAV) = at(c, cell::IHCG);
  at(c, cell::IXDNAV) = at(c, cell::IVGND) * element(c, cell::IDCBR, 1);
  at(c, cell::IYDNAV) = at(c, cell::IVGND) * element(c, cell::IDCBR, 4);
  at(c, cell::IHDNAV) = at(c, cell::IHDTCM);
  for (int i = 1; i <= 3; ++i) {
    element(c, cell::INAVR, i) = 0;
    element(c, cell::IDNVR, i) = 0;
    element(c, cell::IBNAV, i) = 0;
    element(c, cell::INERR, i) = 0;
  }
  at(c, cell::INAVLS) = at(c, cell::INAVSL);
  at(c, cell::IHSRC) = 0;
  at(c, cell::INAVSW) = 0;
  at(c, cell::INAVFH) = 0;
  at(c, cell::INAVFV) = 0;
  at(c, cell::INAVIN) = kSet;
}

// The fixed form's residues below a count, folded into the exact states (0 from the float's own frames).
void fold_residues(FloatBlock c) {
  double* position[3] = {&at(c, cell::IXNAV), &at(c, cell::IYNAV), &at(c, cell::IHNAV)};
  double* velocity[3] = {&at(c, cell::IXDNAV), &at(c, cell::IYDNAV), &at(c, cell::IHDNAV)};
  for (int i = 1; i <= 3; ++i) {
    *position[i - 1] += element(c, cell::INAVR, i);
    *velocity[i - 1] += element(c, cell::IDNVR, i);
    element(c, cell::INAVR, i) = 0;
    element(c, cell::IDNVR, i) = 0;
  }
}

struct HeightFix {
  int source;
  double height_ft;
};

HeightFix height_fix(FloatBlock c, int navaid) {
  if (at(c, cell::IRDVAL) != 0 && at(c, cell::IRDALT) < at(c, cell::IRADLM))
    return {fx::kHeightRadar, at(c, cell::IRDALT)};
  if (navaid == fx::kMls && at(c, cell::IDS14) != 0) return {fx::kHeightElevation, at(c, cell::IHMLS)};
  if (navaid == fx::kIls) return {fx::kHeightElevation, at(c, cell::IHILS)};
  return {fx::kHeightBaro, at(c, cell::IZCG) - at(c, cell::IRNALT)};
}

}  // namespace

void dircos(FloatBlock c) {
  const double phi = at(c, cell::IPHI), theta = at(c, cell::ITHETA), psi = at(c, cell::IPSI);
  const double sf = sine(phi), cf = cosine(phi), st = sine(theta), ct = cosine(theta), sp = sine(psi),
               cp = cosine(psi);
  const std::array<double, 9> m{ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
                                ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,
                                -st,     sf * ct,                cf * ct};
  for (int i = 1; i <= 9; ++i) element(c, cell::IDCBR, i) = m[static_cast<std::size_t>(i - 1)];
}

void inerac(FloatBlock c) {
  const double f[3] = {at(c, cell::IACCXB), at(c, cell::IACCYB), at(c, cell::IACCZB)};  // g
  const auto axis = [&](int row) {
    double sum = 0;
    for (int j = 0; j < 3; ++j) sum += element(c, cell::IDCBR, row + j) * f[j];
    return sum * aircraft::kGravityFps2;
  };
  at(c, cell::IAXNAV) = axis(1);
  at(c, cell::IAYNAV) = axis(4);
  at(c, cell::IAZNAV) = -axis(7) - aircraft::kGravityFps2;
}

void comfil(FloatBlock c) {
  if (at(c, cell::INAVIN) == 0) {
    initialise(c);
    return;
  }
  fold_residues(c);
  const int navaid = static_cast<int>(at(c, cell::INAVSL));
  const HeightFix fix = height_fix(c, navaid);
  const bool horizontal_switch = at(c, cell::INAVLS) != at(c, cell::INAVSL);
  const bool vertical_switch = at(c, cell::IHSRC) != fix.source;
  if (horizontal_switch || vertical_switch)
    at(c, cell::INAVSW) = 0;
  else
    at(c, cell::INAVSW) = std::min<double>(at(c, cell::INAVSW) + 1, fx::kSwitchClockMax);
  at(c, cell::INAVLS) = at(c, cell::INAVSL);
  at(c, cell::IHSRC) = fix.source;
  double eh = fix.height_ft - at(c, cell::IHNAV);
  if (vertical_switch) at(c, cell::INAVFV) = std::abs(eh) > at(c, cell::INAVGV) ? kSet : 0;
  eh = limited(faded(c, at(c, cell::INAVFV), eh), kResidualLimitFt);
  element(c, cell::INERR, 3) = eh;
  const int vertical = fix.source == fx::kHeightRadar
                           ? fx::kGainsRadar
                           : (fix.source == fx::kHeightElevation ? fx::kGainsElevation : fx::kGainsBaro);
  filter_axis(c, 3, at(c, cell::IHNAV), at(c, cell::IHDNAV), at(c, cell::IAZNAV), eh, gains(c, vertical));
  if (navaid == fx::kDeadReckoning) {
    reckon_axis(c, 1, at(c, cell::IXNAV), at(c, cell::IXDNAV), at(c, cell::IVXAIR), at(c, cell::IWNDX));
    reckon_axis(c, 2, at(c, cell::IYNAV), at(c, cell::IYDNAV), at(c, cell::IVYAIR), at(c, cell::IWNDY));
    return;
  }
  const bool mls = navaid == fx::kMls, tacan = navaid == fx::kTacan, vor = navaid == fx::kVorDme;  // vor
  const double x_fix = mls     ? at(c, cell::IXMLS)
                       : tacan ? at(c, cell::IXTCN)
                       : vor   ? at(c, cell::IXVDM)
                               : at(c, cell::IXILS);
  const double y_fix = mls     ? at(c, cell::IYMLS)
                       : tacan ? at(c, cell::IYTCN)
                       : vor   ? at(c, cell::IYVDM)
                               : at(c, cell::IYILS);
  double ex = limited(x_fix - at(c, cell::IXNAV), kDifferenceLimitFt);
  double ey = limited(y_fix - at(c, cell::IYNAV), kDifferenceLimitFt);
  if (horizontal_switch) {
    const double gate = at(c, cell::INAVGH);
    at(c, cell::INAVFH) = std::abs(ex) > gate || std::abs(ey) > gate ? kSet : 0;
  }
  ex = limited(faded(c, at(c, cell::INAVFH), ex), kResidualLimitFt);
  ey = limited(faded(c, at(c, cell::INAVFH), ey), kResidualLimitFt);
  element(c, cell::INERR, 1) = ex;
  element(c, cell::INERR, 2) = ey;
  const Gains k = gains(c, mls ? fx::kGainsMls : (tacan || vor ? fx::kGainsTacan : fx::kGainsIls));  // vor: TACAN's
  filter_axis(c, 1, at(c, cell::IXNAV), at(c, cell::IXDNAV), at(c, cell::IAXNAV), ex, k);
  filter_axis(c, 2, at(c, cell::IYNAV), at(c, cell::IYDNAV), at(c, cell::IAYNAV), ey, k);
}

void inergm(FloatBlock c) {
  const double vg = std::hypot(at(c, cell::IXDNAV), at(c, cell::IYDNAV));
  at(c, cell::IVGNAV) = vg;
  if (vg < kMinimumGroundSpeedFps) {
    at(c, cell::IGAMNV) = 0;
    return;
  }
  at(c, cell::IGAMNV) = std::atan(limited(at(c, cell::IHDNAV) / vg, kSlopeLimit)) * kDegPerRad;
}

}  // namespace sharp::avionics_float
