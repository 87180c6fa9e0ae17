#include "avionics-float/modes.hpp"

#include <array>
#include <utility>

#include "avionics-float/ap4d.hpp"
#include "avionics-float/block.hpp"

namespace sharp::avionics_float {
namespace {

constexpr double kIasHold = 3, kIasSelect = 4, kAltitudeSelect = 7, kAltitudeHold = 6, kHeadingHold = 9,
                 kGlideslope = 14, kGoAround = 16, kFlare = 17;

// The buttons MODEIL takes, in the order it reads them (the higher mode of an axis wins), with the
// arm word of their axis.
enum class Axis { speed, vertical, lateral };
constexpr std::array<std::pair<int, Axis>, 9> kPresses{{{3, Axis::speed},
                                                        {4, Axis::speed},
                                                        {6, Axis::vertical},
                                                        {7, Axis::vertical},
                                                        {8, Axis::vertical},
                                                        {9, Axis::lateral},
                                                        {10, Axis::vertical},
                                                        {11, Axis::lateral},
                                                        {14, Axis::vertical}}};

double& arm_of(FloatBlock c, Axis axis) {
  switch (axis) {
    case Axis::speed:
      return at(c, stl::IATARM);
    case Axis::vertical:
      return at(c, stl::IPARM);
    case Axis::lateral:
      break;
  }
  return at(c, stl::IRARM);
}

void autothrottle_mode(FloatBlock c) {
  double& engaged = at(c, stl::IATENG);
  if (at(c, stl::IDS08) == 0) {
    engaged = 0;
    return;
  }
  if (at(c, stl::IPMODE) == kGoAround) {
    engaged = kGoAround;
    return;
  }
  if (at(c, stl::IPMODE) == kFlare) {
    engaged = 0;  // the flare: the throttle held
    return;
  }
  if (fourd::speed_engage(c, kIasSelect)) return;  // full auto's arm waits for 4D (docs/ap4d.md)
  if (engaged == 0 || engaged == kGoAround) engaged = kIasHold;
}

// The lateral MLS mode's arm and engage (docs/approach.md, "Lateral approach").
void lateral_mls_mode(FloatBlock c) {
  constexpr double kLateralMls = 14;
  double& armed = at(c, stl::ILCARM);
  double& captured = at(c, stl::ILCPFG);
  // Full auto's roll arm keeps it: the 4D lateral mode flies until RMLS captures.
  const double roll_arm = at(c, stl::IRARM);
  if (at(c, stl::IRMODE) == kGoAround || (roll_arm != 0 && roll_arm != fourd::kFullAuto)) {
    armed = 0;
    captured = 0;
  }
  if (at(c, stl::IPARM) == kGlideslope) {
    armed = kSet;
    captured = 0;
  }
  if (captured != 0) at(c, stl::IRMODE) = kLateralMls;
}

}  // namespace

void modeil(FloatBlock c) {
  double& state = at(c, stl::IONSTB);
  if (!(at(c, stl::IMODE) > 0)) {
    state = 0;
    return;
  }
  if (state == 0) {
    state = 1;
    element(c, stl::ID, 1) = kSet;
    return;
  }
  if (state > 0) {
    if (element(c, stl::ID, 1) == 0) return;
    state = kSet;
    element(c, stl::ID, 1) = 0;
  }
  fourd::take_press(c);  // FULL AUTO, ID(2): mode 1 on the three axes (docs/ap4d.md)
  for (const auto& [mode, axis] : kPresses) {
    double& button = element(c, stl::ID, mode + 1);
    if (button == 0) continue;
    arm_of(c, axis) = mode;
    button = 0;
  }
  if (at(c, stl::IDS214) == 0) return;
  at(c, stl::IGAARM) = kSet;
  at(c, stl::IDS214) = 0;
}

void apexec(FloatBlock c) {
  double& pitch = at(c, stl::IPMODE);
  double& roll = at(c, stl::IRMODE);
  if (!(at(c, stl::IONSTB) < 0) || at(c, stl::IAPEN) == 0) {
    pitch = 0;
    roll = 0;
    at(c, stl::IATENG) = 0;
    at(c, stl::IGAARM) = 0;
    return;
  }
  double& pitch_arm = at(c, stl::IPARM);
  if (at(c, stl::IGAARM) != 0) {
    pitch = kGoAround;
    roll = kGoAround;
    pitch_arm = 0;
    at(c, stl::IGAARM) = 0;
  }
  lateral_mls_mode(c);  // the lateral MLS mode: armed by the MLS button, engaged on capture
  fourd::pitch_engage(c, kGlideslope);  // full auto waits for the guidance (docs/ap4d.md)
  if (pitch == kAltitudeSelect && at(c, stl::IALCAP) != 0) pitch = kAltitudeHold;
  if (pitch == kGlideslope) {
    if (at(c, stl::IEXFLR) != 0)
      pitch = kFlare;
    else if (at(c, stl::IGSOFF) != 0)
      pitch = 0;
  }
  fourd::roll_engage(c);  // full auto waits for the guidance (docs/ap4d.md)
  if (roll == kGoAround && pitch != kGoAround) roll = kHeadingHold;
  autothrottle_mode(c);
}

}  // namespace sharp::avionics_float
