// The NEWFI types: what compiles and what does not, rescaling, products and narrowing, SCALN/USCAL.
#include <cmath>
#include <cstdint>
#include <limits>
#include <ratio>
#include <string>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "fixed/fixed.hpp"

namespace fx = sharp::fixed;
namespace unit = sharp::fixed::unit;
using namespace fx::literals;
using sharp::word::Word;

namespace {

using Angle = fx::Scaled<std::ratio<360>, unit::deg>;      // Appendix B: degrees x 360
using Angle720 = fx::Scaled<std::ratio<720>, unit::deg>;
using Altitude = fx::Scaled<std::ratio<4>, unit::ft>;       // feet x 4
using Position = fx::Scaled<std::ratio<1, 4>, unit::ft>;    // feet / 4
using Rate = fx::Scaled<std::ratio<41253, 2>, unit::rad_per_s>;  // 20626.5 per rad/s
using Gain = fx::Scaled<std::ratio<1000>, unit::one>;
using FeetAt360 = fx::Scaled<std::ratio<360>, unit::ft>;
using AngleRecorded = Angle::with_policy<fx::recording>;

template <class A, class B> concept addable = requires(A a, B b) { a + b; };
template <class A, class B> concept subtractable = requires(A a, B b) { a - b; };
template <class A, class B> concept ordered = requires(A a, B b) { a < b; };
template <class A, class B> concept equatable = requires(A a, B b) { a == b; };
template <class A, class B> concept multipliable = requires(A a, B b) { a * b; };
template <class V, class X> concept assignable = requires(V v, X x) { v = x; };
template <class S> concept valid_scale = fx::scale<S>;

using Product = decltype(Angle{} * Gain{});

Word W(std::int64_t v) { return *Word::from_int(v); }

}  // namespace

TEST_CASE("mixing scales, units or policies does not compile") {
  // Positive controls: the same type adds, subtracts, compares.
  STATIC_REQUIRE(addable<Angle, Angle>);
  STATIC_REQUIRE(subtractable<Angle, Angle>);
  STATIC_REQUIRE(ordered<Angle, Angle>);
  STATIC_REQUIRE(addable<fx::Variable<Angle>, Angle>);
  STATIC_REQUIRE(addable<fx::Variable<Angle>, fx::Variable<Angle>>);
  // Different scales, the same unit.
  STATIC_REQUIRE_FALSE(addable<Angle, Angle720>);
  STATIC_REQUIRE_FALSE(subtractable<Angle720, Angle>);
  STATIC_REQUIRE_FALSE(ordered<Angle, Angle720>);
  STATIC_REQUIRE_FALSE(equatable<Angle, Angle720>);
  STATIC_REQUIRE_FALSE(addable<fx::Variable<Angle>, fx::Variable<Angle720>>);
  STATIC_REQUIRE_FALSE(addable<Altitude, Position>);
  // The same scale, different units.
  STATIC_REQUIRE_FALSE(addable<Angle, FeetAt360>);
  STATIC_REQUIRE_FALSE(equatable<Angle, FeetAt360>);
  // Different policies.
  STATIC_REQUIRE_FALSE(addable<Angle, AngleRecorded>);
  STATIC_REQUIRE_FALSE(multipliable<Angle, Gain::with_policy<fx::recording>>);
  // Host numbers have no scale; constants compare only as zero.
  STATIC_REQUIRE_FALSE(addable<Angle, int>);
  STATIC_REQUIRE_FALSE(addable<int, Angle>);
  STATIC_REQUIRE_FALSE(addable<Angle, double>);
  STATIC_REQUIRE_FALSE(ordered<Angle, int>);
  STATIC_REQUIRE(equatable<Angle, decltype(0_c)>);
  STATIC_REQUIRE(ordered<Angle, decltype(0_c)>);
  STATIC_REQUIRE_FALSE(equatable<Angle, decltype(5_c)>);
  STATIC_REQUIRE_FALSE(addable<Angle, decltype(5_c)>);
  // A product must be narrowed before it meets a word.
  STATIC_REQUIRE_FALSE(addable<Angle, Product>);
  STATIC_REQUIRE_FALSE(assignable<fx::Variable<Angle>&, Product>);
  STATIC_REQUIRE(assignable<fx::Variable<Angle>&, decltype(Product{} / 1000_c)>);
  STATIC_REQUIRE_FALSE(assignable<fx::Variable<Angle>&, decltype(Product{} / 100_c)>);
  STATIC_REQUIRE_FALSE(assignable<fx::Variable<Angle>&, Angle720>);
  STATIC_REQUIRE_FALSE(assignable<fx::Variable<Angle>&, int>);
  // Scales are positive ratios in lowest terms.
  STATIC_REQUIRE(valid_scale<std::ratio<41253, 2>>);
  STATIC_REQUIRE_FALSE(valid_scale<std::ratio<720, 2>>);
  STATIC_REQUIRE_FALSE(valid_scale<std::ratio<-360>>);
}

