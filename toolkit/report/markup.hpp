#pragma once
// Text in HTML and SVG markup. Names and descriptions come from users' scenarios, so every text and
// attribute value passes through escape().

#include <string>
#include <string_view>
#include <vector>

namespace sharp::report {

std::string escape(std::string_view text);

// A pixel coordinate, to a tenth of a pixel.
std::string px(double x);

// Axis ticks at 1, 2 or 5 times a power of ten, covering [lo, hi] (widened when lo == hi).
struct Ticks {
  double lo = 0;  // the first tick at or below the range
  double hi = 1;  // the last tick at or above it
  double step = 1;
  int decimals = 0;  // enough to tell the ticks apart
  std::vector<double> values;
  std::string label(double x) const;
};
Ticks nice_ticks(double lo, double hi, int target_count);

}  // namespace sharp::report
