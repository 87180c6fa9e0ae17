// The scenario format: what it reads, and that every fault names file:line:column.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

constexpr const char* kMinimal = R"(
[trim]
veq_kt = 72.15
height_ft = 600
gamma_deg = -6.0
flaps_deg = 40
)";

// The message of the SourceError a text raises, with its position.
std::string fault(const std::string& text) { return fixtures::scenario_fault(text); }

}  // namespace

TEST_CASE("a minimal scenario takes the defaults", "[scenario]") {
  const Scenario s = parse_scenario(kMinimal, "approach.toml");
  CHECK(s.name == "approach");
  CHECK(s.duration_s == 10);
  CHECK(s.ic_frames == 20);
  CHECK(s.mode == CompareMode::independent);
  CHECK(s.tracing == Tracing::record);
  CHECK(s.trim.veq_kt == 72.15);
  CHECK(s.trim.gamma_deg == -6.0);
  REQUIRE(s.configs.size() == 3);
  CHECK(s.configs[0].name == "float");
  CHECK(s.configs[1].default_form == Form::fixed);
  CHECK(s.configs[2].name == "1819");
  CHECK(s.interface.delay_in_frames == 0);
  CHECK_FALSE(s.environment.turbulence);
}

TEST_CASE("a seed is any unsigned 64-bit value, a string of its digits beyond TOML's integers", "[scenario]") {
  const auto seed_of = [](const std::string& line) { return parse_scenario(line + kMinimal, "s.toml").seed; };
  CHECK(seed_of("seed = 0\n") == 0);
  CHECK(seed_of("seed = 9223372036854775807\n") == 9223372036854775807ULL);
  CHECK(seed_of("seed = \"10451816080999400808\"\n") == 10451816080999400808ULL);
  CHECK(seed_of("seed = \"18446744073709551615\"\n") == 18446744073709551615ULL);
  for (const char* bad : {"seed = -1\n", "seed = \"18446744073709551616\"\n", "seed = \"+5\"\n", "seed = \"\"\n",
                          "seed = \"12ab\"\n", "seed = \" 12\"\n", "seed = 1.5\n"}) {
    INFO(bad);
    CHECK(fault(std::string(bad) + kMinimal).find("s.toml:1:8: 'seed' must be an integer from 0 to 18446744073709551615") !=
          std::string::npos);
  }
  // Written back the way it reads: an integer up to 2^63 - 1, the digits as a string above.
  for (const std::uint64_t seed : {std::uint64_t{1975}, std::uint64_t{9223372036854775807ULL},
                                   std::uint64_t{9223372036854775808ULL}, std::uint64_t{18446744073709551615ULL}}) {
    Scenario s = parse_scenario(kMinimal, "s.toml");
    s.seed = seed;
    CHECK(parse_scenario(write_scenario(s), "s.toml").seed == seed);
  }
}

TEST_CASE("a full scenario is read as written", "[scenario]") {
  const Scenario s = parse_scenario(std::string(kMinimal) + R"toml(
[environment]
turbulence = "moderate"
wind_kt = 15

[interface]
delay_in_frames = 1
delay_out_frames = 2
flaps = "avionics"

[stl]
IDS07 = -1
"IZG(5)" = 0.5

[[event]]
time_s = 5
set = { ITHTCM = 2.0 }

[[event]]
time_s = 1
set = { IPHCOM = 10.0, IDS06 = -1 }

[[event]]
cycle = 41
press = [6, 9]
set = { IATENG = 3 }

[configs]
fixed = "fixed"
mixed = { default = "fixed", LATINT = "1819", INTEGC = "float" }

[tolerance]
lsb = 2
cells = { IDELCS = 8 }
trajectory = { theta = 0.05 }
)toml",
                                    "full.toml");
  CHECK(s.environment.turbulence == aircraft::environment::TurbulenceSeverity::moderate);
  CHECK(s.environment.wind_kt == 15);
  CHECK(s.interface.delay_in_frames == 1);
  CHECK(s.interface.delay_out_frames == 2);
  REQUIRE(s.cells.size() == 2);
  CHECK(s.cells[1].cell == "IZG(5)");
  CHECK(s.cells[1].pos.line == 19);
  CHECK(s.interface.flaps == FlapCommand::avionics);
  REQUIRE(s.events.size() == 3);
  CHECK(s.events[0].time_s == 1);  // in time order
  CHECK(s.events[0].set.size() == 2);
  CHECK(s.events[1].cycle == 41);  // the 41st operate frame, 2 s after the first
  CHECK(s.events[1].time_s == Approx(2.0));
  REQUIRE(s.events[1].set.size() == 3);
  CHECK(s.events[1].set[0].cell == "IATENG");
  CHECK(s.events[1].set[1].cell == "ID(7)");  // mode 6, altitude hold
  CHECK(s.events[1].set[2].cell == "ID(10)");
  CHECK(s.events[1].set[2].value == -1);
  REQUIRE(s.configs.size() == 2);
  CHECK(s.configs[1].form_of("LATINT") == Form::emulated);
  CHECK(s.configs[1].form_of("INTEGC") == Form::floating);
  CHECK(s.configs[1].form_of("INPUT") == Form::fixed);
  CHECK(s.tolerances.lsb == 2);
  CHECK(s.tolerances.cells.at("IDELCS") == 8);
  CHECK(s.tolerances.trajectory.at("theta") == 0.05);
}

