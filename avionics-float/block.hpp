#pragma once
// What the float (NEWFL) forms share: the STL common in physical units (harness::FloatBlock, cell n
// at index n - 1), its arrays' elements, and the limiter and servo range of the fixed forms in
// physical terms (docs/routines.md).

#include <numbers>
#include <ratio>

#include "avionics-fixed/stl.hpp"
#include "harness/routine.hpp"

namespace sharp::avionics_float {

using harness::at;
using harness::FloatBlock;

// ARRAY(i), 1-based as the FORTRAN indexes it.
template <class Array>
double& element(FloatBlock c, const Array& array, int i) {
  return c[static_cast<std::size_t>(array.first() + i - 2)];
}

// LIMIT's law: at or beyond +limit, +limit; below -limit, -limit.
constexpr double limited(double value, double limit) {
  if (value >= limit) return limit;
  if (value >= -limit) return value;
  return -limit;
}

// The physical value of one count of a cell.
template <const auto& Cell>
constexpr double lsb() {
  using S = typename stl::quantity_t<Cell>::scale;
  return static_cast<double>(S::den) / static_cast<double>(S::num);
}

// A servo command in degrees, limited to the 12-bit D/A range of its B-1 cell (+-2047 counts).
template <const auto& Cell>
constexpr double servo_command(double degrees) {
  return limited(degrees, 2047 * lsb<Cell>());
}

inline constexpr double kDegPerRad = 180 / std::numbers::pi;
inline constexpr double kFrameSeconds = 0.05;
inline constexpr double kSet = -1;  // a set discrete

}  // namespace sharp::avionics_float
