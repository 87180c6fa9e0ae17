#pragma once
// CONTR2 (high-frequency: elevator, aileron and rudder servos) and CONTR3 (low-frequency: flap drive,
// throttle servo, trims and their limits, landing-gear extension). Commands arrive as the avionics
// send them (Appendix B-1: IDELCS, IDLACS, IDLRCS in surface degrees, IDLTQC a throttle RATE);
// positions leave as the report's BT(24)-BT(35) cells.

#include "aircraft/core/aerodynamics.hpp"
#include "aircraft/core/c8a_data.hpp"

namespace sharp::aircraft {

// One cycle's commands to the aircraft (from the avionics and the cockpit).
struct ControlCommands {
  double elevator_deg = 0;       // IDELCS, + trailing edge down
  double aileron_deg = 0;        // IDLACS, + right wing down
  double rudder_deg = 0;         // IDLRCS, + trailing edge left
  double throttle_rate_dps = 0;  // IDLTQC: the throttle servo integrates it
  double flap_deg = 0;           // DFC
  bool gear_down = true;         // gear handle (IWEEL)
  bool lift_dump = false;        // ISPOIL: both spoilers fully up (ground operation)
  double brake = 0;              // 0 .. 1 of full braking
};

// Trims (Appendix B-2 BT(32)-BT(34)), radians. DELTRIM is the elevator trim, positive nose up
// (trailing edge up): the aerodynamic elevator angle is DE - DELTRIM.
struct Trims {
  double deltrim_rad = 0;  // DELTRM
  double delatt_rad = 0;   // DELATT, adds to the aileron
  double dptrim_rad = 0;   // DPTRIM, adds to the rudder
};

struct ControlState {
  double elevator_deg = 0;  // DE, servo position about the trim
  double aileron_deg = 0;   // DW
  double rudder_deg = 0;    // DR
  double flap_deg = 0;      // DF
  double pclp_deg = 0;      // power lever
  double throttle_rate_dps = 0;  // TSRATE, the servo's actual rate (fed back to the avionics)
  double gear_position = 1;      // 0 up, 1 down and locked
  bool flap_in_position = true;  // IFLAP
  Trims trims;
};

// Commands that hold the present configuration: flaps at their position, gear as it is, throttle
// still, servos centred on the trims. The starting point for a run from a trim (the defaults of
// ControlCommands would retract the flaps and lower the gear).
ControlCommands holding_commands(const ControlState& s);

// CONTR2: one high-frequency step of the three surface servos.
void contr2(const ControlData& c, ControlState& s, const ControlCommands& cmd, double dt);
// CONTR3: one low-frequency step of flaps, throttle, trim limits and gear.
void contr3(const ControlData& c, ControlState& s, const ControlCommands& cmd, double dt);
// The trims clamped to their limits (DHPT, DRT, DWT); the elevator trim within the elevator's travel.
Trims limited_trims(const ControlData& c, const Trims& t);

// Surface angles the aerodynamics see: servo plus trim, with the spoilers that the aileron drives.
SurfacePositions surface_positions(const C8AData& d, const ControlState& s, bool lift_dump);

// The throttle-limit discretes (ITNMIN / IDS45 and ITNMAX / IDS411).
bool throttle_not_min(const ControlData& c, const ControlState& s);
bool throttle_not_max(const ControlData& c, const ControlState& s);

}  // namespace sharp::aircraft
