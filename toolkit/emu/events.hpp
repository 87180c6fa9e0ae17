#pragma once
// What a run of the emulator reports: why it stopped, the fault that stopped it, and the arithmetic
// overflows it passed through (docs/emulator.md, "Faults" and "Overflow records").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "isa/isa.hpp"
#include "word/word.hpp"

namespace sharp::emu {

// The programmer-visible registers. B is the memory word selected by ICR; A = AU:AL.
struct Registers {
  word::Word au;
  word::Word al;
  word::Word b;
  std::uint32_t p = 0;
  std::uint8_t sr = 0;
  std::uint8_t icr = 0;
};

// "AU=000000 AL=000012 B=000000 P=012341 SR=00 ICR=0"
std::string format_registers(const Registers& r);

enum class Stop : std::uint8_t {
  limit,        // the requested instruction count or run time was used up
  returned,     // the routine of a host call returned to its caller
  breakpoint,   // P reached a breakpoint (the instruction there has not executed)
  watchpoint,   // an instruction read or wrote a watched word (it has executed)
  halted,       // a STOP instruction stopped the machine
  waiting,      // WTFI with no interrupt that could ever arrive
  fault,        // see Machine::fault()
};
std::string_view stop_name(Stop s);

enum class FaultKind : std::uint8_t {
  illegal_instruction,  // a data word or an unassigned code was executed
  ndro_write,           // a write into a read-only (NDRO) block
  outside_memory,       // an instruction, operand or jump address beyond the configured memory
  divide_overflow,      // DIVA whose quotient does not fit in 17 bits
  divide_by_zero,       // DIVA by +0 or -0
  runaway,              // a call or frame used more than its cycle budget
};
std::string_view fault_name(FaultKind k);

// A fault names the address, the instruction as disassembled, the routine and the registers. The
// registers are those before the faulting instruction, which has not executed (except runaway,
// which is detected after the instruction that crossed the budget).
struct Fault {
  FaultKind kind = FaultKind::illegal_instruction;
  std::uint32_t address = 0;
  std::optional<word::Word> instruction;  // none when P itself is outside memory
  std::string disassembly;
  std::string routine;
  std::string detail;
  Registers registers;

  // One line: "divide by zero at 012344 in LATINT (26 4230  DIVAL'D1000): ... [AU=... ICR=0]"
  std::string message() const;
};

// An arithmetic overflow the machine passed through without stopping: where, in which routine, the
// operation and its operands. Wide operations (ADDA, SUBA, RND) carry 36-bit operands.
struct OverflowEvent {
  std::uint32_t address = 0;
  std::uint16_t routine = 0;  // index into Machine::routines()
  const isa::Instruction* instruction = nullptr;
  std::uint64_t a = 0;       // first operand (AL, or A for wide operations)
  std::uint64_t b = 0;       // second operand (Y, K, or the 36-bit Y+1:Y)
  std::uint64_t result = 0;  // the machine result, as the register holds it
  bool wide = false;
};

}  // namespace sharp::emu
