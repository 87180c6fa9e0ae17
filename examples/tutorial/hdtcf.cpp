#include "avionics-float/hdtcf.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

namespace {

namespace cell = stl;

// The filter's design (docs/tutorial.md, "The law"): a natural frequency of 0.3 rad/s and a damping
// of 0.7, so the barometric altitude is trusted below about 0.05 Hz and the accelerometers above.
constexpr double kOmega = 0.3;             // rad/s
constexpr double kZeta = 0.7;
constexpr double kK1 = 2 * kZeta * kOmega;  // 1/s
constexpr double kK2 = kOmega * kOmega;     // 1/s^2
constexpr double kGravity = 32.174;         // ft/s^2 per g

// The vertical acceleration in g from the body-axis specific force: the small-angle form of
// n_up = n_x sin(theta) - n_y sin(phi) cos(theta) - n_z cos(phi) cos(theta), less the 1 g of gravity.
// The side force's term n_y phi is left out: it is below 2e-4 g in coordinated flight, and without
// it the listing fits one 64-word slot (docs/tutorial.md, "The law").
double vertical_acceleration(FloatBlock c) {
  const double theta = at(c, cell::ITHETA) / kDegPerRad;
  const double phi = at(c, cell::IPHI) / kDegPerRad;
  const double cosines = 1 - (theta * theta + phi * phi) / 2;
  return at(c, cell::IACCXB) * theta - at(c, cell::IACCZB) * cosines - 1;
}

// The filter runs on the altitude relative to the last barometric altitude: IHFP is the estimate's
// move from it, so the altitude itself, which needs a coarse scale, never enters a fine-scaled state.
void filter(FloatBlock c) {
  const double error = at(c, cell::IZCG) - at(c, cell::IZCGP) - at(c, cell::IHFP);  // ft
  at(c, cell::IHDTFS) += kFrameSeconds * (kGravity * vertical_acceleration(c) + kK2 * error);
  at(c, cell::IHFP) = kFrameSeconds * (at(c, cell::IHDTFS) + kK1 * error) - error;
}

// In the I.C. mode the filter starts from the trim: the altitude rate BASIC gives, no error.
void synchronise(FloatBlock c) {
  at(c, cell::IHDTFS) = at(c, cell::IHDTCM);
  at(c, cell::IHFP) = kFrameSeconds * at(c, cell::IHDTFS);
}

}  // namespace

void hdtcf(FloatBlock c) {
  if (at(c, cell::IMODE) > 0) filter(c);
  else synchronise(c);
  at(c, cell::IZCGP) = at(c, cell::IZCG);
  at(c, cell::IHDTF) = at(c, cell::IHDTFS);
}

}  // namespace sharp::avionics_float
