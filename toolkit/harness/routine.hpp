#pragma once
// An avionics routine registered once: its report name, the STL cells it reads, writes and keeps,
// and its three implementations (docs/harness.md). The harness runs any routine in any form inside
// the same executive; a Program is the routines of one avionics program and its frame sequence.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fixed/policy.hpp"
#include "fixed/variable.hpp"
#include "harness/form.hpp"
#include "harness/waypoints.hpp"
#include "word/word.hpp"

namespace sharp::common {
class CommonBlock;
}

namespace sharp::harness {

// The floating-point (NEWFL) view of a common block: cell n holds its value in physical units
// (the scale's unit) at index n - 1, as the FORTRAN's IA(n) but unscaled.
using FloatBlock = std::span<double>;
using ConstFloatBlock = std::span<const double>;

template <class Q>
double& at(FloatBlock c, const fixed::Cell<Q>& cell) {
  return c[static_cast<std::size_t>(cell.number) - 1];
}
template <class Q>
double at(ConstFloatBlock c, const fixed::Cell<Q>& cell) {
  return c[static_cast<std::size_t>(cell.number) - 1];
}

// A routine's NEWFI form instantiated for the policies the harness runs it under.
struct FixedForm {
  void (*untraced)(fixed::CellBlock) = nullptr;
  void (*recording)(fixed::CellBlock) = nullptr;
  void (*trapping)(fixed::CellBlock) = nullptr;
};
#define SHARP_FIXED_FORM(fn) \
  ::sharp::harness::FixedForm { &fn<::sharp::fixed::untraced>, &fn<::sharp::fixed::recording>, &fn<::sharp::fixed::trapping> }

// Consecutive cells of the common block (one cell, or an array), with the physical interval the
// equivalence test draws random inputs from. A discrete's interval is {-1, 0}: it draws one of them.
struct CellRange {
  std::string_view name;
  int first = 0;
  int count = 1;
  double low = 0, high = 0;  // an empty interval (low == high) takes the cell's value as recorded
};

template <class Q>
constexpr CellRange cells(const fixed::Cell<Q>& cell, double low = 0, double high = 0) {
  return {cell.name, cell.number, 1, low, high};
}
template <class Q, std::size_t N>
constexpr CellRange cells(const fixed::CellArray<Q, N>& array, double low = 0, double high = 0) {
  return {array.name, array.first(), static_cast<int>(N), low, high};
}

// A documented reason for two forms to differ, and the test that it is the reason: `applies` sees
// the block after the first form ran (cells by number, as fixed::CellBlock).
struct Exception {
  Form a = Form::fixed;
  Form b = Form::emulated;
  std::string_view cell;  // the cell that may differ
  std::string_view why;
  bool (*applies)(std::span<const word::Word> after) = nullptr;
};

// How far a cell of the float form may stray from the fixed one, and why: a recursive state
// accumulates the rounding of each step (a washout's by its time constant over the frame, an
// integrator's as a random walk), beyond the default tolerance meant for a single computation.
// An input a cell is computed from which the other form computes its own way (the navigation
// position, WPINTZ's times): what its difference between the two runs carries into the cell.
struct CarriedInput {
  std::string_view cell;  // a cell, or an array's name: the largest difference of its elements
  double gain = 0;        // the cell's units per the input's unit, the sensitivity's bound
  std::string_view times = {};  // non-empty: the gain is per unit of this cell's value in the first run
};

struct Tolerance {
  std::string_view cell;
  double lsb = 0;
  std::string_view why;
  // In the closed loop (sharp compare) a recursive filter also carries the differences of its inputs,
  // which the two forms compute each in their own way: its bound there, when it is larger than `lsb`.
  double loop_lsb = 0;
  std::string_view loop_why = {};
  // A state whose loop closes through the aircraft (the integral of an error the aircraft's response
  // removes, and the commands that add it): in lockstep the follower's copy integrates the flyer's
  // residual error open loop and has no bound of its own. Non-empty: why; `sharp compare` then
  // explains its lockstep divergence with it, and the independent flights' trajectories judge it.
  std::string_view open_in_lockstep = {};
  // A discrete decision (a mode word) the forms may take a few frames apart, the float value a hair
  // the other side of a threshold the fixed one crosses, and the transient that follows. Non-empty: the
  // discretes' cells. `sharp compare` explains this cell's divergence beyond its bound (status
  // "exception", with `transition_why`) when every frame beyond it lies within `transition_frames`
  // after a frame where one of the discretes' two histories differ only in when they change: each
  // form's value there is one the other holds within that many frames. A decision one form never
  // takes stays a failure.
  std::vector<std::string_view> transitions = {};
  int transition_frames = 0;
  std::string_view transition_why = {};
  // With a float form, the cell's bound at each frame adds every carried input's gain times that
  // input's difference between the two runs at the same frame (`sharp compare`, both modes): one
  // call's bound plus what the inputs the cell is a function of carry, as measured, where a bound
  // from the inputs' own closed-loop bounds would be too loose to catch a slip. `carried_why`: the
  // sensitivities' derivation.
  std::vector<CarriedInput> carried = {};
  std::string_view carried_why = {};
  // A cell several routines write, each in its own modes (IPHCOM: AP4DLT in 4D, RMLS in the lateral
  // MLS mode): non-empty, this declaration judges the frames where the discrete `writer_mode` holds
  // one of `writer_modes` in the first run (`sharp compare`); the first declaration naming no mode
  // judges the others.
  std::string_view writer_mode = {};
  std::vector<double> writer_modes = {};
};

struct RoutineSpec {
  std::string_view name;  // the report's: LATINT, INTEGG ...
  std::string_view description;
  std::vector<CellRange> inputs;   // read only
  std::vector<CellRange> outputs;  // written (and possibly read after writing)
  std::vector<CellRange> state;    // read and written: persists from frame to frame
  void (*floating)(FloatBlock) = nullptr;
  FixedForm fixed;
  std::string_view entry;  // the 1819A listing's entry label; empty: the name
  // Repository paths, for the reports. A routine has an 1819A form when it names its listing.
  std::string_view float_source, fixed_source, listing;
  std::vector<Exception> exceptions;
  std::vector<Tolerance> tolerances;  // float against fixed, beyond the scenario's default

