// Every fault class stops the run with a message naming the address (octal), the instruction as
// disassembled, the routine and the registers; none is undefined behaviour.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "emu/machine.hpp"
#include "support/error.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using namespace sharp::emu;
using namespace sharp::emu::test;
using word::Word;

namespace {

constexpr std::uint32_t kCode = 01000;

const emu::Fault& fault_of(const Machine& m) {
  REQUIRE(m.fault().has_value());
  return *m.fault();
}

isa::MachineConfig one_bank() {
  isa::MachineConfig c;
  c.memory_words = 4096;
  return c;
}

}  // namespace

TEST_CASE("executing a data word or an unassigned code is an illegal instruction") {
  Machine m;
  ImageBuilder b(kCode);
  b.label("WORK").emit("ENTALK", k(3)).emit(Word::plus_zero());
  b.routine("WORK", kCode, kCode + 1);
  REQUIRE(run_from(m, b, kCode) == Stop::fault);
  const emu::Fault& f = fault_of(m);
  CHECK(f.kind == FaultKind::illegal_instruction);
  CHECK(f.message() ==
        "illegal instruction at 001001 in WORK (00 0000  0'0): a data word (function code 00) is "
        "not an instruction [AU=000000 AL=000003 B=000000 P=001001 SR=00 ICR=0]");
  CHECK(m.instructions() == 1);  // the faulting word did not count

  ImageBuilder unassigned(kCode);
  unassigned.emit(Word::from_bits(0010123));
  REQUIRE(run_from(m, unassigned, kCode) == Stop::fault);
  CHECK(fault_of(m).detail == "function code 01 is unassigned");
  CHECK(fault_of(m).disassembly == "01'0123");

  ImageBuilder minor(kCode);
  minor.emit(Word::from_bits(0500500));
  REQUIRE(run_from(m, minor, kCode) == Stop::fault);
  CHECK(fault_of(m).detail == "minor code 05 of function code 50 is unassigned");
}

TEST_CASE("a write into an NDRO block faults and leaves the word alone") {
  isa::MachineConfig c;
  c.ndro = {{03000, 03777}};
  Machine m(c);
  ImageBuilder b(kCode);
  b.emit("ENTALK", k(-1)).emit("STRAL", 03100).emit(halt());
  b.symbol("TABLE", 03100, image::SymbolKind::constant).at(03100).emit(w(1000));
  REQUIRE(run_from(m, b, kCode) == Stop::fault);
  const emu::Fault& f = fault_of(m);
  CHECK(f.kind == FaultKind::ndro_write);
  CHECK(f.message() ==
        "write to NDRO at 001001 in (no routine) (44 3100  STRAL'TABLE): write to TABLE (003100) in "
        "the NDRO block 003000-003777 [AU=000000 AL=777776 B=000000 P=001001 SR=00 ICR=0]");
  CHECK(m.read(03100) == w(1000));
  CHECK_THROWS_WITH(m.call(03100), Catch::Contains("is in NDRO"));

  ImageBuilder rjp(kCode);
  rjp.emit("RJP", 03200);
  REQUIRE(run_from(m, rjp, kCode) == Stop::fault);
  CHECK(fault_of(m).kind == FaultKind::ndro_write);
  CHECK(fault_of(m).disassembly == "RJP'03200");
}

TEST_CASE("operands, jumps and instructions outside memory fault") {
  Machine m(one_bank());
  ImageBuilder b(kCode);
  b.emit("ENTBK", k(2000)).emit("ENTBKB", k(2000)).emit("ENTALB", 07000);  // 7000 + 4000 > 7777
  REQUIRE(run_from(m, b, kCode) == Stop::fault);
  CHECK(fault_of(m).kind == FaultKind::outside_memory);
  CHECK(fault_of(m).message() ==
        "address outside memory at 001002 in (no routine) (13 7000  ENTALB'07000): operand address "
        "016640 is outside memory (4096 words) [AU=000000 AL=000000 B=007640 P=001002 SR=00 ICR=0]");

  ImageBuilder indirect(kCode);
  indirect.emit("IJP", 02000).at(02000).emit(Word::from_bits(070000));
  REQUIRE(run_from(m, indirect, kCode) == Stop::fault);
  CHECK(fault_of(m).detail == "jump target 070000 is outside memory (4096 words)");

  ImageBuilder off_the_end(07776);
  off_the_end.emit("ENTALK", k(1)).emit("ENTALK", k(2));
  REQUIRE(run_from(m, off_the_end, 07776) == Stop::fault);
  CHECK(fault_of(m).address == 010000);
  CHECK(fault_of(m).message() ==
        "address outside memory at 010000 in (no routine): the instruction address is outside "
        "memory (4096 words) [AU=000000 AL=000002 B=000000 P=010000 SR=00 ICR=0]");

  ImageBuilder bank(kCode);
  bank.emit("ENTSR", 012).emit("ENTAL", 0100);  // bank 2 of a one-bank machine
  REQUIRE(run_from(m, bank, kCode) == Stop::fault);
  CHECK(fault_of(m).detail == "operand address 020100 is outside memory (4096 words)");
}

