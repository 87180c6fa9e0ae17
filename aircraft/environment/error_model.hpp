#pragma once
// The error of one measured channel (an MLS angle, a DME range, a gyro, ...):
//   measured = truth * (1 + k) + b + n_GM + n_white, then rounded to the output resolution,
// with b and k a fixed part plus a part drawn once per run (Monte Carlo dispersion), n_GM a first-order
// Gauss-Markov process and n_white white noise. The random noise runs only while the channel's noise
// switch is on (NOIS1..NOIS4, INOIS4/5 of Appendix B-2); bias and scale factor always apply.

#include <string_view>

#include "random/random.hpp"

namespace sharp::aircraft::environment {

// A parameter with a fixed part and a per-run random part of standard deviation sigma.
struct Dispersed {
  double value = 0;
  double sigma = 0;
};

// A stationary first-order Gauss-Markov process: autocorrelation sigma^2 exp(-bandwidth |t|).
struct GaussMarkov {
  double sigma = 0;
  double bandwidth_rps = 1;
};

struct ErrorSpec {
  Dispersed bias;          // in the channel's units
  Dispersed scale_factor;  // fraction of the true value
  GaussMarkov correlated;  // in the channel's units
  double white_sigma = 0;  // in the channel's units, per sample
  double quantum = 0;      // output resolution; 0 = none

  // Throws sharp::Error naming `channel` and the bad field.
  void validate(std::string_view channel) const;
};

class ErrorModel {
 public:
  ErrorModel() = default;
  // Draws the per-run bias and scale factor, and starts the Gauss-Markov process in its stationary
  // distribution, from streams derived from (seed, id).
  ErrorModel(const ErrorSpec& spec, random::Seed seed, random::StreamId id, bool noise_on);

  // Steps the random noise over dt seconds (nothing while the noise switch is off).
  void advance(double dt_s);
  // The measurement of `truth` at this instant.
  double apply(double truth) const;
  double measure(double truth, double dt_s) {
    advance(dt_s);
    return apply(truth);
  }

  void set_noise(bool on) { noise_on_ = on; }
  bool noise_on() const { return noise_on_; }
  double bias() const { return bias_; }
  double scale_factor() const { return scale_; }
  double noise() const { return noise_on_ ? noise_ : 0.0; }

 private:
  ErrorSpec spec_;
  random::Stream stream_;
  bool noise_on_ = false;
  double bias_ = 0, scale_ = 0;
  double markov_ = 0, noise_ = 0;
  double step_ = -1, decay_ = 0, drive_ = 0;  // the discrete Gauss-Markov coefficients for step_
};

}  // namespace sharp::aircraft::environment
