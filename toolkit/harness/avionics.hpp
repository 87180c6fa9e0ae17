#pragma once
// One configuration's avionics computer: the STL common block and the routines of a Program, each
// in the form the configuration names, run frame by frame by the host executive (or, when every
// routine is in the 1819A form, by the listing's own executive on the emulator).
//
// Where the state lives follows the report (Fig. 2.1):
//   - all-float: a float common block in physical units; nothing is quantised;
//   - otherwise the fixed-point common block (18-bit words) is the master. A float routine is
//     embedded through USCAL (its cells unscaled before it runs) and SCALN (its outputs and state
//     scaled back after); an 1819A routine through its cells copied into emulator memory at their
//     1819A addresses and back;
//   - all-1819A: the emulator's memory is the master and the listing's STLEXC runs the frame, so its
//     cycle count is the true frame time.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emu/machine.hpp"
#include "fixed/trace.hpp"
#include "harness/configuration.hpp"
#include "harness/routine.hpp"
#include "image/image.hpp"
#include "isa/machine.hpp"

namespace sharp::harness {

// Configuration (which form each routine runs in) and Tracing: harness/configuration.hpp.

// One overflow, from whichever form saw it.
struct OverflowRecord {
  std::string source;     // newfi, emulator, interface (UTIL2 scaling), scaln (a float routine's output)
  std::string routine;
  std::string cell;       // the STL cell it concerns, where one is known
  std::string where;      // C++ file:line, or listing file:line
  std::string operation;
  std::string description;
  std::uint64_t frame = 0;
};

struct TimeStats {
  std::uint64_t calls = 0;
  double min_us = std::numeric_limits<double>::infinity();
  double max_us = 0;
  double sum_us = 0;
  std::uint64_t worst_frame = 0;
  void add(double us, std::uint64_t frame);
  double mean_us() const { return calls ? sum_us / static_cast<double>(calls) : 0; }
};

// The 1819A program, assembled once and shared by every configuration that runs it.
struct EmulatedProgram {
  isa::MachineConfig machine;
  image::Image image;
  std::vector<std::uint32_t> address;  // 1819A address of each cell number (index = cell), 0: none
};
// Assembles the program's listing with its includes (sharp::Error with every diagnostic).
std::shared_ptr<const EmulatedProgram> assemble(const Program& program, const isa::MachineConfig& machine = {});

class Avionics {
 public:
  // `emulated` is needed when any routine runs in the 1819A form.
  Avionics(const Program& program, Configuration configuration, std::shared_ptr<const EmulatedProgram> emulated,
           Tracing tracing = Tracing::record);
  ~Avionics();
  Avionics(const Avionics&) = delete;
  Avionics& operator=(const Avionics&) = delete;

  const Configuration& configuration() const { return configuration_; }
  const Program& program() const { return program_; }
  Form form(std::size_t frame_slot) const { return slots_[frame_slot].form; }
  bool uses(Form form) const;

  // A cell's value in physical units, as the interface delivers and collects it. In the fixed
  // common the value is scaled to the nearest count; a value beyond the word saturates and is
  // recorded as an interface overflow.
  void set(int cell, double physical);
  double get(int cell) const;
  // The word the cell holds (a float common's value scaled to the nearest count, saturated).
  word::Word word(int cell) const;
  // Stores a word as it is (a float common takes its physical value).
  void set_word(int cell, word::Word w);

  // One executive frame (report Fig. 3.11). An emulator fault is a sharp::Error naming the frame.
  void frame();
  // Called before each routine of a host-sequenced frame with the fixed common block as the routine
  // finds it (recording input vectors); only configurations whose master is the fixed block.
  using Observer = std::function<void(const RoutineSpec&, std::span<const word::Word>)>;
  void observe(Observer observer);
  bool observable() const { return !float_master_ && !emulator_master_; }
  std::uint64_t frames() const { return frames_; }

  std::vector<OverflowRecord> overflows() const;  // every record kept, NEWFI ones included
  std::uint64_t overflow_count() const;
  // Frame and routine times: measured on the emulator, estimated from NEWFI operation counts
  // (Tracing::record), or absent for float forms.
  const TimeStats& frame_time() const { return frame_time_; }
  bool frame_time_measured() const { return uses(Form::emulated); }
  bool has_times() const;
  const std::map<std::string, TimeStats, std::less<>>& routine_times() const { return routine_times_; }
  const fixed::Context& newfi_context() const { return context_; }
  const emu::Machine* machine() const { return machine_.get(); }

 private:
  struct Copy {
    int cell;
    std::uint32_t address;
  };
  struct Slot {
    const RoutineSpec* routine = nullptr;
    Form form = Form::fixed;
    std::vector<int> cells;       // every cell it names
    std::vector<int> written;     // outputs and state
    std::vector<Copy> copy_in;    // emulated: into memory before the call
    std::vector<Copy> copy_out;   // emulated: back after it
    std::uint32_t entry = 0;
    std::size_t profile_index = 0;
  };

  void run_slot(Slot& slot);
  void run_float_embedded(const Slot& slot);
  void run_emulated(Slot& slot);
  void run_fixed(const Slot& slot);
  void call_emulated(std::uint32_t entry, std::string_view what);
  void collect_emulator_overflows();
  std::string operand_cell(std::uint32_t instruction_address) const;
  void time_emulated_routines();
  void time_newfi_routines();
  std::uint32_t address_of(int cell) const;
  void record(OverflowRecord r);

  const Program& program_;
  const common::CommonBlock& block_;
  Configuration configuration_;
  std::shared_ptr<const EmulatedProgram> emulated_;
  Tracing tracing_;
  bool float_master_ = false;     // every routine is float: the common is physical
  bool emulator_master_ = false;  // every routine is 1819A: the common is emulator memory
  std::vector<Slot> slots_;
  std::vector<double> floats_;         // the float common, or a float routine's USCAL copy
  std::vector<word::Word> words_;      // the fixed common
  std::unique_ptr<emu::Machine> machine_;
  std::uint32_t executive_entry_ = 0;
  fixed::Context context_;
  Observer observer_;
  std::vector<OverflowRecord> records_;
  std::uint64_t dropped_records_ = 0;
  std::size_t emulator_overflows_seen_ = 0;
  // A routine's time at the end of the last frame, and its statistics (std::map nodes are stable).
  struct Timed {
    std::uint64_t reference = 0;
    TimeStats* stats = nullptr;
  };
  std::vector<Timed> profile_;  // by emulator routine index
  std::vector<Timed> newfi_;    // by NEWFI context routine index
  std::uint64_t frames_ = 0;
  TimeStats frame_time_;
  std::map<std::string, TimeStats, std::less<>> routine_times_;
};

}  // namespace sharp::harness
