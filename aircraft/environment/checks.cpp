#include "aircraft/environment/checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "support/error.hpp"

namespace sharp::aircraft::environment {

namespace {

[[noreturn]] void fail(std::string_view what, double value, std::string_view requirement) {
  throw Error(fmt::format("environment: {} must be {} (got {})", what, requirement, value));
}

bool all_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

void require_finite(std::string_view what, double value) {
  if (!std::isfinite(value)) fail(what, value, "finite");
}

void require_nonnegative(std::string_view what, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(what, value, "finite and >= 0");
}

void require_positive(std::string_view what, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(what, value, "finite and > 0");
}

void require_at_most(std::string_view what, double value, double limit) {
  if (!(std::isfinite(value) && value <= limit))
    fail(what, value, fmt::format("finite and <= {}", limit));
}

void require_step(double dt_s) { require_positive("the time step dt_s", dt_s); }

void require_finite(const Kinematics& k) {
  const bool ok = std::isfinite(k.time_s) && all_finite(k.position_ft) &&
                  all_finite(k.velocity_fps) && all_finite(k.euler_rad) &&
                  all_finite(k.rates_rps) && all_finite(k.specific_force_fps2) &&
                  std::isfinite(k.true_airspeed_fps);
  if (!ok) {
    throw Error(fmt::format(
        "environment: the aircraft state is not finite at t = {} s (position {} {} {} ft, "
        "airspeed {} ft/s)",
        k.time_s, k.position_ft.x(), k.position_ft.y(), k.position_ft.z(), k.true_airspeed_fps));
  }
}

}  // namespace sharp::aircraft::environment
