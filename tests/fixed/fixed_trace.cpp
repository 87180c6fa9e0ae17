// Overflow tracing, the trap policy, range instrumentation and operation counts.
#include <cstdint>
#include <map>
#include <ratio>
#include <source_location>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "fixed/fixed.hpp"
#include "isa/isa.hpp"

namespace fx = sharp::fixed;
namespace unit = sharp::fixed::unit;
namespace isa = sharp::isa;
using namespace fx::literals;
using sharp::word::Word;

namespace {

using Angle = fx::Scaled<std::ratio<360>, unit::deg>;
using Gain = fx::Scaled<std::ratio<1000>, unit::one>;

constexpr fx::Cell<Angle> kIPHCOM{"IPHCOM", 220};
constexpr fx::Cell<Angle> kIDELTA{"IDELTA", 221};
constexpr fx::Cell<Angle> kITEMP{"ITEMP", 222};
constexpr fx::Cell<Gain> kIGAIN{"IGAIN", 223};
constexpr fx::Routine kROLL{"ROLL"};

Word W(std::int64_t v) { return *Word::from_int(v); }

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// A small common block with the variables above bound for policy P.
template <class P>
struct Cells {
  std::vector<Word> block = std::vector<Word>(400);
  fx::Variable<Angle::with_policy<P>> IPHCOM = fx::bind<P>(kIPHCOM, block);
  fx::Variable<Angle::with_policy<P>> IDELTA = fx::bind<P>(kIDELTA, block);
  fx::Variable<Angle::with_policy<P>> ITEMP = fx::bind<P>(kITEMP, block);
  fx::Variable<Gain::with_policy<P>> IGAIN = fx::bind<P>(kIGAIN, block);
};

}  // namespace

TEST_CASE("an overflow record has the statement, the variable, the operands and the frame") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  v.IPHCOM.set_word(W(130000));
  v.IDELTA.set_word(W(2000));
  ctx.set_frame(42);
  std::uint_least32_t line = 0;
  {
    const fx::RoutineScope<fx::recording> routine{kROLL};
    line = std::source_location::current().line() + 1;
    v.IPHCOM = v.IPHCOM + v.IDELTA;
  }
  REQUIRE(ctx.overflows().size() == 1);
  const fx::Overflow& o = ctx.overflows()[0];
  CHECK(o.operation == fx::Operation::add);
  CHECK(o.where.line() == line);
  CHECK(ends_with(o.where.file_name(), "fixed_trace.cpp"));
  CHECK(o.variable == "IPHCOM");
  CHECK(o.lhs.value == 130000);
  CHECK(o.rhs.value == 2000);
  CHECK(o.binary);
  const auto machine = sharp::word::add(W(130000), W(2000));
  CHECK(o.result.bits == machine.value.bits());
  CHECK(o.frame == 42);
  CHECK(o.routine == "ROLL");
  // Record-and-continue: the variable holds the machine's own result.
  CHECK(v.IPHCOM.word() == machine.value);
  CHECK(o.describe() == "fixed_trace.cpp:" + std::to_string(line) +
                            ": IPHCOM: add 130000 (375720), 2000 (003720) leaves the 18-bit word; "
                            "machine result -130143 (401640) (frame 42, in ROLL)");
  CHECK(ctx.range("IPHCOM")->overflows == 1);
}

