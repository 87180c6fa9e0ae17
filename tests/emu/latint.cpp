// The report's LATINT (Fig. 2.2), assembled from avionics-1819/, called on the emulator: it
// computes what the FORTRAN of Fig. 2.3 computes, except at |PHICOM| = 1800 exactly, where the
// listing's JPALP jumps on +0 and clears DZG5, and it takes the time its path costs in the table.
#include <cstdlib>
#include <random>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "emu/machine.hpp"
#include "tests/emu/programs.hpp"
#include "tests/support/avionics_1819.hpp"

using namespace sharp;
using emu::Machine;
using emu::Stop;
using emu::test::w;

namespace {

struct Inputs {
  int al = 0;  // IAL on entry
  int zg5 = 0;
  int latd2 = 0;
  int phicom = 0;
  int hornav = 0;
};

struct Outputs {
  int dzg5 = 0;
  int phicom = 0;
  double micros = 0;
};

// Fig. 2.3, with the listing's comparison: `listing` turns .GT. into the JPALP test (>= 0).
Outputs fortran(const Inputs& in, bool listing) {
  Outputs out;
  out.dzg5 = in.al;                                    // IDZG5 = IAL
  out.phicom = in.phicom + (in.zg5 * in.latd2) / 1000;  // truncation toward zero, as FORTRAN
  const int ial = std::abs(out.phicom) - 1800;
  const bool beyond = listing ? ial >= 0 : ial > 0;
  if (beyond || in.hornav == 0) out.dzg5 = 0;
  // The path's time: RJP STRAL ENTAL MULAL DIVAL ADDAL STRAL JPALP ADDALK JPALP ... IJP
  out.micros = 4 + 4 + 4 + 14 + 14 + 4 + 4 + 2 + 2 + 2 + 4;
  if (out.phicom < 0) out.micros += 2;        // CPAL
  if (!beyond) out.micros += 4 + 2;           // ENTAL HORNAV, JPALNZ
  if (beyond || in.hornav == 0) out.micros += 4;  // STRZ DZG5
  return out;
}

image::Image assembled_latint() {
  const std::filesystem::path dir = std::filesystem::path(SHARP_SOURCE_DIR) / "avionics-1819";
  return assembler::assemble({dir / "constants.s", dir / "latint.s"}, test::avionics_1819_options()).image;
}

Outputs call_latint(Machine& m, const Inputs& in) {
  m.write("ZG5", w(in.zg5));
  m.write("LATD2", w(in.latd2));
  m.write("PHICOM", w(in.phicom));
  m.write("HORNAV", w(in.hornav));
  m.set_al(w(in.al));
  const emu::CallResult r = m.call("LATINT");
  REQUIRE(r.stop == Stop::returned);
  return {m.read("DZG5").value(), m.read("PHICOM").value(), r.micros};
}

void check_case(Machine& m, const Inputs& in) {
  CAPTURE(in.al, in.zg5, in.latd2, in.phicom, in.hornav);
  const Outputs expected = fortran(in, true);
  const Outputs got = call_latint(m, in);
  CHECK(got.dzg5 == expected.dzg5);
  CHECK(got.phicom == expected.phicom);
  CHECK(got.micros == expected.micros);
}

}  // namespace

TEST_CASE("the assembled LATINT is the image the tests build from the instruction table") {
  const image::Image assembled = assembled_latint();
  const image::Image built = emu::test::latint_image();
  for (const auto& [address, word] : built.words) {
    CAPTURE(address);
    REQUIRE(assembled.words.count(address) == 1);
    CHECK(assembled.words.at(address) == word);
  }
}

