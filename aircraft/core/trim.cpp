#include "aircraft/core/trim.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "support/error.hpp"

namespace sharp::aircraft {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

enum Unknown { kTheta, kPclp, kDeltrim, kPhi, kDelatt, kDptrim };
constexpr std::array<const char*, 6> kUnknownNames{"pitch attitude THETIC", "power lever PCLP",
                                                   "elevator trim DELTRIM", "bank angle",
                                                   "aileron trim DELATT", "rudder trim DPTRIM"};
// Newton works on unknowns divided by these, and on accelerations divided by g (angular ones times
// a 10 ft arm), so that every component is of order one.
const Vector6 kScale = (Vector6() << 0.1, 10.0, 0.1, 0.1, 0.05, 0.05).finished();
constexpr double kAngularArmFt = 10;
constexpr double kTolerance = 1e-11;  // on the scaled residual's largest component
constexpr double kJacobianStep = 1e-6;
constexpr double kMaxGammaDeg = 20;
constexpr double kMaxBankDeg = 60;
constexpr double kSlowProgress = 0.999;
constexpr int kSlowIterationLimit = 5;

struct Bounds {
  Vector6 lo, hi;
};

Bounds trim_bounds(const C8AData& d, const TrimLimits& l) {
  const ControlData& c = d.controls;
  Bounds b;
  b.lo << rad(l.theta_min_deg), l.pclp_min_deg, std::max(l.deltrim_min_rad, -rad(c.elevator.max_deg)),
      rad(-kMaxBankDeg), -c.aileron_trim_limit_rad, -c.rudder_trim_limit_rad;
  b.hi << rad(l.theta_max_deg), l.pclp_max_deg, std::min(l.deltrim_max_rad, -rad(c.elevator.min_deg)),
      rad(kMaxBankDeg), c.aileron_trim_limit_rad, c.rudder_trim_limit_rad;
  return b;
}

// The flight state the unknowns describe, and its accelerations.
class TrimProblem {
 public:
  TrimProblem(const AircraftModel& model, const TrimRequest& r) : model_(model), request_(r) {
    atmosphere_ = model.atmosphere(r.height_ft);
    tas_ = true_from_equivalent_airspeed(r.veq_kt * kFpsPerKt, atmosphere_.density_slugft3);
    air_.wind_fps = r.wind_fps;
    const double g = rad(r.gamma_deg), path = rad(r.psi_deg + r.gamma_h_deg);
    air_velocity_runway_ = tas_ * Eigen::Vector3d(std::cos(g) * std::cos(path), std::cos(g) * std::sin(path),
                                                  -std::sin(g));
  }

  struct Point {
    AircraftState state;
    HeldInputs held;
    Evaluation evaluation;
  };

  Point point(const Vector6& z) const {
    Point p;
    AircraftState& s = p.state;
    s.body.x = RigidBodyState::initial();
    s.body.position() = Eigen::Vector3d(request_.x_ft, request_.y_ft, -request_.height_ft);
    s.body.set_attitude(quaternion_from_euler(z[kPhi], z[kTheta], rad(request_.psi_deg)));
    s.body.velocity() = s.body.attitude().conjugate() * (air_velocity_runway_ + request_.wind_fps);
    ControlState& c = s.controls;
    c.flap_deg = request_.flaps_deg;
    c.gear_position = gear_down() ? 1 : 0;
    c.pclp_deg = z[kPclp];
    c.trims = {z[kDeltrim], z[kDelatt], z[kDptrim]};
    c.flap_in_position = true;
    const EngineConditions ec = model_.engine_conditions(s.body.x, c, air_, atmosphere_);
    const EngineState e = engine_steady(model_.data().engine, model_.data().geometry.prop_diameter_ft, ec);
    s.engines = {e, e};
    p.held = model_.held_inputs(c, s.engines, atmosphere_, false, 0);
    p.evaluation = model_.evaluate(s.body.x, p.held, air_);
    return p;
  }

  static Vector6 accelerations(const Evaluation& e) {
    Vector6 a;
    a << e.derivative.segment<3>(3), e.derivative.segment<3>(10);
    return a;
  }

  static Vector6 scaled(const Vector6& a) {
    Vector6 s = a / kGravityFps2;
    s.tail<3>() *= kAngularArmFt;
    return s;
  }

  Vector6 residual(const Vector6& z) const { return scaled(accelerations(point(z).evaluation)); }

