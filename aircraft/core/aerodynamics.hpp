#pragma once
// The C-8A aerodynamics, split as in the report (section 3.2.2): AERO3, in the low-frequency loop,
// forms the flap-, gear- and thrust-dependent coefficient set; AERO2, at every evaluation of the
// equations of motion, turns it and the instantaneous air-relative motion into forces and moments.
//
// Structure (docs/aircraft-model.md gives the equations): wing-body lift with a rounded stall;
// slipstream lift on the immersed wing and flap turning of the slipstream (power effects); a
// horizontal tail with its own angle of attack (downwash, elevator, pitch rate, lagged downwash for
// alpha-dot) and lift limit; drag polar with power, gear, spoiler, stall and sideslip terms; lateral-
// directional derivatives with CL-dependent rate terms; spoilers; ground effect.

#include <array>

#include <Eigen/Core>

#include "aircraft/core/c8a_data.hpp"

namespace sharp::aircraft {

// Control-surface positions as the aerodynamics see them (trims included), radians.
struct SurfacePositions {
  double elevator_rad = 0;  // + trailing edge down
  double aileron_rad = 0;   // + right wing down (right trailing edge up)
  double rudder_rad = 0;    // + trailing edge left
  double spoiler_left = 0;  // fraction of full travel
  double spoiler_right = 0;
};

// AERO3's results, held between low-frequency updates.
struct AeroSlow {
  double flap_deg = 0;
  double alpha0 = 0, lift_slope = 0, cl_max = 0;
  double inverse_cl_max = 0, inverse_tail_cl_max = 0;
  double cd0 = 0, induced_factor = 0, gear_cd = 0;
  double turning_lift = 0, turning_drag = 0;
  double cm_ac = 0, aero_centre = 0, tail_setting = 0;
  double cy_beta = 0, cl_beta = 0, cn_beta = 0, cn_r = 0, cn_da = 0;
  double spoiler_lift = 0;
  std::array<double, 2> thrust_lb{};  // left, right engine
};

AeroSlow aero3(const C8AData& d, double flap_deg, double gear_position,
               const std::array<double, 2>& thrust_lb);

struct AeroInput {
  Eigen::Vector3d air_velocity_body = Eigen::Vector3d::Zero();  // relative to the air
  Eigen::Vector3d air_rates = Eigen::Vector3d::Zero();          // body rates minus gust rates
  double density = 0;
  double height_ft = 1e4;  // CG above the runway (ground effect)
  double cg_shift_mac = 0; // CG aft of the reference 0.275 MAC
};

struct AeroCoefficients {
  double lift = 0, drag = 0, side = 0;        // CL, CD (stability axes), CY (body)
  double axial = 0, normal = 0;               // CX, CZ (body axes, aerodynamic only)
  double roll = 0, pitch = 0, yaw = 0;        // Cl, Cm, Cn about the CG (body axes)
  double wing_lift = 0, power_lift = 0;       // CL_w (incl. power), DELCL (the power part)
  double tail_lift = 0;                       // CL_t on the tail's own area
  double thrust = 0;                          // CT = sum T / (q S)
};

struct AeroResult {
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();   // lb
  Eigen::Vector3d moment_body = Eigen::Vector3d::Zero();  // lb ft about the CG, without alpha-dot
  double pitch_moment_per_alpha_dot = 0;  // lb ft per rad/s (lagged downwash at the tail)
  double alpha = 0, beta = 0, airspeed = 0, dynamic_pressure = 0;
  AeroCoefficients coefficients;
};

AeroResult aero2(const C8AData& d, const AeroSlow& slow, const SurfacePositions& surfaces,
                 const AeroInput& in);

// Below this airspeed the aerodynamic forces are taken as zero (aircraft at rest on the runway).
inline constexpr double kMinimumAirspeedFps = 1.0;

// A lift curve normalised by its maximum: linear to the knee, a parabola to the peak (value 1 at
// 2 - knee), and beyond it a parabolic fall to a floor of 0.6; odd in its argument. Exposed for tests.
double rounded_lift(double x, double knee);
// d rounded_lift / dx.
double rounded_lift_slope(double x, double knee);

// Fraction of the free-air induced drag left in ground effect (McCormick), at height h over span b.
double ground_effect_factor(double height_over_span);

}  // namespace sharp::aircraft
