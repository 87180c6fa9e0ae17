// The generic common-block description: validation, lookup, address allocation, conversions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "common/common_block.hpp"
#include "support/error.hpp"

using sharp::common::AddressPlan;
using sharp::common::CellSpec;
using sharp::common::CommonBlock;
using sharp::word::Word;
using Catch::Contains;

namespace {

CellSpec cell(std::string_view name, int number, std::uint32_t address = 0) {
  CellSpec s;
  s.name = name;
  s.cell = number;
  s.address = address;
  s.unit = "counts";
  s.scale_known = false;
  return s;
}
CellSpec array(std::string_view name, int first, int count, std::uint32_t address = 0) {
  CellSpec s = cell(name, first, address);
  s.count = count;
  return s;
}
CellSpec alias(std::string_view name, std::string_view target, int index, std::uint32_t address = 0) {
  CellSpec s;
  s.name = name;
  s.alias_of = target;
  s.alias_index = index;
  s.address = address;
  return s;
}
CellSpec scaled(CellSpec s, std::intmax_t num, std::intmax_t den, std::string_view unit) {
  s.scale_num = num;
  s.scale_den = den;
  s.unit = unit;
  s.scale_known = true;
  return s;
}

// A small block like the STL's: a scalar, an array with a reported element, aliases.
std::vector<CellSpec> sample() {
  return {scaled(cell("IPHCOM", 20, 012003), 360, 1, "deg"), scaled(array("IDZG", 30, 14), 360, 1, "deg"),
          alias("IDZG5", "IDZG", 5, 011161), cell("IAX", 6), cell("IQ", 1), alias("IQQ", "IQ", 0),
          scaled(cell("ITHDOT", 50), 41253, 2, "rad/s")};
}

CommonBlock build(std::vector<CellSpec> cells, AddressPlan plan = {}) {
  return CommonBlock("STL", 100, std::move(cells), plan);
}

void check_refused(std::vector<CellSpec> cells, const std::string& message, AddressPlan plan = {}) {
  CAPTURE(message);
  CHECK_THROWS_WITH(build(std::move(cells), plan), Contains(message));
}

}  // namespace

TEST_CASE("a common block refuses a description that contradicts itself") {
  check_refused({cell("IA1", 1), cell("IA1", 2)}, "STL common: IA1 is named twice (cell 1 and cell 2)");
  check_refused({cell("IA1", 1), alias("IA1", "IA1", 0)}, "IA1 is named twice");
  check_refused({array("IZG", 10, 5), cell("IX", 12)}, "IX (cell 12) overlaps IZG (cells 10..14)");
  check_refused({array("IZG", 10, 5), array("IZN", 14, 2)}, "IZN (cells 14..15) overlaps IZG (cells 10..14)");
  check_refused({cell("IX", 101)}, "IX is cell 101, outside the block's cells 1..100");
  check_refused({cell("IX", 0)}, "outside the block's cells");
  check_refused({array("IW", 95, 10)}, "IW is cells 95..104, outside the block's cells 1..100");
  check_refused({cell("IX", 1, 011000), cell("IY", 2, 011000)}, "IX at 011000 and IY at 011000 share a word");
  check_refused({array("IW", 1, 4, 011000), cell("IY", 9, 011003)}, "IW at 011000 and IY at 011003 share a word");
  check_refused({cell("IX", 1, 0100000)}, "IX at 100000 runs beyond the memory of 32768 words");
  check_refused({alias("IQ", "INONE", 0)}, "IQ is an alias of INONE, which is not a cell or array");
  check_refused({array("IZG", 10, 5), alias("IZG9", "IZG", 9)}, "IZG9 is IZG(9), outside IZG(1..5)");
  check_refused({cell("IX", 3), alias("IX2", "IX", 2)}, "IX2 is another name of the scalar IX: its index is 0, not 2");
  check_refused({array("IZG", 10, 5, 011000), alias("IZG5", "IZG", 5, 011200)},
                "IZG5 at 011200 puts IZG at 011174, but IZG is given at 011000");
  check_refused({scaled(cell("IX", 1), 0, 1, "deg")}, "IX has the scale 0/1");
  CellSpec unitless = cell("IX", 1);
  unitless.unit = {};
  check_refused({unitless}, "IX has no unit");
  check_refused({scaled(cell("IX", 1), 4, 1, "counts")}, "IX is marked scaled, but its unit is counts");
  CellSpec unknown = scaled(cell("IX", 1), 1, 1, "ft");
  unknown.scale_known = false;
  check_refused({unknown}, "IX is marked without a scale, but its unit is ft");
  CellSpec counted = cell("IX", 1);
  counted.scale_num = 4;
  check_refused({counted}, "IX holds counts, but the scale 4/1 is given");
  check_refused({cell("1X", 1)}, "'1X' is not a FORTRAN name");
  check_refused({cell("ITOOLONG", 1)}, "'ITOOLONG' is not a FORTRAN name");
}