TEST_CASE("scenario faults name the file, line and column", "[scenario]") {
  CHECK(fault("duration_s = = 3") .rfind("s.toml:1:", 0) == 0);
  CHECK(fault(std::string("speed = 3\n") + kMinimal).find("s.toml:1:1: unknown key 'speed' in the scenario") !=
        std::string::npos);
  CHECK(fault(std::string("duration_s = \"long\"\n") + kMinimal).find("s.toml:1:14: 'duration_s' must be a number") !=
        std::string::npos);
  CHECK(fault(std::string("duration_s = -1\n") + kMinimal).find("duration_s must be positive") != std::string::npos);
  CHECK(fault(std::string("mode = \"sideways\"\n") + kMinimal).find("mode is independent, lockstep or both") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[configs]\nx = \"2000\"\n").find("s.toml:8:5: unknown form '2000'") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[interface]\ndelay_in_frames = -1\n").find("at least 0") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[[event]]\nset = { IDS07 = -1 }\n").find("an event needs time_s or cycle") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[[event]]\ntime_s = 1\ncycle = 3\npress = [6]\n")
            .find("s.toml:9:9: an event has time_s or cycle, not both") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[[event]]\ncycle = 0\npress = [6]\n").find("'cycle' must be at least 1") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[[event]]\ncycle = 2\npress = [6, 16]\n")
            .find("s.toml:9:13: a mode number is an integer 0..15") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[[event]]\ncycle = 2\n").find("needs set = { CELL = value, ... } or press") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[interface]\nflaps = \"up\"\n").find("flaps is held") != std::string::npos);
  CHECK(fault(std::string("flying = \"nobody\"\n") + kMinimal).find("flying names no configuration") !=
        std::string::npos);
  CHECK(fault("duration_s = 3\n").find("s.toml:1:1: a scenario needs a [trim] table") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[environment]\nturbulence = \"gale\"\n").find("turbulence is none, light") !=
        std::string::npos);
}

TEST_CASE("forms are spelled float, fixed and 1819", "[scenario]") {
  CHECK(parse_form("float") == Form::floating);
  CHECK(parse_form("1819") == Form::emulated);
  CHECK(form_name(Form::fixed) == "fixed");
  CHECK_THROWS_WITH(parse_form("asm"), Catch::Contains("the forms are float, fixed and 1819"));
}

// nav-wind: the wind's direction and the loss of every navaid (docs/navigation.md, "Dead reckoning").
TEST_CASE("a navaid outage and the wind's direction are read, checked and written back", "[scenario]") {
  const Scenario s = parse_scenario(std::string(kMinimal) + R"toml(
[environment]
wind_kt = 15
wind_from_deg = 30
navaid_outage_s = [180.0, 240.5]
)toml",
                                    "dr.toml");
  CHECK(s.environment.wind_from_deg == 30);
  REQUIRE(s.environment.navaid_outage_s);
  CHECK((*s.environment.navaid_outage_s)[0] == 180);
  CHECK((*s.environment.navaid_outage_s)[1] == 240.5);
  const Scenario back = parse_scenario(write_scenario(s), "back.toml");
  CHECK(back.environment.wind_from_deg == 30);
  REQUIRE(back.environment.navaid_outage_s);
  CHECK(*back.environment.navaid_outage_s == *s.environment.navaid_outage_s);
  CHECK_FALSE(parse_scenario(kMinimal, "none.toml").environment.navaid_outage_s);
  CHECK(fault(std::string(kMinimal) + "[environment]\nnavaid_outage_s = [240.0, 180.0]\n").find(
            "s.toml:8:19: 'navaid_outage_s' is [start, end] with 0 <= start < end") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[environment]\nnavaid_outage_s = 60\n").find(
            "s.toml:8:19: 'navaid_outage_s' is [start, end], in seconds of operate") != std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[environment]\nnavaid_outage_s = [10, \"x\"]\n").find(
            "s.toml:8:24: 'navaid_outage_s' must be a number") != std::string::npos);
}

