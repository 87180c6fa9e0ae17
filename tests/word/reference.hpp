#pragma once
// An exact model of the documented 1819A arithmetic (docs/arithmetic.md), written from values with
// Boost.Multiprecision and independent of word.hpp's bit manipulation. A register is modelled as its
// pattern's value in ones' complement: the value v of pattern p is p below 2^(n-1) and -(M - p)
// above, with M = 2^n - 1, and arithmetic on values is arithmetic modulo M. The only extra state a
// value needs is whether a zero is the -0 pattern.

#include <cstdint>
#include <optional>

// GCC 12 with the sanitizers reports a false -Wmaybe-uninitialized inside cpp_int's limb storage.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/multiprecision/cpp_int.hpp>
#pragma GCC diagnostic pop

namespace sharp::word::reference {

using boost::multiprecision::cpp_int;

inline cpp_int pow2(unsigned k) { return cpp_int(1) << k; }

// A ones' complement register of `bits` bits, as a value.
struct Number {
  cpp_int value;
  bool minus_zero = false;  // only meaningful when value == 0
  bool sign() const { return value < 0 || (value == 0 && minus_zero); }
  cpp_int magnitude() const { return value < 0 ? cpp_int(-value) : value; }
};

class Format {
 public:
  explicit Format(unsigned bits) : bits_(bits), modulus_(pow2(bits) - 1), max_(pow2(bits - 1) - 1) {}

  const cpp_int& max() const { return max_; }
  bool in_range(const cpp_int& v) const { return v <= max_ && v >= -max_; }

  Number decode(const cpp_int& pattern) const {
    if (pattern <= max_) return {pattern, false};
    return {-(modulus_ - pattern), pattern == modulus_};
  }
  cpp_int encode(const Number& n) const {
    if (n.value > 0 || (n.value == 0 && !n.minus_zero)) return n.value;
    return modulus_ + n.value;
  }
  // The representable value congruent to `exact` modulo M (end-around carry).
  cpp_int wrap(const cpp_int& exact) const {
    cpp_int r = exact % modulus_;
    if (r < 0) r += modulus_;
    return r > max_ ? cpp_int(r - modulus_) : r;
  }

 private:
  unsigned bits_;
  cpp_int modulus_;
  cpp_int max_;
};

inline const Format& word_format() {
  static const Format f(18);
  return f;
}
inline const Format& acc_format() {
  static const Format f(36);
  return f;
}
inline const Format& constant_format() {
  static const Format f(12);
  return f;
}

struct Outcome {
  cpp_int pattern;
  bool overflow = false;
};

// The subtractive adder: the exact sum wrapped modulo M; a zero is -0 only for (-0) + (-0).
inline Outcome add(const Format& f, const cpp_int& a, const cpp_int& b) {
  const Number x = f.decode(a), y = f.decode(b);
  const cpp_int exact = x.value + y.value;
  const cpp_int v = f.wrap(exact);
  return {f.encode({v, v == 0 && x.minus_zero && y.minus_zero}), !f.in_range(exact)};
}

// Zero is -0 only for (-0) - (+0).
inline Outcome subtract(const Format& f, const cpp_int& a, const cpp_int& b) {
  const Number x = f.decode(a), y = f.decode(b);
  const cpp_int exact = x.value - y.value;
  const cpp_int v = f.wrap(exact);
  const bool y_plus_zero = y.value == 0 && !y.minus_zero;
  return {f.encode({v, v == 0 && x.minus_zero && y_plus_zero}), !f.in_range(exact)};
}

// Negation as 0 - x: never -0.
inline cpp_int complement(const Format& f, const cpp_int& a) {
  return f.encode({-f.decode(a).value, false});
}

// The exact product; a zero product carries the sign the operand signs give it.
inline cpp_int multiply(const cpp_int& a, const cpp_int& b) {
  const Number x = word_format().decode(a), y = word_format().decode(b);
  return acc_format().encode({x.value * y.value, x.sign() != y.sign()});
}

enum class DivideOutcome { ok, overflow, divide_by_zero };

struct Division {
  cpp_int a;  // the accumulator pattern after the divide
  DivideOutcome status;
};

// Magnitudes divided with truncation; quotient negative when the signs differ, remainder with the
// dividend's sign; an overflowing quotient keeps its low 17 magnitude bits; a zero divisor leaves A.
inline Division divide(const cpp_int& dividend, const cpp_int& divisor) {
  const Number n = acc_format().decode(dividend), d = word_format().decode(divisor);
  if (d.value == 0) return {dividend, DivideOutcome::divide_by_zero};
  const cpp_int q = n.magnitude() / d.magnitude();
  const cpp_int r = n.magnitude() % d.magnitude();
  const bool q_negative = n.sign() != d.sign();
  const cpp_int q_kept = q % pow2(17);
  const cpp_int qw = word_format().encode({q_negative ? cpp_int(-q_kept) : q_kept, q_negative});
  const cpp_int rw = word_format().encode({n.sign() ? cpp_int(-r) : r, n.sign()});
  return {rw * pow2(18) + qw, q > word_format().max() ? DivideOutcome::overflow : DivideOutcome::ok};
}

// Sign-fill right shift: the magnitude is truncated and the sign kept (so toward zero, -0 possible).
inline cpp_int shift_right(const Format& f, const cpp_int& a, unsigned count) {
  const Number x = f.decode(a);
  const cpp_int m = x.magnitude() / pow2(count);
  return f.encode({x.sign() ? cpp_int(-m) : m, x.sign()});
}

// A circular left shift multiplies the pattern by 2^count modulo M (the carry out of the sign is
// the end-around carry); the two zero patterns are fixed points.
inline cpp_int rotate_left(unsigned bits, const cpp_int& a, unsigned count) {
  const cpp_int modulus = pow2(bits) - 1;
  if (a == modulus) return a;
  return (a * pow2(count)) % modulus;
}

// RND: A / 2^18 rounded half away from zero into an 18-bit word; a negative A that rounds to zero
// leaves -0.
inline Outcome round_to_upper(const cpp_int& a) {
  const Number x = acc_format().decode(a);
  const cpp_int r = (x.magnitude() + pow2(17)) / pow2(18);
  const cpp_int exact = x.sign() ? cpp_int(-r) : r;
  const cpp_int v = word_format().wrap(exact);
  return {word_format().encode({v, v == 0 && x.sign()}), !word_format().in_range(exact)};
}

// The K-form constant: the 12-bit field read as a 12-bit ones' complement value, widened.
inline cpp_int sign_extend_constant(std::uint32_t y12) {
  return word_format().encode(constant_format().decode(cpp_int(y12 & 07777u)));
}

inline std::optional<std::uint32_t> constant_field(std::int64_t v) {
  if (!constant_format().in_range(cpp_int(v))) return std::nullopt;
  return static_cast<std::uint32_t>(constant_format().encode({cpp_int(v), false}));
}

inline std::optional<cpp_int> from_int(const Format& f, std::int64_t v) {
  if (!f.in_range(cpp_int(v))) return std::nullopt;
  return f.encode({cpp_int(v), false});
}

}  // namespace sharp::word::reference
