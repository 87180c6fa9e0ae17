// One 50 ms avionics cycle of the simulated C-8A (LOOP3 once, LOOP2 twice) on the STOL approach:
// the aircraft core alone, and with its environment (WINDC mean wind and Dryden turbulence at the
// LOOP2 rate, MLS and TACAN signal generation and sensors once per cycle). Goal (issue 4): at least
// 20 000 times faster than real time, i.e. under 2.5 us per cycle; the counter realtime_x shows it.
#include <benchmark/benchmark.h>

#include "bench/workloads/aircraft.hpp"

namespace {

using namespace sharp::aircraft;

void count_realtime(benchmark::State& state) {
  state.counters["realtime_x"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCycleSeconds, benchmark::Counter::kIsRate);
}

// The aircraft core alone, with a steady air motion (a fixed wind and gust) as input.
void BM_AircraftCycleCore(benchmark::State& state) {
  const AircraftConfig config;
  const AircraftState start = sharp::bench::approach_trim(config);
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
    if (++cycles == 600) {  // restart every 30 simulated seconds, before the approach ends
      aircraft = Aircraft(config, start);
      cycles = 0;
    }
  }
  count_realtime(state);
}
BENCHMARK(BM_AircraftCycleCore);

// The whole 8400 side (bench/workloads/aircraft.hpp; `sharp bench` runs it as
// aircraft_realtime_factor).
void BM_AircraftCycleWithEnvironment(benchmark::State& state) {
  sharp::bench::AircraftCycle cycle;
  for (auto _ : state) {
    cycle.cycle();
    benchmark::DoNotOptimize(&cycle.inputs());
  }
  count_realtime(state);
}
BENCHMARK(BM_AircraftCycleWithEnvironment);

}  // namespace

BENCHMARK_MAIN();
