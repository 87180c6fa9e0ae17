#include "avionics-float/modes.hpp"

#include <array>
#include <utility>

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {
namespace {

constexpr double kIasHold = 3, kAltitudeSelect = 7, kAltitudeHold = 6, kHeadingHold = 9, kGlideslope = 14,
                 kGoAround = 16, kFlare = 17;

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
  double& armed = at(c, stl::IATARM);
  if (armed != 0) {
    engaged = armed;
    armed = 0;
    return;
  }
  if (engaged == 0 || engaged == kGoAround) engaged = kIasHold;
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
  double& roll_arm = at(c, stl::IRARM);
  if (at(c, stl::IGAARM) != 0) {
    pitch = kGoAround;
    roll = kGoAround;
    pitch_arm = 0;
    at(c, stl::IGAARM) = 0;
  }
  if (pitch_arm != 0) {
    pitch = pitch_arm;
    pitch_arm = 0;
    at(c, stl::IALCAP) = 0;
  }
  if (pitch == kAltitudeSelect && at(c, stl::IALCAP) != 0) pitch = kAltitudeHold;
  if (pitch == kGlideslope) {
    if (at(c, stl::IEXFLR) != 0)
      pitch = kFlare;
    else if (at(c, stl::IGSOFF) != 0)
      pitch = 0;
  }
  if (roll_arm != 0) {
    roll = roll_arm;
    roll_arm = 0;
  }
  if (roll == kGoAround && pitch != kGoAround) roll = kHeadingHold;
  autothrottle_mode(c);
}

}  // namespace sharp::avionics_float
