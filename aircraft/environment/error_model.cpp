#include "aircraft/environment/error_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "aircraft/environment/checks.hpp"

namespace sharp::aircraft::environment {

namespace {

// The per-run draws come from their own stream, so changing a channel's noise settings leaves its
// bias draw (and every other channel's numbers) unchanged.
random::StreamId dispersion_stream(random::StreamId id) {
  return random::stream_id("dispersion", id.value);
}

}  // namespace

void ErrorSpec::validate(std::string_view channel) const {
  require_finite(fmt::format("{} bias", channel), bias.value);
  require_nonnegative(fmt::format("{} bias sigma", channel), bias.sigma);
  require_finite(fmt::format("{} scale factor", channel), scale_factor.value);
  require_nonnegative(fmt::format("{} scale factor sigma", channel), scale_factor.sigma);
  require_nonnegative(fmt::format("{} correlated noise sigma", channel), correlated.sigma);
  if (correlated.sigma > 0)
    require_positive(fmt::format("{} correlated noise bandwidth", channel), correlated.bandwidth_rps);
  require_nonnegative(fmt::format("{} white noise sigma", channel), white_sigma);
  require_nonnegative(fmt::format("{} quantum", channel), quantum);
}

ErrorModel::ErrorModel(const ErrorSpec& spec, random::Seed seed, random::StreamId id, bool noise_on)
    : spec_(spec), stream_(seed, id), noise_on_(noise_on) {
  random::Stream dispersion(seed, dispersion_stream(id));
  bias_ = spec.bias.value + spec.bias.sigma * dispersion.normal();
  scale_ = spec.scale_factor.value + spec.scale_factor.sigma * dispersion.normal();
  if (spec_.correlated.sigma > 0) markov_ = spec_.correlated.sigma * stream_.normal();
  noise_ = markov_;
}

void ErrorModel::advance(double dt_s) {
  if (!noise_on_) return;
  const GaussMarkov& gm = spec_.correlated;
  if (gm.sigma > 0) {
    if (dt_s != step_) {  // exact discretisation; the step is normally constant
      step_ = dt_s;
      decay_ = std::exp(-gm.bandwidth_rps * dt_s);
      drive_ = gm.sigma * std::sqrt(-std::expm1(-2.0 * gm.bandwidth_rps * dt_s));
    }
    markov_ = decay_ * markov_ + drive_ * stream_.normal();
  }
  noise_ = markov_;
  if (spec_.white_sigma > 0) noise_ += spec_.white_sigma * stream_.normal();
}

double ErrorModel::apply(double truth) const {
  double m = truth * (1.0 + scale_) + bias_ + noise();
  if (spec_.quantum > 0) m = spec_.quantum * std::nearbyint(m / spec_.quantum);
  return m;
}

}  // namespace sharp::aircraft::environment
