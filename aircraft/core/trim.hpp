#pragma once
// TRIM (the report's BQUIET, section 4.1): steady straight flight at a given equivalent airspeed,
// height, air-mass flight-path angle, flap setting and heading. Unknowns: pitch attitude THETIC,
// power lever PCLP and elevator trim DELTRIM (longitudinal), bank angle and the aileron and rudder
// trims DELATT and DPTRIM (lateral), each within its limits. A damped Newton iteration on the six
// body-axis accelerations with a numerical Jacobian (Eigen), from a start that does not depend on
// any earlier solution, so that a trim is reproducible.

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "aircraft/core/aircraft.hpp"

namespace sharp::aircraft {

struct TrimRequest {
  double veq_kt = 0;      // VEQIC
  double height_ft = 0;   // HIC, CG above the runway
  double gamma_deg = 0;   // GAMVIC, relative to the air mass
  double flaps_deg = 0;   // DFIC
  double psi_deg = 0;     // PSIIC, from the runway x axis
  // GAMHIC: the air path's horizontal angle from the heading (+ right). Not zero, the aircraft flies
  // in a steady sideslip of about this angle, its track (in still air) PSIIC + GAMHIC.
  double gamma_h_deg = 0;
  double x_ft = 0, y_ft = 0;  // XIC, YIC
  std::optional<bool> gear_down;  // IWEEL; default: down with flaps out, up when clean (Table 4.2)
  Eigen::Vector3d wind_fps = Eigen::Vector3d::Zero();  // steady wind, runway axes
  TrimLimits limits;
  int max_iterations = 60;
};

struct TrimResult {
  bool converged = false;
  int iterations = 0;
  std::string failure;  // why not, when not converged
  // u_dot, v_dot, w_dot (ft/s^2) and p_dot, q_dot, r_dot (rad/s^2) left at the solution.
  Eigen::Matrix<double, 6, 1> residual = Eigen::Matrix<double, 6, 1>::Zero();
  AircraftState state;
  HeldInputs held;
  Evaluation evaluation;
  AirMotion air;
  double theta_deg = 0, alpha_deg = 0, beta_deg = 0, phi_deg = 0, pclp_deg = 0;
  double deltrim_rad = 0, delatt_rad = 0, dptrim_rad = 0;
  double true_airspeed_fps = 0;
};

// Solves the trim; a failure is reported in the result (converged = false, failure = why).
// Requests that cannot describe a flight state (NaN, flaps outside 0..40 deg, a speed below the
// stall, a height with the wheels on the runway) throw sharp::Error.
TrimResult solve_trim(const AircraftModel& model, const TrimRequest& request);
// As solve_trim, but a failure to trim throws sharp::Error with its reason.
TrimResult trim(const AircraftModel& model, const TrimRequest& request);

// Power-off 1 g stall speed (EAS, knots) at this flap setting, for messages and checks.
double stall_speed_kt(const C8AData& d, double flaps_deg);

}  // namespace sharp::aircraft
