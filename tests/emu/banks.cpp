// A routine in bank 4 over STL-like cells in bank 1, called from bank 1 through IRJP
// (tests/asm/sources/cross_bank.s; docs/assembler.md, "Routines in another bank"): it reads and
// writes bank 1 with SR set, its own constants with SR off, returns across banks, and takes the time
// the instruction table gives its path, ENTSR and STRSR included.
#include <cstdlib>
#include <initializer_list>
#include <string_view>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "emu/machine.hpp"
#include "isa/isa.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using emu::Machine;
using emu::Stop;
using emu::test::w;

namespace {

image::Image cross_bank() {
  return assembler::assemble({std::filesystem::path(SHARP_SOURCE_DIR) / "tests/asm/sources/cross_bank.s"}).image;
}

double table_micros(std::initializer_list<std::string_view> path) {
  double us = 0;
  for (std::string_view m : path) us += isa::reference_micros(*isa::find(m), 0);
  return us;
}

}  // namespace

TEST_CASE("a bank-4 routine reads and writes bank 1 through SR and returns across banks") {
  Machine m;
  m.load(cross_bank());
  for (const int input : {-1234, 0, 1234, 77}) {
    CAPTURE(input);
    m.write("GAIN", w(3000));
    m.write("INPUT", w(input));
    m.write("OUTPUT", w(0));
    m.write("SRSEEN", w(0));
    m.set_sr(0);
    const emu::CallResult r = m.call("CALLER");
    REQUIRE(r.stop == Stop::returned);
    CHECK(m.read("OUTPUT").value() == std::abs(input) * 3000 / 1000 - 7);
    CHECK(m.read("SRSEEN").value() == 011);  // STRSR saved SR = bank 1 enabled
    CHECK(m.registers().sr == 0);            // SR off again after the return
    // The bank-4 words of the same names were not touched: the cells are in bank 1 only.
    CHECK(m.read(040000 + m.address_of("OUTPUT") % 010000).value() == 0);
    // RJP (the host's call), IRJP, the routine's path, and the caller's STRAL and IJP.
    double expected = table_micros({"RJP", "IRJP", "ENTSR", "ENTAL", "JPALP", "MULAL", "STRSR", "DIVAL",
                                    "ADDAL", "ENTSR", "STRAL", "ENTSR", "ENTAL", "IJP", "STRAL", "IJP"});
    if (input < 0) expected += table_micros({"CPAL"});
    CHECK(r.micros == expected);
  }
}

TEST_CASE("the console names a data operand in the bank SR selects") {
  Machine m;
  m.load(cross_bank());
  const std::uint32_t ental = m.address_of("SCALE") + 2;  // ENTAL'INPUT
  m.set_sr(0);
  CHECK(m.disassemble(ental) != "ENTAL'INPUT");
  m.set_sr(011);
  CHECK(m.disassemble(ental) == "ENTAL'INPUT");
  CHECK(m.disassemble(ental + 1) == "JPALP'LOK+2");  // jumps stay in the bank of P
}
