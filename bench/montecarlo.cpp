// Monte Carlo campaigns (issue 10 "Performance", docs/benchmarks.md):
//
// BM_CampaignScaling: one campaign of 1000 runs of a 60 s approach segment in the all-fixed form (the
// report's Example 2 FPA hold, light turbulence, dispersed height, lateral offset and wind), flown at
// 1 thread and then at 2. Counters runs_per_s_1_thread and runs_per_s_2_threads (wall clock, with the
// nominal run and the fold), and efficiency_2_threads = rate(2) / (2 rate(1)); goal >= 0.9 on an
// otherwise idle 2-core machine. SHARP_BENCH_CAMPAIGN_RUNS=N flies N runs instead, for a quick look.
//
// BM_CampaignMemory: the peak resident memory (getrusage ru_maxrss, KiB) of a fresh process that flies
// a campaign of 100 and one of 10 000 runs of 1 s of the same approach; goal: within 10 % of each other
// (memory does not grow with the number of runs). The process is this program run again with
// `--campaign-child RUNS`, so nothing the benchmark library allocated is counted.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <benchmark/benchmark.h>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "support/error.hpp"

extern char** environ;

namespace {

namespace mc = sharp::montecarlo;

constexpr std::uint64_t kScalingRuns = 1000;                    // issue 10
constexpr std::uint64_t kMemoryRuns[] = {100, 10'000};          // issue 10
constexpr const char* kChildFlag = "--campaign-child";

// The approach segment; `duration` and `points` are filled in per benchmark.
constexpr const char* kScenario = R"toml(
name = "bench-approach"
duration_s = {duration}
ic_frames = 20
seed = 1975
tracing = "off"
[trim]
veq_kt = 72.15
height_ft = 632
gamma_deg = -6.0
flaps_deg = 40
x_ft = -6036
y_ft = -12
[environment]
turbulence = "light"
wind_kt = 5
[stl]
IDS07 = -1
IDS06 = -1
IDS08 = -1
"ID(7)" = 0
"ID(9)" = -1
[configs]
fixed = "fixed"
[montecarlo]
points_s = {points}
[[montecarlo.dispersion]]
target = "trim.height_ft"
sigma = 10.0
min = -30.0
max = 30.0
[[montecarlo.dispersion]]
target = "trim.y_ft"
distribution = "uniform"
min = -50.0
max = 50.0
[[montecarlo.dispersion]]
target = "environment.wind_kt"
distribution = "uniform"
min = -5.0
max = 10.0
)toml";

std::string replace(std::string text, const std::string& key, const std::string& value) {
  return text.replace(text.find(key), key.size(), value);
}

mc::Campaign campaign(bool long_segment, std::uint64_t runs) {
  std::string text = replace(kScenario, "{duration}", long_segment ? "60.0" : "1.0");
  text = replace(text, "{points}", long_segment ? "[10.0, 20.0, 30.0, 40.0, 50.0, 59.95]" : "[0.25, 0.5, 0.95]");
  mc::Campaign c = mc::parse_campaign(text, "bench-approach.toml", sharp::stoland::program());
  c.spec.runs = runs;
  return c;
}

std::uint64_t scaling_runs() {
  const char* n = std::getenv("SHARP_BENCH_CAMPAIGN_RUNS");
  return n && std::strtoull(n, nullptr, 10) > 0 ? std::strtoull(n, nullptr, 10) : kScalingRuns;
}

// The wall-clock rate of one whole campaign on `threads` threads.
double runs_per_s(const mc::Campaign& c, unsigned threads) {
  mc::CampaignOptions o;
  o.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(mc::run_campaign(c, o).statistics.runs());
  return static_cast<double>(c.spec.runs) / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_CampaignScaling(benchmark::State& state) {
  const mc::Campaign c = campaign(true, scaling_runs());
  double one = 0, two = 0;
  for (auto _ : state) {
    try {
      one = runs_per_s(c, 1);
      two = runs_per_s(c, 2);
    } catch (const sharp::Error& e) {
      state.SkipWithError(e.what());
      return;
    }
    state.SetIterationTime(static_cast<double>(c.spec.runs) * (1 / one + 1 / two));
  }
  state.counters["runs"] = static_cast<double>(c.spec.runs);
  state.counters["runs_per_s_1_thread"] = one;
  state.counters["runs_per_s_2_threads"] = two;
  state.counters["efficiency_2_threads"] = two / (2 * one);
}

// The peak resident memory of a fresh process flying `runs` short runs, in KiB.
long child_peak_kib(std::uint64_t runs) {
  std::string self = "/proc/self/exe", flag = kChildFlag, count = std::to_string(runs);
  char* argv[] = {self.data(), flag.data(), count.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv, environ) != 0) throw sharp::Error("cannot start the campaign process");
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw sharp::Error("the campaign process failed");
  return usage.ru_maxrss;  // Linux: KiB
}

void BM_CampaignMemory(benchmark::State& state) {
  long small = 0, large = 0;
  for (auto _ : state) {
    try {
      small = child_peak_kib(kMemoryRuns[0]);
      large = child_peak_kib(kMemoryRuns[1]);
    } catch (const sharp::Error& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  state.counters["peak_kib_100_runs"] = static_cast<double>(small);
  state.counters["peak_kib_10000_runs"] = static_cast<double>(large);
  state.counters["growth"] = static_cast<double>(large) / static_cast<double>(small) - 1;
}

// The child of BM_CampaignMemory: the campaign on every core, nothing else.
int campaign_child(const char* runs) {
  try {
    const mc::Campaign c = campaign(false, std::strtoull(runs, nullptr, 10));
    return mc::run_campaign(c, mc::CampaignOptions{}).complete ? 0 : 1;
  } catch (const sharp::Error& e) {
    std::fprintf(stderr, "campaign process: %s\n", e.what());
    return 1;
  }
}

}  // namespace

BENCHMARK(BM_CampaignScaling)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_CampaignMemory)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], kChildFlag) == 0) return campaign_child(argv[2]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
