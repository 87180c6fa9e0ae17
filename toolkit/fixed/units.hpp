#pragma once
// Physical units of NEWFI quantities. A unit is a type with a printable symbol; the base units are
// the "dimension before scaling" of the report's Appendix B. Products and quotients of units are
// types too, simplified just enough that the usual scaled-integer manipulations (a gain times a
// value, a rate times a time, a value over its own unit) come out as the unit one expects.

#include <array>
#include <concepts>
#include <cstddef>
#include <string_view>

namespace sharp::fixed::unit {

template <class U>
concept Unit = requires {
  { U::symbol } -> std::convertible_to<std::string_view>;
};

#define SHARP_FIXED_UNIT(name, text) \
  struct name {                      \
    static constexpr std::string_view symbol = text; \
  }

SHARP_FIXED_UNIT(one, "1");              // dimensionless: gains, ratios
SHARP_FIXED_UNIT(discrete, "discrete");  // flags and mode words
// A word whose physical meaning the sources do not give (most of the STL common directory of
// Appendix B-3 lists cells without scale factors): read as plain counts, scale 1, until a routine
// fixes it. A unit of its own, so such a cell cannot be mixed with a quantity by accident.
SHARP_FIXED_UNIT(counts, "counts");
SHARP_FIXED_UNIT(deg, "deg");
SHARP_FIXED_UNIT(rad, "rad");
SHARP_FIXED_UNIT(ft, "ft");
SHARP_FIXED_UNIT(s, "s");
SHARP_FIXED_UNIT(g, "g");
SHARP_FIXED_UNIT(deg_per_s, "deg/s");
SHARP_FIXED_UNIT(rad_per_s, "rad/s");
SHARP_FIXED_UNIT(ft_per_s, "ft/s");
SHARP_FIXED_UNIT(ft_per_s2, "ft/s^2");
SHARP_FIXED_UNIT(kt, "kt");

#undef SHARP_FIXED_UNIT

namespace detail {
inline constexpr std::string_view kTimes = "*";
inline constexpr std::string_view kOver = "/";
inline constexpr std::string_view kOpen = "(";
inline constexpr std::string_view kClose = ")";

// The concatenation of string constants, with static storage.
template <const std::string_view&... Parts>
struct Join {
  static constexpr auto storage = [] {
    std::array<char, (Parts.size() + ... + 0) + 1> text{};
    std::size_t i = 0;
    for (std::string_view part : {Parts...})
      for (char c : part) text[i++] = c;
    return text;
  }();
  static constexpr std::string_view value{storage.data(), storage.size() - 1};
};
}  // namespace detail

template <Unit A, Unit B>
struct product {
  static constexpr std::string_view symbol =
      detail::Join<detail::kOpen, A::symbol, detail::kTimes, B::symbol, detail::kClose>::value;
};
template <Unit A, Unit B>
struct quotient {
  static constexpr std::string_view symbol =
      detail::Join<detail::kOpen, A::symbol, detail::kOver, B::symbol, detail::kClose>::value;
};

namespace detail {
template <class A, class B> struct Multiply { using type = product<A, B>; };
template <class A> struct Multiply<A, one> { using type = A; };
template <class B> struct Multiply<one, B> { using type = B; };
template <> struct Multiply<one, one> { using type = one; };
template <class A, class B> struct Multiply<quotient<A, B>, B> { using type = A; };
template <class A, class B> struct Multiply<B, quotient<A, B>> { using type = A; };

template <class A, class B> struct Divide { using type = quotient<A, B>; };
template <class A> struct Divide<A, one> { using type = A; };
template <class A> struct Divide<A, A> { using type = one; };
template <> struct Divide<one, one> { using type = one; };
template <class A, class B> struct Divide<product<A, B>, B> { using type = A; };
}  // namespace detail

template <Unit A, Unit B> using multiply = typename detail::Multiply<A, B>::type;
template <Unit A, Unit B> using divide = typename detail::Divide<A, B>::type;

}  // namespace sharp::fixed::unit
