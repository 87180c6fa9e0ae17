#pragma once
// Sample statistics of long deterministic runs, for the statistical checks of the environment tests.

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace sharp::test {

inline double mean(const std::vector<double>& x) {
  double s = 0;
  for (const double v : x) s += v;
  return s / static_cast<double>(x.size());
}

inline double variance(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (const double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

// Normalised sample autocorrelation at a lag of `lag` samples.
inline double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const double m = mean(x);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - m) * (x[i] - m);
    if (i + lag < x.size()) num += (x[i] - m) * (x[i + lag] - m);
  }
  return num / den;
}

// One-sided power spectral density at angular frequency omega (rad/s), normalised so that its
// integral over omega >= 0 is the variance: Welch's method with Hann-windowed segments of `n` samples
// at step dt, the DFT evaluated at omega directly.
inline double psd(const std::vector<double>& x, double dt, std::size_t n, double omega) {
  std::vector<double> window(n);
  double wsum2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) /
                                     static_cast<double>(n));
    wsum2 += window[i] * window[i];
  }
  std::vector<std::complex<double>> kernel(n);
  for (std::size_t i = 0; i < n; ++i)
    kernel[i] = window[i] * std::polar(1.0, -omega * dt * static_cast<double>(i));
  const double m = mean(x);
  double total = 0;
  std::size_t segments = 0;
  for (std::size_t start = 0; start + n <= x.size(); start += n / 2, ++segments) {
    std::complex<double> s = 0;
    for (std::size_t i = 0; i < n; ++i) s += kernel[i] * (x[start + i] - m);
    total += std::norm(s);
  }
  // |X|^2 dt / (sum w^2) is the two-sided PSD per Hz; one-sided per rad/s is that times 2 / (2 pi).
  return total / static_cast<double>(segments) * dt / wsum2 / std::numbers::pi;
}

}  // namespace sharp::test
