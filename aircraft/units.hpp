#pragma once
// Unit conversions and physical constants of the aircraft and its environment. Both compute in feet,
// slugs, pounds, seconds and radians; knots, degrees and nautical miles appear only at their edges.

namespace sharp::aircraft {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kFtPerM = 1.0 / 0.3048;
inline constexpr double kFpsPerKt = 1852.0 / 3600.0 * kFtPerM;  // 1.6878 ft/s per knot
inline constexpr double kFtPerNmi = 1852.0 * kFtPerM;
inline constexpr double kGravityFps2 = 9.80665 * kFtPerM;        // standard gravity, 32.174 ft/s^2
inline constexpr double kFtLbPerSecPerHp = 550.0;
inline constexpr double kRadPerSecPerRpm = 2.0 * kPi / 60.0;

constexpr double deg(double radians) { return radians * kDegPerRad; }
constexpr double rad(double degrees) { return degrees * kRadPerDeg; }

}  // namespace sharp::aircraft
