#include "harness/run.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aircraft/environment/environment.hpp"
#include "aircraft/units.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "harness/util2.hpp"  // Util2, InterfaceSignals: run.cpp uses them itself
#include "support/error.hpp"

namespace sharp::harness {

namespace {

namespace env = aircraft::environment;
using aircraft::kCycleSeconds;
using aircraft::kLoop2Seconds;

struct ResolvedValue {
  int cell;
  double value;
};

std::vector<ResolvedValue> resolve(const common::CommonBlock& block, const std::vector<CellValue>& values) {
  std::vector<ResolvedValue> out;
  for (const CellValue& v : values) {
    const auto cell = find_cell(block, v.cell);
    if (!cell) throw SourceError(v.pos, fmt::format("the STL common block has no cell {}", v.cell));
    out.push_back({*cell, v.value});
  }
  return out;
}

env::EnvironmentConfig environment_config(const Scenario& s) {
  env::EnvironmentConfig c;
  c.seed = random::Seed{s.seed};
  if (s.environment.wind_kt > 0)
    c.wind = env::WindConfig::altitude_variable(env::stoland_wind(s.environment.wind_kt * aircraft::kFpsPerKt,
                                                                  s.environment.wind_from_deg / aircraft::kDegPerRad));
  if (const auto& w = s.environment.navaid_outage_s) c.navaid_outage = env::NavaidOutage{(*w)[0], (*w)[1]};
  if (s.environment.turbulence) c.turbulence = env::TurbulenceConfig::mil_f_8785c(*s.environment.turbulence);
  apply_errors(s.environment.errors, c);
  return c;
}

// The scenario's trim, in the mean wind at its height unless it asks for still air.
aircraft::TrimRequest trim_request(const Scenario& s) {
  aircraft::TrimRequest request = s.trim;
  if (s.trim_in_wind) request.wind_fps = mean_wind_fps(s, s.trim.height_ft);
  return request;
}

// One computer on one aircraft: the avionics, its interface, and where its histories go.
struct Station {
  ConfigRun* run;
  Util2 util2;
};

// One aircraft in its environment, flown by the first of its stations; the others, in lockstep,
// receive the same inputs.
class Flight {
 public:
  Flight(const aircraft::AircraftConfig& config, const aircraft::TrimResult& trim, const Scenario& scenario)
      : aircraft_(config, trim.state, trim.air),
        environment_(environment_config(scenario)),
        base_(aircraft::holding_commands(trim.state.controls)) {}

  void add(ConfigRun& run, const common::CommonBlock& block, const InterfaceConfig& interface) {
    stations_.push_back({&run, Util2(block, interface)});
  }

  // An I.C. frame: the avionics run with IMODE < 0; the aircraft is held at its initial condition.
  void ic_frame() { send(false); }

  // An operate frame; false when the flight has ended (touchdown cut-off or stop height).
  bool operate_frame(const RunResult& result, bool record, int terminate_cell) {
    const aircraft::Kinematics start = aircraft_.kinematics();
    if (record)
      for (Station& s : stations_) record_trajectory(*s.run);
    send(true);
    aircraft::ControlCommands flown = base_;
    for (std::size_t i = 0; i < stations_.size(); ++i) {
      const aircraft::ControlCommands c = stations_[i].util2.receive(*stations_[i].run->avionics, base_);
      if (i == 0) flown = c;
      if (record) record_cells(*stations_[i].run, result);
      ++stations_[i].run->frames;
    }
    const aircraft::AirMotion first = environment_.air_motion(start, kLoop2Seconds);
    aircraft_.loop3(flown);
    aircraft_.loop2(flown, first);
    aircraft_.loop2(flown, environment_.air_motion(aircraft_.kinematics(), kLoop2Seconds));
    for (Station& s : stations_) {
      s.run->touchdown = aircraft_.state().touchdown;
      s.run->first_contact = aircraft_.state().first_contact;
    }
    return !ended(terminate_cell);
  }

  const aircraft::Aircraft& aircraft() const { return aircraft_; }

  void set(const std::vector<ResolvedValue>& values) {
    for (Station& s : stations_)
      for (const ResolvedValue& v : values) s.run->avionics->set(v.cell, v.value);
  }
  // Each station's configuration's own cells; `own` is indexed like `set`, which holds the stations' runs.
  void set_own(const std::vector<ConfigRun>& set, const std::vector<std::vector<ResolvedValue>>& own) {
    for (Station& s : stations_)
      for (const ResolvedValue& v : own[static_cast<std::size_t>(s.run - set.data())]) s.run->avionics->set(v.cell, v.value);
  }

