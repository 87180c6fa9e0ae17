#pragma once
// The 1819A emulator (reconstructed as a UNIVAC 1219 CPU; docs/emulator.md). Every instruction of
// isa::table() executes through toolkit/word and costs its table time. The hot loop runs from a
// decoded copy of memory; history, per-routine profiling, read watchpoints and tracing switch to an
// instrumented copy of the loop, so they cost nothing when off.
//
// Time is counted in reference microseconds (the table's times at the 1219's 2 us memory cycle) and
// reported in microseconds scaled by MachineConfig::cycle_micros.

#include <array>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "emu/events.hpp"
#include "emu/routines.hpp"
#include "emu/symbols.hpp"
#include "image/image.hpp"
#include "isa/isa.hpp"
#include "isa/machine.hpp"
#include "word/word.hpp"

namespace sharp::emu {

// One executive frame of the report (50 ms): the default budget of a host call.
inline constexpr double kFrameMicros = 50'000.0;

// The return address a host call stores in the entry word; an indirect jump to it ends the call.
// It is beyond every configurable memory, so no program can reach it otherwise.
inline constexpr std::uint32_t kHostReturn = word::kWordMask;

// Fixed low-memory cells of the 1219 model: B registers, real-time clock and its interrupts.
inline constexpr std::uint32_t kBRegisterZero = 010;  // B0 (ICR = 0); B1..B7 are words 1..7
inline constexpr std::uint32_t kRtcMonitorVector = 012;
inline constexpr std::uint32_t kRtcOverflowVector = 013;
inline constexpr std::uint32_t kRtcGoal = 014;
inline constexpr std::uint32_t kRtcCounter = 015;
inline constexpr double kRtcHertz = 1024.0;

inline constexpr unsigned kChannels = 64;  // the 6-bit k field

enum class Access : std::uint8_t { read = 1, write = 2, read_write = 3 };
std::string_view access_name(Access a);

struct RunLimits {
  std::uint64_t instructions = std::numeric_limits<std::uint64_t>::max();
  double micros = std::numeric_limits<double>::infinity();
};

struct CallResult {
  Stop stop = Stop::returned;
  double micros = 0;             // the call's time, the caller's RJP included
  std::uint64_t instructions = 0;  // the RJP included
};

struct HistoryEntry {
  std::uint32_t address = 0;
  word::Word instruction;
  word::Accumulator a;  // after the instruction
  word::Word b;         // after the instruction
  std::uint64_t ref_us = 0;  // time after the instruction
};

struct WatchHit {
  std::uint32_t address = 0;  // the watched word
  Access access = Access::write;
  word::Word before;
  word::Word after;
  std::uint32_t instruction_address = 0;
};

// An I/O channel as host-visible buffers (docs/emulator.md, "I/O"). IN fills a memory buffer from
// `input`; OUT and OUTOV append to `output`, EXF and EXFOV to `functions`.
struct Channel {
  std::deque<word::Word> input;
  std::vector<word::Word> output;
  std::vector<word::Word> functions;
  bool input_active = false;
  bool output_active = false;
  bool function_active = false;
  std::uint32_t input_next = 0;  // the IN buffer still to fill: [input_next, input_end)
  std::uint32_t input_end = 0;
};

class Machine {
 public:
  // Throws sharp::Error for a configuration the model cannot run (see docs/emulator.md).
  explicit Machine(isa::MachineConfig config = {});
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  const isa::MachineConfig& config() const { return config_; }
  std::uint32_t memory_words() const { return size_; }

  // ---- image and symbols
  // Clears the machine (memory, registers, counters, routines, faults; breakpoints stay) and loads
  // the image's words, symbols and routine table. Words outside memory are a sharp::Error.
  void load(const image::Image& image);
  const SymbolTable& symbols() const { return symbols_; }
  const image::Image& image() const { return image_; }
  // An address or a value in the console syntax (symbols.hpp), with LOK = P.
  std::uint32_t address_of(std::string_view text) const { return parse_address(text, symbols_, p_); }
  word::Word value_of(std::string_view text) const { return parse_word(text, symbols_, p_); }

