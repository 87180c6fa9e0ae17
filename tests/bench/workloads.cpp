// The benchmark workloads are the work docs/benchmarks.md says they are: the emulator mix runs
// without stopping, the aircraft cycle stays in the air across its restarts, and the closed-loop
// flights engage the SAS and attitude hold in every form and fly their whole duration.
#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "bench/workloads/aircraft.hpp"
#include "bench/workloads/closed_loop.hpp"
#include "bench/workloads/emulator.hpp"
#include "harness/run.hpp"
#include "support/error.hpp"

using namespace sharp;
using bench::Loop;

namespace {

// The last recorded value of an STL cell in the first configuration of a run.
double last_value(const harness::RunResult& r, const std::string& name) {
  const auto it = std::find(r.cell_names.begin(), r.cell_names.end(), name);
  REQUIRE(it != r.cell_names.end());
  const harness::ConfigRun& c = r.configs.front();
  REQUIRE(c.frames > 0);
  return c.at(c.frames - 1, static_cast<std::size_t>(it - r.cell_names.begin()), r.cells.size());
}

}  // namespace

TEST_CASE("the emulator mix executes exactly the instructions asked, without stopping", "[bench]") {
  bench::EmulatorMix mix;
  CHECK(mix.run(100'000) == 100'000);
  CHECK(mix.run(12'345) == 12'345);
  CHECK(mix.machine().instructions() == 112'345);
  CHECK(mix.machine().micros() > 0);
}

TEST_CASE("the aircraft cycle stays airborne on the approach across its restarts", "[bench]") {
  bench::AircraftCycle cycle;
  const double start_ft = cycle.aircraft().signals().height_ft;
  CHECK(start_ft == Approx(600).margin(40));
  double lowest_ft = start_ft;
  for (int i = 0; i < 2000; ++i) {
    cycle.cycle();
    lowest_ft = std::min(lowest_ft, cycle.aircraft().signals().height_ft);
  }
  CHECK(lowest_ft > 100);
  CHECK(std::isfinite(cycle.aircraft().signals().theta_deg));
}

TEST_CASE("the benchmark flights engage the SAS and attitude hold in every form", "[bench]") {
  const harness::Program& program = stoland::program();
  for (Loop loop : {Loop::floating, Loop::fixed, Loop::emulated}) {
    INFO(bench::loop_name(loop));
    const harness::RunResult r = harness::run(program, bench::loop_scenario(loop, 1.0));
    CHECK(r.configs.front().frames == 20);
    CHECK(last_value(r, "ISASEN") == -1);
    CHECK(last_value(r, "IAPEN") == -1);
  }
}

TEST_CASE("every benchmark flight flies its whole duration", "[bench]") {
  const harness::Program& program = stoland::program();
  for (Loop loop : bench::kLoops) {
    INFO(bench::loop_name(loop));
    CHECK(bench::fly(program, bench::loop_scenario(loop)) == Approx(bench::kLoopSeconds));
  }
  const harness::Scenario lockstep = bench::loop_scenario(Loop::lockstep);
  CHECK(lockstep.mode == harness::CompareMode::lockstep);
  CHECK(lockstep.configs.size() == 3);
}

TEST_CASE("a benchmark flight that ends before its duration is an error, not a shorter figure", "[bench]") {
  const harness::Scenario to_the_ground = bench::loop_scenario(Loop::floating, 120);
  CHECK_THROWS_WITH(bench::fly(stoland::program(), to_the_ground), Catch::Contains("ended early"));
}
