// toolkit/word against the independent Boost.Multiprecision model (reference.hpp): random operands
// from a fixed seed, every edge-case combination, and exhaustive sweeps where the domain is small.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "reference.hpp"
#include "word/word.hpp"

#ifndef SHARP_PROPERTY_CASES
#error "SHARP_PROPERTY_CASES (random operand sets per operation) is set by tests/word/CMakeLists.txt"
#endif

namespace {

namespace w = sharp::word;
namespace ref = sharp::word::reference;
using ref::cpp_int;
using w::Accumulator;
using w::Word;

constexpr long kCases = SHARP_PROPERTY_CASES;
constexpr std::uint64_t kSeed = 0x1819'A000'5AA2'1975ull;

// Patterns that exercise carries, signed zeros and the range ends: +-0, +-1, +-max, and every
// 2^k - 1, 2^k with their complements.
template <unsigned Bits>
std::vector<std::uint64_t> edge_patterns() {
  const std::uint64_t mask = (std::uint64_t{1} << Bits) - 1;
  std::vector<std::uint64_t> out;
  for (unsigned k = 0; k < Bits; ++k) {
    for (std::uint64_t p : {(std::uint64_t{1} << k) - 1, std::uint64_t{1} << k,
                            (std::uint64_t{1} << k) + 1}) {
      out.push_back(p & mask);
      out.push_back(~p & mask);
    }
  }
  out.push_back(mask >> 1);        // +max
  out.push_back(~(mask >> 1) & mask);  // -max
  return out;
}

const std::vector<std::uint64_t>& word_edges() {
  static const auto e = edge_patterns<w::kWordBits>();
  return e;
}
const std::vector<std::uint64_t>& acc_edges() {
  static const auto e = edge_patterns<w::kAccBits>();
  return e;
}

// A deterministic operand source: mostly uniform patterns, one in eight an edge pattern.
class Operands {
 public:
  explicit Operands(std::uint64_t stream) : rng_(kSeed + stream) {}

  std::uint64_t raw() { return rng_(); }
  Word word() {
    const std::uint64_t r = rng_();
    if ((r & 7) == 0) return Word::from_bits(static_cast<std::uint32_t>(pick(word_edges(), r >> 3)));
    return Word::from_bits(static_cast<std::uint32_t>(r >> 3));
  }
  Accumulator acc() {
    const std::uint64_t r = rng_();
    if ((r & 7) == 0) return Accumulator::from_bits(pick(acc_edges(), r >> 3));
    return Accumulator::from_bits(r >> 3);
  }
  // A dividend near the quotient-overflow boundary for this divisor, or a uniform / edge pattern.
  Accumulator dividend(Word divisor) {
    const std::uint64_t r = rng_();
    if (r % 3 == 0) return acc();
    const std::int64_t d = divisor.magnitude() == 0 ? 1 : divisor.magnitude();
    const std::int64_t q = static_cast<std::int64_t>((r >> 2) % (2 * (w::kWordMax + 1) + 64));
    const std::int64_t rem = static_cast<std::int64_t>((r >> 24) % static_cast<std::uint64_t>(d));
    // The largest quotients times the largest divisors pass the accumulator's range: keep in it.
    const std::int64_t v = std::min(q * d + rem, w::kAccMax);
    return *Accumulator::from_int((r & 2) ? -v : v);
  }

 private:
  static std::uint64_t pick(const std::vector<std::uint64_t>& v, std::uint64_t r) {
    return v[static_cast<std::size_t>(r % v.size())];
  }
  std::mt19937_64 rng_;
};

std::string octal(const cpp_int& v) {
  std::ostringstream s;
  s << std::oct << v;
  return s.str();
}
std::string octal(std::uint64_t v) { return octal(cpp_int(v)); }

// Counts mismatches and keeps the first few for the failure message.
class Mismatches {
 public:
  void expect(bool ok, const std::function<std::string()>& describe) {
    if (ok) return;
    if (count_++ < 5) first_.push_back(describe());
  }
  void report() const {
    for (const auto& m : first_) UNSCOPED_INFO(m);
    REQUIRE(count_ == 0);
  }