TEST_CASE("DIVA faults on a quotient beyond 17 bits and on a zero divisor") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTAU", 02000).emit("DIVAL", 02001);
  b.symbol("ONE", 02001).at(02000).emit(w(1)).emit(w(1));
  REQUIRE(run_from(m, b, kCode) == Stop::fault);
  CHECK(fault_of(m).kind == FaultKind::divide_overflow);
  CHECK(fault_of(m).message() ==
        "divide overflow at 001001 in (no routine) (26 2001  DIVAL'ONE): A = 262144 divided by ONE "
        "(002001) = 1 gives a quotient beyond 17 bits [AU=000001 AL=000000 B=000000 P=001001 SR=00 "
        "ICR=0]");

  ImageBuilder zero(kCode);
  zero.emit("ENTALK", k(5)).emit("DIVAL", 02000).at(02000).emit(Word::minus_zero());
  REQUIRE(run_from(m, zero, kCode) == Stop::fault);
  CHECK(fault_of(m).kind == FaultKind::divide_by_zero);
  CHECK(fault_of(m).detail == "the divisor 002000 is -0");
  CHECK(m.registers().al == w(5));  // A is left as it was
}

TEST_CASE("a call or a frame that overruns its cycle budget is a runaway") {
  Machine m;
  ImageBuilder b(kCode);
  b.label("SPIN").emit(Word::plus_zero()).emit("ADDALK", k(1)).emit("JP", kCode + 1);
  b.routine("SPIN", kCode, kCode + 2);
  m.load(b.image());
  const emu::CallResult r = m.call("SPIN", 100.0);
  CHECK(r.stop == Stop::fault);
  CHECK(r.micros > 100.0);
  CHECK(r.micros <= 104.0);
  const emu::Fault& f = fault_of(m);
  CHECK(f.kind == FaultKind::runaway);
  CHECK(f.message().starts_with("runaway at 0010"));
  CHECK(f.message().find("in SPIN (") != std::string::npos);
  CHECK(f.detail == fmt::format("the call of SPIN has used {} us, over its budget of 100 us", r.micros));
  CHECK_FALSE(m.in_call());

  m.load(b.image());
  m.set_frame_budget(1000);
  m.set_p(kCode + 1);
  CHECK(m.run() == Stop::fault);
  CHECK(fault_of(m).detail == "the frame has used more than its budget of 1000 us");
  CHECK(m.micros() > 1000.0);
  m.begin_frame();  // a new frame: the machine may go on
  CHECK(m.run({.instructions = 10}) == Stop::limit);
}

TEST_CASE("an interrupt vector that holds no return jump faults") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ADDALK", k(1)).at(0100).emit("ENTALK", k(3));
  m.load(b.image());
  m.set_p(kCode);
  m.raise_interrupt(0100);
  CHECK(m.run() == Stop::fault);
  CHECK(fault_of(m).kind == FaultKind::illegal_instruction);
  CHECK(fault_of(m).message().starts_with("illegal instruction at 000100 in (no routine) (70 0003  ENTALK'3)"));
}

TEST_CASE("bad requests from the host are errors, not faults") {
  Machine m(one_bank());
  CHECK_THROWS_WITH(m.read(010000), "address 010000 is outside memory (4096 words)");
  CHECK_THROWS_AS(m.set_p(010000), Error);
  CHECK_THROWS_AS(m.set_sr(040), Error);
  CHECK_THROWS_AS(m.write("NOSUCH", w(1)), Error);
  CHECK_THROWS_AS(m.call("NOSUCH"), Error);
  CHECK_THROWS_AS(m.call(07777), Error);  // no body inside memory
  isa::MachineConfig odd;
  odd.bank_words = 3000;
  CHECK_THROWS_WITH(Machine(odd), Catch::Contains("bank size 3000"));
  isa::MachineConfig outside;
  outside.ndro = {{0100, 0200000}};
  CHECK_THROWS_AS(Machine(outside), Error);
  ImageBuilder far(0200000);
  far.emit(w(1));
  CHECK_THROWS_WITH(m.load(far.image()), Catch::Contains("outside the memory"));
}