  std::string_view entry_label() const { return entry.empty() ? name : entry; }
  bool has(Form form) const;
};

// One 1819A source of the program: its file name (as INCLUDE and diagnostics see it) and text.
struct Source {
  std::string name;
  std::string text;
  bool operator==(const Source&) const = default;
};

// An avionics program: its common block, its routines, and the executive's frame sequence
// (report Fig. 3.11). The host executive runs `frame` in order; the 1819A form of the whole frame
// is the listing's `executive` entry, which calls the same routines in the same order.
struct Program {
  std::string name;
  const common::CommonBlock* block = nullptr;
  std::vector<RoutineSpec> routines;
  std::vector<std::string_view> frame;
  std::string_view executive;           // 1819A entry label of the whole frame (STLEXC)
  std::vector<Source> listing_sources;  // assembled in order, as one program
  std::vector<Source> includes;         // INCLUDE files by name (the generated STL include)
  // BLOCK DATA (the report's EBLOCK): cell number -> default value in physical units, set before
  // anything runs.
  std::vector<std::pair<int, double>> block_data;
  // The discrete INPUT sets when the aircraft reaches the touchdown cut-off: the run ends there.
  std::string_view terminate_cell;
  // The reference trajectory of EBLOCK, for a job deck that flies the 4D guidance without waypoints
  // (docs/decks.md); waypoint 1 at 0 s.
  std::vector<Waypoint> stored_trajectory;

  const RoutineSpec* find(std::string_view name) const;
  const RoutineSpec& routine(std::string_view name) const;  // sharp::Error naming the known ones
  // Every cell any routine names, in cell order, without repeats: what comparisons look at.
  std::vector<int> cells() const;
  // The float-against-fixed tolerance a routine declares for the cell (by number), if one does.
  const Tolerance* tolerance(int cell) const;
  // Every routine's declaration for the cell, in the program's order.
  std::vector<const Tolerance*> tolerances(int cell) const;
};

}  // namespace sharp::harness
