// Every routine of stoland::program() alone, and COMFIL (a listing not in the frame yet), on random vectors drawn from its cells' intervals and
// on the ends of each interval: the fixed form and the listing agree to the bit on the whole STL
// block (outside a documented exception); the fixed form records no overflow; the float form, run
// on the same words' physical values, is within the stated LSBs of the fixed form (the routine's
// declared tolerance of a cell, or the default of a single call).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/program_navfilter.hpp"
#include "fixed/fixed.hpp"
#include "harness/cells.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;

namespace {

constexpr int kRandomVectors = 1500;

// Float against fixed, in LSBs of each written cell: what the fixed form's truncations (a divide,
// a shift, the final rescale to a servo's D/A scale) and RND's rounding can leave. The routines
// without arithmetic that rounds agree exactly.
double tolerance_lsb(std::string_view routine) {
  static const std::map<std::string_view, double> kTolerance{{"INTEGC", 1}, {"PITATT", 1}, {"ROLATT", 1},
                                                             {"LATINT", 1}, {"PITSAS", 2}, {"RYSAS", 2}};
  const auto it = kTolerance.find(routine);
  return it == kTolerance.end() ? 0 : it->second;
}

// The routine's own tolerance of a cell, where it declares one (a state that carries a rounding
// from call to call, a filter's gain on a truncated input), else the default of a single call.
double tolerance_lsb(const harness::RoutineSpec& r, int cell) {
  double lsb = tolerance_lsb(r.name);
  for (const harness::Tolerance& t : r.tolerances) {
    // As the harness reads it (an array's element as "IDCBR(5)"; nav-filter).
    const std::optional<int> named = harness::find_cell(*program().block, t.cell);
    if (named && *named == cell) lsb = std::max(lsb, t.lsb);
  }
  return lsb;
}

// A documented exception of the routine for this pair of forms names the cell and holds on the block
// the first form left.
bool explained(const harness::RoutineSpec& r, harness::Form a, harness::Form b, int cell,
               const Block& after) {
  for (const harness::Exception& e : r.exceptions) {
    const common::CellSpec* named = program().block->find(e.cell);
    if (e.a == a && e.b == b && named && named->cell == cell && e.applies(after)) return true;
  }
  return false;
}

// Fixed and 1819A on one vector: every covered cell to the bit.
void check_fixed_against_listing(const harness::RoutineSpec& r, Emulated& emulated, const Block& in) {
  const Block fixed = run_fixed(r, in);
  const Block listing = emulated.run(r, in);
  for (int cell = 1; cell <= static_cast<int>(in.size()); ++cell) {
    const common::CellSpec* spec = program().block->covering(cell);
    if (!spec || word_of(fixed, cell) == word_of(listing, cell)) continue;
    INFO(fmt::format("{}: cell {} ({}) fixed {:06o} listing {:06o}", r.name, cell, spec->name,
                     word_of(fixed, cell).bits(), word_of(listing, cell).bits()));
    CHECK(explained(r, harness::Form::fixed, harness::Form::emulated, cell, fixed));
  }
}

// Float against fixed on one vector: each written cell within the routine's LSBs.
void check_float_against_fixed(const harness::RoutineSpec& r, const Block& in) {
  const Block fixed = run_fixed(r, in);
  const std::vector<double> floating = run_float(r, in);
  Block float_words = in;
  for (int cell : written_cells(r)) set(float_words, cell, floating[static_cast<std::size_t>(cell) - 1]);
  for (int cell : written_cells(r)) {
    const double lsb = program().block->covering(cell)->lsb();
    const double value = floating[static_cast<std::size_t>(cell) - 1];
    const double difference = std::abs(value - physical(fixed, cell));
    if (difference <= (tolerance_lsb(r, cell) + 1e-6) * lsb) continue;  // 1e-6: the doubles' own rounding
    INFO(fmt::format("{}: cell {} float {} fixed {} ({} LSB)", r.name, cell, value, physical(fixed, cell),
                     difference / lsb));
    CHECK(explained(r, harness::Form::floating, harness::Form::fixed, cell, float_words));
  }
}

void check_no_overflow(const harness::RoutineSpec& r, const Block& in) {
  fixed::Context context;
  const fixed::Scope scope(context);
  Block out = in;
  r.fixed.recording(out);
  INFO(r.name << ": "
              << (context.overflows().empty() ? std::string() : context.overflows().front().describe()));
  CHECK(context.overflow_count() == 0);
}

// The vectors of a routine: random ones, then each interval's ends one cell at a time.
std::vector<Block> vectors(const harness::RoutineSpec& r, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Block> all;
  for (int i = 0; i < kRandomVectors; ++i) all.push_back(random_vector(r, rng));
  for (const auto* list : {&r.inputs, &r.state})
    for (const harness::CellRange& range : *list)
      for (const double end : {range.low, range.high})
        for (int i = 0; i < range.count && range.low != range.high; ++i) {
          Block b = random_vector(r, rng);
          set(b, range.first + i, end);
          all.push_back(b);
        }
  return all;
}

// The frame's routines, and COMFIL: its listing is in bank 4 but it is not in the frame yet
// (docs/navigation.md, "COMFIL: the listing in bank 4").
std::vector<harness::RoutineSpec> covered() {
  std::vector<harness::RoutineSpec> all = program().routines;
  all.push_back(stoland::comfil_routine());
  return all;
}

}  // namespace

TEST_CASE("each routine's fixed form and listing agree to the bit, and the float form within its LSBs") {
  Emulated emulated;
  std::uint64_t seed = 1975;
  for (const harness::RoutineSpec& r : covered()) {
    SECTION(std::string(r.name)) {
      for (const Block& in : vectors(r, seed)) {
        check_fixed_against_listing(r, emulated, in);
        check_float_against_fixed(r, in);
        check_no_overflow(r, in);
      }
    }
    ++seed;
  }
}