  // ---- host access to memory and registers: no NDRO check, no watchpoint, no time
  word::Word read(std::uint32_t address) const;
  void write(std::uint32_t address, word::Word w);
  // By name: a register (AU, AL, B, P, SR, ICR; these names take precedence) or an address
  // (a number or SYMBOL[+-n], see symbols.hpp). P, SR and ICR take the word's pattern.
  word::Word read(std::string_view where) const;
  void write(std::string_view where, word::Word w);
  std::span<const std::uint32_t> memory() const { return mem_; }
  Registers registers() const;
  word::Accumulator accumulator() const { return acc_; }
  void set_accumulator(word::Accumulator a) { acc_ = a; }
  void set_au(word::Word w) { acc_ = word::Accumulator(w, acc_.al()); }
  void set_al(word::Word w) { acc_ = word::Accumulator(acc_.au(), w); }
  void set_b(word::Word w) { write(b_address(), w); }
  void set_p(std::uint32_t p);
  void set_sr(unsigned sr);
  void set_icr(unsigned icr);
  std::uint32_t b_address() const { return icr_ == 0 ? kBRegisterZero : icr_; }
  // The base of the bank SR selects for data (SR bit 3 enables it; bits 2-0 and 4 number the bank).
  std::uint32_t sr_bank_base(unsigned sr) const {
    return isa::sr_bank(sr) * config_.bank_words;
  }
  static constexpr bool sr_enables(unsigned sr) { return isa::sr_enables(sr); }

  // ---- running. Each returns why it stopped; after Stop::fault, fault() says what happened.
  Stop step(std::uint64_t n = 1);  // a breakpoint at P does not stop the first instruction
  Stop run(RunLimits limits = {});
  // Host call: RJP to `entry` (the return address goes into the entry word), run until the routine
  // returns through it, a stop, or `max_micros` is exceeded (a runaway fault).
  CallResult call(std::uint32_t entry, double max_micros = kFrameMicros);
  CallResult call(std::string_view routine, double max_micros = kFrameMicros);
  void begin_call(std::uint32_t entry, double max_micros = kFrameMicros);
  bool in_call() const { return call_.active; }
  CallResult call_progress() const;  // the current or the last call
  bool waiting() const { return waiting_; }

  // A cycle budget per frame: set_frame_budget(0) turns it off. begin_frame() starts a frame.
  void set_frame_budget(double micros);
  void begin_frame();

  // ---- counters
  std::uint64_t instructions() const { return instructions_; }
  std::uint64_t ref_us() const { return ref_us_; }
  double micros() const { return to_micros(ref_us_); }
  double to_micros(std::uint64_t ref_us) const;
  const std::optional<Fault>& fault() const { return fault_; }
  void reset_counters();  // instructions, time, routine statistics, overflow records

  // ---- routines and profiling (call counts, instructions and self time per routine)
  void set_profiling(bool on) { profiling_ = on; }
  bool profiling() const { return profiling_; }
  const std::vector<RoutineStats>& routines() const { return routines_; }
  const std::string& routine_name(std::uint32_t address) const;

  // ---- arithmetic overflow records (the first kOverflowRecords; all are counted)
  static constexpr std::size_t kOverflowRecords = 4096;
  const std::vector<OverflowEvent>& overflows() const { return overflows_; }
  std::uint64_t overflow_count() const { return overflow_count_; }
  std::string describe(const OverflowEvent& e) const;

  // ---- breakpoints and watchpoints (addresses; resolve symbols with address_of)
  void set_breakpoint(std::uint32_t address);
  bool clear_breakpoint(std::uint32_t address);
  const std::set<std::uint32_t>& breakpoints() const { return breakpoints_; }
  void set_watchpoint(std::uint32_t address, Access access);
  bool clear_watchpoint(std::uint32_t address);
  const std::map<std::uint32_t, Access>& watchpoints() const { return watchpoints_; }
  const std::optional<WatchHit>& watch_hit() const { return watch_hit_; }

