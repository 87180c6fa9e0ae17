// One 50 ms avionics cycle of the simulated C-8A (LOOP3 once, LOOP2 twice) on the STOL approach:
// the aircraft core alone, and with its environment (WINDC mean wind and Dryden turbulence at the
// LOOP2 rate, MLS and TACAN signal generation and sensors once per cycle). Goal (issue 4): at least
// 20 000 times faster than real time, i.e. under 2.5 us per cycle; the counter realtime_x shows it.
#include <benchmark/benchmark.h>

#include "aircraft/core/calibrate/targets.hpp"
#include "aircraft/environment/environment.hpp"

namespace {

using namespace sharp::aircraft;

AircraftState approach_trim(const AircraftConfig& config) {
  return trim(AircraftModel(config), calibration::trim_request(calibration::kApproachRow)).state;
}

// The aircraft core alone, with a steady air motion (a fixed wind and gust) as input.
void BM_AircraftCycleCore(benchmark::State& state) {
  const AircraftConfig config;
  const AircraftState start = approach_trim(config);
  Aircraft aircraft(config, start);
  ControlCommands commands = holding_commands(start.controls);
  AirMotion air;
  air.gust_body_fps = Eigen::Vector3d(0.5, -0.3, 0.2);
  air.gust_rates_rps = Eigen::Vector3d(1e-3, -1e-3, 5e-4);
  long cycles = 0;
  for (auto _ : state) {
    commands.elevator_deg = 0.5 * ((cycles / 20) % 2 ? 1 : -1);  // keep the state moving
    aircraft.cycle(commands, air);
    benchmark::DoNotOptimize(aircraft.state().body.x.data());
    if (++cycles == 1200) {  // restart each simulated minute, far from the runway
      aircraft = Aircraft(config, start);
      cycles = 0;
    }
  }
  state.counters["realtime_x"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCycleSeconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AircraftCycleCore);

namespace env = sharp::aircraft::environment;

env::EnvironmentConfig stoland_environment() {
  env::EnvironmentConfig c;
  c.seed = sharp::random::Seed{1975};
  c.wind = env::WindConfig::altitude_variable(env::stoland_wind(15 * sharp::aircraft::kFpsPerKt));
  c.turbulence = env::TurbulenceConfig::mil_f_8785c(env::TurbulenceSeverity::moderate);
  return c;
}

// The whole 8400 side: the environment reads the aircraft's Kinematics before each LOOP2; the
// avionics inputs of a cycle are sampled with the first of them, at the cycle's start (the state the
// 1819A reads at the start of its 50 ms frame).
void BM_AircraftCycleWithEnvironment(benchmark::State& state) {
  const AircraftConfig config;
  const AircraftState start = approach_trim(config);
  Aircraft aircraft(config, start);
  env::Environment environment(stoland_environment());
  const ControlCommands commands = holding_commands(start.controls);
  long cycles = 0;
  for (auto _ : state) {
    const Kinematics start_of_cycle = aircraft.kinematics();
    benchmark::DoNotOptimize(environment.avionics_inputs(start_of_cycle, kCycleSeconds));
    const AirMotion first = environment.air_motion(start_of_cycle, kLoop2Seconds);
    aircraft.loop3(commands);
    aircraft.loop2(commands, first);
    aircraft.loop2(commands, environment.air_motion(aircraft.kinematics(), kLoop2Seconds));
    if (++cycles == 1200) {
      aircraft = Aircraft(config, start);
      cycles = 0;
    }
  }
  state.counters["realtime_x"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCycleSeconds, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AircraftCycleWithEnvironment);

}  // namespace

BENCHMARK_MAIN();