  Matrix6 jacobian(const Vector6& z) const {
    Matrix6 j;
    for (int i = 0; i < 6; ++i) {
      Vector6 up = z, down = z;
      up[i] += kJacobianStep * kScale[i];
      down[i] -= kJacobianStep * kScale[i];
      j.col(i) = (residual(up) - residual(down)) / (2 * kJacobianStep);  // per scaled unknown
    }
    return j;
  }

  bool gear_down() const { return request_.gear_down.value_or(request_.flaps_deg > 0); }
  double true_airspeed() const { return tas_; }
  const AirMotion& air() const { return air_; }

 private:
  const AircraftModel& model_;
  const TrimRequest& request_;
  AtmosphereState atmosphere_;
  double tas_ = 0;
  AirMotion air_;
  Eigen::Vector3d air_velocity_runway_;
};

void check_request(const AircraftModel& model, const TrimRequest& r) {
  const bool finite = std::isfinite(r.veq_kt) && std::isfinite(r.height_ft) && std::isfinite(r.gamma_deg) &&
                      std::isfinite(r.flaps_deg) && std::isfinite(r.psi_deg) && std::isfinite(r.x_ft) &&
                      std::isfinite(r.y_ft) && r.wind_fps.allFinite();
  if (!finite) throw Error("trim: every trim input must be a finite number (got NaN or infinity)");
  if (r.flaps_deg < 0 || r.flaps_deg > kFlapMaxDeg) {
    throw Error(fmt::format("trim: flaps {:g} deg are outside the C-8A's range 0 to {:g} deg", r.flaps_deg,
                            kFlapMaxDeg));
  }
  if (r.veq_kt <= 0) throw Error(fmt::format("trim: airspeed VEQ {:g} kt must be positive", r.veq_kt));
  if (std::abs(r.gamma_deg) > kMaxGammaDeg) {
    throw Error(fmt::format("trim: flight-path angle {:g} deg is outside +-{:g} deg", r.gamma_deg, kMaxGammaDeg));
  }
  const double wheels = main_gear_contact_height_ft(model.data().gear);
  if (r.height_ft <= wheels) {
    throw Error(fmt::format("trim: height {:g} ft puts the wheels on the runway (they touch at a CG height "
                            "of {:g} ft)",
                            r.height_ft, wheels));
  }
  const double stall = stall_speed_kt(model.data(), r.flaps_deg);
  // With power the C-8A flies below its power-off stall speed, but not by this much.
  constexpr double kPowerLiftMargin = 0.75;
  if (r.veq_kt < kPowerLiftMargin * stall) {
    throw Error(fmt::format("trim: VEQ {:g} kt is below the stall (power-off stall speed {:.1f} kt at flaps "
                            "{:g} deg)",
                            r.veq_kt, stall, r.flaps_deg));
  }
  if (r.max_iterations < 1) throw Error("trim: the iteration limit must be at least 1");
  const TrimLimits& l = r.limits;
  const bool ordered = l.deltrim_min_rad < l.deltrim_max_rad && l.pclp_min_deg < l.pclp_max_deg &&
                       l.theta_min_deg < l.theta_max_deg;  // false for NaN too
  if (!ordered) throw Error("trim: each trim limit pair must be finite with its lower limit below its upper");
}

// Index of an unknown pinned at a bound that the unconstrained Newton step would push further out.
int blocking_bound(const Vector6& z, const Vector6& r, const Matrix6& j, const Bounds& b) {
  const Vector6 step = -j.colPivHouseholderQr().solve(r);
  for (int i = 0; i < 6; ++i) {
    const double eps = 1e-9 * kScale[i];
    if ((z[i] <= b.lo[i] + eps && step[i] < 0) || (z[i] >= b.hi[i] - eps && step[i] > 0)) return i;
  }
  return -1;
}

std::string bound_message(int i, const Vector6& z, const Bounds& b) {
  const bool degrees = i == kTheta || i == kPhi;
  const auto shown = [&](double v) { return degrees ? deg(v) : v; };
  const char* unit = degrees || i == kPclp ? "deg" : "rad";
  return fmt::format("{} would have to go beyond its limit (held at {:g} {}, limits {:g} to {:g})",
                     kUnknownNames[i], shown(z[i]), unit, shown(b.lo[i]), shown(b.hi[i]));
}

}  // namespace

double stall_speed_kt(const C8AData& d, double flaps_deg) {
  const double cl_max = blend_lift(d.lift.cl_max, flaps_deg);
  return std::sqrt(2 * d.mass.weight_lb / (kSeaLevelDensity * d.geometry.wing_area_ft2 * cl_max)) / kFpsPerKt;
}

