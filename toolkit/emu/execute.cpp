// The instruction loop. Registers live in locals for the length of a pass and are written back on
// every exit; anything rare (faults, watchpoints, overflow records, I/O, interrupts) is an
// out-of-line call. The switch covers every isa::Op without a default, so -Wswitch (an error here)
// proves that every instruction of the table is implemented.
#include <algorithm>
#include <bit>
#include <limits>
#include <utility>

#include "emu/machine.hpp"

namespace sharp::emu {
namespace {

using isa::Op;
using word::Accumulator;
using word::Word;

// Jumps whose operand y is the target itself (an out-of-memory y is a bad jump, not a bad operand).
constexpr bool is_direct_jump(Op op) {
  switch (op) {
    case Op::JP: case Op::JPAUZ: case Op::JPALZ: case Op::JPAUNZ: case Op::JPALNZ: case Op::JPAUP:
    case Op::JPALP: case Op::JPAUNG: case Op::JPALNG: case Op::BJP: case Op::RJP:
      return true;
    default:
      return false;
  }
}

// Memory-operand instructions that read the word at the effective address (for read watchpoints).
constexpr bool reads_operand(Op op) {
  switch (op) {
    case Op::STRZ: case Op::STRB: case Op::STRAL: case Op::STRAU:
      return false;
    default:
      return !is_direct_jump(op);
  }
}

constexpr Word bits(std::uint32_t raw) { return Word::from_bits(raw); }

// The end-around borrow of the subtractive adder that word::add/subtract model: a - b needs one
// exactly when a's pattern is below b's (a + b is a - ~b). Only SKPNBO observes it.
constexpr bool borrows(std::uint64_t a, std::uint64_t b) { return a < b; }

}  // namespace

template <Machine::Instrumentation kLevel>
Machine::Exit Machine::execute(const std::uint64_t end_instructions, const std::uint64_t limit_ref) {
  std::uint32_t* const mem = mem_.data();
  Decoded* const dec = dec_.data();
  const std::uint8_t* const attr = attr_.data();
  const std::uint32_t size = size_;
  // The instrumented loop's state, in locals like the registers.
  HistoryEntry* const ring = history_.data();
  const std::uint64_t ring_mask = history_.size() - 1;
  const bool keep_history = !history_.empty();
  std::uint64_t ring_next = history_next_;
  const bool watch_reads = read_watches_ != 0;
  const bool tracing = trace_ != nullptr;
  // The profile marks where execution entered the routine it is in, and charges the routine the
  // instructions and time since the mark when execution leaves it: one compare an instruction.
  constexpr bool kFull = kLevel == Instrumentation::full;
  const bool profiling = kLevel == Instrumentation::profile || (kFull && profiling_);
  std::uint16_t profiled = kNoRoutine;
  std::uint64_t mark_left = 0;
  std::uint64_t mark_ref = 0;
  const auto charge_profile = [&](std::uint64_t to_left, std::uint64_t to_ref) {
    RoutineStats& r = routines_[profiled];
    r.instructions += mark_left - to_left;
    r.ref_us += to_ref - mark_ref;
    mark_left = to_left;
    mark_ref = to_ref;
  };

  std::uint32_t p = p_;
  Accumulator acc = acc_;
  // Instructions are counted down in `left`; the number of the one executing is start + taken.
  const std::uint64_t start = instructions_;
  constexpr std::uint64_t kMost = std::numeric_limits<std::uint64_t>::max() - 2;  // room for +2 below
  const std::uint64_t budget = end_instructions > start ? std::min(end_instructions - start, kMost) : 0;
  std::uint64_t left = budget;
  std::uint64_t ref = ref_us_;
  mark_left = left;
  mark_ref = ref;
  // The last compare as `left` + 1 when it executed (0: none; budget + 1: the instruction just before
  // this pass), so the instruction right after it sees compare_left == left + 2.
  std::uint64_t compare_left = compare_at_ == start ? budget + 1 : 0;
  bool compare_equal = compare_equal_;
  bool compare_greater = compare_greater_;
  std::uint8_t sr = sr_;
  std::uint8_t icr = icr_;
  std::uint32_t baddr = b_address();
  // kDataBank while SR selects the data bank: the flag test then picks SR's bank.
  std::uint8_t sr_data = sr_enables(sr) ? kDataBank : 0;
  std::uint32_t data_base = sr_bank_base(sr);

  std::uint64_t limit = limit_ref;
  Exit exit = Exit::limit;
  FaultKind fault_kind = FaultKind::illegal_instruction;
  Cause cause = Cause::illegal;
  std::uint32_t fault_operand = 0;

  const auto save = [&] {
    if (profiling) charge_profile(left, ref);
    p_ = p;
    acc_ = acc;
    instructions_ = start + (budget - left);
    ref_us_ = ref;
    compare_at_ = compare_left == 0 ? std::numeric_limits<std::uint64_t>::max()
                                    : start + (budget + 1 - compare_left);
    compare_equal_ = compare_equal;
    compare_greater_ = compare_greater;
    sr_ = sr;
    icr_ = icr;
    history_next_ = ring_next;
  };
  const auto stop_after = [&](Exit e) {
    if (exit == Exit::limit) exit = e;
    limit = 0;
  };
  // A store through the attribute check: NDRO faults, watched words stop after the instruction.
  const auto store = [&](std::uint32_t a, std::uint32_t value) {
    if (attr[a]) [[unlikely]] {
      const std::uint8_t hit = on_attribute(a, Access::write, value, p);
      if (hit & kAttrNdro) {
        fault_kind = FaultKind::ndro_write;
        cause = Cause::ndro;
        fault_operand = a;
        return false;
      }
      if (hit & kAttrWatchWrite) stop_after(Exit::watchpoint);
    }
    mem[a] = value;
    dec[a].flags |= kStale;
    return true;
  };
  const auto b = [&] { return bits(mem[baddr]); };
  const auto al = [&] { return acc.al(); };
  const auto au = [&] { return acc.au(); };
  const auto set_al = [&](Word w) { acc = Accumulator(acc.au(), w); };
  const auto set_au = [&](Word w) { acc = Accumulator(w, acc.al()); };
  const auto overflowed = [&](bool overflow, std::uint64_t x, std::uint64_t y, std::uint64_t r,
                              bool wide) {
    if (overflow) [[unlikely]] note_overflow(p, x, y, r, wide);
  };
  // The result of an 18-bit add or subtract of `v` to AL, its overflow recorded.
  const auto into_al = [&](word::Result<Word> r, Word v) {
    overflowed(r.overflow, acc.al().bits(), v.bits(), r.value.bits(), false);
    set_al(r.value);
  };

  while (left != 0 && ref < limit) {
    const Decoded d = dec[p];
    if (d.flags & kTrap) [[unlikely]] {
      if (d.flags & kStale) {
        redecode(p);
        continue;
      }
      if (d.flags & kBreak) {
        exit = Exit::breakpoint;
        break;
      }
      const bool outside = (d.flags & kOutside) != 0;
      fault_kind = outside ? FaultKind::outside_memory : FaultKind::illegal_instruction;
      cause = outside ? Cause::fetch : Cause::illegal;
      goto fault_at_fetch;
    }
    --left;
    ref += d.ref_us;
    std::uint32_t next = p + 1;
    std::uint32_t instruction_bits = 0;
    if constexpr (kFull) instruction_bits = mem[p];

    std::uint32_t ea = 0;
    if (d.flags & kMemory) {
      ea = d.flags & sr_data ? data_base + d.field : d.ea;
      if (d.flags & kIndexed) ea += mem[baddr];
      if (ea >= size) [[unlikely]] {
        fault_kind = FaultKind::outside_memory;
        cause = is_direct_jump(d.op) ? Cause::jump : Cause::operand;
        fault_operand = ea;
        goto fault_in_instruction;
      }
      if constexpr (kFull) {
        if (watch_reads && (attr[ea] & kAttrWatchRead) && reads_operand(d.op)) {
          on_attribute(ea, Access::read, mem[ea], p);
          stop_after(Exit::watchpoint);
        }
      }
    }
    // An indirect jump: the host-return sentinel ends a host call, anything else beyond memory faults.
    const auto jump_indirect = [&](std::uint32_t target) {
      if (target < size) [[likely]] {
        next = target;
        return true;
      }
      if (target == kHostReturn && call_.active) {
        next = p;
        stop_after(Exit::returned);
        return true;
      }
      fault_kind = FaultKind::outside_memory;
      cause = Cause::jump;
      fault_operand = target;
      return false;
    };
    // The return jump into `entry`: the return address goes into the entry word.
    const auto enter = [&](std::uint32_t entry) {
      if (!store(entry, next)) return false;
      if (!(dec[entry].flags & kEntry)) discover_routine(entry);
      if constexpr (kLevel != Instrumentation::none) {
        if (profiling) note_call(entry);
      }
      next = entry + 1;
      return true;
    };
    // Evaluated only by the cases that use them.
    const auto compared = [&] { return compare_left == left + 2; };
    const auto y = [&] { return bits(mem[ea]); };  // the operand word
    const auto k_constant = [&] { return word::sign_extend_constant(d.field); };

    switch (d.op) {
      case Op::CMAL:
      case Op::CMSK: {
        const Word mask = d.op == Op::CMSK ? au() : Word::minus_zero();
        const std::int32_t lhs = word::bit_and(al(), mask).value();
        const std::int32_t rhs = word::bit_and(y(), mask).value();
        compare_equal = lhs == rhs;
        compare_greater = lhs >= rhs;
        compare_left = left + 1;
        break;
      }
      case Op::SLSU:
        set_al(word::bit_or(word::bit_and(al(), bits(~au().bits())), word::bit_and(y(), au())));
        break;
      case Op::ENTAU: set_au(y()); break;
      case Op::ENTAL: set_al(y()); break;
      case Op::ADDAL: {
        const Word v = y();
        into_al(word::add(al(), v), v);
        break;
      }
      case Op::SUBAL: {
        const Word v = y();
        into_al(word::subtract(al(), v), v);
        break;
      }
      case Op::ADDA:
      case Op::SUBA: {
        // The 36-bit operand is the even/odd pair: low half at the even address.
        const std::uint32_t low = ea & ~1u;
        const Accumulator y36(bits(mem[low | 1u]), bits(mem[low]));
        const bool add = d.op == Op::ADDA;
        auto r = add ? word::add(acc, y36) : word::subtract(acc, y36);
        borrow_indicator_ = borrows(acc.bits(), add ? ~y36.bits() & word::kAccMask : y36.bits());
        if (add && config_.adda_plus_one) {
          const auto plus = word::add(r.value, Accumulator::from_bits(1));
          r = {plus.value, r.overflow || plus.overflow};
        }
        overflowed(r.overflow, acc.bits(), y36.bits(), r.value.bits(), true);
        acc = r.value;
        break;
      }
      case Op::MULAL: acc = word::multiply(al(), y()); break;
      case Op::DIVA: {
        const auto q = word::divide(acc, y());
        if (q.status != word::DivideStatus::ok) [[unlikely]] {
          const bool by_zero = q.status == word::DivideStatus::divide_by_zero;
          fault_kind = by_zero ? FaultKind::divide_by_zero : FaultKind::divide_overflow;
          cause = by_zero ? Cause::divide_by_zero : Cause::divide_overflow;
          fault_operand = ea;
          goto fault_in_instruction;
        }
        acc = q.a;
        break;
      }
      case Op::IRJP: {
        const std::uint32_t target = y().bits();
        if (target >= size) {
          fault_kind = FaultKind::outside_memory;
          cause = Cause::jump;
          fault_operand = target;
          goto fault_in_instruction;
        }
        if (!enter(target)) goto fault_in_instruction;
        break;
      }
      case Op::ENTB:
        if (!store(baddr, y().bits())) goto fault_in_instruction;
        break;
      case Op::JP: next = ea; break;
      case Op::ENTBK:
        if (!store(baddr, k_constant().bits())) goto fault_in_instruction;
        break;
      case Op::ENTBKB:
        if (!store(baddr, word::add(b(), k_constant()).value.bits())) goto fault_in_instruction;
        break;
      case Op::STRZ:
        if (!store(ea, 0)) goto fault_in_instruction;
        break;
      case Op::STRB:
        if (!store(ea, b().bits())) goto fault_in_instruction;
        break;
      case Op::STRAL:
        if (!store(ea, al().bits())) goto fault_in_instruction;
        break;
      case Op::STRAU:
        if (!store(ea, au().bits())) goto fault_in_instruction;
        break;
      case Op::SLSET: set_al(word::bit_or(al(), y())); break;
      case Op::SLCL: set_al(word::bit_and(al(), y())); break;
      case Op::SLCP: set_al(word::bit_xor(al(), y())); break;
      case Op::IJPEI:
        if (!jump_indirect(y().bits())) goto fault_in_instruction;
        interrupt_lockout_ = false;
        stop_after(Exit::attention);
        break;
      case Op::IJP:
        if (!jump_indirect(y().bits())) goto fault_in_instruction;
        break;
      case Op::BSK:
        if (b().value() == y().value()) {
          next = p + 2;
        } else if (!store(baddr, word::add(b(), bits(1)).value.bits())) {
          goto fault_in_instruction;
        }
        break;
      case Op::ISK:
        if (y().is_zero()) {
          next = p + 2;
        } else if (!store(ea, word::subtract(y(), bits(1)).value.bits())) {
          goto fault_in_instruction;
        }
        break;
      case Op::JPAUZ: if (compared() ? compare_equal : au().is_zero()) next = ea; break;
      case Op::JPALZ: if (compared() ? compare_equal : al().is_zero()) next = ea; break;
      case Op::JPAUNZ: if (compared() ? !compare_equal : !au().is_zero()) next = ea; break;
      case Op::JPALNZ: if (compared() ? !compare_equal : !al().is_zero()) next = ea; break;
      case Op::JPAUP: if (compared() ? compare_greater : !au().negative()) next = ea; break;
      case Op::JPALP: if (compared() ? compare_greater : !al().negative()) next = ea; break;
      case Op::JPAUNG: if (compared() ? !compare_greater : au().negative()) next = ea; break;
      case Op::JPALNG: if (compared() ? !compare_greater : al().negative()) next = ea; break;
      case Op::ENTALK: set_al(k_constant()); break;
      case Op::ADDALK: {
        const Word v = k_constant();
        into_al(word::add(al(), v), v);
        break;
      }
      case Op::STRICR:
        if (!store(ea, (y().bits() & ~077u) | icr)) goto fault_in_instruction;
        break;
      case Op::BJP:
        if (!b().is_zero()) {
          if (!store(baddr, word::subtract(b(), bits(1)).value.bits())) goto fault_in_instruction;
          next = ea;
        }
        break;
      case Op::STRADR:
        if (!store(ea, (y().bits() & ~07777u) | (al().bits() & 07777u))) goto fault_in_instruction;
        break;
      case Op::STRSR:
        if (!store(ea, (y().bits() & ~077u) | sr)) goto fault_in_instruction;
        sr = static_cast<std::uint8_t>(sr & ~010u);
        sr_data = sr_enables(sr) ? kDataBank : 0;
        break;
      case Op::RJP:
        if (!enter(ea)) goto fault_in_instruction;
        break;

      // ---- format III
      case Op::SIN: case Op::SOUT: case Op::SEXF: case Op::INSTP: case Op::OUTSTP: case Op::EXFSTP:
        io_flag(d.op, d.field);
        break;
      case Op::IN: case Op::OUT: case Op::EXF:
        if (!io_transfer(d.op, d.field, p)) {
          fault_kind = io_fault_kind_;
          cause = Cause::io_buffer;
          fault_operand = io_fault_address_;
          goto fault_in_instruction;
        }
        next = p + 3;
        break;
      case Op::RTC:
        rtc_enabled_ = true;
        rtc_start_ref_ = ref;
        rtc_ticks_ = 0;
        stop_after(Exit::attention);
        break;
      case Op::SRSM: resume_flag_ = true; break;
      case Op::SKPIIN: case Op::SKPOIN: case Op::SKPFIN:
        if (io_inactive(d.op, d.field)) next = p + 2;
        break;
      case Op::WTFI: stop_after(Exit::wait); break;
      case Op::OUTOV: case Op::EXFOV: io_force(d.op, d.field, al()); break;
      case Op::RIL:
        interrupt_lockout_ = false;
        stop_after(Exit::attention);
        break;
      case Op::RXL:
        external_lockout_ = false;
        stop_after(Exit::attention);
        break;
      case Op::SIL: interrupt_lockout_ = true; break;
      case Op::SXL: external_lockout_ = true; break;
      case Op::RSHAU: set_au(word::shift_right(au(), d.field)); break;
      case Op::RSHAL: set_al(word::shift_right(al(), d.field)); break;
      case Op::RSHA: acc = word::shift_right(acc, d.field); break;
      case Op::SF: {
        // Normalise: double A until its two top bits differ (or A is zero), at most k places; the
        // number of places goes to B, where a program can use it as an exponent.
        unsigned places = 0;
        Accumulator x = acc;
        const auto normalised = [](Accumulator v) {
          return v.is_zero() || ((v.bits() >> 35) & 1u) != ((v.bits() >> 34) & 1u);
        };
        while (places < d.field && !normalised(x)) {
          x = word::rotate_left(x, 1);
          ++places;
        }
        if (!store(baddr, places)) goto fault_in_instruction;
        acc = x;
        break;
      }
      case Op::LSHAU: set_au(word::rotate_left(au(), d.field)); break;
      case Op::LSHAL: set_al(word::rotate_left(al(), d.field)); break;
      case Op::LSHA: acc = word::rotate_left(acc, d.field); break;
      case Op::SKP:
        if ((keys_ >> d.field) & 1u) next = p + 2;
        break;
      // The indicator skips test and clear.
      case Op::SKPNBO: if (!std::exchange(borrow_indicator_, false)) next = p + 2; break;
      case Op::SKPOV: if (std::exchange(overflow_indicator_, false)) next = p + 2; break;
      case Op::SKPNOV: if (!std::exchange(overflow_indicator_, false)) next = p + 2; break;
      case Op::SKPODD:
      case Op::SKPEVN: {
        const bool odd = (std::popcount(word::bit_and(al(), au()).bits()) & 1) != 0;
        if (odd == (d.op == Op::SKPODD)) next = p + 2;
        break;
      }
      case Op::STOP:
        if (d.field == kUnconditionalStop || ((stop_switches_ >> d.field) & 1u)) stop_after(Exit::halted);
        break;
      case Op::SKPNR: if (!std::exchange(resume_flag_, false)) next = p + 2; break;
      case Op::RND: {
        const auto r = word::round_to_upper(acc);
        overflowed(r.overflow, acc.bits(), 0, r.value.bits(), true);
        set_al(r.value);
        break;
      }
      case Op::CPAL: set_al(word::complement(al())); break;
      case Op::CPAU: set_au(word::complement(au())); break;
      case Op::CPA: acc = word::complement(acc); break;
      case Op::ENTICR:
        icr = static_cast<std::uint8_t>(d.field & 07u);
        baddr = icr == 0 ? kBRegisterZero : icr;
        break;
      case Op::ENTSR:
        sr = static_cast<std::uint8_t>(d.field & 037u);
        sr_data = sr_enables(sr) ? kDataBank : 0;
        data_base = sr_bank_base(sr);
        break;
    }
    if constexpr (kFull) {
      if (keep_history) ring[ring_next++ & ring_mask] = {p, bits(instruction_bits), acc, b(), ref};
    }
    if constexpr (kLevel != Instrumentation::none) {
      if (profiling && d.routine != profiled) [[unlikely]] {
        charge_profile(left + 1, ref - d.ref_us);  // up to this instruction, which is d.routine's
        profiled = d.routine;
      }
    }
    if constexpr (kFull) {
      if (tracing) [[unlikely]] write_trace({p, bits(instruction_bits), acc, b(), ref});
    }
    p = next;
  }

  save();
  return exit;

fault_in_instruction:
  ++left;
  ref -= dec[p].ref_us;  // the word has not changed: a faulting instruction stores nothing
fault_at_fetch:
  save();
  raise(fault_kind, cause, p, fault_operand);
  return Exit::fault;
}

Machine::Instrumentation Machine::instrumentation() const {
  if (!history_.empty() || trace_ != nullptr || read_watches_ != 0) return Instrumentation::full;
  return profiling_ ? Instrumentation::profile : Instrumentation::none;
}

Machine::Exit Machine::dispatch(std::uint64_t end_instructions, std::uint64_t limit_ref) {
  switch (instrumentation()) {
    case Instrumentation::none: return execute<Instrumentation::none>(end_instructions, limit_ref);
    case Instrumentation::profile: return execute<Instrumentation::profile>(end_instructions, limit_ref);
    case Instrumentation::full: break;
  }
  return execute<Instrumentation::full>(end_instructions, limit_ref);
}

}  // namespace sharp::emu