// docs/aircraft-model.md, "The ground attitude": the wheels' heights below the CG.
TEST_CASE("the wheels' heights are read, checked and written back", "[scenario]") {
  const Scenario s = parse_scenario(std::string(kMinimal) + "[aircraft]\nnose_wheel_z_ft = 6.5\n", "gear.toml");
  CHECK(s.aircraft.nose_wheel_z_ft == 6.5);
  CHECK_FALSE(s.aircraft.main_wheel_z_ft);
  const Scenario back = parse_scenario(write_scenario(s), "back.toml");
  CHECK(back.aircraft.nose_wheel_z_ft == 6.5);
  CHECK_FALSE(back.aircraft.main_wheel_z_ft);
  CHECK(write_scenario(parse_scenario(kMinimal, "none.toml")).find("[aircraft]") == std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[aircraft]\nmain_wheel_z_ft = 0\n")
            .find("s.toml:8:19: 'main_wheel_z_ft' is the tyre's height below the CG: above 0, at most 30 ft") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[aircraft]\nnose_wheel_z_ft = \"low\"\n").find("s.toml:8:19: 'nose_wheel_z_ft' must be a number") !=
        std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[aircraft]\ntail_z_ft = 1\n").find("s.toml:8:1: unknown key 'tail_z_ft' in [aircraft]") !=
        std::string::npos);
}

// Tables 4.5/4.6: HRWYIC A(170) and GAMHIC A(234) (docs/decks.md).
TEST_CASE("the runway's elevation and the air path's horizontal angle are read, checked and written back", "[scenario]") {
  std::string text(kMinimal);
  text.insert(text.find("[trim]\n") + 7, "gamma_h_deg = -2.7\n");
  const Scenario s = parse_scenario(text + "[environment]\nrunway_elevation_ft = 100\n", "field.toml");
  CHECK(s.trim.gamma_h_deg == -2.7);
  CHECK(s.environment.runway_elevation_ft == 100);
  const Scenario back = parse_scenario(write_scenario(s), "back.toml");
  CHECK(back.trim.gamma_h_deg == -2.7);
  CHECK(back.environment.runway_elevation_ft == 100);
  CHECK(write_scenario(parse_scenario(kMinimal, "none.toml")).find("runway_elevation_ft") == std::string::npos);
  CHECK(fault(std::string(kMinimal) + "[environment]\nrunway_elevation_ft = 20000\n").find(
            "s.toml:8:23: runway_elevation_ft is the runway above sea level, -1400 to 15000 ft") != std::string::npos);
}

TEST_CASE("a configuration's own cells are read, checked and written back", "[scenario]") {
  const Scenario s = parse_scenario(std::string(kMinimal) + R"toml(
[configs]
mls = "fixed"
ils = { default = "fixed", VHFILS = "1819", stl = { IILSSL = -1, "IZG(5)" = 2.5 } }
)toml",
                                    "concept.toml");
  REQUIRE(s.configs.size() == 2);
  const Configuration& ils = s.configs[0];  // toml++ gives the keys in name order
  CHECK(ils.name == "ils");
  CHECK(ils.form_of("VHFILS") == Form::emulated);
  REQUIRE(ils.cells.size() == 2);
  CHECK(ils.cells[0].cell == "IILSSL");
  CHECK(ils.cells[0].value == -1);
  CHECK(ils.cells[0].pos.line == 10);
  CHECK(s.configs[1].cells.empty());
  const Scenario back = parse_scenario(write_scenario(s), "back.toml");
  REQUIRE(back.configs.size() == 2);
  REQUIRE(back.configs[0].cells.size() == 2);
  CHECK(back.configs[0].cells[1].cell == "IZG(5)");
  CHECK(back.configs[0].cells[1].value == 2.5);
  CHECK(fault(std::string(kMinimal) + "[configs]\nils = { default = \"fixed\", stl = { IILSSL = \"on\" } }\n")
            .find("s.toml:8:45:") != std::string::npos);
}

TEST_CASE("the time history's cells are read and written back", "[scenario]") {
  const Scenario s = parse_scenario(std::string(kMinimal) + "[output]\nhistory_cells = [\"IG4EH\", \"IWPGI(2)\"]\n",
                                    "watch.toml");
  CHECK(s.outputs.history_cells == std::vector<std::string>{"IG4EH", "IWPGI(2)"});
  const Scenario back = parse_scenario(write_scenario(s), "again.toml");
  CHECK(back.outputs.history_cells == s.outputs.history_cells);
  CHECK(write_scenario(back) == write_scenario(s));
}
