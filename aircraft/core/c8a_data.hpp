#pragma once
// Every number that describes the C-8A. Each carries its origin in c8a_data.cpp and in
// docs/aircraft-model.md:
//   [DOC]   read in a cited source (report Fig. 3.4, public data),
//   [BRIEF] the report's print-outs (Tables 4.1-4.3, Appendix A/B),
//   [EST]   an engineering estimate from geometry, theory or analog aircraft,
//   [FIT]   calibrated to the report's trim states by scripts/calibrate-aircraft (the residuals are
//           in docs/aircraft-model.md); fixed data here, never fitted at run time.
// The model's structure (which terms exist, how they depend on flap, power and state) lives in
// aerodynamics.cpp and engine.cpp; this file only holds values.

namespace sharp::aircraft {

struct MassData {
  double weight_lb;
  double ixx, iyy, izz, ixz;  // slug ft^2 (Ixz = integral of x z dm, body axes)
  double cg_mac;              // fraction of the MAC; the moment reference point
};

struct GeometryData {
  double wing_area_ft2, span_ft, chord_ft;
  double engine_x_ft, engine_y_ft, engine_z_ft;  // right propeller hub from the CG (body axes)
  double wing_z_ft;          // wing aerodynamic reference height from the CG (negative: above)
  double prop_diameter_ft;
  double tail_area_ft2, tail_arm_ft, tail_lift_slope, tail_efficiency;
  double elevator_effectiveness;  // tail angle of attack per radian of elevator
  double downwash_per_cl;         // rad of downwash at the tail per unit wing lift coefficient
};

// A coefficient given at flaps 0 and flaps 40; values between follow a flap shape (see flap_shape).
struct FlapPair {
  double up, down;  // flaps 0, flaps 40 deg
};

struct LiftData {
  FlapPair alpha_zero_lift_rad;
  FlapPair lift_slope;      // per rad
  FlapPair cl_max;          // power-off, wing-body
  double stall_knee;        // fraction of CLmax where the lift curve starts to round off
  double ground_lift_gain;  // fractional lift increase at the ground (falls off with h/b)
};

struct DragData {
  FlapPair cd0;
  FlapPair induced_factor;  // K in K CL^2
  double gear_cd;
  double sideslip_cd;       // per rad^2 of sideslip
  double stall_cd;          // per unit (CL_lin/CLmax - knee)^2 past the knee
};

struct PowerEffectData {
  double immersed_area_fraction;  // wing area in the two slipstreams / S
  double development;             // fraction of the far-wake velocity rise reached at the wing
  double height_factor;           // finite slipstream-height correction (de Vries beta)
  double turning_lift_40;         // d CL / d Tc from flap turning of the slipstream, flaps 40
  double turning_drag_40;         // d CD / d Tc from the same, flaps 40
};

struct PitchData {
  FlapPair cm_ac;                 // wing-body moment about its aerodynamic centre
  FlapPair aero_centre_mac;       // wing-body aerodynamic centre (moves aft as the flaps extend the chord)
  double power_lift_centre_mac;   // where the slipstream and turned-thrust lift acts
  FlapPair tail_setting_rad;      // tail incidence minus zero-lift downwash
  double tail_cl_max;             // horizontal-tail lift limit (either sign)
  double tail_knee;               // fraction of tail_cl_max where its lift curve rounds off
  double cmq_wing_body;           // wing-body pitch damping (the tail's comes from its geometry)
  double tail_induced_factor;     // K of the tail's own induced drag
};

struct LateralData {
  FlapPair cy_beta, cl_beta, cn_beta;
  double cy_p, cy_r;
  double cl_p;
  double cl_r_base, cl_r_per_cl;  // Cl_r = base + per_cl CL (strip theory)
  double cn_p_per_cl;             // Cn_p = per_cl CL
  FlapPair cn_r;
  double cl_da;
  FlapPair cn_da;
  double cy_dr, cl_dr, cn_dr;
};

struct SpoilerData {
  double lift_full;  // CL lost with both spoilers up at flaps 0; doubled at flaps 40
  double drag_full;
  double roll_full;  // Cl with one spoiler fully up
  double yaw_full;
  double max_deg, aileron_dead_band_deg, aileron_full_deg;
};

struct EngineData {
  double shp_flight_idle;  // shaft power at PCLP 0, sea level static
  double knee_pclp_deg;    // where the power-lever schedule leaves flight idle
  double knee_width_deg;
  double shp_max;          // at PCLP max (T64-10 take-off rating)
  double pclp_max_deg;
  double lag_s;            // shaft power response to the power lever
  double prop_efficiency;  // profile and swirl losses on top of momentum theory
  double governed_rpm;
  double stop_cp0, stop_j0;  // power coefficient on the fine-pitch blade stop: cp0 (1 - J/J0)
  double rpm_lag_s;
  double prop_inertia;     // slug ft^2, propeller and gearbox referred to the prop shaft
};

struct ActuatorData {
  double lag_s, rate_dps, min_deg, max_deg;
};

struct ControlData {
  ActuatorData elevator, aileron, rudder;
  double flap_rate_dps, flap_max_deg, flap_in_position_deg;
  double throttle_rate_max_dps, throttle_min_deg, throttle_max_deg;
  double rudder_trim_limit_rad, aileron_trim_limit_rad;
  double gear_down_time_s, gear_up_time_s;  // GDTIM, GUTIM
};

struct GearData {
  double nose_x_ft, main_x_ft, main_y_ft;  // from the CG, body axes, gear extended
  double nose_z_ft, main_z_ft;             // the tyres' bottoms below the CG: equal, a level ground attitude
  double nose_stiffness, main_stiffness;               // lb/ft
  double nose_damping, main_damping;                   // lb/(ft/s)
  double rolling_friction, brake_friction, side_friction;
  double friction_speed_fps;  // below this the friction forces fade (no chatter at rest)
};

// A tyre's height below the CG that a scenario or a deck may give (nose_z_ft, main_z_ft).
inline constexpr double kWheelHeightMaxFt = 30;
constexpr bool valid_wheel_height(double z_ft) { return z_ft > 0 && z_ft <= kWheelHeightMaxFt; }

// The trim solver's bounds (the report's BQUIET calling sequence, Appendix B-2 BT(40)-BT(45)).
struct TrimLimits {
  double deltrim_min_rad = -1.5, deltrim_max_rad = 1.5;
  double pclp_min_deg = 0, pclp_max_deg = 75;
  double theta_min_deg = -10, theta_max_deg = 10;
};

struct C8AData {
  MassData mass;
  GeometryData geometry;
  LiftData lift;
  DragData drag;
  PowerEffectData power;
  PitchData pitch;
  LateralData lateral;
  SpoilerData spoiler;
  EngineData engine;
  ControlData controls;
  GearData gear;
};

// The calibrated C-8A.
const C8AData& c8a_data();

// How a coefficient moves from its flaps-0 to its flaps-40 value. Lift-type terms follow the
// normalised flap lift increment of a double-slotted flap (DHC-6 dCL_flap table, [DOC] analog);
// drag-type terms grow linearly with deflection (C-130 and DHC-6 analogs).
double flap_lift_shape(double flap_deg);
double flap_drag_shape(double flap_deg);
double blend_lift(const FlapPair& p, double flap_deg);
double blend_drag(const FlapPair& p, double flap_deg);

inline constexpr double kFlapMaxDeg = 40;

}  // namespace sharp::aircraft
