#pragma once
// Runway-to-body rotation for the 3-2-1 Euler angles of aircraft/state.hpp.

#include <Eigen/Core>
#include <cmath>

namespace sharp::aircraft::environment {

// C such that v_body = C v_runway, for euler = (phi, theta, psi).
inline Eigen::Matrix3d runway_to_body(const Eigen::Vector3d& euler) {
  const double sf = std::sin(euler[0]), cf = std::cos(euler[0]);
  const double st = std::sin(euler[1]), ct = std::cos(euler[1]);
  const double sp = std::sin(euler[2]), cp = std::cos(euler[2]);
  Eigen::Matrix3d c;
  c << ct * cp, ct * sp, -st,                                  //
      sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,  //
      cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return c;
}

}  // namespace sharp::aircraft::environment
