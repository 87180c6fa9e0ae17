#pragma once
// The one definition of the Sperry 1819A machine arithmetic (reconstructed as UNIVAC 1219-compatible,
// see docs/arithmetic.md). The scaled NEWFI types and the emulator both compute through these
// functions, so the two cannot disagree by construction.
//
// Numbers are 18-bit ones' complement words; the accumulator A = AU:AL is a 36-bit ones' complement
// value. Addition is done as in a subtractive adder: a + b is computed as a - ~b with end-around
// borrow, which yields -0 only for (-0) + (-0) and (-0) - (+0).

#include <cstdint>
#include <optional>

namespace sharp::word {

inline constexpr int kWordBits = 18;
inline constexpr std::uint32_t kWordMask = (1u << kWordBits) - 1;  // 777777 octal
inline constexpr std::uint32_t kWordSign = 1u << (kWordBits - 1);  // 400000 octal
inline constexpr std::int32_t kWordMax = (1 << (kWordBits - 1)) - 1;  // 131071

inline constexpr int kAccBits = 36;
inline constexpr std::uint64_t kAccMask = (std::uint64_t{1} << kAccBits) - 1;
inline constexpr std::uint64_t kAccSign = std::uint64_t{1} << (kAccBits - 1);
inline constexpr std::int64_t kAccMax = (std::int64_t{1} << (kAccBits - 1)) - 1;

inline constexpr int kConstantBits = 12;  // the y field of a K-form instruction

// An 18-bit ones' complement machine word. Holds any raw pattern, including -0 (777777).
class Word {
 public:
  constexpr Word() = default;

  // The raw pattern; bits above 17 are discarded.
  static constexpr Word from_bits(std::uint32_t raw) { return Word(raw & kWordMask); }
  // A host integer in range [-(2^17-1), 2^17-1]; 0 becomes +0. Out of range gives nullopt.
  static constexpr std::optional<Word> from_int(std::int64_t v) {
    if (v > kWordMax || v < -kWordMax) return std::nullopt;
    return v >= 0 ? Word(static_cast<std::uint32_t>(v))
                  : Word(~static_cast<std::uint32_t>(-v) & kWordMask);
  }
  static constexpr Word plus_zero() { return Word(0); }
  static constexpr Word minus_zero() { return Word(kWordMask); }

  constexpr std::uint32_t bits() const { return bits_; }
  // The value as a host integer; -0 reads as 0.
  constexpr std::int32_t value() const {
    return negative() ? -static_cast<std::int32_t>(~bits_ & kWordMask)
                      : static_cast<std::int32_t>(bits_);
  }
  constexpr bool negative() const { return (bits_ & kWordSign) != 0; }  // sign bit, set for -0 too
  constexpr bool is_zero() const { return bits_ == 0 || bits_ == kWordMask; }
  constexpr bool is_minus_zero() const { return bits_ == kWordMask; }
  constexpr std::uint32_t magnitude() const { return negative() ? ~bits_ & kWordMask : bits_; }

  friend constexpr bool operator==(Word, Word) = default;  // bit identity: +0 != -0