TrimResult solve_trim(const AircraftModel& model, const TrimRequest& request) {
  check_request(model, request);
  const TrimProblem problem(model, request);
  const Bounds bounds = trim_bounds(model.data(), request.limits);

  Vector6 z;  // a fixed start: level attitude along the flight path, mid power, no trims
  z << rad(request.gamma_deg), 0.5 * (bounds.lo[kPclp] + bounds.hi[kPclp]), 0, 0, 0, 0;
  z = z.cwiseMax(bounds.lo).cwiseMin(bounds.hi);

  TrimResult result;
  Vector6 r = problem.residual(z);
  double damping = 1e-6;
  int slow_iterations = 0;  // in a row, each removing less than 0.1 % of the residual
  for (result.iterations = 0; result.iterations < request.max_iterations; ++result.iterations) {
    if (!r.allFinite()) {
      result.failure = "the equations of motion gave a non-finite acceleration";
      break;
    }
    if (r.cwiseAbs().maxCoeff() < kTolerance) {
      result.converged = true;
      break;
    }
    const Matrix6 j = problem.jacobian(z);
    // Levenberg-Marquardt on the scaled unknowns, each step projected onto the bounds.
    const Matrix6 jtj = j.transpose() * j;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      const Matrix6 lhs = jtj + damping * Matrix6(jtj.diagonal().asDiagonal()) + 1e-14 * Matrix6::Identity();
      const Vector6 step = -lhs.ldlt().solve(j.transpose() * r);
      const Vector6 candidate = (z + step.cwiseProduct(kScale)).cwiseMax(bounds.lo).cwiseMin(bounds.hi);
      const Vector6 rc = problem.residual(candidate);
      if (rc.allFinite() && rc.squaredNorm() < r.squaredNorm()) {
        slow_iterations = rc.norm() > kSlowProgress * r.norm() ? slow_iterations + 1 : 0;
        z = candidate;
        r = rc;
        damping = std::max(damping / 10, 1e-12);
        improved = true;
      } else {
        damping *= 10;
      }
    }
    if (!improved || slow_iterations >= kSlowIterationLimit) {
      result.failure = "the iteration stalled without balancing the forces and moments";
      break;
    }
  }
  if (!result.converged) {
    const int bound = r.allFinite() ? blocking_bound(z, r, problem.jacobian(z), bounds) : -1;
    if (bound >= 0) {
      result.failure = bound_message(bound, z, bounds);
    } else if (result.failure.empty()) {
      result.failure = fmt::format("no convergence in {} iterations", request.max_iterations);
    }
  }

  const TrimProblem::Point p = problem.point(z);
  result.state = p.state;
  result.held = p.held;
  result.evaluation = p.evaluation;
  result.air = problem.air();
  result.residual = TrimProblem::accelerations(p.evaluation);
  result.theta_deg = deg(z[kTheta]);
  result.phi_deg = deg(z[kPhi]);
  result.pclp_deg = z[kPclp];
  result.deltrim_rad = z[kDeltrim];
  result.delatt_rad = z[kDelatt];
  result.dptrim_rad = z[kDptrim];
  result.alpha_deg = deg(p.evaluation.aero.alpha);
  result.beta_deg = deg(p.evaluation.aero.beta);
  result.true_airspeed_fps = problem.true_airspeed();

  // A balance found beyond the peak of the lift curve is not a flight state, and a failure below the
  // power-off stall speed is the stall whatever limit the iteration ran into.
  const double x_stall = p.held.aero.lift_slope * (p.evaluation.aero.alpha - p.held.aero.alpha0) / p.held.aero.cl_max;
  const double stall = stall_speed_kt(model.data(), request.flaps_deg);
  const bool past_peak = x_stall > 2 - model.data().lift.stall_knee;
  if (past_peak || (!result.converged && request.veq_kt < stall)) {
    result.converged = false;
    result.failure = fmt::format("VEQ {:g} kt is below the stall at this power and flap setting (power-off "
                                 "stall speed {:.1f} kt{})",
                                 request.veq_kt, stall, past_peak ? "; alpha is past the lift peak" : "");
  }
  return result;
}

TrimResult trim(const AircraftModel& model, const TrimRequest& request) {
  TrimResult r = solve_trim(model, request);
  if (!r.converged) {
    throw Error(fmt::format("cannot trim at VEQ {:g} kt, height {:g} ft, gamma {:g} deg, flaps {:g} deg: {}",
                            request.veq_kt, request.height_ft, request.gamma_deg, request.flaps_deg, r.failure));
  }
  return r;
}

}  // namespace sharp::aircraft
