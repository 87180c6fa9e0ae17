#pragma once
// The one definition of the Sperry 1819A machine arithmetic (reconstructed as UNIVAC 1219-compatible,
// see docs/arithmetic.md). The scaled NEWFI types and the emulator both compute through these
// functions, so the two cannot disagree by construction.
//
// Numbers are 18-bit ones' complement words; the accumulator A = AU:AL is a 36-bit ones' complement
// value. Addition is done as in a subtractive adder: a + b is computed as a - ~b with end-around
// borrow, which yields -0 only for (-0) + (-0) and (-0) - (+0).
//
// A register holds its pattern sign-extended into the host integer (the pattern read as two's
// complement) rather than masked. That reading is in value order, a negative pattern one below its
// value, so the magnitude is s ^ (s >> 31), the sign s < 0, RSHA's sign fill the host's arithmetic
// shift, and a word widens to the accumulator for free; nothing branches on the data. A product
// travels to its divide as SignMagnitude. The code compiles close to int32 code for the same law
// (docs/arithmetic.md, "Host representation").

#include <compare>
#include <cstdint>
#include <optional>
#include <type_traits>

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

class Word;
class Accumulator;

namespace detail {
struct Raw;
// The low `Bits` of `raw` sign-extended; C++20 defines both shifts on every value.
template <int Bits, class Signed, class Unsigned>
constexpr Signed sign_extend(Unsigned raw) {
  constexpr int kSpare = static_cast<int>(sizeof(Signed)) * 8 - Bits;
  return static_cast<Signed>(raw << kSpare) >> kSpare;
}
}  // namespace detail

// An 18-bit ones' complement machine word. Holds any raw pattern, including -0 (777777).
class Word {
 public:
  constexpr Word() = default;

  // The raw pattern; bits above 17 are discarded.
  static constexpr Word from_bits(std::uint32_t raw) {
    return Word(detail::sign_extend<kWordBits, std::int32_t>(raw));
  }
  // A host integer in range [-(2^17-1), 2^17-1]; 0 becomes +0. Out of range gives nullopt.
  static constexpr std::optional<Word> from_int(std::int64_t v) {
    if (v > kWordMax || v < -kWordMax) return std::nullopt;
    return Word(static_cast<std::int32_t>(v < 0 ? v - 1 : v));
  }
  static constexpr Word plus_zero() { return Word(0); }
  static constexpr Word minus_zero() { return Word(-1); }

  constexpr std::uint32_t bits() const { return static_cast<std::uint32_t>(s_) & kWordMask; }
  // The pattern read as an 18-bit two's complement number, in [-2^17, 2^17).
  constexpr std::int32_t signed_bits() const { return s_; }
  // The value as a host integer; -0 reads as 0.
  constexpr std::int32_t value() const { return s_ - (s_ >> 31); }
  constexpr bool negative() const { return s_ < 0; }  // sign bit, set for -0 too
  constexpr bool is_zero() const { return s_ == 0 || s_ == -1; }
  constexpr bool is_minus_zero() const { return s_ == -1; }
  // The mask changes nothing but tells the host compiler the range (products then fit 32 bits).
  constexpr std::uint32_t magnitude() const { return static_cast<std::uint32_t>(s_ ^ (s_ >> 31)) & kWordMax; }

  friend constexpr bool operator==(Word, Word) = default;  // bit identity: +0 != -0

 private:
  friend struct detail::Raw;
  constexpr explicit Word(std::int32_t s) : s_(s) {}
  std::int32_t s_ = 0;
};

namespace detail {
// Builds registers from sign-extended patterns the operations below know to be in range.
struct Raw {
  static constexpr Word word(std::int32_t s) { return Word(s); }
  static constexpr Accumulator accumulator(std::int64_t s);
};
}  // namespace detail

// The 36-bit accumulator A = AU:AL.
class Accumulator {
 public:
  constexpr Accumulator() = default;
  constexpr Accumulator(Word au, Word al)
      : s_(std::int64_t{au.signed_bits()} * (std::int64_t{1} << kWordBits) + al.bits()) {}

  static constexpr Accumulator from_bits(std::uint64_t raw) {
    return Accumulator(detail::sign_extend<kAccBits, std::int64_t>(raw));
  }
  static constexpr std::optional<Accumulator> from_int(std::int64_t v) {
    if (v > kAccMax || v < -kAccMax) return std::nullopt;
    return Accumulator(v < 0 ? v - 1 : v);
  }
  // Sign-extends a word into the whole accumulator (AU filled with AL's sign).
  static constexpr Accumulator extend(Word al) { return Accumulator(std::int64_t{al.signed_bits()}); }