 private:
  constexpr explicit Word(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

// The 36-bit accumulator A = AU:AL.
class Accumulator {
 public:
  constexpr Accumulator() = default;
  constexpr Accumulator(Word au, Word al)
      : bits_((std::uint64_t{au.bits()} << kWordBits) | al.bits()) {}

  static constexpr Accumulator from_bits(std::uint64_t raw) { return Accumulator(raw & kAccMask); }
  static constexpr std::optional<Accumulator> from_int(std::int64_t v) {
    if (v > kAccMax || v < -kAccMax) return std::nullopt;
    return v >= 0 ? Accumulator(static_cast<std::uint64_t>(v))
                  : Accumulator(~static_cast<std::uint64_t>(-v) & kAccMask);
  }
  // Sign-extends a word into the whole accumulator (AU filled with AL's sign).
  static constexpr Accumulator extend(Word al) {
    return Accumulator(al.negative() ? Word::minus_zero() : Word::plus_zero(), al);
  }

  constexpr std::uint64_t bits() const { return bits_; }
  constexpr std::int64_t value() const {
    return negative() ? -static_cast<std::int64_t>(~bits_ & kAccMask)
                      : static_cast<std::int64_t>(bits_);
  }
  constexpr bool negative() const { return (bits_ & kAccSign) != 0; }
  constexpr bool is_zero() const { return bits_ == 0 || bits_ == kAccMask; }
  constexpr std::uint64_t magnitude() const { return negative() ? ~bits_ & kAccMask : bits_; }
  constexpr Word au() const { return Word::from_bits(static_cast<std::uint32_t>(bits_ >> kWordBits)); }
  constexpr Word al() const { return Word::from_bits(static_cast<std::uint32_t>(bits_)); }

  friend constexpr bool operator==(Accumulator, Accumulator) = default;

 private:
  constexpr explicit Accumulator(std::uint64_t bits) : bits_(bits) {}
  std::uint64_t bits_ = 0;
};

// A machine result and whether the true result left the register's range.
template <class T>
struct Result {
  T value;
  bool overflow = false;
};

namespace detail {
// a - b in ones' complement of width `mask`, with end-around borrow (the subtractive adder).
constexpr std::uint64_t subtract_bits(std::uint64_t a, std::uint64_t b, std::uint64_t mask) {
  return a >= b ? a - b : (a - b - 1) & mask;
}
}  // namespace detail

constexpr Result<Word> subtract(Word a, Word b) {
  const auto bits = detail::subtract_bits(a.bits(), b.bits(), kWordMask);
  const std::int64_t exact = std::int64_t{a.value()} - b.value();
  return {Word::from_bits(static_cast<std::uint32_t>(bits)), exact > kWordMax || exact < -kWordMax};
}

constexpr Result<Word> add(Word a, Word b) {
  const auto bits = detail::subtract_bits(a.bits(), ~b.bits() & kWordMask, kWordMask);
  const std::int64_t exact = std::int64_t{a.value()} + b.value();
  return {Word::from_bits(static_cast<std::uint32_t>(bits)), exact > kWordMax || exact < -kWordMax};
}

constexpr Result<Accumulator> subtract(Accumulator a, Accumulator b) {
  const auto bits = detail::subtract_bits(a.bits(), b.bits(), kAccMask);
  // 36-bit magnitudes fit easily in the host's 64 bits.
  const std::int64_t exact = a.value() - b.value();
  return {Accumulator::from_bits(bits), exact > kAccMax || exact < -kAccMax};
}

constexpr Result<Accumulator> add(Accumulator a, Accumulator b) {
  const auto bits = detail::subtract_bits(a.bits(), ~b.bits() & kAccMask, kAccMask);
  const std::int64_t exact = a.value() + b.value();
  return {Accumulator::from_bits(bits), exact > kAccMax || exact < -kAccMax};
}

// Negation as the machine's CPAL/CPAU: the bitwise complement, except that +0 stays +0
// (a subtractive adder computes it as 0 - x, which never yields -0).
constexpr Word complement(Word a) { return a.bits() == 0 ? a : Word::from_bits(~a.bits()); }
constexpr Accumulator complement(Accumulator a) {
  return a.bits() == 0 ? a : Accumulator::from_bits(~a.bits());
}

// The 12-bit y field of a K-form instruction, sign-extended from bit 11 to 18 bits.
constexpr Word sign_extend_constant(std::uint32_t y12) {
  const std::uint32_t y = y12 & ((1u << kConstantBits) - 1);
  return Word::from_bits((y & (1u << (kConstantBits - 1))) ? y | (kWordMask & ~0xFFFu) : y);
}
// The y field that encodes `v` as a K-form constant, if it is representable in 12 bits.
constexpr std::optional<std::uint32_t> constant_field(std::int64_t v) {
  constexpr std::int64_t kMax = (1 << (kConstantBits - 1)) - 1;  // 2047
  if (v > kMax || v < -kMax) return std::nullopt;
  return Word::from_int(v)->bits() & 0xFFFu;
}

// MULAL: 18 x 18 -> 36-bit integer product, right-justified in AU:AL. The magnitudes are multiplied
// and the product complemented when the operand signs differ (so a zero product can be -0). The
// product of two 17-bit magnitudes always fits: multiply never overflows.
constexpr Accumulator multiply(Word a, Word b) {
  const std::uint64_t product = std::uint64_t{a.magnitude()} * b.magnitude();
  const auto positive = Accumulator::from_bits(product);
  return a.negative() != b.negative() ? Accumulator::from_bits(~product) : positive;
}

enum class DivideStatus : std::uint8_t { ok, overflow, divide_by_zero };

struct Quotient {
  Accumulator a;  // AU = remainder (sign of the dividend), AL = quotient
  DivideStatus status = DivideStatus::ok;
  constexpr Word quotient() const { return a.al(); }
  constexpr Word remainder() const { return a.au(); }
};

// DIVA: the 36-bit A divided by the 18-bit Y, on magnitudes; quotient truncated toward zero, negative
// (complemented, so possibly -0) when the signs differ; remainder with the dividend's sign.
// A quotient beyond 17 bits is an overflow: AL then keeps the quotient's low 17 magnitude bits (the
// bits a restoring divider leaves), and AU the remainder. Division by +-0 leaves A unchanged.
constexpr Quotient divide(Accumulator dividend, Word divisor) {
  if (divisor.is_zero()) return {dividend, DivideStatus::divide_by_zero};
  const std::uint64_t n = dividend.magnitude();
  const std::uint64_t d = divisor.magnitude();
  // Most dividends fit 32 bits; a 32-bit host divide is several times cheaper than a 64-bit one.
  const bool narrow = n <= 0xFFFF'FFFFu;
  const std::uint64_t q = narrow ? std::uint32_t(n) / std::uint32_t(d) : n / d;
  const std::uint64_t r = n - q * d;
  const bool q_negative = dividend.negative() != divisor.negative();
  const auto q_mag = static_cast<std::uint32_t>(q & kWordMax);
  const auto r_mag = static_cast<std::uint32_t>(r);
  const Word qw = q_negative ? Word::from_bits(~q_mag) : Word::from_bits(q_mag);
  const Word rw = dividend.negative() ? Word::from_bits(~r_mag) : Word::from_bits(r_mag);
  return {Accumulator(rw, qw), q > static_cast<std::uint64_t>(kWordMax) ? DivideStatus::overflow
                                                                       : DivideStatus::ok};
}

// Arithmetic right shift with sign fill. On a ones' complement negative number this truncates toward
// zero (-1 >> 1 = -0), unlike two's complement. Counts of a word's width or more leave only sign.
constexpr Word shift_right(Word a, unsigned count) {
  if (count >= kWordBits) return a.negative() ? Word::minus_zero() : Word::plus_zero();
  const std::uint32_t fill = a.negative() ? kWordMask & ~(kWordMask >> count) : 0;
  return Word::from_bits((a.bits() >> count) | fill);
}
constexpr Accumulator shift_right(Accumulator a, unsigned count) {
  if (count >= kAccBits) return a.negative() ? Accumulator::from_bits(kAccMask) : Accumulator{};
  const std::uint64_t fill = a.negative() ? kAccMask & ~(kAccMask >> count) : 0;
  return Accumulator::from_bits((a.bits() >> count) | fill);
}

// Circular left shift. In ones' complement this doubles the value per place while it stays in range,
// because the bit rotated out of the sign is exactly the end-around carry.
constexpr Word rotate_left(Word a, unsigned count) {
  const unsigned k = count % kWordBits;
  if (k == 0) return a;
  return Word::from_bits((a.bits() << k) | (a.bits() >> (kWordBits - k)));
}
constexpr Accumulator rotate_left(Accumulator a, unsigned count) {
  const unsigned k = count % kAccBits;
  if (k == 0) return a;
  return Accumulator::from_bits((a.bits() << k) | (a.bits() >> (kAccBits - k)));
}

// Logical operations on raw patterns (SLSET, SLCL, SLCP).
constexpr Word bit_or(Word a, Word b) { return Word::from_bits(a.bits() | b.bits()); }
constexpr Word bit_and(Word a, Word b) { return Word::from_bits(a.bits() & b.bits()); }
constexpr Word bit_xor(Word a, Word b) { return Word::from_bits(a.bits() ^ b.bits()); }

// RND: round A into AL, i.e. AU plus the most significant bit of AL's magnitude part (bit 17 of AL
// is the first fraction bit when A is read as AU.AL). For negative A the fraction bits are
// complemented, so the round-up bit is the complement of AL17.
constexpr Result<Word> round_to_upper(Accumulator a) {
  const Word au = a.au();
  const bool half = (a.al().bits() & kWordSign) != 0;
  if (!a.negative()) return half ? add(au, Word::from_bits(1)) : Result<Word>{au};
  return half ? Result<Word>{au} : subtract(au, Word::from_bits(1));
}

}  // namespace sharp::word