 private:
  long count_ = 0;
  std::vector<std::string> first_;
};

cpp_int pat(Word x) { return cpp_int(x.bits()); }
cpp_int pat(Accumulator x) { return cpp_int(x.bits()); }

// A register holds its pattern sign-extended; a result that held anything else would compute wrongly
// later while its bits() still looked right.
bool canonical(Word x) { return Word::from_bits(x.bits()) == x; }
bool canonical(Accumulator x) { return Accumulator::from_bits(x.bits()) == x; }

template <class R, class T>
void expect_result(Mismatches& m, const char* op, const T& a, const T& b, const R& got,
                   const ref::Outcome& want) {
  m.expect(pat(got.value) == want.pattern && got.overflow == want.overflow && canonical(got.value), [&] {
    return std::string(op) + " " + octal(pat(a)) + ", " + octal(pat(b)) + ": got " +
           octal(pat(got.value)) + (got.overflow ? " (overflow)" : "") + ", want " +
           octal(want.pattern) + (want.overflow ? " (overflow)" : "");
  });
}

template <class T>
void expect_pattern(Mismatches& m, const std::string& what, const T& got, const cpp_int& want) {
  m.expect(pat(got) == want && canonical(got),
           [&] { return what + ": got " + octal(pat(got)) + ", want " + octal(want); });
}

template <class T>
T from_pattern(std::uint64_t p) {
  if constexpr (std::is_same_v<T, Word>) return Word::from_bits(static_cast<std::uint32_t>(p));
  else return Accumulator::from_bits(p);
}

// Runs `body` on kCases random operand sets and on every pair of edge patterns.
template <class T, class Body>
void binary_property(std::uint64_t stream, Body body) {
  Mismatches m;
  Operands ops(stream);
  for (long i = 0; i < kCases; ++i) {
    T a, b;
    if constexpr (std::is_same_v<T, Word>) {
      a = ops.word();
      b = ops.word();
    } else {
      a = ops.acc();
      b = ops.acc();
    }
    body(m, a, b);
  }
  const auto& edges = std::is_same_v<T, Word> ? word_edges() : acc_edges();
  for (auto pa : edges)
    for (auto pb : edges) body(m, from_pattern<T>(pa), from_pattern<T>(pb));
  m.report();
}

template <class T>
const ref::Format& format_of() {
  if constexpr (std::is_same_v<T, Word>) return ref::word_format();
  else return ref::acc_format();
}

template <class T>
void add_subtract_property(std::uint64_t stream) {
  const ref::Format& f = format_of<T>();
  binary_property<T>(stream, [&](Mismatches& m, T a, T b) {
    expect_result(m, "add", a, b, w::add(a, b), ref::add(f, pat(a), pat(b)));
    expect_result(m, "subtract", a, b, w::subtract(a, b), ref::subtract(f, pat(a), pat(b)));
  });
}

// Unary operations: kCases random operands plus every edge pattern, each with every shift count.
template <class T, class Body>
void unary_property(std::uint64_t stream, Body body) {
  Mismatches m;
  Operands ops(stream);
  for (long i = 0; i < kCases; ++i) {
    T a;
    if constexpr (std::is_same_v<T, Word>) a = ops.word();
    else a = ops.acc();
    body(m, a, static_cast<unsigned>(i % 64));
  }
  const auto& edges = std::is_same_v<T, Word> ? word_edges() : acc_edges();
  for (auto p : edges)
    for (unsigned k = 0; k < 64; ++k) body(m, from_pattern<T>(p), k);
  m.report();
}

template <class T>
void shift_property(std::uint64_t stream) {
  const ref::Format& f = format_of<T>();
  const unsigned bits = std::is_same_v<T, Word> ? w::kWordBits : w::kAccBits;
  unary_property<T>(stream, [&](Mismatches& m, T a, unsigned k) {
    const std::string at = octal(pat(a)) + " by " + std::to_string(k);
    expect_pattern(m, "shift_right " + at, w::shift_right(a, k), ref::shift_right(f, pat(a), k));
    expect_pattern(m, "rotate_left " + at, w::rotate_left(a, k), ref::rotate_left(bits, pat(a), k));
  });
}

}  // namespace

TEST_CASE("word add and subtract match the reference") { add_subtract_property<Word>(1); }

TEST_CASE("accumulator add and subtract match the reference") {
  add_subtract_property<Accumulator>(2);
}

TEST_CASE("complement matches the reference (exhaustive over words)") {
  Mismatches m;
  for (std::uint32_t p = 0; p <= w::kWordMask; ++p) {
    const Word a = Word::from_bits(p);
    expect_pattern(m, "complement " + octal(p), w::complement(a),
                   ref::complement(ref::word_format(), p));
  }
  Operands ops(3);
  for (long i = 0; i < kCases; ++i) {
    const Accumulator a = ops.acc();
    expect_pattern(m, "complement " + octal(pat(a)), w::complement(a),
                   ref::complement(ref::acc_format(), pat(a)));
  }
  for (auto p : acc_edges()) {
    const auto a = Accumulator::from_bits(p);
    expect_pattern(m, "complement " + octal(p), w::complement(a),
                   ref::complement(ref::acc_format(), pat(a)));
  }
  m.report();
}

