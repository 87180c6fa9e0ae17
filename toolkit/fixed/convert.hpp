#pragma once
// SCALN and USCAL of the report's Fig. 2.1: physical values (double) to scaled words and back.
// SCALN rounds to the nearest count (halves away from zero) and refuses, with a sharp::Error, a NaN,
// an infinity or a value beyond the 18-bit word. These are the executive's conversions, not 1819A
// code: they are neither counted nor traced.

#include <cstdint>
#include <string_view>

#include "fixed/scaled.hpp"
#include "word/word.hpp"

namespace sharp::fixed {

namespace detail {
struct ScaleText {
  std::intmax_t num;
  std::intmax_t den;
  std::string_view unit;
  std::string_view name;  // the variable converted, for the message; may be empty
};
word::Word scale_to_word(double physical, const ScaleText& scale);
double word_to_physical(word::Word w, std::intmax_t num, std::intmax_t den);
}  // namespace detail

template <class T>
  requires is_scaled<T>::value
T scaln(double physical, std::string_view name = {}) {
  using S = typename T::scale;
  return T::from_word(detail::scale_to_word(physical, {S::num, S::den, T::unit::symbol, name}));
}

template <scaled_operand X>
double uscal(const X& x) {
  using S = typename value_t<X>::scale;
  return detail::word_to_physical(read(x).word(), S::num, S::den);
}

}  // namespace sharp::fixed
