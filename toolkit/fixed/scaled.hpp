#pragma once
// The NEWFI scaled-integer types. A Scaled<S, U, P> is an 18-bit 1819A word holding a physical
// value in unit U times the scale S (counts per unit, a compile-time std::ratio in lowest terms: an
// angle is Scaled<std::ratio<360>, unit::deg>, a rate Scaled<std::ratio<41253, 2>, unit::rad_per_s>).
// A Wide<S, U, P> is a 36-bit accumulator value, what a product leaves in AU:AL.
//
// All arithmetic is toolkit/word's, so NEWFI code and the emulated machine cannot disagree:
//   - +, - and comparisons need the same scale, unit and policy, else they do not compile;
//   - a product widens: Scaled * Scaled -> Wide, with the scales and units multiplied;
//   - a Wide is narrowed by an explicit divide (by a Scaled or a Constant) or by narrow() after
//     shifts, exactly as (IZG5*ILATD2)/1000 is written in Fig. 2.3;
//   - multiplying or dividing by a Constant<N> (written 1000_c) changes the scale, not the value;
//   - rescale<S2>() converts between scales with the machine operations it stands for.
// The policy P (policy.hpp) decides what overflow does and whether ranges and op counts are kept.

#include <bit>
#include <compare>
#include <concepts>
#include <cstdint>
#include <ratio>
#include <source_location>
#include <type_traits>

#include "fixed/cost.hpp"
#include "fixed/policy.hpp"
#include "fixed/trace.hpp"
#include "fixed/units.hpp"
#include "word/word.hpp"

namespace sharp::fixed {

template <class R>
concept scale = requires {
  R::num;
  R::den;
} && std::same_as<R, typename R::type> && (R::num > 0);

template <scale S, unit::Unit U, policy P = untraced> class Scaled;
template <scale S, unit::Unit U, policy P = untraced> class Wide;

// A pure number written in the program (D1000 of Fig. 2.2). Multiplying or dividing by it changes
// the scale and keeps the physical value; it is a memory operand of MULAL or DIVA.
template <std::int64_t N>
struct Constant {
  static constexpr std::int64_t value = N;
};

namespace literals {
namespace detail {
template <char... Digits>
consteval std::int64_t decimal() {
  std::int64_t v = 0;
  for (char c : {Digits...}) {
    if (c == '\'') continue;
    if (c < '0' || c > '9') throw "a NEWFI constant is a decimal integer";
    v = v * 10 + (c - '0');
    if (v > word::kWordMax) throw "a NEWFI constant must fit an 18-bit word";
  }
  return v;
}
}  // namespace detail

// 1000_c is Constant<1000>.
template <char... Digits>
constexpr Constant<detail::decimal<Digits...>()> operator""_c() {
  return {};
}
}  // namespace literals

template <class T> struct is_scaled : std::false_type {};
template <class S, class U, class P> struct is_scaled<Scaled<S, U, P>> : std::true_type {};
template <class T> struct is_wide : std::false_type {};
template <class S, class U, class P> struct is_wide<Wide<S, U, P>> : std::true_type {};

// A Scaled value, or something that reads as one (a Variable bound to a cell).
template <class X>
concept scaled_operand = is_scaled<X>::value || (requires { typename X::value_type; } &&
                                                 is_scaled<typename X::value_type>::value &&
                                                 std::convertible_to<const X&, typename X::value_type>);

namespace detail {
template <class X> struct Value { using type = typename X::value_type; };
template <class S, class U, class P> struct Value<Scaled<S, U, P>> { using type = Scaled<S, U, P>; };
}  // namespace detail

// The Scaled type a scaled_operand reads as.
template <class X>
using value_t = typename detail::Value<X>::type;

template <scaled_operand X>
constexpr value_t<X> read(const X& x) {
  return static_cast<value_t<X>>(x);
}

namespace detail {

template <class A, class B>
using scale_product = typename std::ratio_multiply<A, B>::type;
template <class A, class B>
using scale_quotient = typename std::ratio_divide<A, B>::type;
template <int K>
using pow2 = std::ratio<std::intmax_t{1} << K>;

// Applies the policy to a step's overflow and gives the result's provenance. `make` builds the
// record only when there is one to make.
template <class P, class Make>
constexpr meta_t<P> settle(bool overflow, Make make, const meta_t<P>& a, const meta_t<P>& b = {}) {
  if constexpr (P::on_overflow == OnOverflow::trap) {
    if (overflow) Access::overflowed(OnOverflow::trap, make(), 0, 0);
  }
  if constexpr (!P::uses_context) {
    return {};
  } else {
    Meta m{Origin::computed, 0};
    if (P::on_overflow == OnOverflow::record && overflow)
      m.pending = Access::overflowed(OnOverflow::record, make(), a.pending, b.pending);
    else
      m.pending = Access::join(a.pending, b.pending);
    return m;
  }
}

// The provenance of a result that cannot overflow.
template <class P>
constexpr meta_t<P> carry(const meta_t<P>& a, const meta_t<P>& b = {}) {
  return settle<P>(false, [] { return Overflow{}; }, a, b);
}

inline Overflow step(Operation op, Operand lhs, Operand rhs, Operand result, std::source_location where) {
  Overflow o;
  o.operation = op;
  o.lhs = lhs;
  o.rhs = rhs;
  o.result = result;
  o.where = where;
  return o;
}
inline Overflow step(Operation op, Operand lhs, Operand result, std::source_location where) {
  Overflow o = step(op, lhs, {}, result, where);
  o.binary = false;
  return o;
}

// The implementation of every operation; a friend of both value classes.
struct Ops {
  template <class T, class Register>
  static constexpr T make(Register r, const meta_t<typename T::policy>& m) {
    T t;
    if constexpr (is_wide<T>::value && std::same_as<Register, word::Accumulator>)
      t.acc_ = word::SignMagnitude::of(r);
    else if constexpr (is_wide<T>::value) t.acc_ = r;
    else t.word_ = r;
    t.meta_ = m;
    return t;
  }
  template <class T>
  static constexpr T with_origin(word::Word w, Origin o) {
    meta_t<typename T::policy> m{};
    if constexpr (T::policy::uses_context) m.origin = o;
    return make<T>(w, m);
  }
  template <class T>
  static constexpr meta_t<typename T::policy> meta(const T& v) {
    return v.meta_;
  }
  template <class T>
  static constexpr Origin origin(const T& v) {
    if constexpr (T::policy::uses_context) return v.meta_.origin;
    else return Origin::constant;
  }

