#include "report/markup.hpp"

#include <algorithm>
#include <cmath>

#include "report/numbers.hpp"

namespace sharp::report {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string px(double x) { return fixed(x, 1); }

std::string Ticks::label(double x) const { return fixed(x, decimals); }

Ticks nice_ticks(double lo, double hi, int target_count) {
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) {
    const double half = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= half;
    hi += half;
  }
  const double raw = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normal = raw / magnitude;
  const double mantissa = normal < 1.5 ? 1 : normal < 3 ? 2 : normal < 7 ? 5 : 10;
  Ticks t;
  t.step = mantissa * magnitude;
  // Ticks as integer multiples of the step, so no error accumulates along the axis.
  const auto first = static_cast<long long>(std::floor(lo / t.step + 1e-9));
  const auto last = static_cast<long long>(std::ceil(hi / t.step - 1e-9));
  for (long long k = first; k <= last; ++k) t.values.push_back(double(k) * t.step);
  t.lo = t.values.front();
  t.hi = t.values.back();
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

}  // namespace sharp::report
