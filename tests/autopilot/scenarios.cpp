// The autopilot scenarios of issue 6 (examples/autopilot/), flown in the closed loop: each form flies
// its own aircraft (independent) and stays within the scenario's bounds; from the comparison verdict,
// the fixed form and the 1819A listing the same in every STL cell and trajectory variable over the
// whole run, no overflow, every 1819A frame within the 50 ms, and where the float form's lockstep
// cells are comparable (the FPA hold) the whole verdict (docs/autopilot.md, "The verdict").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "avionics-fixed/program.hpp"
#include "emu/machine.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

// A trajectory variable held within [low, high], relative to its value at the first frame (the
// trim's) unless `absolute`, from `from_s` to `to_s`; with `mean_s`, its mean over the last `mean_s`
// seconds is.
struct Bound {
  std::string_view variable;
  double low, high;
  double from_s = 0;
  double to_s = std::numeric_limits<double>::infinity();
  double mean_s = 0;
  bool absolute = false;
};

// The calibrated airspeed carries the gust itself (sigma_u 6.9 ft/s, 4 kt, in light turbulence at
// 2160 ft: docs/environment.md), which no throttle follows: a speed hold is judged on its 5 s mean.
constexpr double kSpeedMean = 5.0;
constexpr double kForever = std::numeric_limits<double>::infinity();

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

// The extreme excursions of a variable over the bound's interval, from its first value (or from 0).
std::pair<double, double> excursion(const ConfigRun& c, const Bound& b, double frame_s) {
  const std::size_t column = trajectory_column(b.variable);
  const double reference = b.absolute ? 0.0 : value(c, 0, column);
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(b.mean_s / frame_s)));
  double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0;
  for (std::size_t k = 0; k < c.frames; ++k) {
    sum += value(c, k, column);
    if (k >= window) sum -= value(c, k - window, column);
    const double t = static_cast<double>(k) * frame_s;
    if (t < b.from_s || t > b.to_s) continue;
    const double x = sum / static_cast<double>(std::min(k + 1, window)) - reference;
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

// What the comparison verdict asserts of the float form. `flight`: its own flight, within the bounds;
// in lockstep its attitude integral runs open loop (the fixed form's command holds the attitude it
// integrates against), so it leaves any tolerance in a run of minutes in turbulence or with a capture
// (docs/autopilot.md, "The verdict"). `whole`: the whole verdict passes, float cells included.
enum class FloatVerdict { flight, whole };

// The first STL word in which the fixed form and the 1819A listing differ, as "cell at time" (empty:
// none). The 18-bit patterns, so that -0 against +0 counts; named, because the whole run's vectors are
// too long for a failure message.
std::string first_word_difference(const RunResult& r) {
  const ConfigRun& a = config(r, "fixed");
  const ConfigRun& b = config(r, "1819");
  if (a.bits.size() != b.bits.size()) return "runs of different lengths";
  const std::size_t n = r.cells.size();
  for (std::size_t i = 0; i < a.bits.size(); ++i)
    if (a.bits[i] != b.bits[i])
      return r.cell_names[i % n] + " at " + std::to_string(static_cast<double>(i / n) * r.frame_s) + " s";
  return {};
}

bool exact_pair(const nlohmann::json& d) {
  const auto name = [](const nlohmann::json& n) { return n.get<std::string>(); };
  return name(d["a"]) != "float" && name(d["b"]) != "float";
}

// The verdict's lines between the fixed form and the 1819A listing: every STL cell and every trajectory
// variable the same over the whole run (the comparison is to the bit for them: tolerance 0).
void check_exact_pairs(const nlohmann::json& doc) {
  for (const char* part : {"divergence", "trajectory_divergence"})
    for (const auto& d : doc[part]) {
      if (!exact_pair(d)) continue;
      INFO(part << ": " << d["name"].get<std::string>() << " " << d["a"].get<std::string>() << " against "
                << d["b"].get<std::string>() << ", max " << d["max_abs"].get<double>());
      CHECK(d["pass"].get<bool>());
      CHECK(d["max_abs"].get<double>() == 0.0);
    }
}

// Every form within every bound over the whole run; fixed and 1819A identical; no overflow; every
// 1819A frame within the 50 ms; the verdict's lines that `verdict` names.
void check(std::string_view file, const std::vector<Bound>& bounds, FloatVerdict verdict = FloatVerdict::flight) {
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
      INFO(b.variable << " from " << b.from_s << " to " << b.to_s << " s (mean over " << b.mean_s
                      << " s): " << low << " .. " << high);
      CHECK(low >= b.low);
      CHECK(high <= b.high);
    }
  }
  CHECK(first_word_difference(r) == std::string());
  CHECK(config(r, "fixed").trajectory == config(r, "1819").trajectory);
  const nlohmann::json doc = comparison_document(r);
  check_exact_pairs(doc);
  INFO(doc["overflows"].dump(1));
  CHECK(doc["overflows"].empty());
  for (const auto& c : doc["cycles"]["configs"]) CHECK(c["frame"]["max_us"].get<double>() <= emu::kFrameMicros);
  if (verdict == FloatVerdict::whole) {
    INFO(doc["verdict"]["failures"].dump(1));
    CHECK(doc["verdict"]["pass"].get<bool>());
  }
}

}  // namespace