  constexpr std::uint64_t bits() const { return static_cast<std::uint64_t>(s_) & kAccMask; }
  // The pattern read as a 36-bit two's complement number, in [-2^35, 2^35).
  constexpr std::int64_t signed_bits() const { return s_; }
  constexpr std::int64_t value() const { return s_ - (s_ >> 63); }
  constexpr bool negative() const { return s_ < 0; }
  constexpr bool is_zero() const { return s_ == 0 || s_ == -1; }
  constexpr std::uint64_t magnitude() const { return static_cast<std::uint64_t>(s_ ^ (s_ >> 63)); }
  constexpr Word au() const { return detail::Raw::word(static_cast<std::int32_t>(s_ >> kWordBits)); }
  constexpr Word al() const { return Word::from_bits(static_cast<std::uint32_t>(s_)); }

  friend constexpr bool operator==(Accumulator, Accumulator) = default;

 private:
  friend struct detail::Raw;
  constexpr explicit Accumulator(std::int64_t s) : s_(s) {}
  std::int64_t s_ = 0;
};

constexpr Accumulator detail::Raw::accumulator(std::int64_t s) { return Accumulator(s); }

// A machine result and whether the true result left the register's range.
template <class T>
struct Result {
  T value;
  bool overflow = false;
};

namespace detail {
// a - b in ones' complement on sign-extended patterns, with end-around borrow (the subtractive
// adder): the patterns' unsigned order is the host's unsigned order of the sign-extended readings, and
// the wrap is a sign extension from the register's width.
template <int Bits, class Signed>
constexpr Signed subtract_patterns(Signed a, Signed b) {
  using Unsigned = std::make_unsigned_t<Signed>;
  Unsigned difference = 0;
  // The host's own borrow flag (one SBB after the SUB).
  const bool borrow = __builtin_sub_overflow(static_cast<Unsigned>(a), static_cast<Unsigned>(b), &difference);
  return sign_extend<Bits, Signed>(static_cast<Unsigned>(difference - Unsigned{borrow}));
}
}  // namespace detail

constexpr Result<Word> subtract(Word a, Word b) {
  const auto s = detail::subtract_patterns<kWordBits>(a.signed_bits(), b.signed_bits());
  const std::int64_t exact = std::int64_t{a.value()} - b.value();
  return {detail::Raw::word(s), exact > kWordMax || exact < -kWordMax};
}

constexpr Result<Word> add(Word a, Word b) {
  const auto s = detail::subtract_patterns<kWordBits>(a.signed_bits(), ~b.signed_bits());
  const std::int64_t exact = std::int64_t{a.value()} + b.value();
  return {detail::Raw::word(s), exact > kWordMax || exact < -kWordMax};
}

constexpr Result<Accumulator> subtract(Accumulator a, Accumulator b) {
  const auto s = detail::subtract_patterns<kAccBits>(a.signed_bits(), b.signed_bits());
  // 36-bit magnitudes fit easily in the host's 64 bits.
  const std::int64_t exact = a.value() - b.value();
  return {detail::Raw::accumulator(s), exact > kAccMax || exact < -kAccMax};
}

constexpr Result<Accumulator> add(Accumulator a, Accumulator b) {
  const auto s = detail::subtract_patterns<kAccBits>(a.signed_bits(), ~b.signed_bits());
  const std::int64_t exact = a.value() + b.value();
  return {detail::Raw::accumulator(s), exact > kAccMax || exact < -kAccMax};
}

// Negation as the machine's CPAL/CPAU: the bitwise complement, except that +0 stays +0
// (a subtractive adder computes it as 0 - x, which never yields -0).
constexpr Word complement(Word a) {
  return a.signed_bits() == 0 ? a : detail::Raw::word(~a.signed_bits());
}
constexpr Accumulator complement(Accumulator a) {
  return a.signed_bits() == 0 ? a : detail::Raw::accumulator(~a.signed_bits());
}

// The 12-bit y field of a K-form instruction, sign-extended from bit 11 to 18 bits.
constexpr Word sign_extend_constant(std::uint32_t y12) {
  return detail::Raw::word(detail::sign_extend<kConstantBits, std::int32_t>(y12));
}
// The y field that encodes `v` as a K-form constant, if it is representable in 12 bits.
constexpr std::optional<std::uint32_t> constant_field(std::int64_t v) {
  constexpr std::int64_t kMax = (1 << (kConstantBits - 1)) - 1;  // 2047
  if (v > kMax || v < -kMax) return std::nullopt;
  return Word::from_int(v)->bits() & 0xFFFu;
}