  // The register a value lives in: AL for a word, A for a wide value.
  template <class T>
  static constexpr auto reg(const T& v) {
    if constexpr (is_wide<T>::value) return v.acc_.accumulator();
    else return v.word_;
  }

  template <class T>
  static constexpr T add_or_subtract(const T& a, const T& b, bool subtract, std::source_location where) {
    using P = typename T::policy;
    if constexpr (P::instrumented && is_wide<T>::value) charge_wide(subtract ? op::SUBA : op::ADDA);
    else if constexpr (P::instrumented) {
      if (subtract) charge_subtract(origin(a), a.word_, origin(b), b.word_);
      else charge_add(origin(a), a.word_, origin(b), b.word_);
    }
    const auto r = subtract ? word::subtract(reg(a), reg(b)) : word::add(reg(a), reg(b));
    return make<T>(r.value, settle<P>(r.overflow, [&] {
      return step(subtract ? Operation::subtract : Operation::add, Operand::of(reg(a)), Operand::of(reg(b)),
                  Operand::of(r.value), where);
    }, a.meta_, b.meta_));
  }

  template <class T>
  static constexpr T negate(const T& a) {
    if constexpr (T::policy::instrumented && is_wide<T>::value) charge(op::CPA);
    else if constexpr (T::policy::instrumented) charge_unary(origin(a), a.word_, op::CPAL);
    return make<T>(word::complement(reg(a)), carry<typename T::policy>(a.meta_));
  }

  // JPALP over a CPAL, as Fig. 2.2 forms |PHICOM|.
  template <class T>
  static constexpr T absolute(const T& a) {
    if constexpr (T::policy::instrumented) {
      charge_unary(origin(a), a.word_, op::JPALP);
      if (a.word_.negative()) charge(op::CPAL);
    }
    const word::Word w = a.word_.negative() ? word::complement(a.word_) : a.word_;
    return make<T>(w, carry<typename T::policy>(a.meta_));
  }

  template <class R, class A, class B>
  static constexpr R multiply(const A& a, const B& b) {
    using P = typename R::policy;
    if constexpr (P::instrumented) charge_multiply(origin(a), a.word_, origin(b));
    return make<R>(word::product(a.word_, b.word_), carry<P>(a.meta_, b.meta_));
  }

  template <class R, class W, class D>
  static constexpr R divide(const W& dividend, const D& divisor, std::source_location where) {
    using P = typename R::policy;
    if constexpr (P::instrumented) charge_divide(origin(divisor));
    const word::Quotient q = word::divide(dividend.acc_, divisor.word_);
    const bool failed = q.status != word::DivideStatus::ok;
    return make<R>(q.quotient(), settle<P>(failed, [&] {
      const auto op = q.status == word::DivideStatus::divide_by_zero ? Operation::divide_by_zero : Operation::divide;
      return step(op, Operand::of(reg(dividend)), Operand::of(divisor.word_), Operand::of(q.a), where);
    }, dividend.meta_, divisor.meta_));
  }

