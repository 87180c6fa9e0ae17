// The I/O and interrupt model (docs/emulator.md, "I/O and interrupts"): channels are host-visible
// buffers and transfers complete at the instruction; interrupts enter like an RJP to their vector.
#include <cmath>

#include <fmt/format.h>

#include "emu/machine.hpp"
#include "support/error.hpp"

namespace sharp::emu {

using word::Word;

Channel& Machine::channel(unsigned k) {
  if (k >= kChannels) throw Error(fmt::format("channel {:o} does not exist (0..77)", k));
  return channels_[k];
}

const Channel& Machine::channel(unsigned k) const {
  if (k >= kChannels) throw Error(fmt::format("channel {:o} does not exist (0..77)", k));
  return channels_[k];
}

void Machine::io_flag(isa::Op op, unsigned k) {
  Channel& c = channels_[k];
  switch (op) {
    case isa::Op::SIN: c.input_active = true; break;
    case isa::Op::SOUT: c.output_active = true; break;
    case isa::Op::SEXF: c.function_active = true; break;
    case isa::Op::INSTP:
      c.input_active = false;
      c.input_next = c.input_end = 0;
      break;
    case isa::Op::OUTSTP: c.output_active = false; break;
    case isa::Op::EXFSTP: c.function_active = false; break;
    default: break;
  }
}

bool Machine::io_inactive(isa::Op op, unsigned k) const {
  const Channel& c = channels_[k];
  switch (op) {
    case isa::Op::SKPIIN: return !c.input_active;
    case isa::Op::SKPOIN: return !c.output_active;
    default: return !c.function_active;
  }
}

void Machine::io_force(isa::Op op, unsigned k, Word w) {
  Channel& c = channels_[k];
  (op == isa::Op::OUTOV ? c.output : c.functions).push_back(w);
}

// IN/OUT/EXF k: the buffer control words follow the instruction, the terminal address (one past
// the buffer) at P+1 and the initial address at P+2.
bool Machine::io_transfer(isa::Op op, unsigned k, std::uint32_t address) {
  const auto fail = [&](FaultKind kind, std::uint32_t at) {
    io_fault_kind_ = kind;
    io_fault_address_ = at;
    return false;
  };
  if (address + 2 >= size_) return fail(FaultKind::outside_memory, address + 2);
  const std::uint32_t terminal = mem_[address + 1];
  const std::uint32_t initial = mem_[address + 2];
  if (terminal > size_) return fail(FaultKind::outside_memory, terminal);
  if (initial > terminal) return fail(FaultKind::outside_memory, initial);
  Channel& c = channels_[k];
  if (op == isa::Op::IN) {
    for (std::uint32_t a = initial; a < terminal; ++a)
      if (attr_[a] & kAttrNdro) return fail(FaultKind::ndro_write, a);
    c.input_next = initial;
    c.input_end = terminal;
    c.input_active = true;
    deliver_input(c);
    return true;
  }
  std::vector<Word>& sink = op == isa::Op::OUT ? c.output : c.functions;
  for (std::uint32_t a = initial; a < terminal; ++a) sink.push_back(Word::from_bits(mem_[a]));
  (op == isa::Op::OUT ? c.output_active : c.function_active) = false;
  return true;
}

void Machine::deliver_input(Channel& c) {
  while (c.input_next < c.input_end && !c.input.empty()) {
    write(c.input_next++, c.input.front());
    c.input.pop_front();
  }
  if (c.input_next == c.input_end) c.input_active = false;
}

void Machine::push_input(unsigned k, std::span<const Word> words) {
  Channel& c = channel(k);
  c.input.insert(c.input.end(), words.begin(), words.end());
  if (c.input_active) deliver_input(c);
}

// ---------------------------------------------------------------- interrupts and the clock

void Machine::raise_interrupt(std::uint32_t vector) {
  if (vector >= size_)
    throw Error(fmt::format("interrupt vector {:06o} is outside memory ({} words)", vector, size_));
  external_interrupts_.push_back(vector);
}

bool Machine::interrupt_takeable() const {
  if (interrupt_lockout_) return false;
  return !internal_interrupts_.empty() || (!external_lockout_ && !external_interrupts_.empty());
}

// The interrupt executes the return jump in its vector word in place of the next instruction: the
// address of that instruction goes into the routine's entry word. Further interrupts are locked
// out until IJPEI or RIL.
bool Machine::take_interrupt() {
  auto& queue = internal_interrupts_.empty() ? external_interrupts_ : internal_interrupts_;
  const std::uint32_t vector = queue.front();
  queue.pop_front();
  const Word w = Word::from_bits(mem_[vector]);
  const isa::Instruction* in = isa::decode(w);
  if (in == nullptr || (in->op != isa::Op::RJP && in->op != isa::Op::IRJP)) {
    raise(FaultKind::illegal_instruction, Cause::vector, vector, vector);
    return false;
  }
  std::uint32_t entry = (vector & bank_mask_) + isa::y_field(w);
  if (in->op == isa::Op::IRJP) {
    if (in->indexed) entry += mem_[b_address()];
    if (entry >= size_) {
      raise(FaultKind::outside_memory, Cause::operand, vector, entry);
      return false;
    }
    entry = mem_[entry];
  }
  if (entry + 1 >= size_) {
    raise(FaultKind::outside_memory, Cause::jump, vector, entry);
    return false;
  }
  if (attr_[entry] & kAttrNdro) {
    raise(FaultKind::ndro_write, Cause::ndro, vector, entry);
    return false;
  }
  write(entry, Word::from_bits(p_));
  if (!(dec_[entry].flags & kEntry)) discover_routine(entry);
  if (profiling_) note_call(entry);
  ref_us_ += isa::reference_micros(*in, 0);
  ++instructions_;
  p_ = entry + 1;
  interrupt_lockout_ = true;
  waiting_ = false;
  return true;
}

std::uint64_t Machine::next_tick_ref() const {
  const double period_ref = 1e6 / kRtcHertz / scale_;
  return rtc_start_ref_ +
         static_cast<std::uint64_t>(std::ceil(static_cast<double>(rtc_ticks_ + 1) * period_ref));
}

// The 1219's real-time clock: word 15 counts at 1024 Hz; reaching the goal in word 14 interrupts
// to 12, overflowing interrupts to 13.
void Machine::rtc_tick() {
  ++rtc_ticks_;
  const auto next = word::add(Word::from_bits(mem_[kRtcCounter]), Word::from_bits(1));
  write(kRtcCounter, next.value);
  if (next.overflow) internal_interrupts_.push_back(kRtcOverflowVector);
  if (next.value.bits() == mem_[kRtcGoal]) internal_interrupts_.push_back(kRtcMonitorVector);
}

void Machine::set_key(unsigned k, bool on) {
  if (k >= kChannels) throw Error(fmt::format("console key {:o} does not exist (0..77)", k));
  keys_ = on ? keys_ | (std::uint64_t{1} << k) : keys_ & ~(std::uint64_t{1} << k);
}

void Machine::set_stop_switch(unsigned k, bool on) {
  if (k >= kChannels) throw Error(fmt::format("stop switch {:o} does not exist (0..77)", k));
  stop_switches_ = on ? stop_switches_ | (std::uint64_t{1} << k) : stop_switches_ & ~(std::uint64_t{1} << k);
}

}  // namespace sharp::emu