TEST_CASE("a common block refuses labels the 1819A tools could not use") {
  CellSpec s = cell("IAL", 6);
  check_refused({s}, "the label 'AL' of IAL names a register");
  s.label = "LOK";
  check_refused({s}, "the label 'LOK' of IAL is not an 1819A symbol");
  s.label = "9A";
  check_refused({s}, "is not an 1819A symbol");
  CellSpec x = cell("IX", 1);
  x.label = "Y";
  check_refused({x, cell("IY", 2)}, "the label Y is given to IX and IY");
  CellSpec z = cell("IZ", 3);
  z.label = "IX";
  check_refused({cell("IX", 1), z}, "the label IX of IZ is the name of IX");
}

TEST_CASE("cells are found by name, alias, element, label and number") {
  const CommonBlock b = build(sample());
  REQUIRE(b.find("IPHCOM") != nullptr);
  CHECK(b.find("IPHCOM")->cell == 20);
  const CellSpec* dzg5 = b.find("IDZG5");
  REQUIRE(dzg5 != nullptr);
  CHECK(dzg5->is_alias());
  CHECK(dzg5->cell == 34);
  CHECK(dzg5->address == 011161);
  CHECK(dzg5->scale_num == 360);
  CHECK(dzg5->unit == "deg");
  CHECK(b.find("IDZG(5)") == b.find("IDZG"));
  CHECK(b.find("IDZG(14)") == b.find("IDZG"));
  CHECK(b.find("IDZG(15)") == nullptr);
  CHECK(b.find("IDZG(0)") == nullptr);
  CHECK(b.find("IDZG(x)") == nullptr);
  CHECK(b.find("IPHCOM(1)") == nullptr);  // a scalar has no elements
  CHECK(b.find("PHCOM") == b.find("IPHCOM"));  // the default label
  CHECK(b.find("DZG5") == dzg5);
  CHECK(b.find("NOWHERE") == nullptr);
  CHECK(b.find("IQQ")->cell == 1);

  CHECK(b.covering(30) == b.find("IDZG"));
  CHECK(b.covering(43) == b.find("IDZG"));
  CHECK(b.covering(44) == nullptr);
  CHECK(b.covering(29) == nullptr);
  CHECK(b.covering(0) == nullptr);
  CHECK(b.covering(1) == b.find("IQ"));

  CHECK(b.address(30) == 011155);  // the array's base, from IDZG5 = IDZG(5) at 011161
  CHECK(b.address(34) == 011161);
  CHECK(b.address(43) == 011172);
  CHECK(b.find("IDZG")->address_from_report);
  CHECK_THROWS_WITH(b.address(44), "STL common: no named cell covers IA(44)");

  // A copy finds its own cells.
  const CommonBlock copy = b;
  const auto inside = [](const CellSpec* s, std::span<const CellSpec> all) {
    return s >= all.data() && s < all.data() + all.size();
  };
  CHECK(inside(copy.find("IPHCOM"), copy.cells()));
  CHECK(inside(copy.find("IDZG5"), copy.aliases()));
  CHECK(inside(copy.find("DZG"), copy.cells()));

  // cells() is sorted by cell number and holds no alias; aliases() holds them all.
  std::vector<int> numbers;
  for (const CellSpec& c : b.cells()) numbers.push_back(c.cell);
  CHECK(numbers == std::vector<int>{1, 6, 20, 30, 50});
  CHECK(b.aliases().size() == 2);
}

