// The two estimators of toolkit/montecarlo against a two-pass reference on stored samples, the
// report's recursion against hand values and its expected bias, and the merge of parts.
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "montecarlo/statistics.hpp"

namespace mc = sharp::montecarlo;

namespace {

// Two passes in long double: the mean, then the squared deviations from it.
struct TwoPass {
  long double mean = 0, variance = 0;
};
TwoPass two_pass(const std::vector<double>& s, std::size_t n) {
  TwoPass r;
  for (std::size_t i = 0; i < n; ++i) r.mean += s[i];
  r.mean /= static_cast<long double>(n);
  for (std::size_t i = 0; i < n; ++i) r.variance += (s[i] - r.mean) * (s[i] - r.mean);
  r.variance = n < 2 ? 0 : r.variance / static_cast<long double>(n - 1);
  return r;
}

std::vector<double> normal_samples(std::size_t n, double mean, double sigma, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(mean, sigma);
  std::vector<double> s(n);
  for (auto& x : s) x = d(g);
  return s;
}

double relative(long double a, long double b) { return static_cast<double>(std::fabs(a - b) / std::fabs(b)); }

}  // namespace

TEST_CASE("the streaming estimator matches two passes over the stored samples", "[montecarlo]") {
  // A large offset with a small spread is where a one-pass sum of squares loses everything: at 1e9
  // with sigma 0.5 its cancellation leaves no correct digit, where Welford's update keeps six.
  struct Case {
    double offset, tolerance;
  };
  for (const Case c : {Case{0.0, 1e-12}, Case{1e3, 1e-10}, Case{1e9, 1e-6}}) {
    const auto s = normal_samples(10000, c.offset, 0.5, 7);
    mc::Streaming w;
    double sum = 0, squares = 0;
    for (std::size_t n = 1; n <= s.size(); ++n) {
      w.add(s[n - 1]);
      if (n % 997 != 0 && n != s.size()) continue;
      const auto ref = two_pass(s, n);
      INFO("offset " << c.offset << ", n " << n);
      CHECK(std::fabs(w.mean() - ref.mean) < 1e-14 * (c.offset + 1));
      CHECK(relative(w.variance(), ref.variance) < c.tolerance);
    }
    CHECK(w.count() == s.size());
    if (c.offset < 1e9) continue;
    for (double x : s) {
      sum += x;
      squares += x * x;
    }
    const double n = static_cast<double>(s.size());
    const double naive = (squares - sum * sum / n) / (n - 1);
    CHECK(std::fabs(naive - 0.25) > 0.1);
  }
}

TEST_CASE("the streaming estimator keeps the extremes and is zero before two samples", "[montecarlo]") {
  mc::Streaming w;
  CHECK(w.count() == 0);
  CHECK(w.variance() == 0);
  w.add(3.0);
  CHECK(w.variance() == 0);
  CHECK(w.min() == 3.0);
  CHECK(w.max() == 3.0);
  w.add(-1.0);
  w.add(2.0);
  CHECK(w.min() == -1.0);
  CHECK(w.max() == 3.0);
  CHECK(w.mean() == Approx(4.0 / 3.0));
  CHECK(w.variance() == Approx(13.0 / 3.0));
}

TEST_CASE("the report's recursion is Table 4.9's, and not the exact variance", "[montecarlo]") {
  // By hand from the printed formulas, samples 1, 2, 3, 4:
  // eta 1, 1.5, 2, 2.5; sigma^2 0, (0 + 0.25)/1, (0.25 + 1)/2, (2 x 0.625 + 2.25)/3.
  mc::ReportRecursion r;
  mc::Streaming w;
  const double expected[] = {0.0, 0.25, 0.625, 3.5 / 3.0};
  const double exact[] = {0.0, 0.5, 1.0, 5.0 / 3.0};
  for (int k = 1; k <= 4; ++k) {
    r.add(k);
    w.add(k);
    INFO("k = " << k);
    CHECK(r.mean() == Approx((k + 1) / 2.0));
    CHECK(r.variance() == Approx(expected[k - 1]));
    CHECK(w.variance() == Approx(exact[k - 1]));
  }
  CHECK(r.count() == 4);
}

