#pragma once
// ALTHLD, ALTSEL, FPAHLD, FPASEL and GOARND in float form: avionics-fixed/vertical.hpp's laws in
// physical units (degrees, feet, ft/s, the per-frame gains per 50 ms frame).

#include "harness/routine.hpp"

namespace sharp::avionics_float {

// The parts of the flight-path-angle law that the 4D autopilot's vertical law (ap4d.cpp) flies too.
namespace vertical {

inline constexpr double kLowestSpeed = 40;  // ft/s: the ground speed the path angle divides by, at least

// The small angle of the path, tan gamma = h-dot / V_g, in degrees.
double flight_path_angle(harness::FloatBlock c);

struct PitchCommand {
  double command, increment;  // the limited pitch command, deg; the integral's increment this frame
};
PitchCommand fpa_law(harness::FloatBlock c, double gamma_command, double gamma, double reference, double integral);

// A command stepping toward its target by at most `step`.
double toward(double command, double target, double step);

}  // namespace vertical

void althld(harness::FloatBlock c);
void altsel(harness::FloatBlock c);
void fpahld(harness::FloatBlock c);
void fpasel(harness::FloatBlock c);
void goarnd(harness::FloatBlock c);

}  // namespace sharp::avionics_float
