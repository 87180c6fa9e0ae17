#pragma once
// Thinning a long time history for a plot without losing what the eye must see: per pixel column
// the lowest and the highest sample survive (in time order), so every peak, every spike and every
// extreme of a 10^5-frame run is still drawn, and the page stays small. Deterministic: columns are
// assigned by sample index in integer arithmetic.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace sharp::report {

struct Point {
  double t = 0;
  double v = 0;
};
using Polyline = std::vector<Point>;

// One polyline per unbroken run of values (a missing value breaks the line). Series of at most
// 2 * columns samples are kept whole.
std::vector<Polyline> downsample(std::span<const double> time, std::span<const std::optional<double>> values,
                                 std::size_t columns);

}  // namespace sharp::report
