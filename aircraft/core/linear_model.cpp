#include "aircraft/core/linear_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "aircraft/units.hpp"

namespace sharp::aircraft {
namespace {

using Vector9 = Eigen::Matrix<double, 9, 1>;
using Vector4 = Eigen::Matrix<double, 4, 1>;

class Linearisation {
 public:
  Linearisation(const AircraftModel& model, const TrimResult& trim) : model_(model), trim_(trim) {
    const Eigen::Vector3d euler = trim.state.body.euler();
    x0_ << trim.state.body.velocity(), trim.state.body.rates(), euler;
  }

  // d/dt of the nine states at a perturbed state and input.
  Vector9 derivative(const Vector9& xe, const Vector4& du) const {
    StateVector x = trim_.state.body.x;
    x.segment<3>(3) = xe.segment<3>(0);
    x.segment<3>(10) = xe.segment<3>(3);
    const Eigen::Quaterniond q = quaternion_from_euler(xe[6], xe[7], xe[8]);
    x[6] = q.w();
    x[7] = q.x();
    x[8] = q.y();
    x[9] = q.z();
    ControlState c = trim_.state.controls;
    c.pclp_deg += du[3];
    const AtmosphereState atmosphere = model_.atmosphere(-x[2]);
    const EngineConditions ec = model_.engine_conditions(x, c, trim_.air, atmosphere);
    std::array<EngineState, 2> engines = trim_.state.engines;
    for (EngineState& e : engines) {
      e.shaft_hp = power_lever_shp(model_.data().engine, c.pclp_deg) * power_lapse(atmosphere);
      e.thrust_lb = propeller_thrust_lb(e.shaft_hp, model_.data().engine.prop_efficiency, ec.axial_airspeed_fps,
                                        atmosphere.density_slugft3,
                                        kPi * std::pow(model_.data().geometry.prop_diameter_ft, 2) / 4);
    }
    HeldInputs held = model_.held_inputs(c, engines, atmosphere, false, 0);
    held.surfaces.elevator_rad += du[0];
    held.surfaces.aileron_rad += du[1];
    held.surfaces.rudder_rad += du[2];
    const Evaluation e = model_.evaluate(x, held, trim_.air);
    Vector9 d;
    d << e.derivative.segment<3>(3), e.derivative.segment<3>(10),
        euler_rates(xe.segment<3>(6), xe.segment<3>(3));
    return d;
  }

  LinearModel jacobians() const {
    LinearModel m;
    const std::array<double, 9> dx{0.01, 0.01, 0.01, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
    for (int i = 0; i < 9; ++i) {
      Vector9 up = x0_, down = x0_;
      up[i] += dx[i];
      down[i] -= dx[i];
      m.a.col(i) = (derivative(up, Vector4::Zero()) - derivative(down, Vector4::Zero())) / (2 * dx[i]);
    }
    const std::array<double, 4> du{1e-4, 1e-4, 1e-4, 0.01};
    for (int i = 0; i < 4; ++i) {
      Vector4 up = Vector4::Zero(), down = Vector4::Zero();
      up[i] = du[i];
      down[i] = -du[i];
      m.b.col(i) = (derivative(x0_, up) - derivative(x0_, down)) / (2 * du[i]);
    }
    return m;
  }

 private:
  const AircraftModel& model_;
  const TrimResult& trim_;
  Vector9 x0_;
};

Mode pair_mode(std::complex<double> a, std::complex<double> b) {
  Mode m;
  m.root1 = a;
  m.root2 = b;
  const double product = (a * b).real(), sum = (a + b).real();
  m.frequency_rps = std::sqrt(std::abs(product));
  m.damping_ratio = m.frequency_rps > 0 ? -sum / (2 * m.frequency_rps) : 0;
  m.period_s = a.imag() != 0 ? 2 * kPi / std::abs(a.imag()) : 0;
  return m;
}

Mode real_mode(std::complex<double> a) {
  Mode m;
  m.root1 = m.root2 = a;
  m.time_constant_s = a.real() != 0 ? -1 / a.real() : 0;
  return m;
}

std::array<std::complex<double>, 4> roots(const Eigen::Matrix4d& a) {
  const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a).eigenvalues();
  std::array<std::complex<double>, 4> r{ev[0], ev[1], ev[2], ev[3]};
  std::sort(r.begin(), r.end(), [](auto x, auto y) { return std::abs(x) > std::abs(y); });
  return r;
}

Eigen::Matrix4d block(const LinearModel& m, const std::array<int, 4>& index) {
  Eigen::Matrix4d b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b(i, j) = m.a(index[i], index[j]);
  return b;
}

}  // namespace

LinearModel linearize(const AircraftModel& model, const TrimResult& trim) {
  return Linearisation(model, trim).jacobians();
}

Modes modes(const LinearModel& linear) {
  Modes m;
  // Longitudinal: the two largest roots are the short period, the two smallest the phugoid.
  const auto lon = roots(block(linear, {0, 2, 4, 7}));
  m.short_period = pair_mode(lon[0], lon[1]);
  m.phugoid = pair_mode(lon[2], lon[3]);
  // Lateral: the complex pair is the Dutch roll; of the real roots the fast one is roll subsidence
  // and the slow one the spiral.
  const auto lat = roots(block(linear, {1, 3, 5, 6}));
  std::array<std::complex<double>, 4> real{}, complex{};
  std::size_t nr = 0, nc = 0;
  for (const auto& r : lat) (r.imag() != 0 ? complex[nc++] : real[nr++]) = r;
  if (nc == 2) {
    m.dutch_roll = pair_mode(complex[0], complex[1]);
    m.roll = real_mode(real[0]);
    m.spiral = real_mode(real[1]);
  } else {  // no oscillatory lateral mode: report the roots in order of speed
    m.roll = real_mode(lat[0]);
    m.dutch_roll = pair_mode(lat[1], lat[2]);
    m.spiral = real_mode(lat[3]);
  }
  return m;
}

}  // namespace sharp::aircraft
