#pragma once
// The fixed-step integrator of the equations of motion: Heun's method (the explicit trapezoidal
// rule, 2nd-order Runge-Kutta), two derivative evaluations per step. At the 25 ms LOOP2 step the
// C-8A's fastest modes have |lambda h| <= 0.1 (short period at 212 kt, roll subsidence) and the gear
// contact about 0.5, well inside its stability region; its 2nd-order accuracy is shown in
// tests/aircraft (error ratio 4 per halving of the step). The quaternion is renormalised after each
// step, since its norm drifts at the truncation order otherwise.

#include "aircraft/core/rigid_body.hpp"

namespace sharp::aircraft {

template <class Derivative>
StateVector heun_step(const StateVector& x, double h, Derivative&& f) {
  const StateVector k1 = f(x);
  const StateVector k2 = f(StateVector(x + h * k1));
  StateVector next = x + (0.5 * h) * (k1 + k2);
  next.segment<4>(6).normalize();
  return next;
}

}  // namespace sharp::aircraft
