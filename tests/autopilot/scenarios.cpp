// The autopilot scenarios of issue 6 (examples/autopilot/), flown in the closed loop: each form flies
// its own aircraft (independent) and stays within the scenario's bounds; the fixed form and the 1819A
// listing fly to the bit in every STL cell; the comparison's verdict passes (divergence within the
// declared tolerances, no overflow, every 1819A frame within the 50 ms).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "avionics-fixed/program.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

// A trajectory variable held within [low, high] from `from_s` on: relative to its value at the
// first frame, or absolute.
struct Bound {
  std::string_view variable;
  double low, high;
  double from_s = 0;
  bool relative = true;
};

struct Flown {
  Scenario scenario;
  RunResult result;
};

Flown fly(std::string_view file) {
  Flown f{load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/autopilot/" + std::string(file)), {}};
  f.result = run(stoland::program(), f.scenario);
  return f;
}

std::size_t trajectory_column(std::string_view name) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != kTrajectory.end());
  return static_cast<std::size_t>(it - kTrajectory.begin());
}

double value(const ConfigRun& c, std::size_t frame, std::size_t column) {
  return c.trajectory[frame * kTrajectory.size() + column];
}

// The extreme excursions of a variable from `from_s` on, in the bound's reference.
std::pair<double, double> excursion(const ConfigRun& c, const Bound& b, double frame_s) {
  const std::size_t column = trajectory_column(b.variable);
  const double reference = b.relative ? value(c, 0, column) : 0.0;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t k = 0; k < c.frames; ++k) {
    if (static_cast<double>(k) * frame_s < b.from_s) continue;
    const double x = value(c, k, column) - reference;
    low = std::min(low, x);
    high = std::max(high, x);
  }
  return {low, high};
}

const ConfigRun& config(const RunResult& r, std::string_view name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const ConfigRun& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

// Every form within every bound over the whole run; fixed and 1819A identical; the verdict passes.
void check(std::string_view file, const std::vector<Bound>& bounds) {
  INFO(file);
  const Flown f = fly(file);
  const RunResult& r = f.result;
  const auto frames = static_cast<std::size_t>(std::llround(f.scenario.duration_s / r.frame_s));
  for (const ConfigRun& c : r.configs) {
    INFO("config " << c.name);
    CHECK(c.stop.empty());
    CHECK(c.frames == frames);
    for (const Bound& b : bounds) {
      const auto [low, high] = excursion(c, b, r.frame_s);
      INFO(b.variable << " from " << b.from_s << " s: " << low << " .. " << high);
      CHECK(low >= b.low);
      CHECK(high <= b.high);
    }
  }
  CHECK(config(r, "fixed").bits == config(r, "1819").bits);
  CHECK(config(r, "fixed").trajectory == config(r, "1819").trajectory);
  const nlohmann::json doc = comparison_document(r);
  INFO(doc["verdict"].dump(1));
  CHECK(doc["verdict"]["pass"] == true);
  CHECK(doc["overflows"].empty());
}

}  // namespace

TEST_CASE("default modes hold altitude, heading and airspeed at 72 kt, flaps 40", "[autopilot][defaults]") {
  check("default-modes-stol.toml", {{"height", -15, 15}, {"psi", -1.5, 1.5}, {"airspeed", -2, 2}});
}

TEST_CASE("default modes hold altitude, heading and airspeed at 140 kt, flaps 0", "[autopilot][defaults]") {
  check("default-modes-cruise.toml", {{"height", -15, 15}, {"psi", -1.5, 1.5}, {"airspeed", -2, 2}});
}
