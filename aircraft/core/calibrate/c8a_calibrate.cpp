// Fits the [FIT] coefficients of the C-8A model (c8a_data.cpp) to the report's trim states and
// print-outs (targets.hpp) by Levenberg-Marquardt through the real trim solver, with weak priors that
// keep each coefficient near its physical estimate (docs/aircraft-model.md, "Calibration"). Prints the
// fitted values, to be copied into c8a_data.cpp by hand, and the residual table for the docs.
// Run it with scripts/calibrate-aircraft.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "aircraft/core/calibrate/targets.hpp"
#include "aircraft/core/engine.hpp"
#include "aircraft/core/trim.hpp"
#include "aircraft/units.hpp"

namespace sharp::aircraft::calibration {
namespace {

struct Parameter {
  const char* name;
  std::function<double&(C8AData&)> ref;
  double prior, sigma;  // the physical estimate and how far the fit may move it at unit cost
};

std::vector<Parameter> parameters() {
  return {
      {"lift.alpha_zero_lift_rad.up", [](C8AData& d) -> double& { return d.lift.alpha_zero_lift_rad.up; }, -0.063, 0.05},
      {"lift.alpha_zero_lift_rad.down", [](C8AData& d) -> double& { return d.lift.alpha_zero_lift_rad.down; }, -0.33, 0.1},
      {"lift.lift_slope.up", [](C8AData& d) -> double& { return d.lift.lift_slope.up; }, 5.1, 0.5},
      {"lift.lift_slope.down", [](C8AData& d) -> double& { return d.lift.lift_slope.down; }, 5.5, 0.7},
      {"drag.cd0.up", [](C8AData& d) -> double& { return d.drag.cd0.up; }, 0.027, 0.005},
      {"drag.cd0.down", [](C8AData& d) -> double& { return d.drag.cd0.down; }, 0.10, 0.04},
      {"drag.induced_factor.down", [](C8AData& d) -> double& { return d.drag.induced_factor.down; }, 0.045, 0.01},
      {"power.turning_lift_40", [](C8AData& d) -> double& { return d.power.turning_lift_40; }, 0.35, 0.2},
      {"power.turning_drag_40", [](C8AData& d) -> double& { return d.power.turning_drag_40; }, 0.3, 0.2},
      {"pitch.cm_ac.down", [](C8AData& d) -> double& { return d.pitch.cm_ac.down; }, -0.45, 0.15},
      {"pitch.aero_centre_mac.up", [](C8AData& d) -> double& { return d.pitch.aero_centre_mac.up; }, 0.20, 0.05},
      {"pitch.aero_centre_mac.down", [](C8AData& d) -> double& { return d.pitch.aero_centre_mac.down; }, 0.32, 0.06},
      {"pitch.power_lift_centre_mac", [](C8AData& d) -> double& { return d.pitch.power_lift_centre_mac; }, 0.45, 0.1},
      {"pitch.tail_setting_rad.up", [](C8AData& d) -> double& { return d.pitch.tail_setting_rad.up; }, 0.0, 0.1},
      {"pitch.tail_setting_rad.down", [](C8AData& d) -> double& { return d.pitch.tail_setting_rad.down; }, 0.0, 0.1},
      {"power.height_factor", [](C8AData& d) -> double& { return d.power.height_factor; }, 0.6, 0.2},
      {"power.development", [](C8AData& d) -> double& { return d.power.development; }, 0.757, 0.1},
      {"geometry.downwash_per_cl", [](C8AData& d) -> double& { return d.geometry.downwash_per_cl; }, 0.05, 0.02},
      {"geometry.engine_z_ft", [](C8AData& d) -> double& { return d.geometry.engine_z_ft; }, -3.5, 1.0},
      {"geometry.wing_z_ft", [](C8AData& d) -> double& { return d.geometry.wing_z_ft; }, -4.0, 1.0},
      {"drag.induced_factor.up", [](C8AData& d) -> double& { return d.drag.induced_factor.up; }, 0.0435, 0.006},
      {"engine.shp_flight_idle", [](C8AData& d) -> double& { return d.engine.shp_flight_idle; }, 150, 100},
      {"engine.knee_pclp_deg", [](C8AData& d) -> double& { return d.engine.knee_pclp_deg; }, 22, 8},
      {"engine.knee_width_deg", [](C8AData& d) -> double& { return d.engine.knee_width_deg; }, 4, 3},
      {"engine.stop_cp0", [](C8AData& d) -> double& { return d.engine.stop_cp0; }, 0.06, 0.05},
      {"engine.stop_j0", [](C8AData& d) -> double& { return d.engine.stop_j0; }, 1.0, 0.5},
  };
}

struct Residual {
  std::string name;
  double model, target, sigma;
  double scaled() const { return (model - target) / sigma; }
};

constexpr double kFailed = 1e3;  // stands in for a quantity when a trim fails

// A trim with the flaps-out configuration (gear down, blade stop in) or the clean one.
TrimResult trim_at(const C8AData& d, double veq, double h, double gamma, double flaps,
                   bool approach_configuration) {
  AircraftConfig cfg;
  cfg.data = d;
  cfg.blade_stop = approach_configuration;
  TrimRequest q;
  q.veq_kt = veq;
  q.height_ft = h;
  q.gamma_deg = gamma;
  q.flaps_deg = flaps;
  q.gear_down = approach_configuration;
  return solve_trim(AircraftModel(cfg), q);
}

std::vector<Residual> residuals(const C8AData& d) {
  std::vector<Residual> out;
  // Fit to a third of the acceptance tolerance so that the tests pass with margin.
  for (const TrimRow& row : kTable42) {
    AircraftConfig cfg = configuration(row);
    cfg.data = d;
    const TrimResult t = solve_trim(AircraftModel(cfg), trim_request(row));
    const std::string tag = std::to_string(row.veq_kt).substr(0, 6) + " kt " +
                            std::to_string(static_cast<int>(row.height_ft)) + " ft";
    out.push_back({"theta " + tag, t.converged ? t.theta_deg : kFailed, row.theta_deg, kThetaToleranceDeg / 3});
    out.push_back({"PCLP " + tag, t.converged ? t.pclp_deg : kFailed, row.pclp_deg, kPclpToleranceDeg / 3});
    out.push_back({"DELTRIM " + tag, t.converged ? t.deltrim_rad : kFailed, row.deltrim_rad,
                   kDeltrimToleranceRad / 3});
  }
  const ApproachPrintout& a = kApproach;
  const TrimResult t = trim_at(d, a.veq_kt, a.height_ft, a.gamma_deg, a.flaps_deg, true);
  const auto& c = t.evaluation.aero.coefficients;
  out.push_back({"print CL", t.converged ? c.lift : kFailed, a.cl, 0.01});
  out.push_back({"print CD", t.converged ? c.drag : kFailed, a.cd, 0.005});
  out.push_back({"print thrust", t.converged ? t.state.engines[0].thrust_lb : kFailed, a.thrust_lb, 10});
  out.push_back({"print rpm", t.converged ? t.state.engines[0].rpm : kFailed, a.rpm, 3});
  AircraftConfig cfg;
  cfg.data = d;
  const AircraftModel model(cfg);
  EngineConditions ec = model.engine_conditions(t.state.body.x, t.state.controls, t.air, model.atmosphere(a.height_ft));
  ec.pclp_deg = a.ic_pclp_deg;
  const EngineState ic = engine_steady(d.engine, d.geometry.prop_diameter_ft, ec);
  out.push_back({"IC thrust (PCLP 21)", ic.thrust_lb, a.ic_thrust_lb, 10});
  out.push_back({"IC rpm (PCLP 21)", ic.rpm, a.ic_rpm, 3});

  // Fig. 3.4 maximum level speed: the shaft power it needs against the take-off rating at 10 000 ft.
  C8AData heavy = d;
  heavy.mass.weight_lb = kMaxLevelSpeed.weight_lb;
  heavy.engine.shp_max *= 2;  // let the trim find the power whatever it is
  const AtmosphereState air = standard_atmosphere(kMaxLevelSpeed.altitude_ft);
  const double tas = kMaxLevelSpeed.tas_mph * 5280.0 / 3600.0;
  const double veq = tas * std::sqrt(air.density_slugft3 / kSeaLevelDensity) / kFpsPerKt;
  const TrimResult m = trim_at(heavy, veq, kMaxLevelSpeed.altitude_ft, 0, 0, false);
  out.push_back({"max level speed: shp needed", m.converged ? m.state.engines[0].shaft_hp : kFailed,
                 d.engine.shp_max * power_lapse(air), 150});
  return out;
}

Eigen::VectorXd stacked(const C8AData& d, const std::vector<Parameter>& ps, const Eigen::VectorXd& p) {
  C8AData x = d;
  for (std::size_t i = 0; i < ps.size(); ++i) ps[i].ref(x) = p[static_cast<Eigen::Index>(i)];
  const std::vector<Residual> r = residuals(x);
  Eigen::VectorXd v(static_cast<Eigen::Index>(r.size() + ps.size()));
  for (std::size_t i = 0; i < r.size(); ++i) v[static_cast<Eigen::Index>(i)] = r[i].scaled();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    v[static_cast<Eigen::Index>(r.size() + i)] = (p[static_cast<Eigen::Index>(i)] - ps[i].prior) / ps[i].sigma;
  }
  return v;
}

void print_results(const C8AData& d, const std::vector<Parameter>& ps) {
  std::printf("\n| coefficient | fitted | prior (sigma) |\n|---|---|---|\n");
  C8AData x = d;
  for (const Parameter& p : ps) std::printf("| %s | %.6g | %g (%g) |\n", p.name, p.ref(x), p.prior, p.sigma);
  std::printf("\n| target | model | report | residual / tolerance used in the fit |\n|---|---|---|---|\n");
  for (const Residual& r : residuals(d)) {
    std::printf("| %s | %.4f | %.4f | %+.2f |\n", r.name.c_str(), r.model, r.target, r.scaled());
  }
}

int run() {
  const std::vector<Parameter> ps = parameters();
  C8AData d = c8a_data();
  const auto n = static_cast<Eigen::Index>(ps.size());
  Eigen::VectorXd p(n);
  for (Eigen::Index i = 0; i < n; ++i) p[i] = ps[static_cast<std::size_t>(i)].ref(d);
  Eigen::VectorXd r = stacked(d, ps, p);
  std::printf("start: cost %.6g\n", r.squaredNorm());
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 60; ++iteration) {
    Eigen::MatrixXd j(r.size(), n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double h = 1e-4 * ps[static_cast<std::size_t>(i)].sigma;
      Eigen::VectorXd q = p;
      q[i] += h;
      j.col(i) = (stacked(d, ps, q) - r) / h;
    }
    const Eigen::MatrixXd jtj = j.transpose() * j;
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      const Eigen::MatrixXd lhs = jtj + lambda * Eigen::MatrixXd(jtj.diagonal().asDiagonal());
      const Eigen::VectorXd step = -lhs.ldlt().solve(j.transpose() * r);
      const Eigen::VectorXd rc = stacked(d, ps, p + step);
      if (rc.squaredNorm() < r.squaredNorm()) {
        const double gain = r.squaredNorm() - rc.squaredNorm();
        p += step;
        r = rc;
        lambda = std::max(lambda / 5, 1e-9);
        improved = true;
        std::printf("iteration %2d: cost %.6g\n", iteration, r.squaredNorm());
        if (gain < 1e-9 * r.squaredNorm()) iteration = 1000;
      } else {
        lambda *= 8;
      }
    }
    if (!improved) break;
  }
  for (Eigen::Index i = 0; i < n; ++i) ps[static_cast<std::size_t>(i)].ref(d) = p[i];
  print_results(d, ps);
  return 0;
}

}  // namespace
}  // namespace sharp::aircraft::calibration

int main() { return sharp::aircraft::calibration::run(); }