TEST_CASE("LATINT computes the FORTRAN's IDZG5 and IPHCOM and takes its path's time") {
  Machine m;
  m.load(assembled_latint());
  const Inputs cases[] = {
      {77, 300, -20000 / 10, -1000, 1},   // PHICOM -1600: inside the 5 degrees, HORNAV on: kept
      {77, 300, 2000, 1000, 1},           // +1600: kept
      {77, 300, 2000, 1000, 0},           // HORNAV off: cleared
      {77, 300, -2000, -1000, 0},         // negative, HORNAV off: cleared
      {-5, 1200, 1500, 500, 1},           // +2300: beyond: cleared
      {-5, 1200, -1500, -500, 1},         // -2300: beyond through CPAL: cleared
      {-5, -7, 3, 2, 1},                  // -21/1000 truncates to 0
      {123, 0, 0, 0, 1},                  // zero roll command
      {123, 1799, 1000, 0, 1},            // PHICOM 1799: kept
      {123, -1799, 1000, 0, 1},           // -1799: kept
  };
  for (const Inputs& in : cases) check_case(m, in);
  CHECK(m.overflow_count() == 0);
}

TEST_CASE("at |PHICOM| = 1800 the listing clears DZG5 where the FORTRAN keeps it") {
  Machine m;
  m.load(assembled_latint());
  for (const int phicom : {1800, -1800}) {
    const Inputs in{42, 0, 0, phicom, 1};
    CHECK(fortran(in, false).dzg5 == 42);
    CHECK(fortran(in, true).dzg5 == 0);
    check_case(m, in);  // JPALP jumps on the +0 that ADDALK -1800 leaves
  }
}

TEST_CASE("LATINT agrees with the FORTRAN over random inputs and reports its profile") {
  Machine m;
  m.load(assembled_latint());
  m.set_profiling(true);
  std::mt19937 rng(1975);
  std::uniform_int_distribution<int> factor(-10000, 10000);
  std::uniform_int_distribution<int> roll(-5000, 5000);
  std::uniform_int_distribution<int> flag(0, 1);
  constexpr int kCalls = 2000;
  double total = 0;
  for (int i = 0; i < kCalls; ++i) {
    const Inputs in{roll(rng), factor(rng), factor(rng), roll(rng), flag(rng)};
    const Outputs expected = fortran(in, true);
    const Outputs got = call_latint(m, in);
    REQUIRE(got.dzg5 == expected.dzg5);
    REQUIRE(got.phicom == expected.phicom);
    REQUIRE(got.micros == expected.micros);
    total += got.micros;
  }
  const emu::RoutineStats& latint = m.routines().at(1);
  CHECK(latint.name == "LATINT");
  CHECK(latint.calls == kCalls);
  CHECK(m.to_micros(latint.ref_us) == total - 4.0 * kCalls);  // the callers' RJPs are not its own
}

TEST_CASE("an overflowing roll command is recorded against LATINT, next to where it happened") {
  Machine m;
  m.load(assembled_latint());
  const Inputs in{0, 10000, 10000, 100000, 1};  // 100000 + 100000 leaves 18 bits
  call_latint(m, in);
  REQUIRE(m.overflow_count() == 1);
  const emu::OverflowEvent& e = m.overflows().front();
  CHECK(e.address == 012345);
  CHECK(m.routines()[e.routine].name == "LATINT");
  CHECK(e.instruction->mnemonic == "ADDAL");
  CHECK(word::Word::from_bits(static_cast<std::uint32_t>(e.a)).value() == 100000);
  CHECK(word::Word::from_bits(static_cast<std::uint32_t>(e.b)).value() == 100000);
}

TEST_CASE("LATINT runs the same with its data in the SR bank and its constants in NDRO") {
  isa::MachineConfig c;
  c.ndro = {{034000, 037777}};  // bank 3's upper half: the report's 2048-word constant block
  Machine m(c);
  m.load(emu::test::latint_image({.code_bank = 1, .data_bank = 3}));
  m.set_sr(013);  // data instructions address bank 3
  const Inputs in{77, 300, 2000, 1000, 1};
  check_case(m, in);
  CHECK(m.read(034230) == w(1000));
  CHECK(m.read(031161) == w(77));
}
