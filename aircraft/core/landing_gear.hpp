#pragma once
// Tricycle landing gear: three spring-damper struts (no tension) on a flat runway at height 0, with
// rolling, braking and side friction that fade out below a small speed so that the aircraft can come
// to rest without chatter. Enough to carry a run from touchdown through the rollout.

#include <array>

#include <Eigen/Core>

#include "aircraft/core/c8a_data.hpp"
#include "aircraft/core/rigid_body.hpp"

namespace sharp::aircraft {

struct GearLoads {
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body = Eigen::Vector3d::Zero();
  std::array<double, 3> normal_lb{};  // nose, left main, right main
  bool main_contact = false;
  bool any_contact = false;
};

// Loads with the gear at `gear_position` (0 up: no contact possible, 1 down), brakes 0..1 on the mains.
GearLoads gear_loads(const GearData& g, const StateVector& x, const Eigen::Matrix3d& body_to_runway,
                     double gear_position, double brake, double cg_shift_ft);

// CG height above the runway at which the main wheels just touch with the aircraft level.
double main_gear_contact_height_ft(const GearData& g);

}  // namespace sharp::aircraft
