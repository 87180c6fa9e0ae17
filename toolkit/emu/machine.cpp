#include "emu/machine.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "asm/disassembler.hpp"
#include "support/error.hpp"

namespace sharp::emu {
namespace {

using word::Word;

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint32_t kMinBankWords = 256;
constexpr std::uint32_t kMaxBankWords = 4096;      // the 12-bit y window
constexpr std::uint32_t kMaxMemoryWords = 1u << 17;  // keeps kHostReturn beyond every address

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return a > kNever - b ? kNever : a + b;
}

void validate(const isa::MachineConfig& c) {
  if (!std::has_single_bit(c.bank_words) || c.bank_words < kMinBankWords ||
      c.bank_words > kMaxBankWords)
    throw Error(fmt::format("machine: bank size {} is not a power of two in {}..{} words",
                            c.bank_words, kMinBankWords, kMaxBankWords));
  if (c.memory_words == 0 || c.memory_words % c.bank_words != 0 || c.memory_words > kMaxMemoryWords)
    throw Error(fmt::format("machine: memory size {} is not a whole number of {}-word banks up to {}",
                            c.memory_words, c.bank_words, kMaxMemoryWords));
  if (!(c.cycle_micros > 0) || !std::isfinite(c.cycle_micros))
    throw Error(fmt::format("machine: memory cycle {} us is not a positive time", c.cycle_micros));
  for (const isa::AddressRange& r : c.ndro)
    if (r.first > r.last || r.last >= c.memory_words)
      throw Error(fmt::format("machine: NDRO block {:06o}-{:06o} is not inside memory ({} words)",
                              r.first, r.last, c.memory_words));
}

const isa::Instruction& instruction_for(isa::Op op) {
  for (const isa::Instruction& in : isa::table())
    if (in.op == op) return in;
  throw Error("internal: operation missing from the instruction table");
}

}  // namespace

std::string_view access_name(Access a) {
  switch (a) {
    case Access::read: return "read";
    case Access::write: return "write";
    case Access::read_write: return "read/write";
  }
  return "?";
}

Machine::Machine(isa::MachineConfig config) : config_(std::move(config)) {
  validate(config_);
  size_ = config_.memory_words;
  bank_mask_ = ~(config_.bank_words - 1);
  scale_ = config_.cycle_micros / isa::kReferenceCycleMicros;
  rjp_ref_us_ = isa::reference_micros(instruction_for(isa::Op::RJP), 0);
  load(image::Image{});
}

Machine::~Machine() = default;

// ---------------------------------------------------------------- image

void Machine::load(const image::Image& image) {
  for (const auto& [address, w] : image.words)
    if (address >= size_)
      throw Error(fmt::format("image word at {:06o} is outside the memory of {} words", address,
                              size_));
  for (const image::Routine& r : image.routines)
    if (r.entry > r.last || r.last >= size_)
      throw Error(fmt::format("image routine {} ({:06o}-{:06o}) is not inside memory", r.name,
                              r.entry, r.last));
  mem_.assign(size_, 0);
  for (const auto& [address, w] : image.words) mem_[address] = w.bits();
  Decoded guard;
  guard.flags = kOutside;
  dec_.assign(size_ + kGuardWords, guard);
  for (std::uint32_t a = 0; a < size_; ++a) dec_[a] = decode_word(Word::from_bits(mem_[a]), a);
  for (const std::uint32_t a : breakpoints_)
    if (a < size_) dec_[a].flags |= kBreak;
  rebuild_attributes();
  image_ = image;
  symbols_ = SymbolTable(image.symbols);
  assign_routines(image.routines);

  acc_ = {};
  p_ = 0;
  sr_ = icr_ = 0;
  overflow_indicator_ = borrow_indicator_ = resume_flag_ = waiting_ = false;
  fault_.reset();
  watch_hit_.reset();
  call_ = {};
  channels_ = {};
  interrupt_lockout_ = external_lockout_ = false;
  internal_interrupts_.clear();
  external_interrupts_.clear();
  rtc_enabled_ = false;
  history_next_ = 0;
  reset_counters();
}

