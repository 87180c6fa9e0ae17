// The verdict's float-against-fixed tolerances beyond the per-cell bounds (docs/harness.md, "Divergence
// and tolerances"): [tolerance] touchdown, read with its faults at file:line:column and judged between
// every pair of configurations, a discrete decision taken a few frames apart (Tolerance::transition),
// a bound carrying its inputs' differences (Tolerance::carried), and the trajectories judged in the air.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "avionics-fixed/program.hpp"
#include "fixtures.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

using namespace sharp;
using namespace sharp::harness;

namespace {

// The approach's attitude hold, two seconds: short flights whose records the tests then edit.
std::string attitude_hold(const std::string& extra = "") {
  return R"toml(
name = "test"
duration_s = 2.0
)toml" + extra + R"toml(
[trim]
veq_kt = 69.8
height_ft = 2160
flaps_deg = 40
[stl]
IDS07 = -1
IDS06 = -1
"ID(7)" = 0
"ID(10)" = 0
)toml";
}

using fixtures::column;
using fixtures::config;

std::string fault(const std::string& text) { return fixtures::scenario_fault(text); }

void set_cell(ConfigRun& c, const RunResult& r, std::size_t col, std::size_t from, std::size_t to, double value) {
  for (std::size_t k = from; k < std::min(to, c.frames); ++k) c.cells[k * r.cells.size() + col] = value;
}

void add_to_cell(ConfigRun& c, const RunResult& r, std::size_t col, std::size_t from, std::size_t to, double value) {
  for (std::size_t k = from; k < std::min(to, c.frames); ++k) c.cells[k * r.cells.size() + col] += value;
}

aircraft::TouchdownRecord touchdown(double x_ft, double y_ft, double sink_fps, double time_s) {
  aircraft::TouchdownRecord t;
  t.occurred = true;
  t.x_ft = x_ft, t.y_ft = y_ft, t.sink_rate_fps = sink_fps, t.time_s = time_s;
  return t;
}