  template <class R, int K, class T>
  static constexpr R shift_right(const T& a) {
    if constexpr (T::policy::instrumented && is_wide<T>::value) charge(op::RSHA, K);
    else if constexpr (T::policy::instrumented) charge_unary(origin(a), a.word_, op::RSHAL, K);
    return make<R>(word::shift_right(reg(a), K), carry<typename T::policy>(a.meta_));
  }

  // A circular left shift doubles while the value stays in range; beyond it is an overflow and the
  // machine's rotated pattern is the result.
  template <class R, int K, class T>
  static constexpr R shift_left(const T& a, std::source_location where) {
    using P = typename T::policy;
    constexpr bool wide = is_wide<T>::value;
    if constexpr (P::instrumented && wide) charge(op::LSHA, K);
    else if constexpr (P::instrumented) charge_unary(origin(a), a.word_, op::LSHAL, K);
    const auto r = word::rotate_left(reg(a), K);
    const auto max = static_cast<std::uint64_t>(wide ? word::kAccMax : word::kWordMax);
    const bool overflow = reg(a).magnitude() > (max >> K);
    return make<R>(r, settle<P>(overflow, [&] {
      return step(Operation::shift_left, Operand::of(reg(a)), Operand::of(r), where);
    }, a.meta_));
  }

  template <class R, class T>
  static constexpr R widen(const T& a) {
    if constexpr (T::policy::instrumented) charge_widen(origin(a));
    return make<R>(word::Accumulator::extend(a.word_), carry<typename T::policy>(a.meta_));
  }

  // AL is the result when A's value fits a word; otherwise the overflow keeps AL's pattern.
  template <class R, class W>
  static constexpr R narrow(const W& a, std::source_location where) {
    const word::Word al = reg(a).al();
    const bool overflow = a.acc_.magnitude > static_cast<std::uint64_t>(word::kWordMax);
    return make<R>(al, settle<typename W::policy>(overflow, [&] {
      return step(Operation::narrow, Operand::of(reg(a)), Operand::of(al), where);
    }, a.meta_));
  }

  template <class R, class W>
  static constexpr R round_upper(const W& a, std::source_location where) {
    if constexpr (W::policy::instrumented) charge(op::RND);
    const auto r = word::round_to_upper(reg(a));
    return make<R>(r.value, settle<typename W::policy>(r.overflow, [&] {
      return step(Operation::round, Operand::of(reg(a)), Operand::of(r.value), where);
    }, a.meta_));
  }

  template <class T>
  static constexpr std::strong_ordering compare(const T& a, const T& b, const isa::Instruction& jump) {
    if constexpr (T::policy::instrumented) charge_compare(origin(a), a.word_, origin(b), jump);
    return word::compare_values(a.word_, b.word_);
  }
  template <class T>
  static constexpr std::strong_ordering compare_zero(const T& a, const isa::Instruction& jump) {
    if constexpr (T::policy::instrumented) charge_unary(origin(a), a.word_, jump);
    return word::compare_values(a.word_, word::Word::plus_zero());
  }

  template <class R, class T>
  static constexpr R relabel(const T& a) {
    return make<R>(a.word_, a.meta_);
  }
};

// The memory constant a Constant<N> stands for.
template <std::int64_t N, class P>
constexpr Scaled<std::ratio<1>, fixed::unit::one, P> constant_operand();

}  // namespace detail

template <scale S, unit::Unit U, policy P>
class Scaled {
 public:
  using scale = S;
  using unit = U;
  using policy = P;
  template <class P2>
  using with_policy = Scaled<S, U, P2>;

  constexpr Scaled() = default;  // +0, a constant

  // A constant in counts, range-checked at compile time.
  template <std::int64_t N>
  static constexpr Scaled from_counts() {
    static_assert(N >= -word::kWordMax && N <= word::kWordMax, "the constant does not fit an 18-bit word");
    return detail::Ops::with_origin<Scaled>(*word::Word::from_int(N), detail::Origin::constant);
  }
  // A word as read from machine memory (a common cell, an input buffer).
  static constexpr Scaled from_word(word::Word w) {
    return detail::Ops::with_origin<Scaled>(w, detail::Origin::memory);
  }

  constexpr word::Word word() const { return word_; }
  constexpr std::int32_t counts() const { return word_.value(); }  // -0 reads 0