void Machine::assign_routines(const std::vector<image::Routine>& routines) {
  routines_.assign(1, RoutineStats{kNoRoutineName});
  for (const image::Routine& r : routines) {
    if (routines_.size() > std::numeric_limits<std::uint16_t>::max()) break;
    const auto id = static_cast<std::uint16_t>(routines_.size());
    routines_.push_back({r.name, r.entry, r.last});
    for (std::uint32_t a = r.entry; a <= r.last; ++a) dec_[a].routine = id;
    dec_[r.entry].flags |= kEntry;
  }
}

// An RJP into an address that is no routine's entry: a routine from there to the next entry, the
// end of the routine it was inside, or the end of its bank.
void Machine::discover_routine(std::uint32_t entry) {
  if (routines_.size() > std::numeric_limits<std::uint16_t>::max()) return;
  const std::uint16_t outer = dec_[entry].routine;
  std::uint32_t last = std::min(size_, (entry & bank_mask_) + config_.bank_words) - 1;
  if (outer != kNoRoutine) last = std::min(last, routines_[outer].last);
  for (std::uint32_t a = entry + 1; a <= last; ++a)
    if (dec_[a].flags & kEntry) {
      last = a - 1;
      break;
    }
  if (outer != kNoRoutine && last == routines_[outer].last) routines_[outer].last = entry - 1;
  const std::string* name = symbols_.name_at(entry);
  const auto id = static_cast<std::uint16_t>(routines_.size());
  routines_.push_back({name ? *name : fmt::format("R{:06o}", entry), entry, last, true});
  for (std::uint32_t a = entry; a <= last; ++a) dec_[a].routine = id;
  dec_[entry].flags |= kEntry;
}

void Machine::note_call(std::uint32_t entry) { ++routines_[dec_[entry].routine].calls; }

const std::string& Machine::routine_name(std::uint32_t address) const {
  return routines_[address < size_ ? dec_[address].routine : kNoRoutine].name;
}

// ---------------------------------------------------------------- decoding

Machine::Decoded Machine::decode_word(Word w, std::uint32_t address) const {
  Decoded d;
  const isa::Instruction* in = isa::decode(w);
  if (in == nullptr) {
    d.flags = kIllegal;
    return d;
  }
  d.op = in->op;
  const bool format_iii = in->minor >= 0;
  d.field = static_cast<std::uint16_t>(format_iii ? isa::k_field(w) : isa::y_field(w));
  d.ref_us = static_cast<std::uint8_t>(isa::reference_micros(*in, isa::k_field(w)));
  if (in->indexed) d.flags |= kIndexed;
  if (in->bank == isa::Bank::data) d.flags |= kDataBank;
  if (in->operand == isa::Operand::memory) {
    d.flags |= kMemory;
    d.ea = (address & bank_mask_) + d.field;
  }
  return d;
}

void Machine::redecode(std::uint32_t address) {
  Decoded d = decode_word(Word::from_bits(mem_[address]), address);
  d.flags = static_cast<std::uint8_t>(d.flags | (dec_[address].flags & (kBreak | kEntry)));
  d.routine = dec_[address].routine;
  dec_[address] = d;
}

// ---------------------------------------------------------------- host access

word::Word Machine::read(std::uint32_t address) const {
  if (address >= size_)
    throw Error(fmt::format("address {:06o} is outside memory ({} words)", address, size_));
  return Word::from_bits(mem_[address]);
}

void Machine::write(std::uint32_t address, Word w) {
  if (address >= size_)
    throw Error(fmt::format("address {:06o} is outside memory ({} words)", address, size_));
  mem_[address] = w.bits();
  dec_[address].flags |= kStale;
}

word::Word Machine::read(std::string_view where) const {
  const Registers r = registers();
  if (where == "AU") return r.au;
  if (where == "AL") return r.al;
  if (where == "B") return r.b;
  if (where == "P") return Word::from_bits(r.p);
  if (where == "SR") return Word::from_bits(r.sr);
  if (where == "ICR") return Word::from_bits(r.icr);
  return read(address_of(where));
}

void Machine::write(std::string_view where, Word w) {
  if (where == "AU") return set_au(w);
  if (where == "AL") return set_al(w);
  if (where == "B") return set_b(w);
  if (where == "P") return set_p(w.bits());
  if (where == "SR") return set_sr(w.bits());
  if (where == "ICR") return set_icr(w.bits());
  write(address_of(where), w);
}

