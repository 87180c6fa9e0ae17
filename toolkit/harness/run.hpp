#pragma once
// The closed-loop runner: initial condition -> trim -> I.C. frames -> operate, at the report's rates
// (one 50 ms avionics frame per aircraft cycle of LOOP3 once and LOOP2 twice), for every
// configuration of a scenario, independently or in lockstep. Deterministic: the same scenario and
// seed give bit-identical histories.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "aircraft/core/aircraft.hpp"
#include "aircraft/core/trim.hpp"
#include "harness/avionics.hpp"
#include "harness/scenario.hpp"

namespace sharp::harness {

struct TrajectoryVariable {
  std::string_view name;
  std::string_view unit;
  double tolerance;  // default float-against-fixed tolerance in independent runs
};
// The time histories every run records, at the start of each frame.
inline constexpr std::array<TrajectoryVariable, 14> kTrajectory{{
    {"theta", "deg", 0.1},   {"phi", "deg", 0.1},     {"psi", "deg", 0.1},       {"q", "deg/s", 0.2},
    {"p", "deg/s", 0.2},     {"r", "deg/s", 0.2},     {"height", "ft", 1.0},     {"airspeed", "kt", 0.5},
    {"x", "ft", 5.0},        {"y", "ft", 5.0},        {"elevator", "deg", 0.2},  {"aileron", "deg", 0.2},
    {"rudder", "deg", 0.2},  {"pclp", "deg", 0.2},
}};

struct ConfigRun {
  std::string name;
  std::unique_ptr<Avionics> avionics;
  std::size_t frames = 0;           // operate frames recorded
  std::vector<double> trajectory;   // frames x kTrajectory
  std::vector<double> cells;        // frames x RunResult::cells, physical units
  std::vector<std::uint32_t> bits;  // frames x RunResult::cells, the words' patterns
  std::string stop;                 // why it stopped before the scenario's end, if it did
  // The main wheels' first contact in its flight; or, when the flight ended at its stop height (IZ,
  // the report's touchdown cut-off) before any contact, where and how fast it sank there.
  aircraft::TouchdownRecord touchdown;
  bool touchdown_at_stop = false;
  // Any wheel's first contact (the nose wheel's when it came down nose-low); not occurred when the
  // flight stopped before a wheel touched.
  aircraft::FirstContactRecord first_contact;
  double at(std::size_t frame, std::size_t column, std::size_t columns) const {
    return cells[frame * columns + column];
  }
};

struct RunResult {
  const Scenario* scenario = nullptr;
  const Program* program = nullptr;
  std::vector<int> cells;               // the program's cells, compared by name
  std::vector<std::string> cell_names;
  std::vector<ConfigRun> configs;       // independent flights; in lockstep mode, the lockstep set
  std::vector<ConfigRun> lockstep;      // mode both: the lockstep set, whose cells are compared
  std::size_t flying = 0;               // lockstep: the configuration that flew
  // The set whose cells are compared, and the one whose trajectories are.
  const std::vector<ConfigRun>& compared_cells() const { return lockstep.empty() ? configs : lockstep; }
  std::shared_ptr<const EmulatedProgram> emulated;
  double frame_s = 0.05;
};

// Sees the first flight as it goes (`sharp run`'s print-outs, docs/decks.md): the trim it starts
// from, then the aircraft and the flying configuration after the I.C. frames (time 0) and after
// each operate frame (the operate time reached).
class FlightWatch {
 public:
  virtual ~FlightWatch() = default;
  virtual void trimmed(const aircraft::AircraftModel& model, const aircraft::TrimResult& trim) = 0;
  virtual void frame(double time_s, const aircraft::Aircraft& aircraft, const ConfigRun& flying) = 0;
};

struct RunOptions {
  bool record = true;  // keep the histories (benchmarks turn it off)
  FlightWatch* watch = nullptr;
  Avionics::Observer observer;  // given to every configuration whose master is the fixed block
  isa::MachineConfig machine;   // the 1819A the emulated forms run on (`sharp budget` varies it)
};

// sharp::Error for an impossible trim, an unknown cell or routine, or a fault in an emulated routine.
RunResult run(const Program& program, const Scenario& scenario, const RunOptions& options = {});

// The scenario's mean wind at a height above the runway (ft/s, the runway axes, z down): what its
// aircraft meets without the turbulence, and what the trim in the wind trims in.
Eigen::Vector3d mean_wind_fps(const Scenario& s, double height_ft);

}  // namespace sharp::harness
