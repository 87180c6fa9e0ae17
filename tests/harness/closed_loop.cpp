// The closed loop on the STOLAND program: every configuration flies, fixed and 1819A agree to the bit,
// runs are deterministic, lockstep shares one aircraft, mixed configurations embed the other forms.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "aircraft/core/trim.hpp"
#include "avionics-fixed/program.hpp"
#include "fixtures.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

// Attitude hold on the approach, a pitch step at 1 s and a bank step at 2 s.
Scenario attitude_hold(double seconds, const std::string& extra = "") {
  return parse_scenario(R"toml(
name = "test"
duration_s = )toml" + std::to_string(seconds) + "\n" + extra + R"toml(
[trim]
veq_kt = 69.8
height_ft = 2160
flaps_deg = 40
[environment]
turbulence = "light"
[stl]
IDS07 = -1
IDS06 = -1
"ID(7)" = 0
"ID(10)" = 0
[[event]]
time_s = 1.0
set = { ITHCOM = -1.95 }
[[event]]
time_s = 2.0
set = { IPHCOM = 10.0 }
)toml",
                        "test.toml");
}

using fixtures::column;
using fixtures::config;

}  // namespace

TEST_CASE("fixed and 1819A fly the same aircraft to the bit", "[closed loop]") {
  const Scenario s = attitude_hold(4.0);
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& fixed = config(r, "fixed");
  const ConfigRun& emulated = config(r, "1819");
  REQUIRE(fixed.frames == 80);
  REQUIRE(emulated.frames == 80);
  CHECK(fixed.bits == emulated.bits);
  CHECK(fixed.trajectory == emulated.trajectory);
  // The float form flies too, and differently: it is not quantised.
  CHECK(config(r, "float").trajectory != fixed.trajectory);
  // The step was flown: the pitch command moved and the elevator answered.
  const std::size_t n = r.cell_names.size();
  const std::size_t thcom = column(r, "ITHCOM");
  CHECK(fixed.at(0, thcom, n) != fixed.at(79, thcom, n));
  CHECK(std::fabs(fixed.at(79, column(r, "IDELCS"), n)) > 0);
}

TEST_CASE("the comparison document passes for the attitude hold", "[closed loop]") {
  const Scenario s = attitude_hold(4.0, "mode = \"both\"\n");
  const nlohmann::json doc = comparison_document(run(stoland::program(), s));
  INFO(doc["verdict"].dump(1));
  CHECK(doc["verdict"]["pass"] == true);
  CHECK(doc["scenario"]["mode"] == "both");
  bool exact_pair = false;
  for (const auto& d : doc["divergence"]) {
    if ((d["a"] == "fixed" && d["b"] == "1819") || (d["a"] == "1819" && d["b"] == "fixed")) {
      exact_pair = true;
      CHECK(d["tolerance_lsb"] == 0.0);
      CHECK(d["max_abs"] == 0.0);
    }
  }
  CHECK(exact_pair);
  CHECK(doc["overflows"].empty());
  // Core size and cycles for every routine of the frame.
  for (const char* routine : {"INPUT", "CLOCK", "INTEGG", "INTEGN", "INTEGC", "ENGAGE", "PITATT", "ROLATT", "PITSAS", "RYSAS"}) {
    INFO(routine);
    CHECK(std::any_of(doc["core"]["routines"].begin(), doc["core"]["routines"].end(),
                      [&](const auto& c) { return c["name"] == routine && c["words"].template get<int>() > 0; }));
    bool timed = false;
    for (const auto& c : doc["cycles"]["configs"])
      if (c["config"] == "1819")
        for (const auto& t : c["routines"]) timed = timed || (t["name"] == routine && t["calls"] == 80 + 20);
    CHECK(timed);
  }
}

TEST_CASE("runs are deterministic", "[closed loop]") {
  const Scenario s = attitude_hold(2.0);
  const nlohmann::json a = comparison_document(run(stoland::program(), s));
  const nlohmann::json b = comparison_document(run(stoland::program(), s));
  CHECK(a.dump() == b.dump());
}

TEST_CASE("lockstep shares one aircraft and compares what the forms compute", "[closed loop]") {
  const Scenario s = attitude_hold(2.0, "mode = \"lockstep\"\nflying = \"float\"\n");
  const RunResult r = run(stoland::program(), s);
  CHECK(r.configs[r.flying].name == "float");
  CHECK(config(r, "float").trajectory == config(r, "fixed").trajectory);
  CHECK(config(r, "fixed").trajectory == config(r, "1819").trajectory);
  CHECK(config(r, "fixed").bits == config(r, "1819").bits);
  CHECK(config(r, "fixed").cells != config(r, "float").cells);
}

