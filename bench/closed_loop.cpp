// The closed loop of issue 5: the C-8A on the STOL approach with wind, moderate turbulence and navaid
// generation, its avionics (INPUT, the SAS and attitude hold) in one form or in a three-way lockstep
// comparison, run by the harness without histories (bench/workloads/closed_loop.hpp; `sharp bench`
// runs the same flights). Goals on one core: all-float at least 10 000 times real time, all-1819A
// at least 2 000 times, the three-way lockstep at least 1 000 times. The counter realtime_x is
// simulated operate seconds per CPU second; each iteration is one whole run (trim, I.C. frames,
// 30 s of operate), so the setup is included.
//
// BM_ClosedLoopSetup flies one frame: what trimming, assembling and building the avionics cost by
// themselves.
#include <benchmark/benchmark.h>

#include "aircraft/core/aircraft.hpp"
#include "avionics-fixed/program.hpp"
#include "bench/workloads/closed_loop.hpp"
#include "support/error.hpp"

namespace {

using sharp::bench::Loop;

void fly(benchmark::State& state, Loop loop, double duration_s) {
  const sharp::harness::Program& program = sharp::stoland::program();
  const sharp::harness::Scenario scenario = sharp::bench::loop_scenario(loop, duration_s);
  double simulated_s = 0;
  for (auto _ : state) {
    try {
      simulated_s += sharp::bench::fly(program, scenario);
    } catch (const sharp::Error& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.counters["realtime_x"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

void BM_ClosedLoop(benchmark::State& state, Loop loop) { fly(state, loop, sharp::bench::kLoopSeconds); }
void BM_ClosedLoopSetup(benchmark::State& state, Loop loop) { fly(state, loop, sharp::aircraft::kCycleSeconds); }

}  // namespace

BENCHMARK_CAPTURE(BM_ClosedLoop, float, Loop::floating)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, fixed, Loop::fixed)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, fixed_traced, Loop::fixed_traced)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, 1819, Loop::emulated)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, lockstep, Loop::lockstep)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopSetup, float, Loop::floating)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopSetup, 1819, Loop::emulated)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopSetup, lockstep, Loop::lockstep)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
