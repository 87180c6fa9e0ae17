#include "montecarlo/statistics.hpp"

#include <algorithm>

namespace sharp::montecarlo {

// As Table 4.9 writes it: the mean first, then the variance from the new mean, skipped on the
// first run (IF(N.EQ.1) GO TO 30).
void ReportRecursion::add(double s) {
  ++n_;
  const auto n = static_cast<double>(n_);
  mean_ = ((n - 1) * mean_ + s) / n;
  if (n_ == 1) return;
  variance_ = (n - 2) * variance_;
  variance_ = (variance_ + (mean_ - s) * (mean_ - s)) / (n - 1);
}

void Streaming::add(double s) {
  if (n_ == 0) min_ = max_ = s;
  min_ = std::min(min_, s);
  max_ = std::max(max_, s);
  ++n_;
  const double delta = s - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (s - mean_);
}

void Streaming::merge(const Streaming& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  const auto na = static_cast<double>(n_), nb = static_cast<double>(other.n_);
  const double n = na + nb;
  const double delta = other.mean_ - mean_;
  mean_ += delta * (nb / n);
  m2_ += other.m2_ + delta * delta * (na * nb / n);
  n_ += other.n_;
  min_ = std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
}

double Streaming::variance() const { return n_ < 2 ? 0.0 : m2_ / static_cast<double>(n_ - 1); }

Streaming Streaming::from(const State& s) {
  Streaming r;
  r.n_ = s.n;
  r.mean_ = s.mean;
  r.m2_ = s.m2;
  r.min_ = s.min;
  r.max_ = s.max;
  return r;
}

}  // namespace sharp::montecarlo