// A 36-bit value as MULAL forms it and DIVA takes it apart: a sign and a magnitude. Carried in this
// form from a multiply to the divide that narrows it, the product's magnitude reaches the divide as
// the host compiler computed it, with its range known, as in int32 code.
struct SignMagnitude {
  std::int64_t negative = 0;    // all ones when the sign is negative (also for -0), else zero
  std::uint64_t magnitude = 0;  // at most kAccMax

  static constexpr SignMagnitude of(Accumulator a) { return {a.signed_bits() >> 63, a.magnitude()}; }
  constexpr Accumulator accumulator() const {
    return detail::Raw::accumulator(static_cast<std::int64_t>(magnitude) ^ negative);
  }
  friend constexpr bool operator==(SignMagnitude, SignMagnitude) = default;
};

// MULAL: 18 x 18 -> 36-bit integer product, right-justified in AU:AL. The magnitudes are multiplied
// and the product complemented when the operand signs differ (so a zero product can be -0). The
// product of two 17-bit magnitudes always fits: multiply never overflows.
constexpr SignMagnitude product(Word a, Word b) {
  return {(a.signed_bits() ^ b.signed_bits()) >> 31, std::uint64_t{a.magnitude()} * b.magnitude()};
}
constexpr Accumulator multiply(Word a, Word b) { return product(a, b).accumulator(); }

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
constexpr Quotient divide(SignMagnitude dividend, Word divisor) {
  if (divisor.is_zero()) return {dividend.accumulator(), DivideStatus::divide_by_zero};
  const std::uint64_t n = dividend.magnitude;
  const std::uint64_t d = divisor.magnitude();
  // Most dividends fit 31 bits. A 32-bit host divide is several times cheaper than a 64-bit one, and
  // a signed 32-bit divide by a constant is the short multiplication of int32 code.
  const bool narrow = n <= 0x7FFF'FFFFu;
  const std::uint64_t q = __builtin_expect(narrow, true)
                              ? static_cast<std::uint32_t>(static_cast<std::int32_t>(n) / static_cast<std::int32_t>(d))
                              : n / d;
  const std::uint64_t r = n - q * d;
  // All ones or zero: XOR complements a magnitude into a negative pattern.
  const auto n_negative = static_cast<std::int32_t>(dividend.negative);
  const std::int32_t q_negative = n_negative ^ (divisor.signed_bits() >> 31);
  const Word qw = detail::Raw::word(static_cast<std::int32_t>(q & kWordMax) ^ q_negative);
  const Word rw = detail::Raw::word(static_cast<std::int32_t>(r) ^ n_negative);
  return {Accumulator(rw, qw), q > static_cast<std::uint64_t>(kWordMax) ? DivideStatus::overflow
                                                                       : DivideStatus::ok};
}
constexpr Quotient divide(Accumulator dividend, Word divisor) {
  return divide(SignMagnitude::of(dividend), divisor);
}

// Arithmetic right shift with sign fill. On a ones' complement negative number this truncates toward
// zero (-1 >> 1 = -0), unlike two's complement. Counts of a word's width or more leave only sign.
// On the sign-extended pattern that is the host's arithmetic shift.
constexpr Word shift_right(Word a, unsigned count) {
  return detail::Raw::word(a.signed_bits() >> (count < kWordBits ? count : kWordBits - 1));
}
constexpr Accumulator shift_right(Accumulator a, unsigned count) {
  return detail::Raw::accumulator(a.signed_bits() >> (count < kAccBits ? count : kAccBits - 1));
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

// The order of two words' values, -0 equal to +0: a host comparison (what NEWFI's < and == mean),
// not an instruction. The sign-extended readings are in value order except that -0 (-1) and +0 (0)
// tie, so each test moves b's reading by one only when b is a zero, and a constant b costs nothing.
constexpr std::strong_ordering compare_values(Word a, Word b) {
  const std::int32_t x = a.signed_bits(), y = b.signed_bits();
  if (x < y - (y == 0 ? 1 : 0)) return std::strong_ordering::less;
  if (x > y + (y == -1 ? 1 : 0)) return std::strong_ordering::greater;
  return std::strong_ordering::equal;
}

// Logical operations on raw patterns (SLSET, SLCL, SLCP); they commute with sign extension.
constexpr Word bit_or(Word a, Word b) { return detail::Raw::word(a.signed_bits() | b.signed_bits()); }
constexpr Word bit_and(Word a, Word b) { return detail::Raw::word(a.signed_bits() & b.signed_bits()); }
constexpr Word bit_xor(Word a, Word b) { return detail::Raw::word(a.signed_bits() ^ b.signed_bits()); }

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
