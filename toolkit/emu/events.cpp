#include "emu/events.hpp"

#include <fmt/format.h>

namespace sharp::emu {

std::string format_registers(const Registers& r) {
  return fmt::format("AU={:06o} AL={:06o} B={:06o} P={:06o} SR={:02o} ICR={:o}", r.au.bits(),
                     r.al.bits(), r.b.bits(), r.p, r.sr, r.icr);
}

std::string_view stop_name(Stop s) {
  switch (s) {
    case Stop::limit: return "limit";
    case Stop::returned: return "returned";
    case Stop::breakpoint: return "breakpoint";
    case Stop::watchpoint: return "watchpoint";
    case Stop::halted: return "halted";
    case Stop::waiting: return "waiting";
    case Stop::fault: return "fault";
  }
  return "?";
}

std::string_view fault_name(FaultKind k) {
  switch (k) {
    case FaultKind::illegal_instruction: return "illegal instruction";
    case FaultKind::ndro_write: return "write to NDRO";
    case FaultKind::outside_memory: return "address outside memory";
    case FaultKind::divide_overflow: return "divide overflow";
    case FaultKind::divide_by_zero: return "divide by zero";
    case FaultKind::runaway: return "runaway";
  }
  return "?";
}

std::string Fault::message() const {
  std::string instruction_text;
  if (instruction)
    instruction_text = fmt::format(" ({:02o} {:04o}  {})", isa::function_code(*instruction),
                                   isa::y_field(*instruction), disassembly);
  return fmt::format("{} at {:06o} in {}{}: {} [{}]", fault_name(kind), address, routine,
                     instruction_text, detail, format_registers(registers));
}

}  // namespace sharp::emu