TEST_CASE("scales and units of products and quotients") {
  STATIC_REQUIRE(std::is_same_v<Product, fx::Wide<std::ratio<360000>, unit::deg>>);
  STATIC_REQUIRE(std::is_same_v<decltype(Product{} / 1000_c), Angle>);
  STATIC_REQUIRE(std::is_same_v<decltype(Product{} / Gain{}), Angle>);
  STATIC_REQUIRE(std::is_same_v<decltype(fx::widen(Angle{}) / Angle{}), fx::Scaled<std::ratio<1>, unit::one>>);
  STATIC_REQUIRE(std::is_same_v<decltype(Angle{} * 2_c), fx::Wide<std::ratio<720>, unit::deg>>);
  STATIC_REQUIRE(std::is_same_v<decltype(fx::shift_right<2>(Angle{})), fx::Scaled<std::ratio<90>, unit::deg>>);
  STATIC_REQUIRE(std::is_same_v<decltype(fx::shift_left<1>(Angle{})), Angle720>);
  STATIC_REQUIRE(std::is_same_v<decltype(fx::round_upper(Angle{} * Angle{})),
                                fx::Scaled<std::ratio<129600, 262144>::type, unit::product<unit::deg, unit::deg>>>);
  using rate_time = unit::multiply<unit::quotient<unit::deg, unit::s>, unit::s>;
  STATIC_REQUIRE(std::is_same_v<rate_time, unit::deg>);
  STATIC_REQUIRE(std::is_same_v<unit::divide<unit::ft, unit::ft>, unit::one>);
  STATIC_REQUIRE(unit::product<unit::ft, unit::s>::symbol == "(ft*s)");
  STATIC_REQUIRE(unit::divide<unit::deg, unit::s>::symbol == "(deg/s)");
  STATIC_REQUIRE(Rate::scale::num == 41253);
  STATIC_REQUIRE(Rate::scale::den == 2);
}

TEST_CASE("the untraced policy is plain integer code on the word") {
  STATIC_REQUIRE(sizeof(Angle) == sizeof(Word));
  // A wide value is the accumulator as sign and magnitude, the form MULAL makes and DIVA takes.
  STATIC_REQUIRE(sizeof(Product) == sizeof(sharp::word::SignMagnitude));
  STATIC_REQUIRE(std::is_trivially_copyable_v<Angle>);
  STATIC_REQUIRE(sizeof(fx::Variable<Angle>) == 2 * sizeof(void*));
  // Evaluated by the compiler: no trace context, no hidden state.
  constexpr auto sum = Angle::from_counts<100>() + Angle::from_counts<23>();
  STATIC_REQUIRE(sum.counts() == 123);
  constexpr auto roll = (Angle::from_counts<-300>() * Gain::from_counts<4000>()) / 1000_c;
  STATIC_REQUIRE(roll.counts() == -1200);
  constexpr auto wrapped = Angle::from_counts<131071>() + Angle::from_counts<1>();
  STATIC_REQUIRE(wrapped.word().bits() == 0400000u);  // the machine's result, silently
  STATIC_REQUIRE(fx::rescale<std::ratio<90>>(Angle::from_counts<-7>()).counts() == -1);
}

