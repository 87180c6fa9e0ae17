// LATINT in NEWFI form computes what the FORTRAN of Fig. 2.3 computes.
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "avionics-fixed/latint.hpp"
#include "avionics-fixed/stl.hpp"

namespace fx = sharp::fixed;
namespace af = sharp::avionics_fixed;
using sharp::word::Word;

namespace {

// The FORTRAN's variables, as host integers.
struct Latint {
  std::int32_t IAL, IDZG5, ILATD2, IHRNAV, IPHCOM, IZG5;
};

// A plain-integer transliteration of Fig. 2.3. FORTRAN integer division truncates toward zero, as
// C++'s does. The product is formed in 64 bits: the 1819A's is 36 bits, where the IBM 360's
// INTEGER*4 would have overflowed beyond 2^31.
void latint_fortran(Latint& v) {
  v.IDZG5 = v.IAL;
  v.IPHCOM = v.IPHCOM + static_cast<std::int32_t>(std::int64_t{v.IZG5} * v.ILATD2 / 1000);
  v.IAL = std::abs(v.IPHCOM) - 1800;
  if ((v.IAL > 0) || (v.IHRNAV == 0)) v.IDZG5 = 0;
}

// Whether the FORTRAN's arithmetic stays inside the 18-bit words the 1819A computes in.
bool fits_the_machine(const Latint& in) {
  const std::int64_t q = std::int64_t{in.IZG5} * in.ILATD2 / 1000;
  const std::int64_t phicom = in.IPHCOM + q;
  const std::int64_t ial = (phicom < 0 ? -phicom : phicom) - 1800;
  return std::abs(q) <= sharp::word::kWordMax && std::abs(phicom) <= sharp::word::kWordMax &&
         std::abs(ial) <= sharp::word::kWordMax;
}

void set(sharp::stl::StlCommon& stl, int cell, std::int32_t v) {
  stl[static_cast<std::size_t>(cell) - 1] = *Word::from_int(v);
}
std::int32_t get(const sharp::stl::StlCommon& stl, int cell) { return stl[static_cast<std::size_t>(cell) - 1].value(); }

sharp::stl::StlCommon load(const Latint& in) {
  namespace cell = sharp::stl;
  sharp::stl::StlCommon stl{};
  set(stl, cell::IAL.number, in.IAL);
  set(stl, cell::IDZG5.number, in.IDZG5);
  set(stl, cell::ILATD2.number, in.ILATD2);
  set(stl, cell::IHRNAV.number, in.IHRNAV);
  set(stl, cell::IPHCOM.number, in.IPHCOM);
  set(stl, cell::IZG5.number, in.IZG5);
  return stl;
}

Latint unload(const sharp::stl::StlCommon& stl) {
  namespace cell = sharp::stl;
  return {get(stl, cell::IAL.number),    get(stl, cell::IDZG5.number),  get(stl, cell::ILATD2.number),
          get(stl, cell::IHRNAV.number), get(stl, cell::IPHCOM.number), get(stl, cell::IZG5.number)};
}

std::string text(const Latint& v) {
  return "IAL " + std::to_string(v.IAL) + " IDZG5 " + std::to_string(v.IDZG5) + " ILATD2 " +
         std::to_string(v.ILATD2) + " IHRNAV " + std::to_string(v.IHRNAV) + " IPHCOM " +
         std::to_string(v.IPHCOM) + " IZG5 " + std::to_string(v.IZG5);
}

bool same(const Latint& a, const Latint& b) {
  return a.IAL == b.IAL && a.IDZG5 == b.IDZG5 && a.ILATD2 == b.ILATD2 && a.IHRNAV == b.IHRNAV &&
         a.IPHCOM == b.IPHCOM && a.IZG5 == b.IZG5;
}

template <class P>
Latint run_newfi(const Latint& in) {
  sharp::stl::StlCommon stl = load(in);
  af::latint<P>(stl);
  return unload(stl);
}

// Runs the three policies on `in` and checks each against the FORTRAN.
void check_against_fortran(const Latint& in) {
  Latint want = in;
  latint_fortran(want);
  INFO("inputs " << text(in) << "\nFORTRAN " << text(want));
  fx::Context ctx;
  fx::Scope scope(ctx);
  const Latint plain = run_newfi<fx::untraced>(in);
  const Latint recorded = run_newfi<fx::recording>(in);
  const Latint trapped = run_newfi<fx::trapping>(in);
  CHECK(same(plain, want));
  CHECK(same(recorded, want));
  CHECK(same(trapped, want));
  CHECK(ctx.overflows().empty());
}

}  // namespace