  // ---- history: a ring of at least `capacity` entries (rounded to a power of two); 0 turns it off
  void set_history(std::size_t capacity);
  std::size_t history_capacity() const { return history_.size(); }
  std::vector<HistoryEntry> history(std::size_t n) const;  // the most recent n, oldest first

  // ---- trace: one line per executed instruction
  void trace_to(const std::filesystem::path& path);  // sharp::Error if it cannot be opened
  void stop_trace();
  bool tracing() const { return trace_ != nullptr; }
  std::string trace_line(const HistoryEntry& e) const;

  // The word at `address` as an instruction, operands named by symbol where one names them.
  std::string disassemble(std::uint32_t address) const;
  std::string disassemble(word::Word w, std::uint32_t address) const;

  // ---- I/O, interrupts, console keys and stop switches
  Channel& channel(unsigned k);
  const Channel& channel(unsigned k) const;
  void push_input(unsigned k, std::span<const word::Word> words);
  void raise_interrupt(std::uint32_t vector);
  bool interrupt_lockout() const { return interrupt_lockout_; }
  void set_key(unsigned k, bool on);
  void set_stop_switch(unsigned k, bool on);

 private:
  // The decoded form of a memory word plus facts about its address.
  struct Decoded {
    isa::Op op = isa::Op::CMAL;
    std::uint8_t ref_us = 0;   // table time including the shift-count term
    std::uint8_t flags = 0;
    std::uint16_t field = 0;   // y, or k for format III
    std::uint16_t routine = kNoRoutine;
    std::uint32_t ea = 0;      // memory forms: y in the bank of the word's own address
  };
  static constexpr std::uint8_t kIndexed = 1;
  static constexpr std::uint8_t kDataBank = 2;  // operand in the SR-selected bank when SR enables it
  static constexpr std::uint8_t kIllegal = 4;
  static constexpr std::uint8_t kStale = 8;     // memory written since decoding: decode again
  static constexpr std::uint8_t kBreak = 16;
  static constexpr std::uint8_t kOutside = 32;  // a guard word past the end of memory
  static constexpr std::uint8_t kEntry = 64;    // a routine's entry word
  static constexpr std::uint8_t kMemory = 128;  // y is an address: an effective address is formed
  static constexpr std::uint8_t kTrap = kIllegal | kStale | kBreak | kOutside;
  static constexpr std::uint8_t kWordFlags = kIndexed | kDataBank | kIllegal | kMemory;
  static constexpr unsigned kUnconditionalStop = 040;  // STOP k with this k always stops
  static constexpr std::uint32_t kGuardWords = 4;  // P+1, P+2 (skips), P+3 (IN/OUT) past the end

  static constexpr std::uint8_t kAttrNdro = 1;
  static constexpr std::uint8_t kAttrWatchRead = 2;
  static constexpr std::uint8_t kAttrWatchWrite = 4;

  // How a pass of the hot loop ended.
  enum class Exit : std::uint8_t { limit, breakpoint, watchpoint, returned, halted, wait, attention, fault };
  // What a fault is about, for its message.
  enum class Cause : std::uint8_t {
    fetch, operand, jump, ndro, illegal, vector, divide_overflow, divide_by_zero, io_buffer, budget
  };

  struct CallState {
    bool active = false;
    std::uint32_t entry = 0;
    std::uint64_t start_ref = 0;
    std::uint64_t start_instructions = 0;
    std::uint64_t end_ref = 0;  // the first time that exceeds the budget
    std::uint64_t last_ref = 0;
    std::uint64_t last_instructions = 0;
    Stop last_stop = Stop::returned;
  };

  // What the run loop observes besides executing: nothing, the routine profile alone (the harness's
  // frames), or everything the console can ask for (history, trace, read watches, the profile).
  enum class Instrumentation : std::uint8_t { none, profile, full };
  template <Instrumentation kLevel>
  Exit execute(std::uint64_t end_instructions, std::uint64_t limit_ref);
  Exit dispatch(std::uint64_t end_instructions, std::uint64_t limit_ref);
  Exit step_over_breakpoint(std::uint64_t limit_ref);
  Instrumentation instrumentation() const;