TEST_CASE("arithmetic is the machine's") {
  const Angle a = Angle::from_word(W(-1999));
  const Gain k = Gain::from_word(W(1));
  CHECK(((a * k) / 1000_c).counts() == -1);           // truncation toward zero
  CHECK((fx::shift_right<1>(Angle::from_word(W(-7)))).counts() == -3);
  CHECK(abs(Angle::from_word(W(-5))).counts() == 5);
  CHECK(abs(Angle::from_word(Word::minus_zero())).word() == Word::plus_zero());
  CHECK((-Angle::from_word(W(42))).counts() == -42);
  CHECK(Angle::from_word(Word::minus_zero()) == Angle{});  // values compare; -0 equals +0
  CHECK(Angle::from_word(W(-1)) < 0_c);
  CHECK(0_c < Angle::from_word(W(1)));
  const auto w = Angle::from_word(W(3)) * Angle::from_word(W(5));
  CHECK((w + w).counts() == 30);
  CHECK((w - w - w).counts() == -15);
  CHECK(fx::narrow(fx::shift_right<1>(w)).counts() == 7);
  CHECK(fx::round_upper(fx::shift_left<17>(fx::widen(Angle::from_word(W(5))))).counts() == 3);  // 2.5 -> 3
  CHECK(fx::relabel<std::ratio<360>, unit::deg>(fx::shift_right<1>(Angle::from_word(W(9)))).counts() == 4);
}

namespace {

// x * P / Q truncated toward zero, the value a rescale by P/Q must give.
template <std::int64_t P, std::int64_t Q>
std::int64_t truncated(std::int64_t x) {
  return x * P / Q;
}

template <class To, class From, std::int64_t P, std::int64_t Q>
void check_rescale_everywhere() {
  using FromRecorded = typename From::template with_policy<fx::recording>;
  fx::Context ctx(1);
  fx::Scope scope(ctx);
  long mismatches = 0, expected_overflows = 0;
  for (std::uint32_t bits = 0; bits <= sharp::word::kWordMask; ++bits) {
    const Word x = Word::from_bits(bits);
    const std::int64_t want = truncated<P, Q>(x.value());
    const bool overflow = want > sharp::word::kWordMax || want < -sharp::word::kWordMax;
    expected_overflows += overflow;
    const auto got = fx::rescale<typename To::scale>(From::from_word(x));
    STATIC_REQUIRE(std::is_same_v<decltype(got), const To>);
    if (!overflow && got.counts() != want) ++mismatches;
    static_cast<void>(fx::rescale<typename To::scale>(FromRecorded::from_word(x)));
  }
  CHECK(mismatches == 0);
  CHECK(ctx.overflow_count() == static_cast<std::uint64_t>(expected_overflows));
}

}  // namespace

TEST_CASE("rescale gives the truncated value and flags every overflow (all words)") {
  SECTION("x2 is a left shift") { check_rescale_everywhere<Angle720, Angle, 2, 1>(); }
  SECTION("/4 is a right shift") { check_rescale_everywhere<fx::Scaled<std::ratio<90>, unit::deg>, Angle, 1, 4>(); }
  SECTION("1000/360 = 25/9 is MULAL 25, DIVA 9") {
    check_rescale_everywhere<fx::Scaled<std::ratio<1000>, unit::deg>, Angle, 25, 9>();
  }
  SECTION("360/1000 = 9/25") { check_rescale_everywhere<Angle, fx::Scaled<std::ratio<1000>, unit::deg>, 9, 25>(); }
  SECTION("/3 widens and divides") { check_rescale_everywhere<fx::Scaled<std::ratio<120>, unit::deg>, Angle, 1, 3>(); }
  SECTION("x3 multiplies and narrows") {
    check_rescale_everywhere<fx::Scaled<std::ratio<1080>, unit::deg>, Angle, 3, 1>();
  }
  SECTION("rad/s at 20626.5 to deg/s-like 360: 720/41253") {
    using RateAt360 = fx::Scaled<std::ratio<360>, unit::rad_per_s>;
    check_rescale_everywhere<RateAt360, Rate, 720, 41253>();
  }
}