  friend constexpr Scaled operator+(operand_t<Scaled, P> a, const Scaled& b) {
    return detail::Ops::add_or_subtract(value_of(a), b, false, where_of(a));
  }
  friend constexpr Scaled operator-(operand_t<Scaled, P> a, const Scaled& b) {
    return detail::Ops::add_or_subtract(value_of(a), b, true, where_of(a));
  }
  friend constexpr Scaled operator-(const Scaled& a) { return detail::Ops::negate(a); }
  friend constexpr Scaled abs(const Scaled& a) { return detail::Ops::absolute(a); }

  // MULAL: the 36-bit product, scales and units multiplied.
  template <scaled_operand B>
    requires std::same_as<typename value_t<B>::policy, P>
  friend constexpr auto operator*(const Scaled& a, const B& b) {
    using Y = value_t<B>;
    using R = Wide<detail::scale_product<S, typename Y::scale>, fixed::unit::multiply<U, typename Y::unit>, P>;
    return detail::Ops::multiply<R>(a, read(b));
  }
  template <std::int64_t N>
  friend constexpr auto operator*(const Scaled& a, Constant<N>) {
    using R = Wide<detail::scale_product<S, std::ratio<N>>, U, P>;
    return detail::Ops::multiply<R>(a, detail::constant_operand<N, P>());
  }

  // Comparisons are of values (-0 equals +0); against anything but the same type only with 0_c.
  friend constexpr bool operator==(const Scaled& a, const Scaled& b) {
    return detail::Ops::compare(a, b, detail::op::JPALZ) == 0;
  }
  friend constexpr std::strong_ordering operator<=>(const Scaled& a, const Scaled& b) {
    return detail::Ops::compare(a, b, detail::op::JPALP);
  }
  friend constexpr bool operator==(const Scaled& a, Constant<0>) {
    return detail::Ops::compare_zero(a, detail::op::JPALZ) == 0;
  }
  friend constexpr std::strong_ordering operator<=>(const Scaled& a, Constant<0>) {
    return detail::Ops::compare_zero(a, detail::op::JPALP);
  }

 private:
  friend struct detail::Ops;
  word::Word word_{};
  [[no_unique_address]] detail::meta_t<P> meta_{};
};

template <scale S, unit::Unit U, policy P>
class Wide {
 public:
  using scale = S;
  using unit = U;
  using policy = P;

  constexpr Wide() = default;  // +0

  constexpr word::Accumulator accumulator() const { return acc_.accumulator(); }
  constexpr std::int64_t counts() const { return accumulator().value(); }

  friend constexpr Wide operator+(operand_t<Wide, P> a, const Wide& b) {
    return detail::Ops::add_or_subtract(value_of(a), b, false, where_of(a));
  }
  friend constexpr Wide operator-(operand_t<Wide, P> a, const Wide& b) {
    return detail::Ops::add_or_subtract(value_of(a), b, true, where_of(a));
  }
  friend constexpr Wide operator-(const Wide& a) { return detail::Ops::negate(a); }

  // DIVA: the quotient in AL; the scales and units divide.
  template <scaled_operand B>
    requires std::same_as<typename value_t<B>::policy, P>
  friend constexpr auto operator/(operand_t<Wide, P> a, const B& b) {
    using Y = value_t<B>;
    using R = Scaled<detail::scale_quotient<S, typename Y::scale>, fixed::unit::divide<U, typename Y::unit>, P>;
    return detail::Ops::divide<R>(value_of(a), read(b), where_of(a));
  }
  // DIVA by a constant in memory: the scale divides, the value stays.
  template <std::int64_t N>
  friend constexpr auto operator/(operand_t<Wide, P> a, Constant<N>) {
    using R = Scaled<detail::scale_quotient<S, std::ratio<N>>, U, P>;
    return detail::Ops::divide<R>(value_of(a), detail::constant_operand<N, P>(), where_of(a));
  }