Registers Machine::registers() const {
  return {acc_.au(), acc_.al(), Word::from_bits(mem_[b_address()]), p_, sr_, icr_};
}

void Machine::set_p(std::uint32_t p) {
  if (p >= size_) throw Error(fmt::format("P {:06o} is outside memory ({} words)", p, size_));
  p_ = p;
  waiting_ = false;
}

void Machine::set_sr(unsigned sr) {
  if (sr > 037) throw Error(fmt::format("SR {:o} does not fit in 5 bits", sr));
  sr_ = static_cast<std::uint8_t>(sr);
}

void Machine::set_icr(unsigned icr) {
  if (icr > 07) throw Error(fmt::format("ICR {:o} does not fit in 3 bits", icr));
  icr_ = static_cast<std::uint8_t>(icr);
}

// ---------------------------------------------------------------- running

double Machine::to_micros(std::uint64_t ref_us) const { return static_cast<double>(ref_us) * scale_; }

// The first reference time that exceeds a budget of `micros` from now.
std::uint64_t Machine::budget_end(double micros) const {
  if (std::isinf(micros)) return kNever;
  return saturating_add(ref_us_, static_cast<std::uint64_t>(std::floor(micros / scale_)) + 1);
}

std::uint64_t Machine::run_limit(std::uint64_t run_end_ref) const {
  std::uint64_t limit = std::min(run_end_ref, frame_end_ref_);
  if (call_.active) limit = std::min(limit, call_.end_ref);
  if (rtc_enabled_) limit = std::min(limit, next_tick_ref());
  return limit;
}

// The hot loop stopped at its time or count limit: which one, and is it the end of the run?
std::optional<Stop> Machine::on_limit(std::uint64_t run_end_ref, std::uint64_t end_instructions) {
  while (rtc_enabled_ && ref_us_ >= next_tick_ref()) rtc_tick();
  if ((call_.active && ref_us_ >= call_.end_ref) || ref_us_ >= frame_end_ref_) {
    raise(FaultKind::runaway, Cause::budget, p_, 0);
    return Stop::fault;
  }
  if (instructions_ >= end_instructions || ref_us_ >= run_end_ref) return Stop::limit;
  return std::nullopt;
}

Machine::Exit Machine::step_over_breakpoint(std::uint64_t limit_ref) {
  const std::uint32_t at = p_;
  dec_[at].flags &= static_cast<std::uint8_t>(~kBreak);
  const Exit e = dispatch(instructions_ + 1, limit_ref);
  dec_[at].flags |= kBreak;
  return e;
}

Stop Machine::run(RunLimits limits) {
  if (!(limits.micros >= 0)) throw Error("run: the time limit must not be negative");
  fault_.reset();
  watch_hit_.reset();
  const std::uint64_t end_instructions = saturating_add(instructions_, limits.instructions);
  const std::uint64_t run_end =
      std::isinf(limits.micros)
          ? kNever
          : saturating_add(ref_us_, static_cast<std::uint64_t>(std::ceil(limits.micros / scale_)));
  bool first = true;
  for (;;) {
    if (waiting_) {
      if (interrupt_takeable()) {
        waiting_ = false;
      } else if (rtc_enabled_ && !interrupt_lockout_) {
        ref_us_ = std::max(ref_us_, run_limit(run_end));  // idle until the next event
      } else {
        return Stop::waiting;
      }
    }
    if (!waiting_ && interrupt_takeable() && !take_interrupt()) {
      finish_call(Stop::fault);
      return Stop::fault;
    }
    const std::uint64_t limit = run_limit(run_end);
    Exit e = Exit::limit;
    if (!waiting_) {
      const bool resume_at_break = first && (dec_[p_].flags & kBreak);
      e = resume_at_break ? step_over_breakpoint(limit) : dispatch(end_instructions, limit);
      if (resume_at_break && e == Exit::limit && instructions_ < end_instructions &&
          ref_us_ < limit)
        e = Exit::attention;  // the one instruction went well: carry on with the run
    }
    first = false;
    switch (e) {
      case Exit::limit:
        if (const auto stop = on_limit(run_end, end_instructions)) {
          if (*stop == Stop::fault) finish_call(Stop::fault);
          return *stop;
        }
        continue;
      case Exit::attention: continue;
      case Exit::wait: waiting_ = true; continue;
      case Exit::breakpoint: return Stop::breakpoint;
      case Exit::watchpoint: return Stop::watchpoint;
      case Exit::halted: return Stop::halted;
      case Exit::returned: finish_call(Stop::returned); return Stop::returned;
      case Exit::fault: finish_call(Stop::fault); return Stop::fault;
    }
  }
}

