#include "aircraft/core/landing_gear.hpp"

#include <algorithm>
#include <cmath>

namespace sharp::aircraft {
namespace {

struct Strut {
  Eigen::Vector3d position;  // body axes from the CG
  double stiffness, damping;
  bool braked;
};

}  // namespace

double main_gear_contact_height_ft(const GearData& g) { return g.main_z_ft; }

GearLoads gear_loads(const GearData& g, const StateVector& x, const Eigen::Matrix3d& to_runway,
                     double gear_position, double brake, double cg_shift_ft) {
  GearLoads loads;
  if (gear_position < 1) return loads;  // not down and locked
  // No wheel reaches further from the CG than this: above it no contact is possible.
  const double reach_x = std::max(std::abs(g.nose_x_ft), std::abs(g.main_x_ft)) + std::abs(cg_shift_ft);
  const double reach_z = std::max(g.nose_z_ft, g.main_z_ft);
  const double height = -x[2];
  if (height > 0 && height * height > reach_x * reach_x + g.main_y_ft * g.main_y_ft + reach_z * reach_z) {
    return loads;
  }
  const std::array<Strut, 3> struts{{
      {{g.nose_x_ft + cg_shift_ft, 0, g.nose_z_ft}, g.nose_stiffness, g.nose_damping, false},
      {{g.main_x_ft + cg_shift_ft, -g.main_y_ft, g.main_z_ft}, g.main_stiffness, g.main_damping, true},
      {{g.main_x_ft + cg_shift_ft, g.main_y_ft, g.main_z_ft}, g.main_stiffness, g.main_damping, true},
  }};
  const Eigen::Vector3d position = x.segment<3>(0);
  const Eigen::Vector3d velocity = x.segment<3>(3);
  const Eigen::Vector3d rates = x.segment<3>(10);
  // Wheel rolling direction: body x projected on the runway.
  Eigen::Vector3d forward = to_runway.col(0);
  forward.z() = 0;
  if (forward.norm() < 1e-6) return loads;
  forward.normalize();
  const Eigen::Vector3d side(-forward.y(), forward.x(), 0);
  const double brake_mu = g.brake_friction * std::clamp(brake, 0.0, 1.0);
  for (std::size_t i = 0; i < struts.size(); ++i) {
    const Strut& s = struts[i];
    const Eigen::Vector3d r = to_runway * s.position;
    const double compression = position.z() + r.z();  // runway surface at z = 0, z down
    if (compression <= 0) continue;
    const Eigen::Vector3d v = to_runway * (velocity + rates.cross(s.position));
    const double normal = std::max(s.stiffness * compression + s.damping * v.z(), 0.0);
    loads.normal_lb[i] = normal;
    if (normal <= 0) continue;
    loads.any_contact = true;
    loads.main_contact = loads.main_contact || s.braked;
    const double mu_roll = g.rolling_friction + (s.braked ? brake_mu : 0.0);
    const double v_forward = v.dot(forward), v_side = v.dot(side);
    const Eigen::Vector3d f_runway = Eigen::Vector3d(0, 0, -normal) -
                                     forward * (mu_roll * normal * std::tanh(v_forward / g.friction_speed_fps)) -
                                     side * (g.side_friction * normal * std::tanh(v_side / g.friction_speed_fps));
    const Eigen::Vector3d f_body = to_runway.transpose() * f_runway;
    loads.force_body += f_body;
    loads.moment_body += s.position.cross(f_body);
  }
  return loads;
}

}  // namespace sharp::aircraft