 private:
  friend struct detail::Ops;
  word::SignMagnitude acc_{};  // A as MULAL leaves it and DIVA takes it (see word::SignMagnitude)
  [[no_unique_address]] detail::meta_t<P> meta_{};
};

template <std::int64_t N, class P>
constexpr Scaled<std::ratio<1>, fixed::unit::one, P> detail::constant_operand() {
  static_assert(N > 0, "a scale-changing constant is positive");
  return Scaled<std::ratio<1>, fixed::unit::one, P>::template from_counts<N>();
}

// RSHAL / RSHA k: truncation toward zero, the scale divided by 2^k.
template <int K, class X>
  requires(scaled_operand<X> || is_wide<X>::value)
constexpr auto shift_right(const X& x) {
  if constexpr (is_wide<X>::value) {
    static_assert(K >= 0 && K < word::kAccBits, "shift count out of the accumulator");
    using R = Wide<detail::scale_quotient<typename X::scale, detail::pow2<K>>, typename X::unit, typename X::policy>;
    return detail::Ops::shift_right<R, K>(x);
  } else {
    using T = value_t<X>;
    static_assert(K >= 0 && K < word::kWordBits, "shift count out of the word");
    using R = Scaled<detail::scale_quotient<typename T::scale, detail::pow2<K>>, typename T::unit, typename T::policy>;
    return detail::Ops::shift_right<R, K>(read(x));
  }
}

// LSHAL / LSHA k: the scale times 2^k; leaving the register is an overflow.
template <int K, class X>
  requires(scaled_operand<X> || is_wide<X>::value)
constexpr auto shift_left(const X& x, std::source_location where = std::source_location::current()) {
  if constexpr (is_wide<X>::value) {
    static_assert(K >= 0 && K < word::kAccBits, "shift count out of the accumulator");
    using R = Wide<detail::scale_product<typename X::scale, detail::pow2<K>>, typename X::unit, typename X::policy>;
    return detail::Ops::shift_left<R, K>(x, where);
  } else {
    using T = value_t<X>;
    static_assert(K >= 0 && K < word::kWordBits, "shift count out of the word");
    using R = Scaled<detail::scale_product<typename T::scale, detail::pow2<K>>, typename T::unit, typename T::policy>;
    return detail::Ops::shift_left<R, K>(read(x), where);
  }
}

// The word sign-extended into the accumulator (ENTAU, RSHA 18), ready for a divide.
template <scaled_operand X>
constexpr auto widen(const X& x) {
  using T = value_t<X>;
  return detail::Ops::widen<Wide<typename T::scale, typename T::unit, typename T::policy>>(read(x));
}

// AL, when the accumulator's value fits a word (after shifts that brought it there).
template <class S, class U, class P>
constexpr Scaled<S, U, P> narrow(const Wide<S, U, P>& w,
                                 std::source_location where = std::source_location::current()) {
  return detail::Ops::narrow<Scaled<S, U, P>>(w, where);
}

// RND: A / 2^18 rounded into AL.
template <class S, class U, class P>
constexpr auto round_upper(const Wide<S, U, P>& w,
                           std::source_location where = std::source_location::current()) {
  using R = Scaled<detail::scale_quotient<S, detail::pow2<word::kWordBits>>, U, P>;
  return detail::Ops::round_upper<R>(w, where);
}

// The same physical value at scale S2, by the machine operations the ratio S2/S stands for: a shift
// for a power of two, otherwise MULAL by its numerator and DIVA by its denominator (truncating).
template <scale S2, scaled_operand X>
constexpr auto rescale(const X& x, std::source_location where = std::source_location::current()) {
  using T = value_t<X>;
  using R = detail::scale_quotient<S2, typename T::scale>;
  static_assert(R::num <= word::kWordMax && R::den <= word::kWordMax,
                "the rescale factor needs constants beyond 18 bits: rescale in steps");
  if constexpr (R::num == 1 && R::den == 1) {
    return read(x);
  } else if constexpr (R::den == 1 && std::has_single_bit(static_cast<std::uint64_t>(R::num))) {
    return shift_left<std::countr_zero(static_cast<std::uint64_t>(R::num))>(x, where);
  } else if constexpr (R::num == 1 && std::has_single_bit(static_cast<std::uint64_t>(R::den))) {
    return shift_right<std::countr_zero(static_cast<std::uint64_t>(R::den))>(x);
  } else {
    const auto wide = [&] {
      if constexpr (R::num == 1) return widen(x);
      else return read(x) * Constant<R::num>{};
    }();
    if constexpr (R::den == 1) return narrow(wide, where);
    else return detail::Ops::divide<Scaled<S2, typename T::unit, typename T::policy>>(
        wide, detail::constant_operand<R::den, typename T::policy>(), where);
  }
}

// The same word read at another scale or unit: no machine operation, the meaning changes. For the
// manipulations scaled-integer programmers do on purpose (x/2 at the same scale is
// relabel<S>(shift_right<1>(x))).
template <scale S2, unit::Unit U2, scaled_operand X>
constexpr auto relabel(const X& x) {
  using T = value_t<X>;
  return detail::Ops::relabel<Scaled<S2, U2, typename T::policy>>(read(x));
}

}  // namespace sharp::fixed