TEST_CASE("a mixed configuration runs each routine in its own form", "[closed loop]") {
  Scenario s = attitude_hold(2.0, R"toml(
[configs]
fixed = "fixed"
mixed = { default = "fixed", PITSAS = "float", ROLATT = "1819", INTEGG = "1819" }
)toml");
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& mixed = config(r, "mixed");
  const Avionics& a = *mixed.avionics;
  CHECK(a.uses(Form::floating));
  CHECK(a.uses(Form::emulated));
  CHECK(mixed.frames == 40);
  // The 1819A routines of the mix are timed on the emulator.
  CHECK(a.routine_times().count("ROLATT") == 1);
  // Replacing fixed routines by their listings changes nothing; the float pitch SAS changes its own
  // output by quantisation only.
  const std::size_t n = r.cell_names.size();
  const std::size_t elevator = column(r, "IDELCS");
  const ConfigRun& fixed = config(r, "fixed");
  double worst = 0;
  for (std::size_t k = 0; k < 40; ++k) worst = std::max(worst, std::fabs(mixed.at(k, elevator, n) - fixed.at(k, elevator, n)));
  CHECK(worst < 0.5);
}

TEST_CASE("configuration faults are reported clearly", "[closed loop]") {
  Scenario s = attitude_hold(1.0, "[configs]\nbad = { default = \"fixed\", NOSUCH = \"1819\" }\n");
  CHECK_THROWS_WITH(run(stoland::program(), s), Catch::Contains("has no routine NOSUCH"));
  Scenario cells = attitude_hold(1.0);
  cells.cells.push_back({"NOSUCH", 1.0, {"test.toml", 30, 1}});
  CHECK_THROWS_WITH(run(stoland::program(), cells), Catch::Contains("test.toml:30:1: the STL common block has no cell NOSUCH"));
  Scenario trim = attitude_hold(1.0);
  trim.trim.veq_kt = 20;  // below the stall
  CHECK_THROWS_AS(run(stoland::program(), trim), Error);
}

// HRWYIC (Table 4.5's A(170) = 100): the runway above sea level. The aircraft flies the same heights
// above the runway in thinner air, its altimeter reads the pressure altitude, and UTIL2 sends the
// runway's altitude IRNALT, which COMFIL takes from the baro height.
TEST_CASE("a runway above sea level moves the altimeter and IRNALT, not the heights", "[closed loop]") {
  const auto scenario = [](double elevation_ft) {
    return parse_scenario(R"toml(
name = "field"
duration_s = 0.5
[trim]
veq_kt = 72
height_ft = 2100
flaps_deg = 40
[environment]
runway_elevation_ft = )toml" + std::to_string(elevation_ft) + R"toml(
[configs]
fixed = "fixed"
)toml",
                          "field.toml");
  };
  const Scenario at_sea = scenario(0), at_field = scenario(100);
  const RunResult sea = run(stoland::program(), at_sea), field = run(stoland::program(), at_field);
  const ConfigRun& a = config(sea, "fixed");
  const ConfigRun& b = config(field, "fixed");
  const std::size_t n = field.cell_names.size();
  CHECK(b.at(0, column(field, "IRNALT"), n) == 100);
  CHECK(a.at(0, column(sea, "IRNALT"), n) == 0);
  CHECK(b.at(0, column(field, "IZCG"), n) - a.at(0, column(sea, "IZCG"), n) == Approx(100).margin(1));
  // COMFIL's baro height, IZCG - IRNALT, is the same height above the runway.
  CHECK(b.at(9, column(field, "IHNAV"), n) == Approx(a.at(9, column(sea, "IHNAV"), n)).margin(1));
  // The same equivalent airspeed in thinner air is a faster true airspeed.
  aircraft::TrimRequest request;
  request.veq_kt = 72;
  request.height_ft = 2100;
  request.flaps_deg = 40;
  aircraft::AircraftConfig high;
  high.runway_elevation_ft = 100;
  CHECK(aircraft::trim(aircraft::AircraftModel(high), request).true_airspeed_fps >
        aircraft::trim(aircraft::AircraftModel(aircraft::AircraftConfig{}), request).true_airspeed_fps);
}
