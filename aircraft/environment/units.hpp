#pragma once
// The environment computes in feet, seconds and radians; degrees, knots and nautical miles appear in
// its parameters only where the report or the navaid specifications give them so.

#include <numbers>

namespace sharp::aircraft::environment {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kFtPerNmi = 1852.0 / 0.3048;
inline constexpr double kFpsPerKnot = kFtPerNmi / 3600.0;

}  // namespace sharp::aircraft::environment
