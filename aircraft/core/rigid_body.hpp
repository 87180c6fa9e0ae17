#pragma once
// The rigid-body core: Newton-Euler equations of a body of constant mass with a full inertia tensor,
// over a flat, non-rotating Earth in runway axes (aircraft/state.hpp: x toward the stop end, y right,
// z down). It knows nothing of aircraft: applied forces and moments go in, state derivatives come
// out, so any external check case can be run on it.
//
// State (13 numbers): runway position; inertial velocity resolved in body axes (u, v, w); attitude as
// a unit quaternion (w, x, y, z) that rotates body vectors into runway axes; body rates (p, q, r).
// The quaternion avoids the Euler singularity at 90 deg pitch; Euler angles (3-2-1: psi, theta, phi)
// are derived for output.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sharp::aircraft {

using StateVector = Eigen::Matrix<double, 13, 1>;

struct MassProperties {
  double mass_slug = 1;
  double inverse_mass = 1;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();          // slug ft^2, body axes
  Eigen::Matrix3d inverse_inertia = Eigen::Matrix3d::Identity();

  // The inertia tensor of a body symmetric about its x-z plane, from the moments and the product
  // Ixz = integral of x z dm (the report's XIXZ; positive when the principal x axis lies nose-down).
  // Throws sharp::Error for a non-physical set (non-positive, or violating the triangle inequalities).
  static MassProperties symmetric(double mass_slug, double ixx, double iyy, double izz, double ixz);
  // Any symmetric positive-definite tensor (checked).
  static MassProperties general(double mass_slug, const Eigen::Matrix3d& inertia);
};

// Named views into the 13-element state.
struct RigidBodyState {
  StateVector x = initial();

  static StateVector initial();
  auto position() { return x.segment<3>(0); }
  auto position() const { return x.segment<3>(0); }
  auto velocity() { return x.segment<3>(3); }
  auto velocity() const { return x.segment<3>(3); }
  auto rates() { return x.segment<3>(10); }
  auto rates() const { return x.segment<3>(10); }
  Eigen::Quaterniond attitude() const { return {x[6], x[7], x[8], x[9]}; }
  void set_attitude(const Eigen::Quaterniond& q);
  Eigen::Matrix3d body_to_runway() const { return attitude().toRotationMatrix(); }
  Eigen::Vector3d euler() const;  // phi, theta, psi (rad)
};

// Quaternion of the 3-2-1 rotation psi (about z), theta (about y), phi (about x).
Eigen::Quaterniond quaternion_from_euler(double phi, double theta, double psi);
// phi, theta, psi of a unit quaternion; theta in [-pi/2, pi/2], psi in (-pi, pi].
Eigen::Vector3d euler_from_quaternion(const Eigen::Quaterniond& q);
// Euler-angle rates (phi_dot, theta_dot, psi_dot) from body rates at the given Euler angles.
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& body_rates);

// State derivative under applied (non-gravitational) force and moment about the centre of mass,
// both in body axes, and a uniform gravitational acceleration given in runway axes.
StateVector rigid_body_derivative(const MassProperties& body, const StateVector& x,
                                  const Eigen::Vector3d& force_body, const Eigen::Vector3d& moment_body,
                                  const Eigen::Vector3d& gravity_runway);
// The same, with the attitude's rotation matrix (body to runway) already at hand.
StateVector rigid_body_derivative(const MassProperties& body, const StateVector& x,
                                  const Eigen::Matrix3d& body_to_runway, const Eigen::Vector3d& force_body,
                                  const Eigen::Vector3d& moment_body, const Eigen::Vector3d& gravity_runway);

// Inertial acceleration of the centre of mass resolved in body axes minus the transport term, i.e.
// the d/dt of (u, v, w) the translational equations give; separated so that a caller can compute
// alpha-dot before it evaluates moments that depend on it.
Eigen::Vector3d body_velocity_derivative(const MassProperties& body, const StateVector& x,
                                         const Eigen::Matrix3d& body_to_runway,
                                         const Eigen::Vector3d& force_body,
                                         const Eigen::Vector3d& gravity_runway);

// Conserved quantities of torque-free motion, for checks: angular momentum in runway axes and
// rotational plus translational kinetic energy.
Eigen::Vector3d angular_momentum_runway(const MassProperties& body, const StateVector& x);
double kinetic_energy(const MassProperties& body, const StateVector& x);

}  // namespace sharp::aircraft