TEST_CASE("multiply matches the reference") {
  binary_property<Word>(4, [](Mismatches& m, Word a, Word b) {
    const cpp_int want = ref::multiply(pat(a), pat(b));
    expect_pattern(m, "multiply " + octal(pat(a)) + ", " + octal(pat(b)), w::multiply(a, b), want);
    const ref::Number n = ref::acc_format().decode(want);
    const w::SignMagnitude p = w::product(a, b);
    m.expect(cpp_int(p.magnitude) == n.magnitude() && p.negative == (n.sign() ? -1 : 0),
             [&] { return "product " + octal(pat(a)) + ", " + octal(pat(b)); });
  });
}

TEST_CASE("divide matches the reference, including overflow and division by zero") {
  Mismatches m;
  long overflows = 0, by_zero = 0, ok = 0;
  const auto check = [&](Accumulator n, Word d) {
    const w::Quotient got = w::divide(n, d);
    const ref::Division want = ref::divide(pat(n), pat(d));
    const auto status = static_cast<int>(want.status);
    m.expect(pat(got.a) == want.a && static_cast<int>(got.status) == status && canonical(got.a), [&] {
      return "divide " + octal(pat(n)) + " by " + octal(pat(d)) + ": got " + octal(pat(got.a)) +
             " status " + std::to_string(static_cast<int>(got.status)) + ", want " +
             octal(want.a) + " status " + std::to_string(status);
    });
    overflows += want.status == ref::DivideOutcome::overflow;
    by_zero += want.status == ref::DivideOutcome::divide_by_zero;
    ok += want.status == ref::DivideOutcome::ok;
  };
  Operands ops(5);
  for (long i = 0; i < kCases; ++i) {
    const Word d = ops.word();
    check(ops.dividend(d), d);
  }
  for (auto pn : acc_edges())
    for (auto pd : word_edges()) check(Accumulator::from_bits(pn), from_pattern<Word>(pd));
  m.report();
  // The operand mix must reach all three outcomes in quantity.
  CHECK(overflows > kCases / 10);
  CHECK(ok > kCases / 10);
  CHECK(by_zero > 0);
}

TEST_CASE("word shifts match the reference for every count 0..63") { shift_property<Word>(6); }

TEST_CASE("accumulator shifts match the reference for every count 0..63") {
  shift_property<Accumulator>(7);
}

TEST_CASE("round_to_upper matches the reference") {
  unary_property<Accumulator>(8, [](Mismatches& m, Accumulator a, unsigned) {
    const auto got = w::round_to_upper(a);
    const auto want = ref::round_to_upper(pat(a));
    m.expect(pat(got.value) == want.pattern && got.overflow == want.overflow && canonical(got.value), [&] {
      return "round_to_upper " + octal(pat(a)) + ": got " + octal(pat(got.value)) +
             (got.overflow ? " (overflow)" : "") + ", want " + octal(want.pattern) +
             (want.overflow ? " (overflow)" : "");
    });
  });
}

TEST_CASE("every 12-bit constant sign-extends as the reference") {
  Mismatches m;
  Operands ops(9);
  for (std::uint32_t y = 0; y <= 07777u; ++y) {
    expect_pattern(m, "sign_extend_constant " + octal(y), w::sign_extend_constant(y),
                   ref::sign_extend_constant(y));
    // Bits above the 12-bit field are ignored.
    const std::uint32_t noisy = y | (static_cast<std::uint32_t>(ops.raw()) & ~07777u);
    expect_pattern(m, "sign_extend_constant " + octal(noisy), w::sign_extend_constant(noisy),
                   ref::sign_extend_constant(noisy));
  }
  m.report();
}

TEST_CASE("constant_field covers exactly the 12-bit range and round-trips") {
  Mismatches m;
  const auto check = [&](std::int64_t v) {
    const auto got = w::constant_field(v);
    const auto want = ref::constant_field(v);
    m.expect(got == want, [&] { return "constant_field " + std::to_string(v); });
    if (got) {
      m.expect(w::sign_extend_constant(*got).value() == v &&
                   !w::sign_extend_constant(*got).is_minus_zero(),
               [&] { return "constant_field round trip " + std::to_string(v); });
    }
  };
  for (std::int64_t v = -5000; v <= 5000; ++v) check(v);
  Operands ops(10);
  for (long i = 0; i < kCases; ++i) check(static_cast<std::int64_t>(ops.raw()) >> (i % 64));
  m.report();
}

