// `sharp compare`'s navigation error section (docs/reports.md, docs/navigation.md "Navigation errors"):
// the estimate IXNAV IYNAV IHNAV minus the recorded x, y, height, checked against a direct computation
// from the recorded cells and trajectory of COMFIL's closed loop (float and fixed).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "avionics-fixed/program.hpp"
#include "avionics-fixed/program_navfilter.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

// The STOLAND program with COMFIL in the frame after INERAC, where docs/navigation.md places it (its
// float and fixed forms: the 1819A executive's frame is the listing's own), whether or not the
// program has it there yet.
const Program& program_with_comfil() {
  static const Program p = [] {
    Program program = stoland::program();
    if (std::find(program.frame.begin(), program.frame.end(), "COMFIL") != program.frame.end()) return program;
    program.name = "STOLAND with COMFIL";
    program.routines.push_back(stoland::comfil_routine());
    const auto inerac = std::find(program.frame.begin(), program.frame.end(), "INERAC");
    if (inerac == program.frame.end()) throw Error("the STOLAND frame has no INERAC to put COMFIL after");
    program.frame.insert(inerac + 1, "COMFIL");
    return program;
  }();
  return p;
}

// The same without COMFIL and the routines that read its estimate (PAMLS): nothing declares it.
const Program& program_without_comfil() {
  static const Program p = [] {
    Program program = program_with_comfil();
    program.name = "STOLAND without COMFIL";
    const auto names_estimate = [](const RoutineSpec& r) {
      for (const auto* list : {&r.inputs, &r.outputs, &r.state})
        for (const CellRange& range : *list)
          if (range.name == "IXNAV") return true;
      return false;
    };
    for (const RoutineSpec& r : program.routines)
      if (names_estimate(r)) std::erase(program.frame, r.name);
    std::erase_if(program.routines, names_estimate);
    return program;
  }();
  return p;
}

// examples/navigation/mls-straight-in.toml's flight: the report's -6 deg initial condition at 72 kt, the
// FPA hold, the receivers' default (noisy) errors.
Scenario straight_in(const std::string& compare) {
  return parse_scenario(R"toml(
name = "nav-error"
duration_s = 30.0
)toml" + compare + R"toml(
[trim]
veq_kt = 72.0
height_ft = 632
gamma_deg = -6.0
flaps_deg = 40
x_ft = -6036
[stl]
IDS07 = -1
IDS06 = -1
IDS08 = -1
"ID(7)" = 0
"ID(9)" = -1
[configs]
float = "float"
fixed = "fixed"
)toml",
                        "nav.toml");
}

std::size_t column(const RunResult& r, const std::string& cell) {
  const auto it = std::find(r.cell_names.begin(), r.cell_names.end(), cell);
  REQUIRE(it != r.cell_names.end());
  return static_cast<std::size_t>(it - r.cell_names.begin());
}

std::size_t truth_column(const std::string& name) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != kTrajectory.end());
  return static_cast<std::size_t>(it - kTrajectory.begin());
}

// Two passes (mean, then the spread about it), unlike the section's one.
struct Direct {
  double mean = 0, sigma = 0, max_abs = 0, time_of_max_s = 0;
};
Direct direct(const RunResult& r, const ConfigRun& c, const std::string& cell, const std::string& truth,
              std::size_t first) {
  const std::size_t n = r.cells.size(), i = column(r, cell), v = truth_column(truth);
  std::vector<double> e;
  for (std::size_t k = first; k < c.frames; ++k) e.push_back(c.at(k, i, n) - c.trajectory[k * kTrajectory.size() + v]);
  REQUIRE(!e.empty());
  Direct d;
  for (double x : e) d.mean += x / static_cast<double>(e.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    d.sigma += (e[k] - d.mean) * (e[k] - d.mean) / static_cast<double>(e.size());
    if (std::fabs(e[k]) > d.max_abs) d.max_abs = std::fabs(e[k]), d.time_of_max_s = static_cast<double>(k + first) * r.frame_s;
  }
  d.sigma = std::sqrt(d.sigma);
  return d;
}

}  // namespace