 private:
  void send(bool operate) {
    InterfaceSignals signals;
    const aircraft::Kinematics k = aircraft_.kinematics();
    signals.aircraft = aircraft_.signals();
    const env::AvionicsInputs inputs = environment_.avionics_inputs(k, kCycleSeconds);
    signals.sensors = inputs.sensors;
    signals.ils = inputs.ils;  // nav-ils
    signals.mls = inputs.mls;      // nav-filter
    signals.tacan = inputs.tacan;  // nav-filter
    signals.vor = inputs.vor;      // vor
    signals.operate = operate;
    for (Station& s : stations_) {
      s.util2.send(signals, *s.run->avionics);
      s.run->avionics->frame();
    }
  }

  bool ended(int terminate_cell) {
    Station& flyer = stations_.front();
    std::string why;
    if (aircraft_.stop_height_reached()) why = "the aircraft reached its stop height";
    else if (terminate_cell > 0 && flyer.run->avionics->word(terminate_cell).value() != 0)
      why = "the avionics set the touchdown cut-off";
    if (why.empty()) return false;
    for (Station& s : stations_) s.run->stop = fmt::format("{} at {:.2f} s", why, aircraft_.state().time_s);
    // Nose down, the mains are still a few tenths of a foot up when the CG reaches the level-contact
    // stop height, or when INPUT's cut-off IZ (the report's touchdown, section 3.3 (1)) ends the run:
    // the run's touchdown is then the stop.
    if (!aircraft_.state().touchdown.occurred) {
      const aircraft::TouchdownRecord t = aircraft_.contact_record();
      for (Station& s : stations_) {
        s.run->touchdown = t;
        s.run->touchdown_at_stop = true;
      }
    }
    return true;
  }

  void record_trajectory(ConfigRun& run) const {
    const aircraft::AvionicsSignals a = aircraft_.signals();
    const aircraft::ControlState& c = aircraft_.state().controls;
    const std::array<double, kTrajectory.size()> v{
        a.theta_deg,
        a.phi_deg,
        a.psi_deg,
        a.body_rates_rps.y() * aircraft::kDegPerRad,
        a.body_rates_rps.x() * aircraft::kDegPerRad,
        a.body_rates_rps.z() * aircraft::kDegPerRad,
        a.height_ft,
        a.calibrated_airspeed_kt,
        a.x_ft,
        a.y_ft,
        c.elevator_deg,
        c.aileron_deg,
        c.rudder_deg,
        c.pclp_deg,
    };
    run.trajectory.insert(run.trajectory.end(), v.begin(), v.end());
  }

  static void record_cells(ConfigRun& run, const RunResult& result) {
    for (int cell : result.cells) {
      run.cells.push_back(run.avionics->get(cell));
      run.bits.push_back(run.avionics->word(cell).bits());
    }
  }

