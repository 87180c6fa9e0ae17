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

// The backside (gnc-notes C9, docs/autopilot-vertical.md): the altitude laws' P on the path errors
// IBKHE, IBKHDE of the cells; the elevator's P on the speed with a share of a law's P; the increment of
// its integral this frame (the throttle's crossfeed less the speed error's); the path laws' arrangement
// (a speed mode held from IBKFLP on) and their share IKBPH.
inline constexpr double kAltitudeIntegralLimit = 10;  // deg: ALTHLD's integral limit, the backside integrals' too
double path_term(harness::FloatBlock c);
double backside_term(harness::FloatBlock c, double share);
double backside_increment(harness::FloatBlock c);
bool path_backside(harness::FloatBlock c);
double path_backside_term(harness::FloatBlock c, double term);

}  // namespace vertical

void althld(harness::FloatBlock c);
void altsel(harness::FloatBlock c);
void fpahld(harness::FloatBlock c);
void fpasel(harness::FloatBlock c);
void goarnd(harness::FloatBlock c);

}  // namespace sharp::avionics_float