TEST_CASE("the navigation error section is the estimate minus the recorded truth", "[navigation error]") {
  const Scenario s = straight_in("[compare]\nnavigation_from_s = 10.0\n");
  const RunResult r = run(program_with_comfil(), s);
  const nlohmann::json doc = comparison_document(r);
  const nlohmann::json& nav = doc["navigation_error"];
  REQUIRE(nav.is_object());
  CHECK(nav["from_s"] == 10.0);
  REQUIRE(nav["configs"].size() == r.configs.size());
  const std::size_t first = 200;  // 10 s of 50 ms frames
  const char* cells[] = {"IXNAV", "IYNAV", "IHNAV"};
  const char* truths[] = {"x", "y", "height"};
  const char* axes[] = {"along-track", "cross-track", "height"};
  for (std::size_t c = 0; c < r.configs.size(); ++c) {
    const nlohmann::json& config = nav["configs"][c];
    CHECK(config["config"] == r.configs[c].name);
    CHECK(config["frames"] == r.configs[c].frames - first);
    REQUIRE(config["axes"].size() == 3);
    for (std::size_t a = 0; a < 3; ++a) {
      INFO(r.configs[c].name << " " << axes[a]);
      const nlohmann::json& axis = config["axes"][a];
      CHECK(axis["name"] == axes[a]);
      CHECK(axis["cell"] == cells[a]);
      CHECK(axis["truth"] == truths[a]);
      CHECK(axis["unit"] == "ft");
      const Direct d = direct(r, r.configs[c], cells[a], truths[a], first);
      CHECK(axis["mean"].get<double>() == Approx(d.mean).margin(1e-9));
      CHECK(axis["sigma"].get<double>() == Approx(d.sigma).margin(1e-6));
      CHECK(axis["max_abs"].get<double>() == Approx(d.max_abs).margin(1e-12));
      CHECK(axis["time_of_max_s"].get<double>() == Approx(d.time_of_max_s).margin(1e-12));
      // COMFIL follows the aircraft: the estimate is not stuck at its initial value or a cell's zero.
      CHECK(d.max_abs < 100.0);
    }
  }
}

TEST_CASE("the navigation error is measured from the scenario's settle time", "[navigation error]") {
  const Scenario from_start = straight_in("");  // the runs point to their scenarios
  const RunResult all = run(program_with_comfil(), from_start);
  const nlohmann::json doc = comparison_document(all);
  const nlohmann::json& config = doc["navigation_error"]["configs"][0];
  CHECK(doc["navigation_error"]["from_s"] == 0.0);
  CHECK(config["frames"] == all.configs[0].frames);
  const Direct d = direct(all, all.configs[0], "IXNAV", "x", 0);
  CHECK(config["axes"][0]["mean"].get<double>() == Approx(d.mean).margin(1e-9));
  // Beyond the run's end: no frame measured, no figures.
  const Scenario after_end = straight_in("[compare]\nnavigation_from_s = 60\n");
  const RunResult late = run(program_with_comfil(), after_end);
  const nlohmann::json none = comparison_document(late)["navigation_error"]["configs"][0];
  CHECK(none["frames"] == 0);
  CHECK(none["axes"][0]["mean"].is_null());
  CHECK(none["axes"][0]["max_abs"].is_null());
}

TEST_CASE("a program without a navigation estimate has no navigation error section", "[navigation error]") {
  const Scenario s = straight_in("");
  const RunResult r = run(program_without_comfil(), s);
  REQUIRE(std::find(r.cell_names.begin(), r.cell_names.end(), "IXNAV") == r.cell_names.end());
  CHECK(comparison_document(r)["navigation_error"].is_null());
}