  aircraft::Aircraft aircraft_;
  env::Environment environment_;
  aircraft::ControlCommands base_;
  std::vector<Station> stations_;
};

void check_configs(const Scenario& s) {
  if (s.configs.empty()) throw Error("scenario " + s.name + " names no configuration");
  for (std::size_t i = 0; i < s.configs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.configs[i].name == s.configs[j].name)
        throw Error(fmt::format("scenario {}: configuration {} is named twice", s.name, s.configs[i].name));
}

// What every flight of a run starts from.
struct Flown {
  const Scenario& scenario;
  const RunOptions& options;
  const std::vector<ResolvedValue>& block_data;
  const std::vector<ResolvedValue>& udat;
  const std::vector<std::vector<ResolvedValue>>& events;
  int terminate;
  const aircraft::AircraftConfig& aircraft;
  const aircraft::TrimResult& trim;
};

// Builds a configuration set and flies it: one aircraft per configuration, or one for all (lockstep).
void fly(const Program& program, const Flown& f, RunResult& result, std::vector<ConfigRun>& set, bool lockstep) {
  const Scenario& scenario = f.scenario;
  const common::CommonBlock& block = *program.block;
  for (const Configuration& c : scenario.configs) {
    ConfigRun r;
    r.name = c.name;
    r.avionics = std::make_unique<Avionics>(program, c, result.emulated, scenario.tracing);
    if (f.options.observer && r.avionics->observable()) r.avionics->observe(f.options.observer);
    set.push_back(std::move(r));
  }
  std::vector<std::unique_ptr<Flight>> flights;
  const auto new_flight = [&] {
    flights.push_back(std::make_unique<Flight>(f.aircraft, f.trim, scenario));
    return flights.back().get();
  };
  if (lockstep) {
    Flight* flight = new_flight();
    flight->add(set[result.flying], block, scenario.interface);
    for (std::size_t i = 0; i < set.size(); ++i)
      if (i != result.flying) flight->add(set[i], block, scenario.interface);
  } else {
    for (ConfigRun& r : set) new_flight()->add(r, block, scenario.interface);
  }
  const auto frames = static_cast<std::size_t>(std::llround(scenario.duration_s / kCycleSeconds));
  if (f.options.record)  // the histories grow without reallocating in the frame loop
    for (ConfigRun& r : set) {
      r.trajectory.reserve(frames * kTrajectory.size());
      r.cells.reserve(frames * result.cells.size());
      r.bits.reserve(frames * result.cells.size());
    }
  std::vector<std::vector<ResolvedValue>> own;
  for (const Configuration& c : scenario.configs) own.push_back(resolve(block, c.cells));
  FlightWatch* watch = f.options.watch;
  const ConfigRun& watched = set[lockstep ? result.flying : 0];
  for (auto& flight : flights) {
    flight->set(f.block_data);
    flight->set(f.udat);
    flight->set_own(set, own);
    for (int i = 0; i < scenario.ic_frames; ++i) flight->ic_frame();
    if (watch) watch->frame(0, flight->aircraft(), watched);
    std::size_t next_event = 0;
    for (std::size_t k = 0; k < frames; ++k) {
      const double t = static_cast<double>(k) * kCycleSeconds;
      for (; next_event < f.events.size() && scenario.events[next_event].time_s <= t + 1e-9; ++next_event)
        flight->set(f.events[next_event]);
      const bool flying = flight->operate_frame(result, f.options.record, f.terminate);
      if (watch) watch->frame(static_cast<double>(k + 1) * kCycleSeconds, flight->aircraft(), watched);
      if (!flying) break;
    }
    watch = nullptr;  // the first flight only
  }
}

}  // namespace

Eigen::Vector3d mean_wind_fps(const Scenario& s, double height_ft) {
  const env::EnvironmentConfig c = environment_config(s);
  return env::WindModel(c.wind, c.airfield.runway_heading_mag_rad).at(height_ft).wind_fps;
}

RunResult run(const Program& program, const Scenario& scenario, const RunOptions& options) {
  check_configs(scenario);
  const common::CommonBlock& block = *program.block;
  RunResult result;
  result.scenario = &scenario;
  result.program = &program;
  result.cells = program.cells();
  for (int c : result.cells) result.cell_names.push_back(cell_name(block, c));
  const bool any_emulated = std::any_of(scenario.configs.begin(), scenario.configs.end(), [&](const Configuration& c) {
    return c.default_form == Form::emulated ||
           std::any_of(c.forms.begin(), c.forms.end(), [](const auto& f) { return f.second == Form::emulated; });
  });
  if (any_emulated) result.emulated = assemble(program, options.machine);

  std::vector<ResolvedValue> block_data;
  for (const auto& [cell, value] : program.block_data) block_data.push_back({cell, value});
  const std::vector<ResolvedValue> udat = resolve(block, scenario.cells);
  std::vector<std::vector<ResolvedValue>> events;
  for (const Event& e : scenario.events) events.push_back(resolve(block, e.set));
  const int terminate = program.terminate_cell.empty() ? 0 : find_cell(block, program.terminate_cell).value_or(0);

  aircraft::AircraftConfig aircraft_config;
  aircraft_config.runway_elevation_ft = scenario.environment.runway_elevation_ft;
  aircraft::GearData& gear = aircraft_config.data.gear;
  gear.nose_z_ft = scenario.aircraft.nose_wheel_z_ft.value_or(gear.nose_z_ft);
  gear.main_z_ft = scenario.aircraft.main_wheel_z_ft.value_or(gear.main_z_ft);
  const aircraft::AircraftModel model(aircraft_config);
  aircraft::TrimResult trim;
  try {
    trim = aircraft::trim(model, trim_request(scenario));
  } catch (const SourceError&) {
    throw;
  } catch (const Error& e) {  // at the deck's TRIM card, or the scenario's [trim]
    if (scenario.trim_pos.line > 0) throw SourceError(scenario.trim_pos, e.what());
    throw;
  }
  if (options.watch) options.watch->trimmed(model, trim);
  if (!scenario.flying.empty())
    for (std::size_t i = 0; i < scenario.configs.size(); ++i)
      if (scenario.configs[i].name == scenario.flying) result.flying = i;

  const Flown flown{scenario, options, block_data, udat, events, terminate, aircraft_config, trim};
  fly(program, flown, result, result.configs, scenario.mode == CompareMode::lockstep);
  if (scenario.mode == CompareMode::both) {
    RunOptions unwatched = options;  // the watch has seen the independent flight
    unwatched.watch = nullptr;
    const Flown again{scenario, unwatched, block_data, udat, events, terminate, aircraft_config, trim};
    fly(program, again, result, result.lockstep, true);
  }
  return result;
}

}  // namespace sharp::harness