TEST_CASE("records are named after the variable their value is stored to") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  v.IPHCOM.set_word(W(100000));
  v.IDELTA.set_word(W(100000));
  v.IGAIN.set_word(W(1000));

  SECTION("through later operations, both overflows of one expression") {
    // Two overflowing operands joined by a subtract that does not overflow (-62143 - 62143).
    v.ITEMP = (v.IPHCOM + v.IDELTA) - (-v.IPHCOM - v.IDELTA) + Angle::with_policy<fx::recording>{};
    REQUIRE(ctx.overflows().size() == 2);
    for (const auto& o : ctx.overflows()) CHECK(o.variable == "ITEMP");
    CHECK(ctx.range("ITEMP")->overflows == 2);
  }
  SECTION("a value never stored stays unnamed") {
    const bool positive = v.IPHCOM + v.IDELTA > 0_c;
    CHECK_FALSE(positive);  // the machine's wrapped sum is negative
    REQUIRE(ctx.overflows().size() == 1);
    CHECK(ctx.overflows()[0].variable.empty());
    CHECK(ends_with(ctx.overflow_report(), "(not stored): add 100000 (303240), 100000 (303240) leaves the 18-bit "
                                           "word; machine result -62143 (606500) (frame 0)\n"));
  }
  SECTION("a value stored twice keeps the first name") {
    const auto sum = v.IPHCOM + v.IDELTA;
    v.ITEMP = sum;
    v.IPHCOM = sum;
    REQUIRE(ctx.overflows().size() == 1);
    CHECK(ctx.overflows()[0].variable == "ITEMP");
  }
  SECTION("divide overflow and division by zero") {
    v.ITEMP = (v.IPHCOM * v.IGAIN) / v.IGAIN;
    CHECK(ctx.overflows().empty());
    v.IGAIN.set_word(W(2000));
    v.ITEMP = (v.IPHCOM * v.IGAIN) / 1000_c;
    REQUIRE(ctx.overflows().size() == 1);
    CHECK(ctx.overflows()[0].operation == fx::Operation::divide);
    CHECK(ctx.overflows()[0].lhs.value == 200000000);
    CHECK(ctx.overflows()[0].lhs.wide);
    CHECK(ctx.overflows()[0].rhs.value == 1000);
    CHECK(ctx.overflows()[0].variable == "ITEMP");
    v.IGAIN.set_word(Word::minus_zero());
    v.ITEMP = (v.IPHCOM * v.IGAIN) / v.IGAIN;
    REQUIRE(ctx.overflows().size() == 2);
    CHECK(ctx.overflows()[1].operation == fx::Operation::divide_by_zero);
    CHECK(ctx.overflows()[1].rhs.bits == Word::minus_zero().bits());
  }
  SECTION("left shifts, narrowing and 36-bit sums") {
    v.ITEMP = fx::relabel<std::ratio<360>, unit::deg>(fx::shift_left<1>(v.IPHCOM));
    v.ITEMP = fx::narrow(fx::widen(v.IPHCOM) + fx::widen(v.IDELTA));
    const auto big = fx::shift_left<18>(fx::widen(v.IPHCOM));
    v.ITEMP = fx::narrow(fx::shift_right<18>(big + big));
    REQUIRE(ctx.overflows().size() == 3);
    CHECK(ctx.overflows()[0].operation == fx::Operation::shift_left);
    CHECK_FALSE(ctx.overflows()[0].binary);
    CHECK(ctx.overflows()[1].operation == fx::Operation::narrow);
    CHECK(ctx.overflows()[1].lhs.value == 200000);
    CHECK(ctx.overflows()[2].operation == fx::Operation::add);
    CHECK(ctx.overflows()[2].result.wide);
    CHECK(ctx.overflows()[2].describe().find("leaves the 36-bit accumulator") != std::string::npos);
  }
}

TEST_CASE("the record keeps a bounded number of records and counts the rest") {
  fx::Context ctx(3);
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  v.IPHCOM.set_word(W(100000));
  for (int i = 0; i < 5; ++i) v.ITEMP = v.IPHCOM + v.IPHCOM;
  CHECK(ctx.overflows().size() == 3);
  CHECK(ctx.overflow_count() == 5);
  CHECK(ends_with(ctx.overflow_report(), "... and 2 more overflows (not kept)\n"));
}

TEST_CASE("the trap policy throws at the overflowing operation") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::trapping> v;
  v.IPHCOM.set_word(W(130000));
  v.IDELTA.set_word(W(2000));
  ctx.set_frame(7);
  std::uint_least32_t line = 0;
  try {
    line = std::source_location::current().line() + 1;
    v.ITEMP = v.IPHCOM + v.IDELTA;
    FAIL("no trap");
  } catch (const fx::OverflowTrap& trap) {
    CHECK(trap.overflow().where.line() == line);
    CHECK(trap.overflow().lhs.value == 130000);
    CHECK(trap.overflow().frame == 7);
    CHECK(std::string(trap.what()).find("overflow trap: fixed_trace.cpp:" + std::to_string(line)) == 0);
  }
  CHECK(v.ITEMP.word() == Word::plus_zero());  // the store never happened
  CHECK(ctx.overflows().size() == 1);
}

