#pragma once
// Test fixtures: variants of the STOLAND program that are wrong on purpose, to show the harness
// catches them.
#include <cstddef>
#include <string>

#include "harness/routine.hpp"
#include "harness/run.hpp"

namespace sharp::harness::fixtures {

// The STOLAND program plus PITMIS, a pitch-attitude monitor whose NEWFI form holds the attitude at
// 128 times the scale of ITHETA (46080 counts per degree): beyond 2.84 degrees it overflows, and
// the approach trim is at -3.95 degrees. Its float form is right; its 1819A form does not exist.
const Program& misscaled_program();

// The STOLAND program with LATINT's declaration missing its output IDZG5: the forms write a cell the
// routine does not declare.
const Program& undeclared_output_program();

// A configuration's flight by name, and a cell's column in the histories (each REQUIREs it exists).
const ConfigRun& config(const RunResult& r, const std::string& name);
ConfigRun& config(RunResult& r, const std::string& name);
std::size_t column(const RunResult& r, const std::string& cell);

// The message of the SourceError a scenario text read as s.toml raises, with its position; "(no error)".
std::string scenario_fault(const std::string& text);

}  // namespace sharp::harness::fixtures
