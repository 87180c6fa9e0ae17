// Hand-checked cases of the 1819A arithmetic (the property tests cover the rest).
#include <catch2/catch.hpp>

#include "word/word.hpp"

using sharp::word::Word;
namespace w = sharp::word;

static Word W(int v) { return *Word::from_int(v); }

TEST_CASE("signed zeros follow the subtractive adder") {
  CHECK(w::add(Word::plus_zero(), Word::minus_zero()).value == Word::plus_zero());
  CHECK(w::add(Word::minus_zero(), Word::minus_zero()).value == Word::minus_zero());
  CHECK(w::add(W(w::kWordMax), Word::from_bits(0400000)).value == Word::plus_zero());
  CHECK(w::subtract(Word::minus_zero(), Word::plus_zero()).value == Word::minus_zero());
  CHECK(w::subtract(Word::minus_zero(), Word::minus_zero()).value == Word::plus_zero());
  CHECK(w::add(W(5), W(-5)).value == Word::plus_zero());
}

TEST_CASE("overflow wraps end-around and is reported") {
  const auto r = w::add(W(w::kWordMax), W(1));
  CHECK(r.overflow);
  CHECK(r.value.bits() == 0400000u);
  CHECK_FALSE(w::add(W(w::kWordMax), W(0)).overflow);
}

TEST_CASE("the LATINT constant -1800 is 4367 in the y field") {
  CHECK(w::constant_field(-1800) == 04367u);
  CHECK(w::sign_extend_constant(04367).bits() == 0774367u);
  CHECK(w::sign_extend_constant(04367).value() == -1800);
  CHECK_FALSE(w::constant_field(2048).has_value());
}

TEST_CASE("multiply and divide as LATINT uses them") {
  const auto p = w::multiply(W(-300), W(4000));
  CHECK(p.value() == -1200000);
  const auto q = w::divide(p, W(1000));
  CHECK(q.status == w::DivideStatus::ok);
  CHECK(q.quotient().value() == -1200);
  CHECK(w::divide(w::multiply(W(-1999), W(1)), W(1000)).remainder().value() == -999);
  CHECK(w::divide(p, Word::minus_zero()).status == w::DivideStatus::divide_by_zero);
  CHECK(w::divide(w::multiply(W(w::kWordMax), W(w::kWordMax)), W(2)).status ==
        w::DivideStatus::overflow);
}

TEST_CASE("right shifts truncate toward zero on negatives") {
  CHECK(w::shift_right(W(-1), 1) == Word::minus_zero());
  CHECK(w::shift_right(W(-7), 1).value() == -3);
  CHECK(w::shift_right(W(7), 1).value() == 3);
  CHECK(w::rotate_left(W(-3), 1).value() == -6);
}
