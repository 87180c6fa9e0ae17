#include "fixed/convert.hpp"

#include <cmath>

#include <fmt/format.h>

#include "support/error.hpp"

namespace sharp::fixed::detail {

namespace {

std::string subject(const ScaleText& s, double physical) {
  const std::string scale = s.den == 1 ? fmt::format("{}", s.num) : fmt::format("{}/{}", s.num, s.den);
  return fmt::format("SCALN{}{}: {} {} at {} counts per {}", s.name.empty() ? "" : " ", s.name, physical, s.unit,
                     scale, s.unit);
}

}  // namespace

word::Word scale_to_word(double physical, const ScaleText& s) {
  if (std::isnan(physical)) throw Error(subject(s, physical) + ": not a number");
  if (std::isinf(physical)) throw Error(subject(s, physical) + ": not a finite value");
  const double counts = std::round(physical * static_cast<double>(s.num) / static_cast<double>(s.den));
  if (!(std::fabs(counts) <= static_cast<double>(word::kWordMax)))
    throw Error(fmt::format("{}: {} counts is outside the 18-bit word (at most {} in magnitude)",
                            subject(s, physical), counts, word::kWordMax));
  return *word::Word::from_int(static_cast<std::int64_t>(counts));
}

double word_to_physical(word::Word w, std::intmax_t num, std::intmax_t den) {
  return static_cast<double>(w.value()) * static_cast<double>(den) / static_cast<double>(num);
}

}  // namespace sharp::fixed::detail