  // ---- run-loop services (slow paths, out of line)
  void redecode(std::uint32_t address);
  Decoded decode_word(word::Word w, std::uint32_t address) const;
  void raise(FaultKind kind, Cause cause, std::uint32_t address, std::uint32_t operand);
  std::string fault_detail(Cause cause, std::uint32_t address, std::uint32_t operand) const;
  std::uint8_t on_attribute(std::uint32_t ea, Access access, std::uint32_t new_bits,
                            std::uint32_t instruction_address);
  void note_overflow(std::uint32_t address, std::uint64_t a, std::uint64_t b, std::uint64_t result,
                     bool wide);
  void note_call(std::uint32_t entry);
  void discover_routine(std::uint32_t entry);
  void write_trace(const HistoryEntry& e);
  std::uint64_t run_limit(std::uint64_t run_end_ref) const;
  std::optional<Stop> on_limit(std::uint64_t run_end_ref, std::uint64_t end_instructions);
  std::uint64_t budget_end(double micros) const;
  void finish_call(Stop stop);
  void rebuild_attributes();
  void assign_routines(const std::vector<image::Routine>& routines);

  // ---- I/O and interrupts (io.cpp)
  bool io_transfer(isa::Op op, unsigned k, std::uint32_t address);
  void io_flag(isa::Op op, unsigned k);
  bool io_inactive(isa::Op op, unsigned k) const;
  void io_force(isa::Op op, unsigned k, word::Word w);
  void deliver_input(Channel& c);
  bool interrupt_takeable() const;
  bool take_interrupt();
  void rtc_tick();
  std::uint64_t next_tick_ref() const;

  isa::MachineConfig config_;
  std::uint32_t size_ = 0;
  std::uint32_t bank_mask_ = 0;
  double scale_ = 1.0;  // actual microseconds per reference microsecond
  std::uint32_t rjp_ref_us_ = 0;  // what the caller's RJP of a host call costs
  std::vector<std::uint32_t> mem_;
  std::vector<Decoded> dec_;
  std::vector<std::uint8_t> attr_;
  image::Image image_;  // as loaded: its symbols name operands in disassembly
  SymbolTable symbols_;

  word::Accumulator acc_;
  std::uint32_t p_ = 0;
  std::uint8_t sr_ = 0;
  std::uint8_t icr_ = 0;
  std::uint64_t compare_at_ = std::numeric_limits<std::uint64_t>::max();  // instruction number
  bool compare_equal_ = false;
  bool compare_greater_ = false;  // greater or equal
  bool overflow_indicator_ = false;
  bool borrow_indicator_ = false;
  bool resume_flag_ = false;
  bool waiting_ = false;

  std::uint64_t instructions_ = 0;
  std::uint64_t ref_us_ = 0;
  std::optional<Fault> fault_;
  CallState call_;
  std::uint64_t frame_budget_ref_ = 0;  // 0: no frame budget
  std::uint64_t frame_end_ref_ = std::numeric_limits<std::uint64_t>::max();

  bool profiling_ = false;
  std::vector<RoutineStats> routines_;
  std::vector<OverflowEvent> overflows_;
  std::uint64_t overflow_count_ = 0;

  std::set<std::uint32_t> breakpoints_;
  std::map<std::uint32_t, Access> watchpoints_;
  std::size_t read_watches_ = 0;
  std::optional<WatchHit> watch_hit_;

  std::vector<HistoryEntry> history_;
  std::uint64_t history_next_ = 0;
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, FileCloser> trace_;

  std::array<Channel, kChannels> channels_;
  FaultKind io_fault_kind_ = FaultKind::outside_memory;  // why the last io_transfer failed
  std::uint32_t io_fault_address_ = 0;
  std::uint64_t keys_ = 0;
  std::uint64_t stop_switches_ = 0;
  bool interrupt_lockout_ = false;
  bool external_lockout_ = false;
  std::deque<std::uint32_t> internal_interrupts_;
  std::deque<std::uint32_t> external_interrupts_;
  bool rtc_enabled_ = false;
  std::uint64_t rtc_start_ref_ = 0;
  std::uint64_t rtc_ticks_ = 0;
};

}  // namespace sharp::emu