bool fails_with(const nlohmann::json& doc, const std::string& text) {
  for (const auto& f : doc["verdict"]["failures"])
    if (f.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

const nlohmann::json& cell_row(const nlohmann::json& doc, const std::string& name, const std::string& a,
                               const std::string& b) {
  for (const auto& d : doc["divergence"])
    if (d["name"] == name && d["a"] == a && d["b"] == b) return d;
  FAIL("no divergence row for " << name);
  return doc;
}

}  // namespace

TEST_CASE("[tolerance] touchdown is read and written back", "[tolerance][scenario]") {
  const std::string text = attitude_hold() + "[tolerance]\ntouchdown = { x_ft = 60, y_ft = 10, sink_fps = 0.5, time_s = 0.75 }\n";
  const Scenario s = parse_scenario(text, "s.toml");
  REQUIRE(s.tolerances.touchdown);
  CHECK(s.tolerances.touchdown->x_ft == 60);
  CHECK(s.tolerances.touchdown->y_ft == 10);
  CHECK(s.tolerances.touchdown->sink_fps == 0.5);
  CHECK(s.tolerances.touchdown->time_s == 0.75);
  CHECK(parse_scenario(write_scenario(s), "again.toml").tolerances.touchdown == s.tolerances.touchdown);
  CHECK_FALSE(parse_scenario(attitude_hold(), "s.toml").tolerances.touchdown);
}

TEST_CASE("[tolerance] touchdown faults name file:line:column", "[tolerance][scenario]") {
  const std::string head = attitude_hold() + "[tolerance]\n";  // the touchdown line is line 15
  CHECK(fault(head + "touchdown = { x_ft = 1, y_ft = 1, sink = 1, time_s = 1 }\n") ==
        "s.toml:15:35: unknown key 'sink' in [tolerance] touchdown (known: x_ft, y_ft, sink_fps, time_s)");
  CHECK(fault(head + "touchdown = { x_ft = 1, y_ft = 1, sink_fps = 1 }\n") ==
        "s.toml:15:13: touchdown needs 'time_s' (x_ft, y_ft, sink_fps and time_s)");
  CHECK(fault(head + "touchdown = { x_ft = 1, y_ft = -2, sink_fps = 1, time_s = 1 }\n") ==
        "s.toml:15:32: a tolerance is 0 or more");
  CHECK(fault(head + "touchdown = { x_ft = \"far\", y_ft = 1, sink_fps = 1, time_s = 1 }\n") ==
        "s.toml:15:22: 'x_ft' must be a number");
  CHECK(fault(head + "touchdown = 3\n") == "s.toml:15:13: 'touchdown' must be a table");
}

TEST_CASE("the verdict judges every pair's touchdowns", "[tolerance][compare]") {
  const std::string bound = "[tolerance]\ntouchdown = { x_ft = 60, y_ft = 10, sink_fps = 0.5, time_s = 0.75 }\n";
  const Scenario with = parse_scenario(attitude_hold() + bound, "s.toml");
  const Scenario without = parse_scenario(attitude_hold(), "s.toml");
  RunResult r = run(stoland::program(), with);
  REQUIRE(comparison_document(r)["verdict"]["pass"] == true);  // nobody landed: nothing to judge
  config(r, "fixed").touchdown = touchdown(300, 2, 2.4, 76.2);
  config(r, "1819").touchdown = touchdown(300, 2, 2.4, 76.2);

  SECTION("a float touchdown within the tolerance passes") {
    config(r, "float").touchdown = touchdown(250, -7, 2.85, 76.9);
    const nlohmann::json doc = comparison_document(r);
    INFO(doc["verdict"].dump(1));
    CHECK(doc["verdict"]["pass"] == true);
    CHECK(doc["touchdown_divergence"].size() == 3);
  }
  SECTION("each quantity beyond it fails") {
    config(r, "float").touchdown = touchdown(239, 2, 2.4, 76.2);
    CHECK(fails_with(comparison_document(r), "touchdown x differs between float and fixed by 61 ft (tolerance 60)"));
    config(r, "float").touchdown = touchdown(300, 12.5, 2.4, 76.2);
    CHECK(fails_with(comparison_document(r), "touchdown y differs between float and fixed"));
    config(r, "float").touchdown = touchdown(300, 2, 3.0, 76.2);
    CHECK(fails_with(comparison_document(r), "touchdown sink_rate differs between float and fixed"));
    config(r, "float").touchdown = touchdown(300, 2, 2.4, 77.0);
    CHECK(fails_with(comparison_document(r), "touchdown time differs between float and fixed"));
  }
  SECTION("a form that does not land fails") {
    CHECK(fails_with(comparison_document(r), "touchdown: float did not touch down and fixed did"));
  }
  SECTION("without a float form the touchdowns agree exactly, with or without the tolerance") {
    config(r, "float").touchdown = config(r, "fixed").touchdown;
    config(r, "1819").touchdown.x_ft += 0.01;
    CHECK(fails_with(comparison_document(r), "touchdown x differs between fixed and 1819"));
    r.scenario = &without;
    const nlohmann::json doc = comparison_document(r);
    CHECK(fails_with(doc, "touchdown x differs between fixed and 1819"));
    CHECK(doc["touchdown_divergence"][0]["judged"] == false);  // float against 1819: no tolerance given
  }
}

// IRMODE, the roll mode word, switching from 1 (4D) to 14 (lateral MLS) at frame 20 in the fixed form and a frame later in
// the float one, with a 100-LSB IPHCOM transient in between; the program declares the transition for
// IPHCOM (and IRMODE itself) with a 3-frame window.
TEST_CASE("a discrete decision a few frames apart explains the transient that follows", "[tolerance][compare]") {
  Program program = stoland::program();
  const auto declare = [&](std::string_view cell) {
    // The first declaration judges every frame: RMLS's own, for its mode, would judge those of IRMODE 14.
    for (RoutineSpec& routine : program.routines)
      for (Tolerance& t : routine.tolerances)
        if (t.cell == cell) t.writer_mode = {};
    for (RoutineSpec& routine : program.routines)
      for (Tolerance& t : routine.tolerances)
        if (t.cell == cell) {
          // One call's bound alone: the transient must not hide under the 4D laws' derived loop bound.
          t.loop_lsb = 0;
          t.transitions = {"IRMODE"}, t.transition_frames = 3, t.transition_why = "the capture a frame apart";
          return;
        }
    program.routines.front().tolerances.push_back({cell, 0, {}, 0, {}, {}, {"IRMODE"}, 3, "the capture a frame apart"});
  };
  declare("IPHCOM");
  declare("IRMODE");
  const Scenario s = parse_scenario(attitude_hold("mode = \"lockstep\"\nflying = \"fixed\"\n"), "s.toml");
  RunResult r = run(stoland::program(), s);
  r.program = &program;
  const std::size_t mode = column(r, "IRMODE"), bank = column(r, "IPHCOM");
  const double lsb = stoland::program().block->covering(*find_cell(*program.block, "IPHCOM"))->lsb();
  ConfigRun& flyer = config(r, "fixed");
  ConfigRun& follower = config(r, "float");
  for (ConfigRun* c : {&flyer, &config(r, "1819")}) set_cell(*c, r, mode, 0, 20, 1), set_cell(*c, r, mode, 20, 40, 14);
  set_cell(follower, r, mode, 0, 21, 1);
  set_cell(follower, r, mode, 21, 40, 14);
  REQUIRE(comparison_document(r)["verdict"]["pass"] == true);  // the same flight without the transient

  SECTION("the shifted decision and its transient within the window pass, explained") {
    add_to_cell(follower, r, bank, 20, 23, 100 * lsb);
    const nlohmann::json doc = comparison_document(r);
    INFO(doc["verdict"].dump(1));
    CHECK(doc["verdict"]["pass"] == true);
    CHECK(cell_row(doc, "IPHCOM", "float", "fixed")["exception"] == "the capture a frame apart");
    CHECK(cell_row(doc, "IRMODE", "float", "fixed")["exception"] == "the capture a frame apart");
  }
  SECTION("a difference beyond the window fails") {
    add_to_cell(follower, r, bank, 20, 23, 100 * lsb);
    add_to_cell(follower, r, bank, 30, 31, 100 * lsb);
    CHECK(fails_with(comparison_document(r), "IPHCOM differs between float and fixed"));
  }
  SECTION("a decision the float form never takes fails") {
    set_cell(follower, r, mode, 21, 40, 1);
    add_to_cell(follower, r, bank, 20, 23, 100 * lsb);
    const nlohmann::json doc = comparison_document(r);
    CHECK(fails_with(doc, "IRMODE differs between float and fixed"));
    CHECK(fails_with(doc, "IPHCOM differs between float and fixed"));
  }
  SECTION("a decision taken more frames apart than the window fails") {
    set_cell(follower, r, mode, 0, 25, 1);
    CHECK(fails_with(comparison_document(r), "IRMODE differs between float and fixed"));
  }
}

// A cell declared a function of inputs the forms compute each their own way (Tolerance::carried): its
// bound at a frame is its own plus the gain times the inputs' difference at that frame (an array's
// largest element's; a gain `times` a cell of the first run). IG4PHR carries IVGNAV at 0.5 deg per
// ft/s, IG4SPH WPINTZ's times IWPTI at 1.6878 ft/s per kt of IG4VR; the follower's cells are edited.
TEST_CASE("a cell's bound carries its inputs' differences at each frame", "[tolerance][compare]") {
  Program program = stoland::program();
  for (RoutineSpec& routine : program.routines)
    for (Tolerance& t : routine.tolerances) {
      if (t.cell == "IG4PHR") t.loop_lsb = 0, t.carried = {{"IVGNAV", 0.5}}, t.carried_why = "the bank's V";
      if (t.cell == "IG4SPH") t.loop_lsb = 0, t.carried = {{"IWPTI", 1.6878, "IG4VR"}}, t.carried_why = "the times";
    }
  const Scenario s = parse_scenario(attitude_hold("mode = \"lockstep\"\nflying = \"fixed\"\n"), "s.toml");
  RunResult r = run(stoland::program(), s);
  r.program = &program;
  const std::size_t speed = column(r, "IVGNAV"), bank = column(r, "IG4PHR");
  const std::size_t phantom = column(r, "IG4SPH"), time = column(r, "IWPTI(5)"), reference = column(r, "IG4VR");
  const double bank_lsb = program.block->covering(*find_cell(*program.block, "IG4PHR"))->lsb();
  const double bank_bound = 4 * bank_lsb;  // IG4PHR's one call's bound, 4 counts
  ConfigRun& follower = config(r, "float");
  for (ConfigRun& c : r.configs) set_cell(c, r, reference, 0, 40, 72);
  REQUIRE(comparison_document(r)["verdict"]["pass"] == true);

  SECTION("a difference within the input's share passes, and the row says why") {
    add_to_cell(follower, r, speed, 10, 20, 2.0);        // 2 ft/s: 1 deg of IG4PHR carried
    add_to_cell(follower, r, bank, 10, 20, 0.9 + bank_bound);
    const nlohmann::json doc = comparison_document(r);
    INFO(doc["verdict"].dump(1));
    CHECK(doc["verdict"]["pass"] == true);
    CHECK(cell_row(doc, "IG4PHR", "float", "fixed")["tolerance_carried"] == "the bank's V");
    // How near the bound it came at its tightest frame: 0.91 of it, give or take the flight's own
    // IVGNAV differences.
    const double of_bound = cell_row(doc, "IG4PHR", "float", "fixed")["of_bound"];
    CHECK(of_bound > 0.85);
    CHECK(of_bound < 1);
  }
  SECTION("beyond it, or where the input agrees, it fails") {
    add_to_cell(follower, r, speed, 10, 20, 2.0);
    add_to_cell(follower, r, bank, 10, 20, 1.1 + bank_bound);
    CHECK(fails_with(comparison_document(r), "IG4PHR differs between float and fixed"));
    add_to_cell(follower, r, bank, 10, 20, -1.1 - bank_bound);
    add_to_cell(follower, r, bank, 25, 26, 0.9 + bank_bound);  // the speeds agree at frame 25
    CHECK(fails_with(comparison_document(r), "IG4PHR differs between float and fixed"));
  }
  SECTION("an array's largest element carries, times the named cell") {
    add_to_cell(follower, r, time, 0, 40, 0.2);  // 0.2 s at 72 kt: 24.3 ft
    add_to_cell(follower, r, phantom, 5, 6, 24 + 12);
    CHECK(comparison_document(r)["verdict"]["pass"] == true);
    add_to_cell(follower, r, phantom, 5, 6, 1.0);
    CHECK(fails_with(comparison_document(r), "IG4SPH differs between float and fixed"));
  }
}

// With a float form the trajectories are judged up to the first wheel contact of either flight (the
// impact and the roll-out are the touchdowns' comparison's); between forms without float, throughout.
TEST_CASE("the trajectories are judged in the air", "[tolerance][compare]") {
  const Scenario s = parse_scenario(attitude_hold(), "s.toml");
  RunResult r = run(stoland::program(), s);
  const auto theta = static_cast<std::size_t>(
      std::find_if(kTrajectory.begin(), kTrajectory.end(), [](const TrajectoryVariable& v) { return v.name == "theta"; }) -
      kTrajectory.begin());
  const auto offset = [&](ConfigRun& c, std::size_t from, double by) {
    for (std::size_t k = from; k < c.frames; ++k) c.trajectory[k * kTrajectory.size() + theta] += by;
  };
  const auto contact = [&](double time_s) {  // the fixed and 1819A flights, which are one
    for (ConfigRun* c : {&config(r, "fixed"), &config(r, "1819")}) c->first_contact.occurred = true, c->first_contact.time_s = time_s;
  };
  REQUIRE(comparison_document(r)["verdict"]["pass"] == true);
  offset(config(r, "float"), 30, 1.0);  // 1 deg from frame 30 (1.5 s) on, against theta's 0.1
  CHECK(fails_with(comparison_document(r), "trajectory theta differs between float and fixed"));
  contact(1.5);  // the fixed flight's nose wheel meets the runway at frame 30
  const nlohmann::json doc = comparison_document(r);
  INFO(doc["verdict"].dump(1));
  CHECK(doc["verdict"]["pass"] == true);
  for (const auto& d : doc["trajectory_divergence"])
    if (d["b"] == "float" || d["a"] == "float") CHECK(d["judged_until_s"] == Approx(1.5));
  contact(1.6);  // two frames later: the offset is in the air
  CHECK(fails_with(comparison_document(r), "trajectory theta differs between float and fixed"));
  contact(1.5);
  offset(config(r, "1819"), 35, 1e-9);  // fixed against 1819A: to the bit, on the runway too
  CHECK(fails_with(comparison_document(r), "trajectory theta differs between fixed and 1819"));
}

// IPHCOM, which AP4DLT writes in 4D and RMLS in the lateral MLS mode (IRMODE 14), is judged at each
// frame by its writer's declaration (Tolerance::writer_mode): AP4DLT's derived 1375 counts elsewhere,
// RMLS's 134 (plus what its inputs carry) where IRMODE is 14.
TEST_CASE("a cell two routines write is judged by its writer's bound in the writer's mode", "[tolerance][compare]") {
  const Scenario s = parse_scenario(attitude_hold("mode = \"lockstep\"\nflying = \"fixed\"\n"), "s.toml");
  RunResult r = run(stoland::program(), s);
  const std::size_t mode = column(r, "IRMODE"), bank = column(r, "IPHCOM");
  const double lsb = stoland::program().block->covering(*find_cell(*stoland::program().block, "IPHCOM"))->lsb();
  for (ConfigRun& c : r.configs) set_cell(c, r, mode, 20, 40, 14);
  REQUIRE(comparison_document(r)["verdict"]["pass"] == true);
  ConfigRun& follower = config(r, "float");
  add_to_cell(follower, r, bank, 5, 10, 200 * lsb);  // in the roll mode 0: AP4DLT's bound, the first declared
  {
    const nlohmann::json doc = comparison_document(r);
    INFO(doc["verdict"].dump(1));
    CHECK(doc["verdict"]["pass"] == true);
    CHECK(cell_row(doc, "IPHCOM", "float", "fixed")["tolerance_lsb"] == Approx(1375));
  }
  add_to_cell(follower, r, bank, 25, 26, 250 * lsb);  // in RMLS's mode, the largest
  const nlohmann::json doc = comparison_document(r);
  CHECK(fails_with(doc, "IPHCOM differs between float and fixed"));
  CHECK(cell_row(doc, "IPHCOM", "float", "fixed")["tolerance_lsb"] == Approx(134));
}
