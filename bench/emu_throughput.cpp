// Emulated instructions per second on a long-running realistic mix (issue 3's performance goal:
// at least 200 million per second on one core with tracing off), and what history and per-routine
// profiling cost when turned on.
//
// The program is bench/workloads/emulator.hpp's control-law-like mix (`sharp bench` runs it too).
#include <benchmark/benchmark.h>

#include <cstdint>

#include "bench/workloads/emulator.hpp"
#include "support/error.hpp"

namespace {

constexpr std::uint64_t kInstructionsPerRun = 10'000'000;

void run_mix(benchmark::State& state, bool history, bool profiling) {
  sharp::bench::EmulatorMix mix({.history = history, .profiling = profiling});
  std::uint64_t executed = 0;
  for (auto _ : state) {
    try {
      executed += mix.run(kInstructionsPerRun);
    } catch (const sharp::Error& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(executed));
  state.counters["emulated_us_per_instruction"] =
      mix.machine().micros() / static_cast<double>(mix.machine().instructions());
}

void BM_Emulator(benchmark::State& state) { run_mix(state, false, false); }
void BM_EmulatorHistory(benchmark::State& state) { run_mix(state, true, false); }
void BM_EmulatorProfiling(benchmark::State& state) { run_mix(state, false, true); }
void BM_EmulatorHistoryAndProfiling(benchmark::State& state) { run_mix(state, true, true); }

}  // namespace

BENCHMARK(BM_Emulator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorHistory)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorProfiling)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorHistoryAndProfiling)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
