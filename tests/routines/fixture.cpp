#include "tests/routines/fixture.hpp"

#include <catch2/catch.hpp>

#include "harness/avionics.hpp"

namespace sharp::routines_test {

namespace {

const common::CommonBlock& table() { return *program().block; }

bool covered(int cell) { return table().covering(cell) != nullptr; }

}  // namespace

const harness::Program& program() { return stoland::program(); }

const image::Image& assembled() {
  static const std::shared_ptr<const harness::EmulatedProgram> assembled_program = harness::assemble(program());
  return assembled_program->image;
}

word::Word& word_of(Block& block, int cell) { return block[static_cast<std::size_t>(cell) - 1]; }
word::Word word_of(const Block& block, int cell) { return block[static_cast<std::size_t>(cell) - 1]; }
void set(Block& block, int cell, double value) { word_of(block, cell) = table().to_word(cell, value); }
void set_counts(Block& block, int cell, std::int32_t n) { word_of(block, cell) = *word::Word::from_int(n); }
double physical(const Block& block, int cell) { return table().to_physical(cell, word_of(block, cell)); }
std::int32_t counts(const Block& block, int cell) { return word_of(block, cell).value(); }

Block block_data() {
  Block b{};
  for (const auto& [cell, value] : program().block_data) set(b, cell, value);
  return b;
}

Block random_vector(const harness::RoutineSpec& routine, std::mt19937_64& rng) {
  Block b = block_data();
  std::uniform_real_distribution<double> unit(0, 1);
  for (const auto* list : {&routine.inputs, &routine.state})
    for (const harness::CellRange& range : *list) {
      if (range.low == range.high) continue;
      for (int i = 0; i < range.count; ++i) {
        const int cell = range.first + i;
        const bool discrete = table().covering(cell)->unit == "discrete";
        const double u = unit(rng);
        set(b, cell,
            discrete ? (u < 0.5 ? range.low : range.high) : range.low + (range.high - range.low) * u);
      }
    }
  return b;
}

Block run_fixed(const harness::RoutineSpec& routine, const Block& in) {
  Block out = in;
  routine.fixed.untraced(out);
  return out;
}

std::vector<double> run_float(const harness::RoutineSpec& routine, const Block& in) {
  std::vector<double> c(in.size(), 0.0);
  for (int cell = 1; cell <= static_cast<int>(in.size()); ++cell)
    if (covered(cell)) c[static_cast<std::size_t>(cell) - 1] = physical(in, cell);
  routine.floating(c);
  return c;
}

Emulated::Emulated() { machine_.load(assembled()); }

Block Emulated::call(std::string_view entry, const Block& in) {
  for (int cell = 1; cell <= static_cast<int>(in.size()); ++cell)
    if (covered(cell)) machine_.write(table().address(cell), word_of(in, cell));
  last_ = machine_.call(entry);
  REQUIRE(last_.stop == emu::Stop::returned);
  Block out{};
  for (int cell = 1; cell <= static_cast<int>(out.size()); ++cell)
    if (covered(cell)) word_of(out, cell) = machine_.read(table().address(cell));
  return out;
}

std::vector<int> named_cells(const harness::RoutineSpec& routine) {
  std::vector<int> all;
  for (const auto* list : {&routine.inputs, &routine.outputs, &routine.state})
    for (const harness::CellRange& range : *list)
      for (int i = 0; i < range.count; ++i) all.push_back(range.first + i);
  return all;
}

std::vector<int> written_cells(const harness::RoutineSpec& routine) {
  std::vector<int> all;
  for (const auto* list : {&routine.outputs, &routine.state})
    for (const harness::CellRange& range : *list)
      for (int i = 0; i < range.count; ++i) all.push_back(range.first + i);
  return all;
}

Ran run(Emulated& emulated, std::string_view routine, const Block& in) {
  const harness::RoutineSpec& r = program().routine(routine);
  Ran ran{run_fixed(r, in), run_float(r, in)};
  const Block listing = emulated.run(r, in);
  for (int c = 1; c <= static_cast<int>(in.size()); ++c) {
    INFO(routine << " cell " << c);
    REQUIRE(word_of(ran.fixed, c) == word_of(listing, c));
  }
  return ran;
}

}  // namespace sharp::routines_test
