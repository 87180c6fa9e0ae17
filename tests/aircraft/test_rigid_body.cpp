// The rigid-body core on its own: analytical cases and conservation laws, and the order of the
// integrator the aircraft uses.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "aircraft/core/integrator.hpp"
#include "aircraft/core/rigid_body.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

using namespace sharp::aircraft;

namespace {

// A C-8A-like asymmetric body with a product of inertia, spinning about no principal axis.
MassProperties body() { return MassProperties::symmetric(1015.7, 0.2763e6, 0.2231e6, 0.4590e6, 0.2950e5); }

StateVector tumbling() {
  RigidBodyState s;
  s.velocity() = Eigen::Vector3d(120, -3, 5);
  s.rates() = Eigen::Vector3d(0.4, -0.6, 0.3);
  s.set_attitude(quaternion_from_euler(0.2, -0.1, 0.5));
  return s.x;
}

StateVector integrate(const MassProperties& m, StateVector x, double t_end, double h, const Eigen::Vector3d& f,
                      const Eigen::Vector3d& moment, const Eigen::Vector3d& g) {
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int i = 0; i < steps; ++i) {
    x = heun_step(x, h, [&](const StateVector& y) { return rigid_body_derivative(m, y, f, moment, g); });
  }
  return x;
}

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

}  // namespace

TEST_CASE("torque-free rotation conserves angular momentum and kinetic energy at the method's order",
          "[rigid_body]") {
  const MassProperties m = body();
  const StateVector x0 = tumbling();
  const Eigen::Vector3d h0 = angular_momentum_runway(m, x0);
  const double e0 = kinetic_energy(m, x0);
  double previous_h = 0, previous_e = 0;
  for (const double h : {0.05, 0.025, 0.0125}) {
    const StateVector x = integrate(m, x0, 20.0, h, kZero, kZero, kZero);
    const double dh = (angular_momentum_runway(m, x) - h0).norm() / h0.norm();
    const double de = std::abs(kinetic_energy(m, x) - e0) / e0;
    CHECK(dh < 2e-3);
    CHECK(de < 2e-3);
    if (previous_h > 0) {
      // Second order: halving the step divides the error by about four.
      CHECK(previous_h / dh == Approx(4).margin(0.6));
      CHECK(previous_e / de > 3.0);
    }
    previous_h = dh;
    previous_e = de;
  }
}

TEST_CASE("a constant force moves the body on the exact parabola", "[rigid_body]") {
  const MassProperties m = body();
  RigidBodyState s;
  s.velocity() = Eigen::Vector3d(100, 0, 0);
  s.set_attitude(quaternion_from_euler(0, rad(10), rad(30)));
  const Eigen::Vector3d force(2000, -500, 1000);
  const Eigen::Vector3d gravity(0, 0, kGravityFps2);
  const StateVector x = integrate(m, s.x, 10.0, 0.025, force, kZero, gravity);
  const Eigen::Matrix3d r = s.body_to_runway();
  const Eigen::Vector3d a = r * force / m.mass_slug + gravity;
  const Eigen::Vector3d expected = r * Eigen::Vector3d(100, 0, 0) * 10.0 + 0.5 * a * 100.0;
  // Heun's method is exact for motion quadratic in time.
  CHECK((x.segment<3>(0) - expected).norm() < 1e-8 * expected.norm());
  CHECK(x.segment<3>(10).norm() == 0);
}

TEST_CASE("a constant moment about a principal axis spins the body up uniformly", "[rigid_body]") {
  const MassProperties m = MassProperties::symmetric(100, 50, 80, 120, 0);
  const Eigen::Vector3d moment(0, 0, 24);  // 0.2 rad/s^2 about z
  const StateVector x = integrate(m, RigidBodyState().x, 5.0, 0.025, kZero, moment, kZero);
  CHECK(x[12] == Approx(1.0).epsilon(1e-12));
  RigidBodyState s;
  s.x = x;
  CHECK(s.euler()[2] == Approx(0.5 * 0.2 * 25).epsilon(1e-4));  // psi = 1/2 alpha t^2
  CHECK(std::abs(s.euler()[0]) < 1e-12);
  CHECK(std::abs(s.euler()[1]) < 1e-12);
}

TEST_CASE("a steady spin about a principal axis keeps its rate and turns the attitude at it", "[rigid_body]") {
  const MassProperties m = MassProperties::symmetric(100, 50, 80, 120, 0);
  RigidBodyState s;
  s.rates() = Eigen::Vector3d(0.7, 0, 0);
  std::vector<double> errors;
  for (const double h : {0.05, 0.025, 0.0125}) {
    RigidBodyState e;
    e.x = integrate(m, s.x, 4.0, h, kZero, kZero, kZero);
    CHECK(e.x[10] == 0.7);
    CHECK(std::abs(e.x.segment<4>(6).norm() - 1) < 1e-15);
    errors.push_back(std::abs(e.euler()[0] - 2.8));
  }
  CHECK(errors[0] < 1e-3);  // radians, after 2.8 rad of rotation at the coarsest step
  CHECK(errors[0] / errors[1] == Approx(4).margin(0.2));
  CHECK(errors[1] / errors[2] == Approx(4).margin(0.2));
}

TEST_CASE("Euler angles and quaternions convert both ways, and Euler rates follow body rates", "[rigid_body]") {
  const Eigen::Vector3d e(0.3, -0.4, 2.5);
  const Eigen::Vector3d back = euler_from_quaternion(quaternion_from_euler(e[0], e[1], e[2]));
  CHECK((back - e).norm() < 1e-14);
  // 3-2-1 order: a pure pitch turns body x up toward -z in runway axes.
  const Eigen::Vector3d nose = quaternion_from_euler(0, rad(10), 0) * Eigen::Vector3d::UnitX();
  CHECK(nose.z() == Approx(-std::sin(rad(10))));
  // Euler rates against a numerical derivative of the attitude under constant body rates.
  const MassProperties m = MassProperties::symmetric(1, 1, 1, 1, 0);
  RigidBodyState s;
  s.set_attitude(quaternion_from_euler(e[0], e[1], e[2]));
  s.rates() = Eigen::Vector3d(0.1, 0.2, -0.3);
  const double dt = 1e-6;
  RigidBodyState n;
  n.x = heun_step(s.x, dt, [&](const StateVector& y) { return rigid_body_derivative(m, y, kZero, kZero, kZero); });
  const Eigen::Vector3d numeric = (n.euler() - s.euler()) / dt;
  CHECK((numeric - euler_rates(e, s.rates())).norm() < 1e-5);
}

TEST_CASE("non-physical mass properties are refused", "[rigid_body]") {
  CHECK_THROWS_AS(MassProperties::symmetric(0, 1, 1, 1, 0), sharp::Error);
  CHECK_THROWS_AS(MassProperties::symmetric(1, -1, 1, 1, 0), sharp::Error);
  CHECK_THROWS_AS(MassProperties::symmetric(1, 1, 1, 3, 0), sharp::Error);  // violates Ixx + Iyy >= Izz
  CHECK_THROWS_AS(MassProperties::symmetric(1, 1, 1, 1, 2), sharp::Error);  // not positive definite
  CHECK_THROWS_AS(MassProperties::symmetric(1, std::nan(""), 1, 1, 0), sharp::Error);
  CHECK_NOTHROW(body());
}
