#pragma once
// Linearisation about a trim (numerical Jacobian, central differences) and the classical modes:
// short period and phugoid from the longitudinal block (u, w, q, theta), Dutch roll, roll subsidence
// and spiral from the lateral block (v, p, r, phi). The engine is taken as quasi-steady at the trim's
// shaft power (thrust follows airspeed through momentum theory); the servos and the engine lag are
// not in the model.

#include <complex>

#include <Eigen/Core>

#include "aircraft/core/trim.hpp"

namespace sharp::aircraft {

// States: u, v, w (ft/s), p, q, r (rad/s), phi, theta, psi (rad). Inputs: elevator, aileron, rudder
// (rad, aerodynamic angles), power lever (deg).
struct LinearModel {
  Eigen::Matrix<double, 9, 9> a = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 4> b = Eigen::Matrix<double, 9, 4>::Zero();
};

// A pair of roots read as a second-order factor s^2 + 2 zeta omega s + omega^2 (an oscillatory mode
// when complex), or a single real root (time constant).
struct Mode {
  std::complex<double> root1, root2;  // root2 == root1 for a single real root
  double frequency_rps = 0;  // undamped natural frequency (pairs)
  double damping_ratio = 0;  // (pairs)
  double period_s = 0;       // damped period, 0 when not oscillatory
  double time_constant_s = 0;  // -1/root for a single real root (negative: divergent)
  bool oscillatory() const { return root1.imag() != 0; }
};

struct Modes {
  Mode short_period, phugoid, dutch_roll, roll, spiral;
};

LinearModel linearize(const AircraftModel& model, const TrimResult& trim);
Modes modes(const LinearModel& linear);

}  // namespace sharp::aircraft