Stop Machine::step(std::uint64_t n) { return run({.instructions = n}); }

void Machine::begin_call(std::uint32_t entry, double max_micros) {
  if (entry + 1 >= size_)
    throw Error(fmt::format("call: entry {:06o} leaves no body inside memory", entry));
  if (attr_[entry] & kAttrNdro)
    throw Error(fmt::format("call: entry word {:06o} is in NDRO, so RJP cannot store the return address",
                            entry));
  if (!(max_micros > 0)) throw Error("call: the budget must be a positive time");
  fault_.reset();
  waiting_ = false;
  call_ = {.active = true, .entry = entry, .start_ref = ref_us_,
           .start_instructions = instructions_, .end_ref = budget_end(max_micros)};
  // The host plays the caller's RJP: the entry word receives the return address.
  write(entry, Word::from_bits(kHostReturn));
  ref_us_ += rjp_ref_us_;
  ++instructions_;
  if (!(dec_[entry].flags & kEntry)) discover_routine(entry);
  if (profiling_) note_call(entry);
  p_ = entry + 1;
}

CallResult Machine::call(std::uint32_t entry, double max_micros) {
  begin_call(entry, max_micros);
  const Stop stop = run();
  CallResult r = call_progress();
  r.stop = stop;
  return r;
}

CallResult Machine::call(std::string_view routine, double max_micros) {
  const assembler::Value* entry = symbols_.find(routine);
  if (entry == nullptr || !entry->address)
    throw Error(fmt::format("call: '{}' is not a routine of the image", routine));
  return call(static_cast<std::uint32_t>(entry->number), max_micros);
}

void Machine::finish_call(Stop stop) {
  if (!call_.active) return;
  call_.active = false;
  call_.last_ref = ref_us_ - call_.start_ref;
  call_.last_instructions = instructions_ - call_.start_instructions;
  call_.last_stop = stop;
}

CallResult Machine::call_progress() const {
  if (!call_.active) return {call_.last_stop, to_micros(call_.last_ref), call_.last_instructions};
  return {Stop::limit, to_micros(ref_us_ - call_.start_ref),
          instructions_ - call_.start_instructions};
}

void Machine::set_frame_budget(double micros) {
  if (!(micros >= 0)) throw Error("frame budget must not be negative");
  frame_budget_ref_ = micros == 0 ? 0 : budget_end(micros) - ref_us_;
  begin_frame();
}

void Machine::begin_frame() {
  frame_end_ref_ = frame_budget_ref_ == 0 ? kNever : saturating_add(ref_us_, frame_budget_ref_);
}

void Machine::reset_counters() {
  if (call_.active) throw Error("counters cannot be reset during a call");
  instructions_ = 0;
  ref_us_ = 0;
  compare_at_ = kNever;  // it counts in instructions
  rtc_start_ref_ = 0;
  rtc_ticks_ = 0;
  begin_frame();
  for (RoutineStats& r : routines_) r.calls = r.instructions = r.ref_us = 0;
  overflows_.clear();
  overflow_count_ = 0;
}

// ---------------------------------------------------------------- faults and overflows

void Machine::raise(FaultKind kind, Cause cause, std::uint32_t address, std::uint32_t operand) {
  Fault f;
  f.kind = kind;
  f.address = address;
  if (address < size_) {
    f.instruction = Word::from_bits(mem_[address]);
    f.disassembly = disassemble(*f.instruction, address);
  }
  f.routine = routine_name(address);
  f.detail = fault_detail(cause, address, operand);
  f.registers = registers();
  fault_ = std::move(f);
}