TEST_CASE("[compare] navigation_from_s is read, checked and written back", "[navigation error]") {
  const Scenario s = straight_in("[compare]\nnavigation_from_s = 3.5\n");
  CHECK(s.compare.navigation_from_s == 3.5);
  CHECK(parse_scenario(write_scenario(s), "again.toml").compare.navigation_from_s == 3.5);
  CHECK_THROWS_WITH(straight_in("[compare]\nnavigation_from_s = -1\n"),
                    Catch::Contains("nav.toml:5:21: navigation_from_s is a time, 0 or more"));
  CHECK_THROWS_WITH(straight_in("[compare]\nsettle_s = 1\n"), Catch::Contains("nav.toml:5:1"));
}

// The figures docs/navigation.md ("Navigation errors") gives for the MLS straight-in from 10 s, as
// bounds on |mean| + 3 sigma and on max |error| per axis (along-track, cross-track, height).
TEST_CASE("COMFIL's errors on the MLS straight-in stay within the documented bounds", "[navigation error]") {
  const Scenario s = straight_in("[compare]\nnavigation_from_s = 10.0\n");
  const nlohmann::json doc = comparison_document(run(program_with_comfil(), s));
  const double spread[] = {40.0, 15.0, 15.0}, largest[] = {40.0, 15.0, 15.0};
  for (const auto& c : doc["navigation_error"]["configs"])
    for (std::size_t a = 0; a < 3; ++a) {
      const nlohmann::json& axis = c["axes"][a];
      INFO(c["config"].get<std::string>() << " " << axis["name"].get<std::string>() << ": mean " << axis["mean"]
                                          << ", sigma " << axis["sigma"] << ", max " << axis["max_abs"]);
      CHECK(std::fabs(axis["mean"].get<double>()) + 3 * axis["sigma"].get<double>() < spread[a]);
      CHECK(axis["max_abs"].get<double>() < largest[a]);
    }
}

// [trim] in_wind (docs/scenarios.md): trimmed in the mean wind the aircraft starts steady through the
// moving air; trimmed in still air the wind meets it as a step at the first operate frame.
TEST_CASE("the trim in the wind starts steady, the trim in still air meets the wind as a step", "[trim]") {
  const auto in_wind = [](const std::string& choice) {
    return parse_scenario(R"toml(
name = "trim-in-wind"
duration_s = 2.0
[trim]
veq_kt = 72.0
height_ft = 2000
gamma_deg = 0.0
flaps_deg = 40
x_ft = -20000
)toml" + choice + R"toml(
[environment]
wind_kt = 15
[configs]
fixed = "fixed"
)toml",
                          "wind.toml");
  };
  const Scenario steady = in_wind(""), step = in_wind("in_wind = false\n");
  CHECK(steady.trim_in_wind);  // the default: in the wind
  CHECK_FALSE(step.trim_in_wind);
  CHECK_FALSE(parse_scenario(write_scenario(step), "again.toml").trim_in_wind);
  CHECK(parse_scenario(write_scenario(steady), "again.toml").trim_in_wind);
  CHECK_THROWS_WITH(in_wind("in_wind = 1\n"), Catch::Contains("wind.toml:10:11: 'in_wind' must be true or false"));
  // The airspeed's largest departure from the trim's 72 kt, from the first frame: the I.C. frames'
  // air data are the trim's, in its air motion.
  const auto departure = [](const Scenario& s) {
    const RunResult r = run(stoland::program(), s);
    const std::size_t v = truth_column("airspeed");
    double worst = 0;
    for (std::size_t k = 0; k < r.configs[0].frames; ++k)
      worst = std::max(worst, std::fabs(r.configs[0].trajectory[k * kTrajectory.size() + v] - 72.0));
    return worst;
  };
  // The STOLAND wind is 27 kt at 2000 ft, a headwind here: met as a step it throws the airspeed.
  CHECK(departure(steady) < 0.5);
  CHECK(departure(step) > 20.0);
}
