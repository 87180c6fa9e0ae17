#pragma once
// Each subcommand group of `sharp` adds itself to the application here; main() calls them in order.
#include <CLI/CLI.hpp>

namespace sharp::cli {

// Thrown by a command that ran but whose result calls for a non-zero exit (a failed comparison).
struct ExitStatus {
  int status;
};

void add_compare_command(CLI::App& app);  // compare (docs/harness.md)
void add_equiv_commands(CLI::App& app);   // equiv, audit
void add_bench_command(CLI::App& app);    // bench (docs/benchmarks.md)
void add_budget_command(CLI::App& app);   // budget (docs/budget.md)

void add_demo_command(CLI::App& app);
void add_asm_commands(CLI::App& app);  // asm, disasm
void add_isa_command(CLI::App& app);
void add_emu_command(CLI::App& app);
void add_debug_command(CLI::App& app);
void add_trim_command(CLI::App& app);  // the C-8A's TRIM
void add_stl_command(CLI::App& app);   // the STL common table (docs/stl.md)
void add_new_routine_command(CLI::App& app);  // new-routine (docs/new-routine.md)
void add_run_commands(CLI::App& app);  // run, convert: the job decks (docs/decks.md)
void add_montecarlo_commands(CLI::App& app);  // montecarlo, merge (docs/montecarlo.md)

}  // namespace sharp::cli
