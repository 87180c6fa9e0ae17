#include "aircraft/core/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "support/error.hpp"

namespace sharp::aircraft {

MassProperties MassProperties::symmetric(double mass_slug, double ixx, double iyy, double izz,
                                         double ixz) {
  Eigen::Matrix3d i;
  i << ixx, 0, -ixz, 0, iyy, 0, -ixz, 0, izz;
  return general(mass_slug, i);
}

MassProperties MassProperties::general(double mass_slug, const Eigen::Matrix3d& inertia) {
  if (!(mass_slug > 0) || !std::isfinite(mass_slug)) throw Error("rigid body: mass must be positive");
  if (!inertia.allFinite() || !inertia.isApprox(inertia.transpose())) {
    throw Error("rigid body: inertia tensor must be finite and symmetric");
  }
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double slack = 1e-9 * principal.maxCoeff();
  if (principal.minCoeff() <= 0 || principal[0] + principal[1] < principal[2] - slack) {
    throw Error("rigid body: inertia tensor is not that of a physical body (principal moments must be "
                "positive and satisfy the triangle inequality)");
  }
  MassProperties m;
  m.mass_slug = mass_slug;
  m.inverse_mass = 1 / mass_slug;
  m.inertia = inertia;
  m.inverse_inertia = inertia.inverse();
  return m;
}

StateVector RigidBodyState::initial() {
  StateVector x = StateVector::Zero();
  x[6] = 1;
  return x;
}

void RigidBodyState::set_attitude(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  x[6] = n.w();
  x[7] = n.x();
  x[8] = n.y();
  x[9] = n.z();
}

Eigen::Vector3d RigidBodyState::euler() const { return euler_from_quaternion(attitude()); }

Eigen::Quaterniond quaternion_from_euler(double phi, double theta, double psi) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d euler_from_quaternion(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double sin_theta = std::clamp(2 * (w * y - x * z), -1.0, 1.0);
  return {std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), std::asin(sin_theta),
          std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
}

Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& body_rates) {
  const double sphi = std::sin(euler[0]), cphi = std::cos(euler[0]);
  const double ttheta = std::tan(euler[1]), ctheta = std::cos(euler[1]);
  const double p = body_rates[0], q = body_rates[1], r = body_rates[2];
  return {p + (q * sphi + r * cphi) * ttheta, q * cphi - r * sphi, (q * sphi + r * cphi) / ctheta};
}

Eigen::Vector3d body_velocity_derivative(const MassProperties& body, const StateVector& x,
                                         const Eigen::Matrix3d& body_to_runway,
                                         const Eigen::Vector3d& force_body,
                                         const Eigen::Vector3d& gravity_runway) {
  const Eigen::Vector3d v = x.segment<3>(3);
  const Eigen::Vector3d w = x.segment<3>(10);
  return body.inverse_mass * force_body + body_to_runway.transpose() * gravity_runway - w.cross(v);
}

StateVector rigid_body_derivative(const MassProperties& body, const StateVector& x,
                                  const Eigen::Vector3d& force_body, const Eigen::Vector3d& moment_body,
                                  const Eigen::Vector3d& gravity_runway) {
  const Eigen::Quaterniond q(x[6], x[7], x[8], x[9]);
  return rigid_body_derivative(body, x, q.normalized().toRotationMatrix(), force_body, moment_body,
                               gravity_runway);
}

StateVector rigid_body_derivative(const MassProperties& body, const StateVector& x,
                                  const Eigen::Matrix3d& body_to_runway, const Eigen::Vector3d& force_body,
                                  const Eigen::Vector3d& moment_body, const Eigen::Vector3d& gravity_runway) {
  const Eigen::Vector3d v = x.segment<3>(3);
  const Eigen::Vector3d w = x.segment<3>(10);
  const double qw = x[6], qx = x[7], qy = x[8], qz = x[9];
  StateVector d;
  d.segment<3>(0) = body_to_runway * v;
  d.segment<3>(3) = body_velocity_derivative(body, x, body_to_runway, force_body, gravity_runway);
  // q_dot = 1/2 q (x) (0, w)
  d[6] = -0.5 * (qx * w[0] + qy * w[1] + qz * w[2]);
  d[7] = 0.5 * (qw * w[0] + qy * w[2] - qz * w[1]);
  d[8] = 0.5 * (qw * w[1] + qz * w[0] - qx * w[2]);
  d[9] = 0.5 * (qw * w[2] + qx * w[1] - qy * w[0]);
  d.segment<3>(10) = body.inverse_inertia * (moment_body - w.cross(body.inertia * w));
  return d;
}

Eigen::Vector3d angular_momentum_runway(const MassProperties& body, const StateVector& x) {
  const Eigen::Quaterniond q(x[6], x[7], x[8], x[9]);
  return q.normalized() * (body.inertia * x.segment<3>(10));
}

double kinetic_energy(const MassProperties& body, const StateVector& x) {
  const Eigen::Vector3d v = x.segment<3>(3);
  const Eigen::Vector3d w = x.segment<3>(10);
  return 0.5 * body.mass_slug * v.squaredNorm() + 0.5 * w.dot(body.inertia * w);
}

}  // namespace sharp::aircraft
