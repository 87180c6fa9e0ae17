#pragma once
// `sharp budget` (docs/budget.md): the hardware budget of the avionics program.
//   - Stage reports: what the NEWFI stage estimates a routine costs in core words and 1819A time
//     (fixed/cost.hpp: the instructions its operations stand for, timed by the ISA table), next to
//     what its listing measures (words of the assembled image, time on the emulator), with the
//     estimate's error. `sharp equiv` and `sharp audit` carry one per routine; `sharp budget
//     --routines` tabulates them for the whole program.
//   - Trade-offs: core by bank against the memory's capacity, and the worst frame of the 1819A
//     program flown in a scenario against the 50 ms frame, for any memory size, bank size and
//     memory-cycle time (isa::MachineConfig).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fixed/trace.hpp"
#include "harness/avionics.hpp"
#include "harness/routine.hpp"
#include "harness/scenario.hpp"
#include "isa/machine.hpp"

namespace sharp::harness {

// The 1819A instructions a NEWFI context has counted so far, by ISA table entry, over every routine.
using InstructionCounts = std::array<std::uint64_t, fixed::OpCounts::kInstructions>;
InstructionCounts instruction_counts(const fixed::Context& context);

// The code words a routine's NEWFI code stands for, with the routines it calls. Every instruction
// a call executes is a word of the listing, and a branch one call skips another takes, so the
// estimate is, per instruction, the most any one call executed; the RJP a call is charged stands
// for the entry word the return address goes into. A loop's body is counted once per pass: loops
// make the estimate high.
class CoreEstimate {
 public:
  // One call, from the context's counts before and after it.
  void add_call(const InstructionCounts& before, const InstructionCounts& after);
  std::uint64_t words() const;
  std::uint64_t calls() const { return calls_; }

 private:
  InstructionCounts most_{};
  std::uint64_t calls_ = 0;
};

// The NEWFI stage's figures and the listing's for one routine, on the same calls: per call times
// (the estimate of every routine the call entered, against the emulator's time of the host call).
struct StageFigures {
  CoreEstimate core;
  TimeStats estimated;
  TimeStats measured;
};

// The stage report of a routine with a listing: code words and µs per call (mean and worst),
// estimate, measured and the estimate's error in percent of the measured figure. The listing's
// words are those of its entry routine and of every routine an RJP in them reaches.
nlohmann::json stage_report(const RoutineSpec& routine, const StageFigures& figures, const EmulatedProgram& emulated);
// The stage reports of an equivalence or audit document's routines as one Markdown table.
std::string stage_markdown(const nlohmann::json& routines);

// `sharp budget --routines`: every routine with a listing, from an equivalence document.
nlohmann::json routine_budget(const nlohmann::json& equivalence);
std::string routine_budget_markdown(const nlohmann::json& doc);

struct BudgetOptions {
  isa::MachineConfig machine;     // memory size, bank size and the cycle when `cycles_us` is empty
  std::vector<double> cycles_us;  // memory-cycle times to fly the program at, one run each
};

// Core by bank and the worst frame at each cycle. sharp::Error when the program does not fit the
// configured memory.
nlohmann::json program_budget(const Program& program, const Scenario& scenario, const BudgetOptions& options);
std::string program_budget_markdown(const nlohmann::json& doc);

}  // namespace sharp::harness