TEST_CASE("LATINT computes what the FORTRAN computes on hand-picked inputs") {
  // {IAL, IDZG5, ILATD2, IHRNAV, IPHCOM, IZG5}
  const Latint cases[] = {
      {100, 0, 2000, 1, -1000, 300},        // negative PHICOM within 5 degrees: DZG5 = AL
      {100, 0, 2000, 1, -4000, 300},        // negative PHICOM beyond 5 degrees: cleared
      {100, 0, 2000, 0, -1000, 300},        // HORNAV off: cleared
      {-77, 5, 1000, 1, 1800, 0},           // |PHICOM| = 1800 exactly: .GT. is false, kept
      {-77, 5, 1000, 1, -1800, 0},          // the same, negative
      {-77, 5, 1000, 1, 1801, 0},           // one count beyond: cleared
      {-77, 5, 1000, 1, -1801, 0},
      {-77, 5, 1000, 1, 1799, 0},
      {12, 0, 1000, 1, 1500, 300},          // PHICOM reaches exactly 1800 through the update
      {12, 0, -1000, 1, -1500, 300},        // ... and exactly -1800
      {12, 0, 1, 1, 0, -1999},              // -1999/1000 truncates to -1, not -2
      {12, 0, 1, 1, 0, 1999},
      {12, 0, 1, 1, 0, -1},                 // the quotient is -0; PHICOM stays +0
      {12, 0, -131071, 1, 0, 1000},         // the largest quotients
      {12, 0, 131071, 1, -131071, 1000},
      {0, 9, 0, 1, 131071, 0},              // the largest PHICOM: AL = 129271
      {0, 9, 500, 1, -131071, 0},
  };
  for (const Latint& in : cases) {
    REQUIRE(fits_the_machine(in));
    check_against_fortran(in);
  }
}

TEST_CASE("LATINT computes what the FORTRAN computes on random inputs") {
  std::mt19937_64 rng(0x1A71'7000'0000'1975ull);
  const auto draw = [&](std::int32_t magnitude) {
    const auto span = static_cast<std::uint64_t>(2 * magnitude + 1);
    return static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % span) - magnitude);
  };
  int checked = 0;
  while (checked < 20000) {
    // Mostly operational magnitudes (roll commands within +-30 degrees), some full-range words.
    const bool wide = rng() % 4 == 0;
    const Latint in{draw(sharp::word::kWordMax), draw(sharp::word::kWordMax), draw(wide ? 131071 : 3000),
                    static_cast<std::int32_t>(rng() % 3) - 1, draw(wide ? 131071 : 10800),
                    draw(wide ? 131071 : 10800)};
    if (!fits_the_machine(in)) continue;
    check_against_fortran(in);
    ++checked;
  }
}

TEST_CASE("LATINT beyond the word: the NEWFI records what the FORTRAN does not see") {
  const Latint in{100, 0, 1000, 1, 130000, 30000};  // PHICOM + 30000 leaves the word
  Latint fortran = in;
  latint_fortran(fortran);
  CHECK(fortran.IPHCOM == 160000);  // the host's 32 bits hold it

  fx::Context ctx;
  fx::Scope scope(ctx);
  ctx.set_frame(3);
  const Latint got = run_newfi<fx::recording>(in);
  const auto machine = sharp::word::add(*Word::from_int(130000), *Word::from_int(30000));
  CHECK(got.IPHCOM == machine.value.value());  // the 1819A's end-around result, -102143
  CHECK(got.IPHCOM == -102143);
  REQUIRE(ctx.overflows().size() == 1);
  const fx::Overflow& o = ctx.overflows()[0];
  CHECK(o.variable == "IPHCOM");
  CHECK(o.routine == "LATINT");
  CHECK(o.frame == 3);
  CHECK(o.lhs.value == 130000);
  CHECK(o.rhs.value == 30000);
  CHECK(std::string(o.where.file_name()).find("latint.hpp") != std::string::npos);
  CHECK_THROWS_AS(run_newfi<fx::trapping>(in), fx::OverflowTrap);
}

TEST_CASE("LATINT's cells, ranges and operation counts") {
  namespace cell = sharp::stl;
  CHECK(cell::IPHCOM.number == 220);
  CHECK(cell::IZG5.number == 651);
  CHECK(cell::IDZG5.number == 534);
  CHECK(cell::IPHCOM.scale_num == 360);
  CHECK(cell::ILATD2.scale_num == 1000);

  fx::Context ctx;
  fx::Scope scope(ctx);
  // Negative PHICOM within 5 degrees, HORNAV on: the path that complements and keeps DZG5.
  run_newfi<fx::recording>({100, 0, 2000, 1, -1000, 300});
  const fx::OpCounts* c = ctx.counts("LATINT");
  REQUIRE(c != nullptr);
  namespace isa = sharp::isa;
  CHECK(c->count(*isa::find("ENTAL")) == 5);
  CHECK(c->count(*isa::find("STRAL")) == 3);
  CHECK(c->count(*isa::find("MULAL")) == 1);
  CHECK(c->count(*isa::find("DIVA")) == 1);
  CHECK(c->count(*isa::find("ADDAL")) == 1);
  CHECK(c->count(*isa::find("ADDALK")) == 1);  // ADDALK'-1800, as in the listing
  CHECK(c->count(*isa::find("CPAL")) == 1);
  CHECK(c->count(*isa::find("JPALP")) == 2);
  CHECK(c->count(*isa::find("JPALZ")) == 1);
  CHECK(c->count(*isa::find("STRZ")) == 0);
  std::uint64_t micros = 0;
  for (const auto& [m, n] : {std::pair{"RJP", 1}, {"IJP", 1}, {"ENTAL", 5}, {"STRAL", 3}, {"MULAL", 1},
                             {"DIVA", 1}, {"ADDAL", 1}, {"ADDALK", 1}, {"CPAL", 1}, {"JPALP", 2}, {"JPALZ", 1}})
    micros += static_cast<std::uint64_t>(n) * isa::reference_micros(*isa::find(m), 0);
  CHECK(c->reference_micros() == micros);
  const fx::Range* phicom = ctx.range("IPHCOM");
  REQUIRE(phicom != nullptr);
  CHECK(phicom->min == -1000);
  CHECK(phicom->max == -400);
  CHECK(phicom->writes == 1);
}