TEST_CASE("a trap needs no context when nothing else is instrumented") {
  using TrapOnly = fx::Policy<fx::OnOverflow::trap, false>;
  REQUIRE(fx::Context::current() == nullptr);
  CHECK_THROWS_AS(Angle::with_policy<TrapOnly>::from_counts<131071>() + Angle::with_policy<TrapOnly>::from_counts<1>(),
                  fx::OverflowTrap);
  CHECK_NOTHROW(Angle::with_policy<TrapOnly>::from_counts<131070>() + Angle::with_policy<TrapOnly>::from_counts<1>());
}

TEST_CASE("instrumented code outside a scope is an error, not a silent loss") {
  Cells<fx::recording> v;
  CHECK(fx::Context::current() == nullptr);
  CHECK_THROWS_WITH(v.IPHCOM = v.IDELTA, Catch::Matchers::Contains("no trace context"));
}

TEST_CASE("ranges record the minimum, maximum and headroom of each variable") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  for (int x : {-1800, 25, 1799, -7}) v.ITEMP = Angle::with_policy<fx::recording>::from_word(W(x));
  v.IPHCOM.set_word(W(131071));
  v.IDELTA = v.IPHCOM;
  const fx::Range* r = ctx.range("ITEMP");
  REQUIRE(r != nullptr);
  CHECK(r->min == -1800);
  CHECK(r->max == 1799);
  CHECK(r->writes == 4);
  CHECK(r->reads == 0);
  CHECK(r->headroom_bits() == 6);  // 1800 needs 11 of the 17 magnitude bits
  CHECK(r->cell == 222);
  CHECK(r->unit == "deg");
  CHECK(ctx.range("IPHCOM")->reads == 1);
  CHECK(ctx.range("IPHCOM")->headroom_bits() == 0);
  CHECK(ctx.range("IDELTA")->max == 131071);
  CHECK(ctx.range("IGAIN") == nullptr);  // never touched
  const std::string table = ctx.range_report();
  CHECK(table.find("ITEMP      222       360 deg         -1800     1799           -5       4.9972        6         0") !=
        std::string::npos);
}

namespace {

std::uint64_t micros_of(std::initializer_list<std::pair<const char*, unsigned>> instructions) {
  std::uint64_t total = 0;
  for (auto [mnemonic, k] : instructions) total += isa::reference_micros(*isa::find(mnemonic), k);
  return total;
}

}  // namespace

TEST_CASE("operation counts follow the cost model and give an 1819A time") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  v.IPHCOM.set_word(W(-300));
  v.IDELTA.set_word(W(40));
  v.IGAIN.set_word(W(1500));
  {
    const fx::RoutineScope<fx::recording> routine{kROLL};
    v.ITEMP = v.IPHCOM + (v.IDELTA * v.IGAIN) / 1000_c;  // ENTAL MULAL DIVA ADDAL STRAL
    v.ITEMP = v.ITEMP - Angle::with_policy<fx::recording>::from_counts<5>();  // ENTAL ADDALK STRAL
    v.ITEMP = Angle::with_policy<fx::recording>{};                             // STRZ
    v.IDELTA = fx::rescale<std::ratio<360>>(fx::shift_right<3>(v.IPHCOM)) - v.IPHCOM;
  }
  const fx::OpCounts* c = ctx.counts("ROLL");
  REQUIRE(c != nullptr);
  CHECK(c->calls() == 1);
  // The last statement: ENTAL, RSHAL 3, the rescale back by LSHAL 3, SUBAL, STRAL.
  CHECK(c->count(*isa::find("ENTAL")) == 3);
  CHECK(c->count(*isa::find("MULAL")) == 1);
  CHECK(c->count(*isa::find("DIVA")) == 1);
  CHECK(c->count(*isa::find("ADDAL")) == 1);
  CHECK(c->count(*isa::find("ADDALK")) == 1);
  CHECK(c->count(*isa::find("STRAL")) == 3);
  CHECK(c->count(*isa::find("STRZ")) == 1);
  CHECK(c->count(*isa::find("RSHAL")) == 1);
  CHECK(c->count(*isa::find("LSHAL")) == 1);
  CHECK(c->count(*isa::find("SUBAL")) == 1);
  CHECK(c->count(fx::OpClass::load) == 3);
  CHECK(c->count(fx::OpClass::store) == 4);
  CHECK(c->count(fx::OpClass::add) == 3);
  CHECK(c->count(fx::OpClass::multiply) == 1);
  CHECK(c->count(fx::OpClass::divide) == 1);
  CHECK(c->count(fx::OpClass::shift) == 2);
  CHECK(c->count(fx::OpClass::call) == 2);  // RJP in, IJP out
  CHECK(c->reference_micros() ==
        micros_of({{"RJP", 0}, {"IJP", 0}, {"ENTAL", 0}, {"MULAL", 0}, {"DIVA", 0}, {"ADDAL", 0}, {"STRAL", 0},
                   {"ENTAL", 0}, {"ADDALK", 0}, {"STRAL", 0}, {"STRZ", 0}, {"ENTAL", 0}, {"RSHAL", 3},
                   {"LSHAL", 3}, {"SUBAL", 0}, {"STRAL", 0}}));
  CHECK(ctx.counts("(top level)") == nullptr);
  v.ITEMP = v.IDELTA;
  REQUIRE(ctx.counts("(top level)") != nullptr);
  CHECK(ctx.counts("(top level)")->count(fx::OpClass::load) == 1);
  CHECK(ctx.count_report().find("ROLL: 1 call(s)") == 0);
}