std::string Machine::fault_detail(Cause cause, std::uint32_t address, std::uint32_t operand) const {
  const auto where = [&](std::uint32_t a) {
    const std::string name = symbols_.describe(a);
    return name == fmt::format("{:06o}", a) ? name : fmt::format("{} ({:06o})", name, a);
  };
  switch (cause) {
    case Cause::fetch:
      return fmt::format("the instruction address is outside memory ({} words)", size_);
    case Cause::illegal: {
      const Word w = Word::from_bits(mem_[address]);
      if (isa::function_code(w) == 0) return "a data word (function code 00) is not an instruction";
      if (isa::function_code(w) == isa::kFormatIII)
        return fmt::format("minor code {:02o} of function code 50 is unassigned", isa::minor_code(w));
      return fmt::format("function code {:02o} is unassigned", isa::function_code(w));
    }
    case Cause::vector:
      return "an interrupt vector word must hold a return jump (RJP or IRJP)";
    case Cause::operand:
      return fmt::format("operand address {:06o} is outside memory ({} words)", operand, size_);
    case Cause::jump:
      return fmt::format("jump target {:06o} is outside memory ({} words)", operand, size_);
    case Cause::ndro: {
      for (const isa::AddressRange& r : config_.ndro)
        if (r.contains(operand))
          return fmt::format("write to {} in the NDRO block {:06o}-{:06o}", where(operand), r.first,
                             r.last);
      return fmt::format("write to {} in NDRO", where(operand));
    }
    case Cause::divide_overflow:
      return fmt::format("A = {} divided by {} = {} gives a quotient beyond 17 bits", acc_.value(),
                         where(operand), Word::from_bits(mem_[operand]).value());
    case Cause::divide_by_zero:
      return fmt::format("the divisor {} is {}0", where(operand),
                         Word::from_bits(mem_[operand]).negative() ? '-' : '+');
    case Cause::io_buffer:
      return fmt::format("I/O buffer word {:06o} is {}", operand,
                         io_fault_kind_ == FaultKind::ndro_write ? "in NDRO" : "outside memory");
    case Cause::budget:
      if (call_.active && ref_us_ >= call_.end_ref)
        return fmt::format("the call of {} has used {} us, over its budget of {} us",
                           routine_name(call_.entry), to_micros(ref_us_ - call_.start_ref),
                           to_micros(call_.end_ref - 1 - call_.start_ref));
      return fmt::format("the frame has used more than its budget of {} us",
                         to_micros(frame_budget_ref_ - 1));
  }
  return "?";
}

void Machine::note_overflow(std::uint32_t address, std::uint64_t a, std::uint64_t b,
                            std::uint64_t result, bool wide) {
  ++overflow_count_;
  overflow_indicator_ = true;
  if (overflows_.size() < kOverflowRecords)
    overflows_.push_back({address, dec_[address].routine, isa::decode(Word::from_bits(mem_[address])),
                          a, b, result, wide});
}

std::string Machine::describe(const OverflowEvent& e) const {
  const auto value = [&](std::uint64_t raw) {
    return e.wide ? fmt::format("{:012o} ({})", raw, word::Accumulator::from_bits(raw).value())
                  : fmt::format("{:06o} ({})", raw,
                                Word::from_bits(static_cast<std::uint32_t>(raw)).value());
  };
  const std::string_view name = e.instruction ? e.instruction->mnemonic : "?";
  const std::string& routine = routines_[e.routine].name;
  if (e.instruction && e.instruction->op == isa::Op::RND)
    return fmt::format("overflow at {:06o} in {}: RND of A = {} gives AL = {}", e.address, routine,
                       value(e.a), fmt::format("{:06o}", e.result));
  const bool subtract =
      e.instruction && (e.instruction->op == isa::Op::SUBAL || e.instruction->op == isa::Op::SUBA);
  return fmt::format("overflow at {:06o} in {}: {} {} {} {} -> {}", e.address, routine, name,
                     value(e.a), subtract ? '-' : '+', value(e.b), value(e.result));
}

// ---------------------------------------------------------------- breakpoints and watchpoints

void Machine::set_breakpoint(std::uint32_t address) {
  if (address >= size_)
    throw Error(fmt::format("breakpoint {:06o} is outside memory ({} words)", address, size_));
  breakpoints_.insert(address);
  dec_[address].flags |= kBreak;
}

bool Machine::clear_breakpoint(std::uint32_t address) {
  if (breakpoints_.erase(address) == 0) return false;
  dec_[address].flags &= static_cast<std::uint8_t>(~kBreak);
  return true;
}