TEST_CASE("SCALN rounds to the nearest count and USCAL inverts it") {
  CHECK(fx::scaln<Angle>(5.0).counts() == 1800);
  CHECK(fx::scaln<Angle>(-5.0).counts() == -1800);
  CHECK(fx::scaln<Altitude>(0.125).counts() == 1);    // 0.5 count: halves away from zero
  CHECK(fx::scaln<Altitude>(-0.125).counts() == -1);
  CHECK(fx::scaln<Altitude>(0.124).counts() == 0);
  CHECK(fx::scaln<Altitude>(-0.01).word() == Word::plus_zero());  // never -0
  CHECK(fx::scaln<Position>(1000.0).counts() == 250);
  CHECK(fx::scaln<Rate>(1.0).counts() == 20627);       // 20626.5
  CHECK(fx::scaln<Rate>(-1.0).counts() == -20627);
  CHECK(fx::scaln<Altitude>(32767.75).counts() == sharp::word::kWordMax);
  CHECK(fx::uscal(Altitude::from_word(W(-6))) == -1.5);
  CHECK(fx::uscal(Rate::from_word(W(41253))) == 2.0);
  CHECK(fx::uscal(Angle::from_word(Word::minus_zero())) == 0.0);
  for (double deg = -364.0; deg <= 364.0; deg += 0.37) {
    const double back = fx::uscal(fx::scaln<Angle>(deg));
    CHECK(std::fabs(back - deg) <= 0.5 / 360.0 + 1e-12);
  }
}

TEST_CASE("SCALN refuses NaN, infinities and values beyond the word") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_MATCHES(fx::scaln<Angle>(std::nan("")), sharp::Error, Catch::Matchers::Message(
      "SCALN: nan deg at 360 counts per deg: not a number"));
  CHECK_THROWS_WITH(fx::scaln<Angle>(std::numeric_limits<double>::infinity()), Contains("not a finite value"));
  CHECK_THROWS_WITH(fx::scaln<Angle>(-std::numeric_limits<double>::infinity()), Contains("not a finite value"));
  CHECK_THROWS_WITH(fx::scaln<Altitude>(32767.9), Contains("131072 counts is outside the 18-bit word"));
  CHECK_THROWS_WITH(fx::scaln<Angle>(-400.0), Contains("-144000 counts is outside"));
  CHECK_THROWS_WITH(fx::scaln<Altitude>(1e308), Contains("outside the 18-bit word"));
  CHECK_THROWS_WITH(fx::scaln<Rate>(7.0, "ITHDOT"), Contains("SCALN ITHDOT: 7 rad/s at 41253/2 counts per rad/s"));

  static constexpr fx::Cell<Altitude> kIHCG{"IHCG", 1265};
  std::vector<Word> block(1400);
  auto IHCG = fx::bind<fx::untraced>(kIHCG, block);
  CHECK_THROWS_WITH(IHCG.scaln(1e6), Contains("SCALN IHCG: 1000000 ft at 4 counts per ft"));
  IHCG.scaln(50.25);
  CHECK(block[1264].value() == 201);
  CHECK(IHCG.uscal() == 50.25);
}

TEST_CASE("variables bind to 1-based cells of a common block") {
  static constexpr fx::Cell<Angle> kIPHI{"IPHI", 1249};
  static constexpr fx::Cell<Angle> kOutside{"IBEYOND", 1401};
  static constexpr fx::Cell<Angle> kZero{"IZERO", 0};
  std::vector<Word> block(1400);
  auto IPHI = fx::bind<fx::untraced>(kIPHI, block);
  IPHI = Angle::from_counts<-900>();
  CHECK(block[1248].value() == -900);
  CHECK(IPHI.read().counts() == -900);
  CHECK(IPHI.cell().name == "IPHI");
  CHECK(IPHI.cell().unit == "deg");
  CHECK(IPHI.cell().scale_num == 360);
  auto copy = IPHI;  // the same cell
  copy = Angle::from_counts<5>();
  CHECK(IPHI.read().counts() == 5);
  CHECK_THROWS_WITH(fx::bind<fx::untraced>(kOutside, block),
                    "IBEYOND is cell 1401, outside the 1400-word common block");
  CHECK_THROWS_AS(fx::bind<fx::untraced>(kZero, block), sharp::Error);
}