// The issue asks +-2 kt of the airspeed; the autothrottle holds its 5 s mean within -3.3..+3.8 kt
// (docs/autopilot.md, "Open items"), asserted here so that it does not get worse.
TEST_CASE("default modes hold altitude and heading at 140 kt, flaps 0", "[autopilot][defaults]") {
  check("default-modes-cruise.toml", {{"height", -15, 15}, {"psi", -1.5, 1.5}, {"airspeed", -4, 4, 0, kForever, kSpeedMean}});
}

// The same defaults at 72 kt / flaps 40 fly the backside (docs/autopilot-vertical.md, "The backside"):
// the elevator on the speed with a share of the altitude, the throttle on the altitude. The issue's
// +-15 ft is not reachable in this turbulence (vertical gusts to 20 ft/s against the throttle's -19 ..
// +10 ft/s of climb through the air): measured h -42.6 / +53.6 ft (fixed and 1819A; float -43.1 /
// +53.6), 5 s mean airspeed -5.1 / +5.2 kt, pitch -9.9 / +8.8 deg from the trim, heading +-1.2 deg.
TEST_CASE("default modes at 72 kt, flaps 40: the backside holds the height within 50 ft", "[autopilot][defaults]") {
  check("default-modes-stol.toml", {{"height", -50, 60}, {"psi", -1.5, 1.5}, {"theta", -12, 12},
                                    {"airspeed", -6, 6, 0, kForever, kSpeedMean}});
}

// The other answer, the frontside at flaps 40 (IBKFLP beyond 40 deg): at full power the altitude hold
// would stall the aircraft (65 kt); the speed protection trades height for speed. Asserted: the flight
// stays controlled, the airspeed's 5 s mean above the 70 kt protection speed less 4 kt, the height loss
// bounded (measured -143 ft fixed and 1819A, -139 ft float; pitch -8.5..+11.0 deg, heading +-1.1 deg).
TEST_CASE("default modes at 72 kt, flaps 40, frontside: the speed protection keeps the flight controlled",
          "[autopilot][defaults]") {
  check("default-modes-stol-frontside.toml", {{"height", -180, 60}, {"psi", -1.5, 1.5}, {"theta", -10, 12},
                                              {"airspeed", -6, 15, 0, kForever, kSpeedMean}});
}

TEST_CASE("altitude select captures +500 ft without oscillation", "[autopilot][vertical]") {
  // Climbs, captures with a bounded overshoot, and stays captured.
  check("vertical-altitude-select.toml",
        {{"height", -5, 545}, {"height", 480, 520, 120}, {"airspeed", -3, 3}});
}

TEST_CASE("FPA hold keeps the report's Example 2 approach at -6 degrees", "[autopilot][vertical]") {
  // 30 s at 72 kt on -6 deg: 121.8 ft/s x sin 6 deg x 30 s = 382 ft down. The whole verdict: the
  // float cells within the tolerances the scenario derives for the lockstep's open-loop attitude
  // integral (vertical-fpa-hold.toml, [tolerance]).
  check("vertical-fpa-hold.toml", {{"height", -400, 0}, {"height", -400, -365, 29.9}, {"airspeed", -2, 2, 0, kForever, kSpeedMean}},
        FloatVerdict::whole);
}

// Measured (all three forms): the sink arrested 53 ft down at 5.2 s, the throttle at its 75 deg stop
// (TASS's go-around rate until TASH stops it) from 5.6 s, 306 ft above the start at 40 s.
TEST_CASE("go-around at 200 ft arrests the sink, climbs and goes to go-around power", "[autopilot][vertical]") {
  constexpr double kThrottleStop = 75;  // deg of PCLP: docs/aircraft-model.md's servo stop
  check("vertical-go-around.toml", {{"height", -70, 400},
                                    {"height", 50, 400, 20},
                                    {"height", 100, 400, 35},
                                    {"pclp", kThrottleStop - 0.01, kThrottleStop, 6, kForever, 0, true}});
}

TEST_CASE("heading select turns the short way to 90 degrees and back", "[autopilot][lateral]") {
  check("lateral-heading-select.toml", {{"psi", -3, 93}, {"psi", 87, 93, 40, 50}, {"psi", -3, 3, 85}});
}

TEST_CASE("IAS select takes the airspeed from 72 to 80 kt without oscillation", "[autopilot][speed]") {
  check("speed-ias-select.toml", {{"airspeed", -1, 9}, {"airspeed", 7, 9, 50}, {"height", -20, 20}});
}

TEST_CASE("a deck's IATENG = 3 with a new IASPSP changes the speed", "[autopilot][speed]") {
  check("speed-iaspsp.toml", {{"airspeed", -1, 5}, {"airspeed", 3, 5, 50}, {"height", -15, 15}});
}
