#pragma once
// The comparison report document (docs/reports.md) read into types. Every renderer works from this
// model, never from the JSON, so a document is checked once, completely, before anything is drawn.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace sharp::report {

struct Scenario {
  std::string name;
  std::optional<std::string> file;
  std::string mode;
  double duration_s = 0;
  double frame_s = 0;
  std::int64_t frames = 0;
  std::uint64_t seed = 0;
  std::optional<std::string> description;
  std::optional<std::string> flying;  // lockstep: the configuration that flies (optional member)
};

struct RoutineForm {
  std::string routine;
  std::string form;
};

// When and where a wheel met the runway, and how fast the CG sank there.
struct ContactPoint {
  double time_s = 0, x_ft = 0, y_ft = 0, sink_rate_fps = 0;
};

// The first wheel of any strut to meet the runway: the nose wheel's when the flight came down nose-low.
struct FirstContact : ContactPoint {
  std::string gear;  // "nose" or "main"
  double theta_deg = 0;
};

// Where the main wheels first met the runway (or the touchdown cut-off ended the flight before them).
struct Touchdown : ContactPoint {
  std::optional<double> theta_deg;            // optional member (older documents): the pitch attitude there
  std::optional<FirstContact> first_contact;  // optional member (older documents); null: no wheel touched
};

struct Config {
  std::string name;
  std::vector<RoutineForm> forms;
  std::optional<std::int64_t> frames;  // frames it ran (optional member)
  std::optional<std::string> stop;     // why it stopped before the end (optional member)
  std::optional<Touchdown> touchdown;  // optional member; null: the flight did not touch down
};

// Difference between two configurations in one STL cell.
struct CellDivergence {
  std::string a;
  std::string b;
  std::string kind;
  std::string name;
  std::optional<std::int64_t> cell;
  std::string unit;
  double lsb = 0;
  double max_abs = 0;
  double max_lsb = 0;
  double rms = 0;
  double rms_lsb = 0;
  std::optional<double> time_of_max_s;
  std::optional<double> first_beyond_s;
  double tolerance_lsb = 0;
  bool pass = false;
  std::optional<std::string> exception;  // the documented reason a difference is accepted
};

// Difference between two configurations in one aircraft trajectory variable.
struct TrajectoryDivergence {
  std::string a;
  std::string b;
  std::string name;
  std::string unit;
  double max_abs = 0;
  double rms = 0;
  std::optional<double> time_of_max_s;
  double tolerance = 0;
  std::optional<double> first_beyond_s;
  bool pass = false;
};

// One traced overflow site (NEWFI or emulator) with how often it fired.
struct Overflow {
  std::string config;
  std::string run;  // "independent" (its own aircraft) or "lockstep"
  std::string source;
  std::optional<std::string> routine;
  std::optional<std::string> cell;
  std::optional<std::string> where;
  double first_time_s = 0;
  std::int64_t count = 0;
  std::string operation;
  std::string description;
  std::optional<std::string> explained;
};

struct CoreBank {
  std::int64_t bank = 0;
  std::int64_t code = 0;
  std::int64_t constant = 0;
  std::int64_t data = 0;
  std::int64_t common = 0;  // STL common words allocated in the bank (optional member, 0 if absent)
  std::int64_t used = 0;
};

struct CoreRoutine {
  std::string name;
  std::int64_t bank = 0;
  std::string entry;
  std::int64_t code = 0;
  std::int64_t constant = 0;
  std::int64_t data = 0;
  std::int64_t words = 0;
};

struct Core {
  std::int64_t bank_words = 0;
  std::vector<CoreBank> banks;
  std::vector<CoreRoutine> routines;
};

struct Timing {
  double min_us = 0;
  double mean_us = 0;
  double max_us = 0;
};

struct FrameTiming : Timing {
  std::int64_t worst_frame = 0;
  double worst_time_s = 0;
};

struct RoutineTiming : Timing {
  std::string name;
  std::int64_t calls = 0;
};

struct ConfigCycles {
  std::string config;
  bool measured = false;  // counted on the emulator; false: estimated by the NEWFI cost model
  FrameTiming frame;
  std::vector<RoutineTiming> routines;
};

struct Cycles {
  double frame_budget_us = 0;
  std::vector<ConfigCycles> configs;
};

// One configuration's time history of a variable; nullopt where it has no value (a non-finite one).
struct Series {
  std::size_t config = 0;  // index into Document::configs
  std::vector<std::optional<double>> values;
};

struct Variable {
  std::string name;
  std::string unit;
  std::vector<Series> series;  // in the order of Document::configs
};

struct Trajectories {
  std::vector<double> time_s;
  std::vector<Variable> variables;
};

// The navigation estimate minus the truth on one axis, over the measured frames (none: no frame).
struct NavigationAxisError {
  std::string name;   // along-track, cross-track, height
  std::string cell;   // the estimate's STL cell
  std::string truth;  // the trajectory variable it estimates
  std::string unit;
  std::optional<double> mean;
  std::optional<double> sigma;
  std::optional<double> max_abs;
  std::optional<double> time_of_max_s;
};

// A change of the selected navaid (INAVSL) and the horizontal estimate's transient after it
// (docs/reports.md, "Navigation error").
struct NavaidSwitch {
  double time_s = 0;
  double from = 0, to = 0;  // INAVSL before and after
  double window_s = 0;      // measured over
  double step_ft = 0;       // from the error before to the settled error
  double moved_ft = 0;      // the error's largest distance from its value before
  double largest_step_ft = 0;  // in one frame
  double settled_after_s = 0;  // the last time it was beyond 10 ft of the settled error
};

struct ConfigNavigationError {
  std::string config;
  std::int64_t frames = 0;  // measured
  std::vector<NavigationAxisError> axes;
  std::vector<NavaidSwitch> switches;
};

struct NavigationError {
  double from_s = 0;  // measured from this operate time ([compare] navigation_from_s)
  std::vector<ConfigNavigationError> configs;
};

struct Verdict {
  bool pass = false;
  std::vector<std::string> failures;
};

struct Document {
  std::string tool;
  std::string version;
  Scenario scenario;
  std::vector<Config> configs;
  std::vector<CellDivergence> divergence;
  std::vector<TrajectoryDivergence> trajectory_divergence;
  std::vector<Overflow> overflows;
  std::optional<Core> core;  // none when no configuration was assembled for the 1819A
  Cycles cycles;
  Trajectories trajectories;
  std::optional<NavigationError> navigation;  // none when the program has no navigation estimate
  Verdict verdict;
};

// The document, or sharp::Error naming the first missing, mistyped or inconsistent field by its JSON
// pointer.
Document read_document(const nlohmann::json& doc);

}  // namespace sharp::report