TEST_CASE("the report's recursion is the prefix-mean sum it writes down, on stored samples", "[montecarlo]") {
  // (k-1) sigma_k^2 = sum over j = 2..k of (eta_j - s_j)^2, eta_j the mean of the first j samples.
  const auto s = normal_samples(2000, 10.0, 2.0, 11);
  mc::ReportRecursion r;
  long double sum = 0;
  for (std::size_t k = 1; k <= s.size(); ++k) {
    r.add(s[k - 1]);
    const auto eta = two_pass(s, k).mean;
    if (k >= 2) sum += (eta - s[k - 1]) * (eta - s[k - 1]);
    if (k % 250 != 0) continue;
    INFO("k = " << k);
    CHECK(relative(r.mean(), eta) < 1e-12);
    CHECK(relative(r.variance(), sum / static_cast<long double>(k - 1)) < 1e-10);
  }
}

TEST_CASE("the report's variance is low by (H_n - 1)/(n - 1) in expectation", "[montecarlo]") {
  // 20,000 campaigns of 10 runs of unit variance: the exact estimator averages 1, the report's
  // 1 - (H_10 - 1)/9 = 0.7857. One campaign's sample variance has a spread of sqrt(2/9) = 0.47, so
  // the averages have a standard error of 0.0033: the bounds are 4.5 of them.
  constexpr std::size_t kRuns = 10, kCampaigns = 20000;
  double harmonic = 0;
  for (std::size_t k = 1; k <= kRuns; ++k) harmonic += 1.0 / static_cast<double>(k);
  const double expected = 1 - (harmonic - 1) / (kRuns - 1);
  const auto s = normal_samples(kRuns * kCampaigns, 0.0, 1.0, 1975);
  double report = 0, exact = 0;
  for (std::size_t c = 0; c < kCampaigns; ++c) {
    mc::ReportRecursion r;
    mc::Streaming w;
    for (std::size_t k = 0; k < kRuns; ++k) {
      r.add(s[c * kRuns + k]);
      w.add(s[c * kRuns + k]);
    }
    report += r.variance() / kCampaigns;
    exact += w.variance() / kCampaigns;
  }
  CHECK(std::fabs(exact - 1.0) < 0.015);
  CHECK(std::fabs(report - expected) < 0.015);
  CHECK(report < exact - 0.15);
}

TEST_CASE("parts merged in a fixed order give the whole, the same bits every time", "[montecarlo]") {
  const auto s = normal_samples(5000, 1e6, 3.0, 3);
  mc::Streaming whole;
  for (double x : s) whole.add(x);
  const auto merged = [&](std::size_t part) {
    mc::Streaming all;
    for (std::size_t first = 0; first < s.size(); first += part) {
      mc::Streaming p;
      for (std::size_t i = first; i < std::min(s.size(), first + part); ++i) p.add(s[i]);
      all.merge(p);
    }
    return all;
  };
  for (const std::size_t part : {1u, 7u, 64u, 1000u, 5000u}) {
    const auto m = merged(part);
    INFO("parts of " << part);
    CHECK(m.count() == whole.count());
    CHECK(relative(m.mean(), whole.mean()) < 1e-14);
    CHECK(relative(m.variance(), whole.variance()) < 1e-9);
    CHECK(m.min() == whole.min());
    CHECK(m.max() == whole.max());
    const auto again = merged(part);
    CHECK(again.mean() == m.mean());
    CHECK(again.variance() == m.variance());
  }
  mc::Streaming empty, one;
  one.add(2.0);
  empty.merge(one);
  CHECK(empty.count() == 1);
  CHECK(empty.mean() == 2.0);
  one.merge(mc::Streaming{});
  CHECK(one.count() == 1);
}

TEST_CASE("the stored state restores the estimator bit for bit", "[montecarlo]") {
  mc::Streaming w;
  for (double x : normal_samples(100, 5.0, 1.0, 5)) w.add(x);
  const auto back = mc::Streaming::from(w.state());
  CHECK(back.count() == w.count());
  CHECK(back.mean() == w.mean());
  CHECK(back.variance() == w.variance());
  CHECK(back.sum_of_squared_deviations() == w.sum_of_squared_deviations());
  CHECK(back.min() == w.min());
  CHECK(back.max() == w.max());
}
