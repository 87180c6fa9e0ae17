#include "report/numbers.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>

#include <fmt/format.h>

namespace sharp::report {
namespace {

// Exponents whose numbers are written out positionally.
constexpr int smallest_positional = -4;
constexpr int largest_positional = 6;

// "-0.000" reads as a sign with nothing to carry it.
std::string without_negative_zero(std::string s) {
  if (!s.empty() && s.front() == '-' &&
      std::all_of(s.begin() + 1, s.end(), [](char c) { return c == '0' || c == '.'; }))
    s.erase(0, 1);
  return s;
}

}  // namespace

std::string fixed(double x, int decimals) {
  return without_negative_zero(fmt::format("{:.{}f}", x, decimals));
}

std::string significant(double x, int digits) {
  if (x == 0) return "0";
  // The exponent after rounding to `digits` (9.9996 has the exponent of 10.00).
  const std::string scientific = fmt::format("{:.{}e}", x, digits - 1);
  const int exponent = std::atoi(scientific.c_str() + scientific.find('e') + 1);
  if (exponent < smallest_positional || exponent > largest_positional) return scientific;
  std::string s = fixed(x, std::max(0, digits - 1 - exponent));
  if (s.find('.') != std::string::npos) s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

void append_exact(std::string& out, double x) {
  if (x == 0)
    out += '0';  // also -0
  else
    fmt::format_to(std::back_inserter(out), "{}", x);
}

std::string exact(double x) {
  std::string out;
  append_exact(out, x);
  return out;
}

std::string percent(double part, double whole) {
  return whole == 0 ? "-" : fixed(100.0 * part / whole, 1) + "%";
}

}  // namespace sharp::report
