#pragma once
// `sharp run`: flies a scenario (a deck converted, or a scenario file) through the one closed-loop
// runner and prints what the report's DRIVER printed, where it printed it: the input echo, the
// I.C. run, "TRIM IS SUCCESSFUL AFTER N CYCLES", the C-8 initial-condition print-out (PRNT 3), the
// BASIC commons (PRNT 2), the avionics variables (PRNT 4), messages, the once-a-second dynamic
// print (IDYNPR) and the CSV time history (IDYNTP) under the output folder.
#include <filesystem>
#include <ostream>

#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::deck {

// The print-outs go to `out` as they happen, and the time history to out_dir/<name>-history.csv,
// so a run that fails part-way keeps what it printed and wrote. Returns the operate time reached.
double drive(const harness::Program& program, const harness::Scenario& scenario, std::ostream& out,
             const std::filesystem::path& out_dir);

}  // namespace sharp::deck