TEST_CASE("allocation: report addresses kept, the rest first fit in cell order, runs of numbers together, deterministic") {
  AddressPlan plan;
  plan.windows = {{0100, 0117}};  // 16 words
  // A report address inside the window is skipped; an array needs a run of free words.
  std::vector<CellSpec> cells = {cell("IA1", 1), array("IAR", 2, 4), cell("IA6", 6, 010102), cell("IA7", 7),
                                 array("IBR", 8, 3), cell("IA11", 11, 012003)};
  const CommonBlock b = build(cells, plan);
  // IA1 and IAR (cells 1..5) are a run of numbers, as are IA7 and IBR (7..10): each takes consecutive
  // words, first fit. 010100..010101 are free but 010102 is taken: the first run starts after it.
  CHECK(b.find("IA1")->address == 010103);
  CHECK(b.find("IAR")->address == 010104);
  CHECK(b.find("IA6")->address == 010102);
  CHECK(b.find("IA7")->address == 010110);
  CHECK(b.find("IBR")->address == 010111);
  CHECK(b.find("IA11")->address == 012003);  // outside the window: kept as given
  CHECK_FALSE(b.find("IA1")->address_from_report);
  CHECK(b.find("IA6")->address_from_report);

  // The order of the description does not matter.
  std::mt19937 rng(1975);
  for (int round = 0; round < 20; ++round) {
    std::shuffle(cells.begin(), cells.end(), rng);
    const CommonBlock again = build(cells, plan);
    for (const CellSpec& c : b.cells()) CHECK(again.find(c.name)->address == c.address);
  }

  cells.push_back(array("IFULL", 20, 7));  // 16 - 10 = 6 words left
  check_refused(cells, "no room for IFULL (7 words) in offsets 0100..0117 of bank 1", plan);
  plan.windows = {{0100, 010000}};
  check_refused({cell("IX", 1)}, "the allocation window 100..10000 is not inside a bank of 4096 words", plan);
  plan.windows = {{0100, 0117}, {0110, 0130}};
  check_refused({cell("IX", 1)}, "the allocation windows 100..117 and 110..130 overlap", plan);

  // An array does not straddle two windows: it takes the first window with room for it.
  plan.windows = {{0100, 0103}, {0104, 0117}};
  const CommonBlock split = build({array("IAR", 1, 3), array("IBR", 5, 3)}, plan);
  CHECK(split.find("IAR")->address == 010100);
  CHECK(split.find("IBR")->address == 010104);
  // A run of numbers (IAR 1..3, IBR 4..6) takes one window when one has room for it ...
  const CommonBlock run = build({array("IAR", 1, 3), array("IBR", 4, 3)}, plan);
  CHECK(run.find("IAR")->address == 010104);
  CHECK(run.find("IBR")->address == 010107);
  // ... and is placed cell by cell when none has.
  const CommonBlock long_run = build({array("IAR", 1, 3), array("IBR", 4, 12)}, plan);
  CHECK(long_run.find("IAR")->address == 010100);
  CHECK(long_run.find("IBR")->address == 010104);
  check_refused({array("IBIG", 1, 15)}, "no room for IBIG (15 words) in offsets 0100..0103, 0104..0117 of bank 1", plan);
}

