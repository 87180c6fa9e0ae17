#include "avionics-float/input.hpp"

#include <cmath>

#include "avionics-float/block.hpp"
#include "word/word.hpp"

namespace sharp::avionics_float {

void input(FloatBlock c) {
  constexpr int kModeSwitches = 5;
  constexpr double kModes = 16;
  double& count = at(c, stl::ICOUNT);
  if (!(at(c, stl::IMODE) > 0)) {
    count = 0;
    return;
  }
  // TOUCHDOWN CUT-OFF
  if (at(c, stl::IHCG) + at(c, stl::IZ) <= 0) at(c, stl::IDS44) = kSet;
  // THE ITERATION NUMBER
  if (count < static_cast<double>(word::kWordMax)) count = count + 1;
  // MODE SWITCHING
  for (int j = kModeSwitches; j >= 1; --j) {
    if (element(c, stl::IMDSWT, 2 * j) != count) continue;
    const double mode = element(c, stl::IMDSWT, 2 * j - 1);
    if (mode >= kModes || mode < 0) continue;
    element(c, stl::ID, static_cast<int>(std::lround(mode)) + 1) = kSet;
  }
}

}  // namespace sharp::avionics_float