TEST_CASE("the spill, complement and widen rules") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::recording> v;
  v.IPHCOM.set_word(W(10));
  v.IDELTA.set_word(W(3));
  const auto& top = [&] { return *ctx.counts("(top level)"); };
  v.ITEMP = (v.IPHCOM + v.IDELTA) + (v.IPHCOM - v.IDELTA);  // ENTAL ADDAL, ENTAL SUBAL, STRAL spill, ADDAL, STRAL
  CHECK(top().count(*isa::find("STRAL")) == 2);
  CHECK(top().count(*isa::find("ENTAL")) == 2);
  v.ITEMP = v.IPHCOM - (v.IDELTA + v.IDELTA);  // ENTAL ADDAL, CPAL, ADDAL, STRAL
  CHECK(top().count(*isa::find("CPAL")) == 1);
  v.ITEMP = fx::widen(v.IPHCOM) / 1_c;  // ENTAU, RSHA 18, DIVA, STRAL
  CHECK(top().count(*isa::find("ENTAU")) == 1);
  CHECK(top().count(*isa::find("RSHA")) == 1);
  CHECK(top().count(*isa::find("DIVA")) == 1);
  CHECK(top().reference_micros() >= isa::reference_micros(*isa::find("RSHA"), 18));
}

TEST_CASE("scopes nest and every thread traces into its own context") {
  fx::Context outer, inner;
  {
    fx::Scope a(outer);
    CHECK(fx::Context::current() == &outer);
    {
      fx::Scope b(inner);
      CHECK(fx::Context::current() == &inner);
    }
    CHECK(fx::Context::current() == &outer);
  }
  CHECK(fx::Context::current() == nullptr);

  const auto run = [](int start) {
    fx::Context ctx;
    fx::Scope scope(ctx);
    Cells<fx::recording> v;
    for (int i = 0; i < 2000; ++i) {
      ctx.set_frame(static_cast<std::uint64_t>(i));
      v.IPHCOM.set_word(W(start + 40 * i));
      v.ITEMP = v.IPHCOM + v.IPHCOM;
    }
    return ctx.overflow_report() + ctx.range_report() + ctx.count_report();
  };
  std::string first, second;
  std::thread t1([&] { first = run(0); });
  std::thread t2([&] { second = run(0); });
  t1.join();
  t2.join();
  CHECK(first == second);
  CHECK(first == run(0));
  CHECK(first.find("IPHCOM") != std::string::npos);
}

TEST_CASE("the counted policy keeps ranges and counts and reports no overflow") {
  fx::Context ctx;
  fx::Scope scope(ctx);
  Cells<fx::counted> v;
  v.IPHCOM.set_word(W(100000));
  v.ITEMP = v.IPHCOM + v.IPHCOM;
  CHECK(v.ITEMP.word() == sharp::word::add(W(100000), W(100000)).value);  // the machine's wrap
  CHECK(ctx.overflow_count() == 0);
  CHECK(ctx.range("ITEMP")->writes == 1);
  CHECK(ctx.counts("(top level)")->count(fx::OpClass::add) == 1);
  STATIC_REQUIRE_FALSE(fx::counted::locates);
  STATIC_REQUIRE(fx::recording::locates);
}
