#pragma once
// Statistics of a quantity over the runs of a Monte Carlo campaign, in constant memory
// (docs/montecarlo.md). Two estimators side by side:
// - ReportRecursion is the STAT routine of the report (section 2.1, Table 4.9), step for step, so that
//   historical results can be reproduced. Its variance recursion is not the exact sample variance.
// - Streaming is exact: Welford's update, and the pairwise merge of Chan, Golub and LeVeque for
//   parts of a campaign computed apart (threads, ranks, shards).
#include <cstdint>

namespace sharp::montecarlo {

// eta_k = ((k-1) eta_{k-1} + s_k) / k;
// sigma_k^2 = ((k-2) sigma_{k-1}^2 + (eta_k - s_k)^2) / (k-1), sigma_1^2 = 0.
// The exact update has (s_k - eta_{k-1})(s_k - eta_k) = k/(k-1) (eta_k - s_k)^2 in place of
// (eta_k - s_k)^2, so each step adds (k-1)/k of its exact share. For independent samples the
// report's variance is low by (H_k - 1)/(k - 1) in expectation, H_k the harmonic number: 4.2 % after
// 100 runs, 0.65 % after 1000. A recursion has no merge: it is defined only in run order.
class ReportRecursion {
 public:
  void add(double s);
  std::uint64_t count() const { return n_; }
  double mean() const { return mean_; }
  double variance() const { return variance_; }

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0;      // S(I,1,K)
  double variance_ = 0;  // S(I,2,K)
};

// The exact sample mean, variance (divided by n - 1) and extremes.
class Streaming {
 public:
  void add(double s);
  // This part and `other` as if `other`'s samples had been added after this part's. The result's
  // bits depend on the order of merges, so a campaign merges its parts in a fixed order.
  void merge(const Streaming& other);

  std::uint64_t count() const { return n_; }
  double mean() const { return mean_; }
  double variance() const;  // 0 for fewer than two samples
  double min() const { return min_; }
  double max() const { return max_; }
  double sum_of_squared_deviations() const { return m2_; }

  // The state exactly as stored (a campaign database keeps it to resume and to merge shards).
  struct State {
    std::uint64_t n = 0;
    double mean = 0, m2 = 0, min = 0, max = 0;
  };
  State state() const { return {n_, mean_, m2_, min_, max_}; }
  static Streaming from(const State& s);

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0, m2_ = 0, min_ = 0, max_ = 0;
};

}  // namespace sharp::montecarlo
