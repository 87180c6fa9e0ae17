// Thinning long time histories for plots keeps every extreme.
#include "report/downsample.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using sharp::report::downsample;
using sharp::report::Point;
using sharp::report::Polyline;

namespace {

struct Run {
  std::vector<double> time;
  std::vector<std::optional<double>> values;
};

// A slow sine with a little deterministic noise, a one-sample spike up and a one-sample dip.
Run long_run(std::size_t n) {
  Run r;
  for (std::size_t i = 0; i < n; ++i) {
    r.time.push_back(double(i) * 0.05);
    r.values.push_back(std::sin(double(i) * 1e-4) + 0.01 * double((i * 7919) % 13) / 13.0);
  }
  r.values[31337] = 5.0;
  r.values[77777] = -4.0;
  return r;
}

bool contains(const std::vector<Polyline>& lines, Point p) {
  return std::any_of(lines.begin(), lines.end(), [&](const Polyline& l) {
    return std::any_of(l.begin(), l.end(), [&](const Point& q) { return q.t == p.t && q.v == p.v; });
  });
}

}  // namespace

TEST_CASE("a short series is kept whole") {
  Run r;
  for (int i = 0; i < 100; ++i) {
    r.time.push_back(i);
    r.values.push_back(i * i);
  }
  const auto lines = downsample(r.time, r.values, 50);
  REQUIRE(lines.size() == 1);
  REQUIRE(lines[0].size() == 100);
  CHECK(lines[0][42].t == 42);
  CHECK(lines[0][42].v == 42 * 42);
}

TEST_CASE("a long series keeps at most two samples per column, including every extreme") {
  const auto r = long_run(100000);
  const auto lines = downsample(r.time, r.values, 680);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].size() <= 2 * 680);
  CHECK(lines[0].size() >= 680);
  CHECK(contains(lines, {r.time[31337], 5.0}));
  CHECK(contains(lines, {r.time[77777], -4.0}));
  // Per column the lowest and highest sample survive: so does the extreme of every stretch of
  // samples that fills a column.
  const std::size_t column = 7;
  // Sample i is in column i * 680 / 100000.
  const std::size_t first = (column * 100000 + 679) / 680, end = ((column + 1) * 100000 + 679) / 680;
  const auto highest = std::max_element(r.values.begin() + long(first), r.values.begin() + long(end));
  CHECK(contains(lines, {r.time[std::size_t(highest - r.values.begin())], **highest}));
  CHECK(std::is_sorted(lines[0].begin(), lines[0].end(),
                       [](const Point& a, const Point& b) { return a.t < b.t; }));
}

TEST_CASE("a missing value breaks the line") {
  auto r = long_run(100000);
  r.values[50000] = std::nullopt;
  r.values[50001] = std::nullopt;
  r.values[99999] = std::nullopt;
  const auto lines = downsample(r.time, r.values, 680);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].back().t < r.time[50000]);
  CHECK(lines[1].front().t > r.time[50001]);
  CHECK(lines[1].back().t < r.time[99999]);
  CHECK(contains(lines, {r.time[77777], -4.0}));
}

TEST_CASE("a series without values draws nothing") {
  const std::vector<double> time{0, 1, 2};
  const std::vector<std::optional<double>> none(3);
  CHECK(downsample(time, none, 680).empty());
  CHECK(downsample({}, {}, 680).empty());
}

TEST_CASE("thinning is deterministic") {
  const auto r = long_run(100000);
  const auto a = downsample(r.time, r.values, 680), b = downsample(r.time, r.values, 680);
  REQUIRE(a.size() == b.size());
  CHECK(std::equal(a[0].begin(), a[0].end(), b[0].begin(), b[0].end(),
                   [](const Point& p, const Point& q) { return p.t == q.t && p.v == q.v; }));
}
