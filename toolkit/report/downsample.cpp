#include "report/downsample.hpp"

#include <cstdint>

namespace sharp::report {
namespace {

// Appends samples [begin, end) of one unbroken run, keeping per column its extremes.
void thin_run(std::span<const double> time, std::span<const std::optional<double>> values, std::size_t begin,
              std::size_t end, std::size_t columns, Polyline& out) {
  const std::uint64_t n = values.size();
  const bool whole = n <= 2 * std::uint64_t(columns);
  const auto column = [&](std::size_t i) {
    return whole ? std::uint64_t(i) : std::uint64_t(i) * columns / n;
  };
  std::size_t i = begin;
  while (i < end) {
    const auto c = column(i);
    std::size_t lowest = i, highest = i;
    for (; i < end && column(i) == c; ++i) {
      if (*values[i] < *values[lowest]) lowest = i;
      if (*values[i] > *values[highest]) highest = i;
    }
    const std::size_t first = std::min(lowest, highest), second = std::max(lowest, highest);
    out.push_back({time[first], *values[first]});
    if (second != first) out.push_back({time[second], *values[second]});
  }
}

}  // namespace

std::vector<Polyline> downsample(std::span<const double> time, std::span<const std::optional<double>> values,
                                 std::size_t columns) {
  std::vector<Polyline> lines;
  if (columns == 0) return lines;
  std::size_t i = 0;
  while (i < values.size()) {
    if (!values[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < values.size() && values[end]) ++end;
    thin_run(time, values, i, end, columns, lines.emplace_back());
    i = end;
  }
  return lines;
}

}  // namespace sharp::report
