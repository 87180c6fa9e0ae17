#pragma once
// The routines of stoland::program() run alone in their three forms on one STL block: the fixed
// form on the words, the listing on the emulator (the program's embedded sources assembled in
// memory with the generated include, the cells written at their 1819A addresses), the float form on
// the words' physical values.
#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "emu/machine.hpp"
#include "harness/routine.hpp"
#include "image/image.hpp"

namespace sharp::routines_test {

using Block = stl::StlCommon;

const harness::Program& program();
const image::Image& assembled();  // the program's listings, assembled once

// BLOCK DATA's values, every other cell +0.
Block block_data();

word::Word& word_of(Block& block, int cell);
word::Word word_of(const Block& block, int cell);
void set(Block& block, int cell, double physical);
void set_counts(Block& block, int cell, std::int32_t counts);
double physical(const Block& block, int cell);
std::int32_t counts(const Block& block, int cell);

// A vector for the routine: BLOCK DATA, then every input and state cell drawn from its interval
// (uniform; a discrete one of its ends; a cell whose interval is empty keeps BLOCK DATA's value).
Block random_vector(const harness::RoutineSpec& routine, std::mt19937_64& rng);

// The forms. Each returns the block after the routine ran on `in`.
Block run_fixed(const harness::RoutineSpec& routine, const Block& in);
std::vector<double> run_float(const harness::RoutineSpec& routine, const Block& in);

// One emulator with the program loaded; a call writes every cell the STL table covers into memory,
// calls the entry and reads them all back.
class Emulated {
 public:
  Emulated();
  Block call(std::string_view entry, const Block& in);
  Block run(const harness::RoutineSpec& routine, const Block& in) { return call(routine.entry_label(), in); }
  const emu::CallResult& last() const { return last_; }
  emu::Machine& machine() { return machine_; }

 private:
  emu::Machine machine_;
  emu::CallResult last_;
};

// A routine run in its three forms from `in`: the fixed block, which the listing's must equal in every
// cell (a failed REQUIRE), and the float form's physical values.
struct Ran {
  Block fixed;
  std::vector<double> floating;
  double at(int cell_number) const { return physical(fixed, cell_number); }
  double float_at(int cell_number) const { return floating[static_cast<std::size_t>(cell_number) - 1]; }
};
Ran run(Emulated& emulated, std::string_view routine, const Block& in);

// Every cell the routine names (inputs, outputs, state).
std::vector<int> named_cells(const harness::RoutineSpec& routine);
// The cells it writes: outputs and state.
std::vector<int> written_cells(const harness::RoutineSpec& routine);

}  // namespace sharp::routines_test
