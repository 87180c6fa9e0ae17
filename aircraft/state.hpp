#pragma once
// The contract between the aircraft's equations of motion (aircraft/core) and its environment
// (aircraft/environment: winds, turbulence, navaid signals, sensors). Conventions, for both:
//   runway axes: origin at the runway threshold on the centreline, x along the runway toward the
//   stop end, y to the right, z down (height above the runway h = -z); feet, seconds, radians.
//   Euler angles phi, theta, psi (3-2-1), psi measured from the runway x axis, positive right.

#include <Eigen/Core>

namespace sharp::aircraft {

// What the environment needs to know of the aircraft at an instant.
struct Kinematics {
  double time_s = 0;
  Eigen::Vector3d position_ft = Eigen::Vector3d::Zero();   // runway axes
  Eigen::Vector3d velocity_fps = Eigen::Vector3d::Zero();  // inertial, runway axes
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();     // phi, theta, psi
  Eigen::Vector3d rates_rps = Eigen::Vector3d::Zero();     // body p, q, r
  Eigen::Vector3d specific_force_fps2 = Eigen::Vector3d::Zero();  // body axes, what accelerometers sense
  double true_airspeed_fps = 0;
  double height_ft() const { return -position_ft.z(); }
};

// The motion of the air at the aircraft, as the aerodynamics need it.
// Signs (aircraft/environment, docs/environment.md): the air-relative velocity is
// v_body - C_runway_to_body wind - gust_body, the air-relative rates are (p, q, r) - gust_rates, with
// p_g = dw_g/dy, q_g = -dw_g/dx, r_g = dv_g/dx in body axes.
struct AirMotion {
  Eigen::Vector3d wind_fps = Eigen::Vector3d::Zero();        // steady wind, runway axes
  Eigen::Vector3d gust_body_fps = Eigen::Vector3d::Zero();   // turbulence velocity, body axes
  Eigen::Vector3d gust_rates_rps = Eigen::Vector3d::Zero();  // turbulence rotary terms p_g, q_g, r_g
};

}  // namespace sharp::aircraft
