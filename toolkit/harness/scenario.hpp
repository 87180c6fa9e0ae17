#pragma once
// A closed-loop scenario (docs/scenarios.md): initial condition and trim, environment, interface,
// STL cell values, timed events, the configurations to run, how to compare them and with what
// tolerances. Read from TOML; every fault names file:line:column.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/core/trim.hpp"
#include "aircraft/environment/turbulence.hpp"
#include "harness/configuration.hpp"  // not avionics.hpp: the reader builds alone (tests/fuzz)
#include "harness/navaid_errors.hpp"
#include "harness/waypoints.hpp"
#include "support/error.hpp"

namespace sharp::harness {

// Independent: each configuration flies its own aircraft from the same trim and seeds. Lockstep:
// one flies; the others receive the same inputs each frame and their outputs are compared. Both:
// the cells are compared in lockstep (what the forms compute from the same inputs) and the
// trajectories in independent flights (what each form does to the aircraft).
enum class CompareMode : std::uint8_t { independent, lockstep, both };

// Applied before the avionics run of the operate frame at time_s; `cycle = N` in the file is the
// report's iteration number (N = 1 the first operate frame, at 0 s), kept for the print-outs.
// `press = [n, ...]` presses the mode buttons of modes n (ID(n+1) = -1), as IMDSWT does.
struct Event {
  double time_s = 0;
  std::optional<int> cycle;
  std::vector<CellValue> set;
};

// How far apart two configurations' touchdowns (ConfigRun::touchdown) may be when a float form flies
// in one of them; between the others they agree exactly.
struct TouchdownTolerance {
  double x_ft = 0, y_ft = 0, sink_fps = 0, time_s = 0;
  bool operator==(const TouchdownTolerance&) const = default;
};

struct Tolerances {
  double lsb = 4.0;  // float against fixed or 1819A, per cell, unless `cells` says otherwise
  std::map<std::string, double, std::less<>> cells;       // LSBs
  std::map<std::string, double, std::less<>> trajectory;  // physical units, per variable
  std::optional<TouchdownTolerance> touchdown;  // none: a float form's touchdown is not judged
};

// [compare]: how `sharp compare` measures (docs/scenarios.md).
struct CompareSettings {
  double navigation_from_s = 0;  // the navigation errors are measured from this operate time on
};

// The runways of the world: the Dead Sea's shore to the highest airfields, inside the standard atmosphere.
inline constexpr double kLowestRunwayFt = -1400, kHighestRunwayFt = 15000;

struct EnvironmentChoice {
  std::optional<aircraft::environment::TurbulenceSeverity> turbulence;  // none by default
  double wind_kt = 0;  // the STOLAND altitude-variable wind, its speed at 20 ft
  double wind_from_deg = 0;  // its direction at the surface, coming from, from magnetic north (nav-wind)
  double runway_elevation_ft = 0;  // the runway above sea level (HRWYIC A(170)): the atmosphere and IRNALT
  std::optional<std::array<double, 2>> navaid_outage_s;  // every navaid lost over [start, end) of operate (nav-wind)
  NavaidErrors errors;  // [environment.mls], [environment.tacan], [environment.sensors]
};

// [aircraft]: the model data a scenario may change (docs/aircraft-model.md, "The ground attitude"):
// the tyres' bottoms below the CG in body axes, the model's 8 ft (a level floor) when not given.
struct AircraftChoice {
  std::optional<double> nose_wheel_z_ft, main_wheel_z_ft;
};

// What `sharp run` prints and writes (docs/decks.md): the deck's PRNT n, MESG, DYNC and the trim
// report at their place in the run, the dynamic print (IDYNPR = 1) and the CSV time history
// (IDYNTP = 1, ended by ITCLOS = 1) from their times.
enum class PrintKind : std::uint8_t { trim, basic_commons, initial_condition, avionics, message, dynamic_check };
// ic: after the I.C. cycles, before the trim; trim: after it; operate: at time_s of the operate run.
enum class Phase : std::uint8_t { ic, trim, operate };
struct Print {
  PrintKind kind = PrintKind::initial_condition;
  Phase phase = Phase::trim;
  double time_s = 0;
  std::string text;  // message
  SourcePos pos;
};
struct Outputs {
  std::vector<Print> prints;  // in the order they happen
  std::optional<double> dynamic_print_s;
  std::optional<double> time_history_s;
  std::optional<double> time_history_end_s;
  // STL cells the time history adds as columns, in physical units (a name, an alias or ARRAY(i)).
  std::vector<std::string> history_cells;
  SourcePos history_cells_pos;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  double duration_s = 10;
  int ic_frames = 20;  // ICRN: frames in the I.C. mode before operate
  std::uint64_t seed = 1975;
  CompareMode mode = CompareMode::independent;
  std::string flying;  // lockstep: the configuration that flies (default: the first)
  Tracing tracing = Tracing::record;
  aircraft::TrimRequest trim;
  // Trim in the mean wind at the initial height (docs/scenarios.md): the aircraft starts in steady
  // flight through the moving air; false trims in still air and meets the wind on the first frame
  // (a deck's TRIM).
  bool trim_in_wind = true;
  EnvironmentChoice environment;
  AircraftChoice aircraft;
  InterfaceConfig interface;
  std::vector<CellValue> cells;  // UDAT: set before the I.C. frames
  std::vector<Event> events;     // in time order
  std::vector<Configuration> configs;
  Tolerances tolerances;
  CompareSettings compare;
  Outputs outputs;
  SourcePos trim_pos;  // where the trim is asked for: a failure to trim points here
};

// sharp::SourceError at the offending key or value for syntax, unknown keys, wrong types and
// impossible values; the configurations' routine names are checked when the run starts.
Scenario load_scenario(const std::filesystem::path& file);
Scenario parse_scenario(std::string_view text, const std::filesystem::path& name);

std::string_view mode_name(CompareMode mode);
std::string_view print_kind_name(PrintKind kind);
std::string_view phase_name(Phase phase);

// The scenario as TOML that parse_scenario reads back to the same scenario (sharp convert).
std::string write_scenario(const Scenario& scenario);

// The cells a reference trajectory sets, as [[waypoint]] does: INWP at `list`, IWPTI(1) where a start
// time is given, and each waypoint's IWPXI(i) ... IWPVMX(i) at at[i - 1] (the deck converter writes
// the program's stored trajectory with them).
void append_waypoint_cells(const std::vector<Waypoint>& waypoints, std::optional<double> start_s, const SourcePos& list,
                           const std::vector<SourcePos>& at, std::vector<CellValue>& cells);

}  // namespace sharp::harness
