#pragma once
// exp, log and sqrt from IEEE-754 basic operations and bit manipulation only, usable at compile time.
// The ziggurat tables are built from them by the compiler and its run-time tests use them, so the
// normal draws do not depend on any platform's libm (whose last bits may differ between systems).
// Accuracy: a few ulp (tested against the C library); the domain is that of normal doubles.

#include <array>
#include <bit>
#include <cstdint>

namespace sharp::random {

namespace detail {
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 to 32 bits: k * kLn2Hi is exact
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kSqrt2 = 1.41421356237309504880;
inline constexpr std::uint64_t kExponentMask = 0x7ff0000000000000ull;
inline constexpr int kExponentBias = 1023;

template <int N, int Step>
constexpr std::array<double, N> reciprocals(int first) {
  std::array<double, N> r{};
  for (int i = 0; i < N; ++i) r[static_cast<std::size_t>(i)] = 1.0 / (first + Step * i);
  return r;
}
inline constexpr auto kOddReciprocals = reciprocals<12, 2>(1);  // 1, 1/3, ..., 1/23

constexpr std::array<double, 14> inverse_factorials() {
  std::array<double, 14> r{};
  double f = 1;
  for (int n = 0; n < 14; ++n) {
    if (n > 0) f *= n;
    r[static_cast<std::size_t>(n)] = 1.0 / f;
  }
  return r;
}
inline constexpr auto kInverseFactorials = inverse_factorials();  // 1/0! .. 1/13!
}  // namespace detail

// ln x for a positive normal double.
constexpr double portable_log(double x) {
  using namespace detail;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  int e = static_cast<int>((bits & kExponentMask) >> 52) - kExponentBias;
  double m = std::bit_cast<double>((bits & ~kExponentMask) |
                                   (std::uint64_t{kExponentBias} << 52));  // [1, 2)
  if (m > kSqrt2) {
    m *= 0.5;
    ++e;
  }
  // ln m = 2 atanh(s), s = (m-1)/(m+1), |s| <= 0.1716: the odd series to s^23 is below 1e-18.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double series = kOddReciprocals[11];
  for (int i = 10; i >= 0; --i) series = series * s2 + kOddReciprocals[static_cast<std::size_t>(i)];
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + 2.0 * s * series);
}

// e^x for |x| <= 700.
constexpr double portable_exp(double x) {
  using namespace detail;
  const double k = static_cast<double>(
      static_cast<std::int64_t>(x * (1.0 / 0.69314718055994530942) + (x < 0 ? -0.5 : 0.5)));
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;  // |r| <= ln2 / 2
  double series = kInverseFactorials[13];  // Taylor to r^13: the tail is below 4e-18
  for (int n = 12; n >= 0; --n) series = series * r + kInverseFactorials[static_cast<std::size_t>(n)];
  const auto scale =
      std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + kExponentBias)
                            << 52);
  return series * scale;
}

// sqrt by Newton's iteration, for compile-time tables (at run time std::sqrt is exact IEEE).
constexpr double portable_sqrt(double x) {
  if (x <= 0) return 0;
  double y = x > 1 ? x : 1.0;
  for (;;) {
    const double next = 0.5 * (y + x / y);
    if (next >= y) return y;  // decreasing from above until it stops
    y = next;
  }
}

}  // namespace sharp::random
