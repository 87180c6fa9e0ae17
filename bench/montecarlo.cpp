// A Monte Carlo campaign (issue 10): runs of a 60 s approach segment in the all-fixed form (the
// report's Example 2 FPA hold, light turbulence, dispersed initial condition and wind), at 1 and 2
// threads. Counters: runs_per_s (wall clock: `UseRealTime`), and from the two, the parallel
// efficiency at 2 threads = rate(2) / (2 rate(1)); goal >= 90 % on an otherwise idle 2-core machine.
// Each iteration is a whole campaign of kRuns runs, with its nominal run and its fold.
#include <benchmark/benchmark.h>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "support/error.hpp"

namespace {

namespace mc = sharp::montecarlo;

constexpr std::uint64_t kRuns = 16;

constexpr const char* kScenario = R"toml(
name = "bench-approach"
duration_s = 60.0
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
points_s = [10.0, 20.0, 30.0, 40.0, 50.0, 59.95]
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

void BM_Campaign(benchmark::State& state) {
  mc::Campaign c = mc::parse_campaign(kScenario, "bench-approach.toml", sharp::stoland::program());
  c.spec.runs = kRuns;
  mc::CampaignOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  double runs = 0;
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(mc::run_campaign(c, o).statistics.runs());
      runs += static_cast<double>(kRuns);
    } catch (const sharp::Error& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Campaign)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