TEST_CASE("word from_int / value round-trip, and every pattern decodes as the reference") {
  Mismatches m;
  const auto& f = ref::word_format();
  for (std::uint32_t p = 0; p <= w::kWordMask; ++p) {
    const Word a = Word::from_bits(p);
    const ref::Number n = f.decode(p);
    m.expect(cpp_int(a.value()) == n.value && a.is_minus_zero() == (n.value == 0 && n.minus_zero) &&
                 a.negative() == n.sign() && a.is_zero() == (n.value == 0) &&
                 cpp_int(a.magnitude()) == n.magnitude() && a.bits() == p,
             [&] { return "decode " + octal(p); });
  }
  const auto check = [&](std::int64_t v) {
    const auto got = Word::from_int(v);
    const auto want = ref::from_int(f, v);
    m.expect(got.has_value() == want.has_value() && (!got || (pat(*got) == *want && got->value() == v)),
             [&] { return "Word::from_int " + std::to_string(v); });
  };
  for (std::int64_t v = -(w::kWordMax + 10); v <= w::kWordMax + 10; ++v) check(v);
  Operands ops(11);
  for (long i = 0; i < kCases; ++i) check(static_cast<std::int64_t>(ops.raw()) >> (i % 64));
  m.report();
}

TEST_CASE("accumulator from_int / value round-trip and decode as the reference") {
  Mismatches m;
  const auto& f = ref::acc_format();
  const auto check_int = [&](std::int64_t v) {
    const auto got = Accumulator::from_int(v);
    const auto want = ref::from_int(f, v);
    m.expect(got.has_value() == want.has_value() && (!got || (pat(*got) == *want && got->value() == v)),
             [&] { return "Accumulator::from_int " + std::to_string(v); });
  };
  const auto check_pattern = [&](Accumulator a) {
    const ref::Number n = f.decode(pat(a));
    const auto sm = w::SignMagnitude::of(a);
    m.expect(cpp_int(a.value()) == n.value && a.negative() == n.sign() &&
                 a.is_zero() == (n.value == 0) && cpp_int(a.magnitude()) == n.magnitude() &&
                 cpp_int(sm.magnitude) == n.magnitude() && sm.negative == (n.sign() ? -1 : 0) &&
                 sm.accumulator() == a && canonical(a.au()) && canonical(a.al()) &&
                 pat(Accumulator(a.au(), a.al())) == pat(a) &&
                 pat(a) == pat(a.au()) * ref::pow2(18) + pat(a.al()),
             [&] { return "decode " + octal(pat(a)); });
  };
  for (std::int64_t v : {w::kAccMax, w::kAccMax + 1, -w::kAccMax, -w::kAccMax - 1, std::int64_t{0},
                         INT64_MAX, INT64_MIN})
    check_int(v);
  for (auto p : acc_edges()) check_pattern(Accumulator::from_bits(p));
  Operands ops(12);
  for (long i = 0; i < kCases; ++i) {
    check_int(static_cast<std::int64_t>(ops.raw()) >> (i % 64));
    check_pattern(ops.acc());
  }
  m.report();
}

TEST_CASE("extend sign-fills AU from every word") {
  Mismatches m;
  for (std::uint32_t p = 0; p <= w::kWordMask; ++p) {
    const Word a = Word::from_bits(p);
    const ref::Number n = ref::word_format().decode(p);
    expect_pattern(m, "extend " + octal(p), Accumulator::extend(a), ref::acc_format().encode(n));
  }
  m.report();
}

TEST_CASE("compare_values orders values, -0 equal to +0") {
  Mismatches m;
  const auto check = [&](Word a, Word b) {
    m.expect(w::compare_values(a, b) == (a.value() <=> b.value()),
             [&] { return "compare_values " + octal(pat(a)) + ", " + octal(pat(b)); });
  };
  for (std::uint32_t p = 0; p <= w::kWordMask; ++p)
    for (auto q : word_edges()) {
      check(Word::from_bits(p), from_pattern<Word>(q));
      check(from_pattern<Word>(q), Word::from_bits(p));
    }
  Operands ops(14);
  for (long i = 0; i < kCases; ++i) check(ops.word(), ops.word());
  m.report();
}

TEST_CASE("logical operations act on raw patterns") {
  binary_property<Word>(13, [](Mismatches& m, Word a, Word b) {
    const cpp_int x = pat(a), y = pat(b);
    const std::string at = octal(x) + ", " + octal(y);
    expect_pattern(m, "bit_or " + at, w::bit_or(a, b), cpp_int(x | y));
    expect_pattern(m, "bit_and " + at, w::bit_and(a, b), cpp_int(x & y));
    expect_pattern(m, "bit_xor " + at, w::bit_xor(a, b), cpp_int(x ^ y));
  });
}