TEST_CASE("to_word and to_physical convert by the covering cell's scale") {
  const CommonBlock b = build(sample());
  CHECK(b.find("ITHDOT")->lsb() == 2.0 / 41253.0);
  CHECK(b.find("IPHCOM")->lsb() == 1.0 / 360.0);
  CHECK(b.to_word(20, 5.0).value() == 1800);
  CHECK(b.to_word(20, -5.0).value() == -1800);
  CHECK(b.to_word(20, 0.5 / 360.0).value() == 1);    // halves round away from zero
  CHECK(b.to_word(20, -0.5 / 360.0).value() == -1);
  CHECK(b.to_word(20, 0.49 / 360.0).value() == 0);
  CHECK(b.to_physical(20, *Word::from_int(1800)) == 5.0);
  CHECK(b.to_physical(34, *Word::from_int(-360)) == -1.0);  // an element, by its array's scale
  CHECK(b.to_physical(50, *Word::from_int(41253)) == 2.0);
  CHECK(b.to_physical(6, *Word::from_int(-77)) == -77.0);   // no scale given: counts
  for (int counts = -131071; counts <= 131071; counts += 997) {
    const Word w = *Word::from_int(counts);
    CHECK(b.to_word(20, b.to_physical(20, w)) == w);
    CHECK(b.to_word(50, b.to_physical(50, w)) == w);
  }

  bool saturated = false;
  CHECK(b.to_word(20, 364.0, &saturated).value() == 131040);
  CHECK_FALSE(saturated);
  CHECK(b.to_word(20, 365.0, &saturated).value() == sharp::word::kWordMax);
  CHECK(saturated);
  CHECK(b.to_word(20, -1e9, &saturated).value() == -sharp::word::kWordMax);
  CHECK(saturated);
  CHECK(b.to_word(20, -std::numeric_limits<double>::infinity(), &saturated).value() == -sharp::word::kWordMax);
  CHECK(saturated);
  CHECK_THROWS_WITH(b.to_word(20, std::nan("")), "STL common: IPHCOM (IA(20)): the value is not a number");
  CHECK_THROWS_AS(b.to_word(44, 1.0), sharp::Error);
  CHECK_THROWS_AS(b.to_physical(44, Word{}), sharp::Error);
}

TEST_CASE("the include has one EQU per cell, array and alias, in cell order") {
  sharp::common::Declaration d;
  d.origin = "GENERATED FOR A TEST\nSECOND LINE";
  const CommonBlock b("STL", 100, sample(), {}, d);
  const std::string inc = b.assembler_include();
  CHECK_THAT(inc, Contains("3  GENERATED FOR A TEST\n3  SECOND LINE\n"));
  CHECK_THAT(inc, Contains("3  COMMON /STL/ IA(100)"));
  const auto at = [&](std::string_view s) { return inc.find(s); };
  CHECK(at("Q        EQU'010100          IA(1)         IQ") != std::string::npos);
  CHECK(at("QQ       EQU'010100          IA(1)         IQQ=IQ") != std::string::npos);
  CHECK(at("PHCOM    EQU'012003          IA(20)        IPHCOM          360 PER DEG") != std::string::npos);
  CHECK(at("DZG      EQU'011155          IA(30-43)     IDZG(14)        360 PER DEG") != std::string::npos);
  CHECK(at("DZG5     EQU'011161          IA(34)        IDZG5=IDZG(5)   360 PER DEG") != std::string::npos);
  CHECK(at("THDOT    EQU'") != std::string::npos);
  CHECK_THAT(inc, Contains("IA(50)        ITHDOT          41253/2 PER RAD/S"));
  CHECK_THAT(inc, Contains("IA(6)         IAX             SCALE NOT GIVEN\n"));
  CHECK(at("Q        EQU") < at("QQ       EQU"));
  CHECK(at("QQ       EQU") < at("AX       EQU"));
  CHECK(at("DZG      EQU") < at("DZG5     EQU"));
  CHECK(at("DZG5     EQU") < at("THDOT    EQU"));
}
