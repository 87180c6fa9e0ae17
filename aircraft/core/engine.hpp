#pragma once
// ENGINE: two General Electric T64-10 turboprops driving Hamilton Standard 63E60 constant-speed
// propellers. Power lever (PCLP) -> shaft-power schedule (with the corrected-power lapse delta
// sqrt(theta)) -> first-order engine lag -> thrust by actuator-disk momentum theory with a profile
// efficiency. Propeller speed is governed, except that with the blade-angle stop in (IDLEBT) a low
// power puts the blades on their fine-pitch stop and the propeller runs below governed speed at the
// rpm where it absorbs the shaft power.

#include "aircraft/core/atmosphere.hpp"
#include "aircraft/core/c8a_data.hpp"

namespace sharp::aircraft {

struct EngineState {
  double shaft_hp = 0;  // delivered shaft power
  double thrust_lb = 0;
  double rpm = 0;       // propeller
  double torque_lbft = 0;  // propeller shaft
};

struct EngineConditions {
  double pclp_deg = 0;
  double axial_airspeed_fps = 0;  // air velocity along the propeller axis (body x)
  AtmosphereState air;
  bool blade_stop = true;  // IDLEBT
};

// Sea-level static shaft power the power-lever schedule demands at this PCLP (clamped to its range).
double power_lever_shp(const EngineData& e, double pclp_deg);
// Corrected-power lapse delta sqrt(theta) of the ambient air.
double power_lapse(const AtmosphereState& air);
// Thrust of an actuator disk absorbing this shaft power: T (V + v_i) = eta P. A positive `guess`
// (the last solution) starts the iteration; the result does not depend on it beyond round-off.
double propeller_thrust_lb(double shaft_hp, double efficiency, double axial_speed_fps, double density,
                           double disk_area_ft2, double guess_lb = 0);
// Propeller rpm at steady state: governed, or on the fine-pitch stop where it absorbs the power.
double equilibrium_rpm(const EngineData& e, double diameter_ft, double shaft_hp, double axial_speed_fps,
                       double density, bool blade_stop, double guess_rpm = 0);

// The engine settled at these conditions (trim, initial conditions).
EngineState engine_steady(const EngineData& e, double diameter_ft, const EngineConditions& c);
// One low-frequency step of dt seconds from `previous`, towards the shaft power the power lever
// demands in this air (power_lever_shp times power_lapse, computed once for both engines).
EngineState engine_step(const EngineData& e, double diameter_ft, const EngineState& previous,
                        double demanded_shp, const EngineConditions& c, double dt);

}  // namespace sharp::aircraft