void Machine::set_watchpoint(std::uint32_t address, Access access) {
  if (address >= size_)
    throw Error(fmt::format("watchpoint {:06o} is outside memory ({} words)", address, size_));
  watchpoints_[address] = access;
  rebuild_attributes();
}

bool Machine::clear_watchpoint(std::uint32_t address) {
  if (watchpoints_.erase(address) == 0) return false;
  rebuild_attributes();
  return true;
}

void Machine::rebuild_attributes() {
  attr_.assign(size_, 0);
  for (const isa::AddressRange& r : config_.ndro)
    for (std::uint32_t a = r.first; a <= r.last; ++a) attr_[a] |= kAttrNdro;
  read_watches_ = 0;
  for (const auto& [address, access] : watchpoints_) {
    if (address >= size_) continue;
    const auto mode = static_cast<std::uint8_t>(access);
    if (mode & static_cast<std::uint8_t>(Access::read)) {
      attr_[address] |= kAttrWatchRead;
      ++read_watches_;
    }
    if (mode & static_cast<std::uint8_t>(Access::write)) attr_[address] |= kAttrWatchWrite;
  }
}

std::uint8_t Machine::on_attribute(std::uint32_t ea, Access access, std::uint32_t new_bits,
                                   std::uint32_t instruction_address) {
  const std::uint8_t at = attr_[ea];
  const Word before = Word::from_bits(mem_[ea]);
  if (access == Access::write) {
    if (at & kAttrNdro) return kAttrNdro;
    if (!(at & kAttrWatchWrite)) return 0;
    watch_hit_ = WatchHit{ea, Access::write, before, Word::from_bits(new_bits), instruction_address};
    return kAttrWatchWrite;
  }
  if (!(at & kAttrWatchRead)) return 0;
  watch_hit_ = WatchHit{ea, Access::read, before, before, instruction_address};
  return kAttrWatchRead;
}

// ---------------------------------------------------------------- history and trace

void Machine::set_history(std::size_t capacity) {
  history_.assign(capacity == 0 ? 0 : std::bit_ceil(capacity), HistoryEntry{});
  history_next_ = 0;
}

std::vector<HistoryEntry> Machine::history(std::size_t n) const {
  const std::uint64_t kept = std::min<std::uint64_t>(history_next_, history_.size());
  const std::uint64_t count = std::min<std::uint64_t>(n, kept);
  std::vector<HistoryEntry> out;
  out.reserve(count);
  for (std::uint64_t i = history_next_ - count; i < history_next_; ++i)
    out.push_back(history_[i & (history_.size() - 1)]);
  return out;
}

void Machine::trace_to(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr)
    throw Error(fmt::format("cannot open trace file '{}': {}", path.string(), std::strerror(errno)));
  trace_.reset(f);
  std::fputs("# address  word     instruction          registers after it                  time (us)\n",
             f);
}

void Machine::stop_trace() { trace_.reset(); }

void Machine::write_trace(const HistoryEntry& e) {
  const std::string line = trace_line(e);
  std::fwrite(line.data(), 1, line.size(), trace_.get());
}

std::string Machine::trace_line(const HistoryEntry& e) const {
  return fmt::format("{:06o}  {:02o} {:04o}  {:<20} AU={:06o} AL={:06o} B={:06o}  {:.1f}\n", e.address,
                     isa::function_code(e.instruction), isa::y_field(e.instruction),
                     disassemble(e.instruction, e.address), e.a.au().bits(), e.a.al().bits(),
                     e.b.bits(), to_micros(e.ref_us));
}

// ---------------------------------------------------------------- disassembly

std::string Machine::disassemble(std::uint32_t address) const { return disassemble(read(address), address); }

// The assembler's one-statement printer. A data-bank operand is named in the bank SR selects, by
// presenting the instruction at the same offset in that bank.
std::string Machine::disassemble(Word w, std::uint32_t address) const {
  const isa::Instruction* in = isa::decode(w);
  const bool data_bank = in && in->bank == isa::Bank::data && sr_enables(sr_);
  const std::uint32_t context =
      data_bank ? sr_bank_base(sr_) + (address & (config_.bank_words - 1)) : address;
  return assembler::statement_text(w, context, &image_, config_);
}

}  // namespace sharp::emu
