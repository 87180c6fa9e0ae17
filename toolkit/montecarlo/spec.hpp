#pragma once
// A campaign as the scenario file declares it, in its [montecarlo] table (docs/montecarlo.md): how
// many runs from which seed, the variables and the points where their statistics are kept, and the
// dispersions, each a target of the scenario with a distribution and bounds. Everything is checked
// against the scenario and the program before any run: a fault is a sharp::SourceError at the
// offending key. The reader needs only the program's cells (ProgramCells), not its routines, so
// that it builds without the avionics (tests/fuzz/montecarlo_fuzz.cpp).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/scenario.hpp"
#include "random/random.hpp"
#include "support/error.hpp"

namespace sharp::harness {
struct Program;
}

namespace sharp::montecarlo {

// A variable whose statistics a campaign keeps: a recorded trajectory column (harness::kTrajectory),
// or its rate over one frame. The first five are the STAT routine's (Table 4.9).
struct Variable {
  std::string_view name;
  std::string_view unit;
  std::string_view column;  // the harness::kTrajectory variable it reads
  bool rate = false;        // its change over the frame before the point, per second
};
inline constexpr std::array<Variable, 16> kVariables{{
    {"along_track", "ft", "x"},
    {"cross_track", "ft", "y"},
    {"altitude", "ft", "height"},
    {"airspeed", "kt", "airspeed"},
    {"airspeed_rate", "kt/s", "airspeed", true},
    {"theta", "deg", "theta"},
    {"phi", "deg", "phi"},
    {"psi", "deg", "psi"},
    {"q", "deg/s", "q"},
    {"p", "deg/s", "p"},
    {"r", "deg/s", "r"},
    {"elevator", "deg", "elevator"},
    {"aileron", "deg", "aileron"},
    {"rudder", "deg", "rudder"},
    {"pclp", "deg", "pclp"},
    {"time", "s", ""},  // the operate time: at points along x, the time of arrival
}};
inline constexpr std::size_t kStatVariables = 5;  // the default: STAT's five

// Where the statistics are kept: at operate times, or where the aircraft crosses positions along x
// (the report's stations on the approach).
enum class PointAxis : std::uint8_t { time, x };

enum class Distribution : std::uint8_t { normal, uniform, choice };

struct Dispersion {
  std::string target;  // trim.x_ft, environment.wind_kt, environment.turbulence, stl.CELL, ...
  Distribution distribution = Distribution::normal;
  double mean = 0, sigma = 0;  // normal, before truncation to [min, max]
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> values;  // choice: drawn with equal probability
  SourcePos pos;
};

// What a landing must meet to count (the `landed` scalar): the touchdown's x within [x_min, x_max]
// and the sink rate below sink_max at the touchdown and, with first_contact, at the first wheel's
// contact too (a nose wheel that met the runway before the mains).
struct TouchdownZone {
  double x_min_ft = 0, x_max_ft = 0, sink_max_fps = 0;
  bool first_contact = true;
};

struct Spec {
  std::uint64_t runs = 100;
  std::uint64_t seed = 0;              // default: the scenario's seed
  PointAxis axis = PointAxis::time;
  std::vector<double> points;          // operate times (s) or positions along x (ft), increasing
  std::vector<std::size_t> variables;  // indices of kVariables
  std::vector<Dispersion> dispersions;
  // "IPMODE": the first operate time the cell changes; "IPMODE=8": the first it holds 8.
  std::vector<std::string> transitions;
  std::optional<TouchdownZone> zone;  // none: `landed` has no samples
};

struct Transition {
  std::string cell;
  std::optional<double> value;  // NaN when the text after '=' is not a number (parse_spec refuses it)
};
Transition parse_transition(const std::string& text);

// What the reader checks stl.CELL targets and transitions against.
struct ProgramCells {
  std::function<std::optional<int>(std::string_view)> find;  // a cell's number by name (harness::find_cell)
  std::vector<int> recorded;                                   // what a run records: harness::Program::cells()
};
ProgramCells program_cells(const harness::Program& program);

// The [montecarlo] table of the scenario file `text` (named `file` in messages); `scenario` is that
// file already parsed, `cells` those of the avionics it runs, or `program` itself (for stl.CELL
// targets and transitions).
Spec parse_spec(std::string_view text, const std::filesystem::path& file, const harness::Scenario& scenario,
                const ProgramCells& cells);
Spec parse_spec(std::string_view text, const std::filesystem::path& file, const harness::Scenario& scenario,
                const harness::Program& program);

// One run's draws, one per dispersion (a choice draws the index of its value), from the stream of
// (run seed, target): adding or removing a dispersion leaves the others' draws unchanged.
std::vector<double> draw(const Spec& spec, random::Seed run_seed);
// The scenario with the draws applied: offsets added to the trim, wind and STL cells, the
// turbulence intensity replaced.
void apply(const Spec& spec, const std::vector<double>& drawn, const harness::Program& program,
           harness::Scenario& scenario);
// The cell an stl.CELL dispersion offsets (its base is the program's BLOCK DATA: apply), or empty.
std::string_view dispersed_cell(const Dispersion& d);
// A draw applied to any other target.
void apply_to_scenario(const Dispersion& d, double drawn, harness::Scenario& scenario);

// "0.25" for a number, the chosen value's name for a choice.
std::string drawn_text(const Dispersion& d, double drawn);

}  // namespace sharp::montecarlo
