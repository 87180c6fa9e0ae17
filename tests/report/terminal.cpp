// The terminal summary: what an engineer reads after `sharp compare`.
#include <catch2/catch.hpp>

#include <algorithm>

#include "report/report.hpp"
#include "report/table.hpp"
#include "sample.hpp"

using nlohmann::json;
using sharp::report::terminal_summary;
using sharp::test::awkward_document;
using sharp::test::line_with;
using sharp::test::lines;
using sharp::test::sample_document;

namespace {

json cell(const std::string& name, double max_lsb, bool pass) {
  auto c = sample_document(2)["divergence"][0];
  c["name"] = name;
  c["max_lsb"] = max_lsb;
  c["pass"] = pass;
  return c;
}

}  // namespace

TEST_CASE("the summary opens with the scenario, the configurations and the verdict") {
  const auto text = terminal_summary(sample_document());
  const auto all = lines(text);
  CHECK(all[0] == "SHARP comparison report: attitude-hold");
  CHECK(all[1] == "  scenario     attitude-hold");
  CHECK(all[2] == "  file         examples/attitude-hold.toml");
  CHECK(all[5] == "  run          600 frames of 0.05 s = 30 s, seed 1975");
  CHECK(line_with(all, {"float", "all float (3 routines)", "600", "-"}) < all.size());
  CHECK(line_with(all, {"fixed", "all fixed (3 routines)", "-", "-"}) < all.size());
  CHECK(line_with(all, {"VERDICT: PASS"}) < all.size());
}

TEST_CASE("the divergence table lists the worst cells first, with LSB, times and status") {
  const auto all = lines(terminal_summary(sample_document()));
  CHECK(line_with(all, {"Divergence per STL cell: 4 comparisons, 0 failing"}) < all.size());
  const auto header =
      line_with(all, {"pair", "cell", "no.", "max LSB", "RMS LSB", "t max (s)", "first > tol (s)", "status"});
  REQUIRE(header + 5 < all.size());
  CHECK(all[header + 2] ==
        "  float vs fixed  IDELCS   47  deg      0.03     2.00   0.01     0.60      12.35                -   "
        "  4.00  pass");
  CHECK(all[header + 3] ==
        "  fixed vs 1819   IPHCOM   12  deg   0.01098     1.00  0.001     0.09       7.50             7.50   "
        "  0.00  exception [1]");
  CHECK(all[header + 5].find("fixed vs 1819   IDELCS") != std::string::npos);
  CHECK(all[header + 6] == "  [1] LATINT rounds its quotient on the 1819A (docs/routines.md)");
  // The per-pair summary names each pair's worst cell.
  CHECK(line_with(all, {"fixed vs 1819", "2", "0", "1", "IPHCOM", "1.00", "0.00"}) < header);
}

TEST_CASE("overflows are grouped by configuration, source, routine and cell, unexplained first") {
  const auto all = lines(terminal_summary(sample_document()));
  const auto title = line_with(all, {"Overflows: 6 at 3 sites in 2 groups, 1 unexplained"});
  REQUIRE(title + 4 < all.size());
  CHECK(all[title + 3] ==
        "  1819 (lockstep)  emulator  INTEGC   IDZG5       1       2.50  add              "
        "avionics-1819/integc.s:31     UNEXPLAINED");
  // The two LATINT sites: counts added, the earliest site's time and place, both operations.
  CHECK(all[title + 4] ==
        "  fixed            newfi     LATINT   IPHCOM      5       0.75  add, shift_left  "
        "avionics-fixed/latint.hpp:54  explained [1]");
  CHECK(all[title + 5] == "  [1] limited in the next statement");
}

TEST_CASE("core size is shown per bank and per routine against the bank capacity") {
  const auto all = lines(terminal_summary(sample_document()));
  const auto title = line_with(all, {"Core size: 2 banks of 4096 words"});
  REQUIRE(title + 5 < all.size());
  CHECK(all[title + 1] == "  bank  code  constant  data  common  used  capacity  used %");
  CHECK(all[title + 3] == "     1   300        20   700       0  1020      4096   24.9%");
  CHECK(all[title + 4] == "     2   100         4    20      20   144      4096    3.5%");
  CHECK(all[title + 5] == "   all   400        24   720      20  1164      8192   14.2%");
  CHECK(line_with(all, {"INTEGG", "2", "022000", "60", "4", "8", "72", "1.8%"}) < all.size());
}

TEST_CASE("cycles are shown per frame and per routine against the frame budget") {
  const auto all = lines(terminal_summary(sample_document()));
  const auto title = line_with(all, {"Cycles: frame budget 50000 us (50 ms)"});
  REQUIRE(title + 4 < all.size());
  CHECK(all[title + 3] ==
        "  1819    measured (1819A emulator)        900.0      950.0    1010.0    1.9%   2.0%           17   "
        " 0.85");
  CHECK(all[title + 4].find("fixed   estimated (NEWFI cost model)") != std::string::npos);
  const auto routines = line_with(all, {"Routines, configuration 1819: measured (1819A emulator)"});
  REQUIRE(routines + 5 < all.size());
  CHECK(all[routines + 3] == "  LATINT     600      62.0       64.0      70.0            0.1%");
  CHECK(all[routines + 5] == "  INTEGG     300      40.0       41.0      44.0            0.1%");
}

TEST_CASE("a failing run with nothing to report in places still reads clearly") {
  const auto text = terminal_summary(awkward_document());
  const auto all = lines(text);
  CHECK(all[0] == "SHARP comparison report: <script>alert(\"x\")</script> & 'co'");
  CHECK(line_with(all, {"file"}) == all.size());  // null file: no line
  CHECK(line_with(all, {"VERDICT: FAIL (2 failures)"}) < all.size());
  CHECK(line_with(all, {"  - fixed vs a<b>&\"c',d: I<PH>COM differs by 1 LSB"}) < all.size());
  CHECK(line_with(all, {"Overflows: none traced"}) < all.size());
  CHECK(line_with(all, {"fixed", "all fixed (3 routines)", "30", "aircraft below the runway at 1.5 s",
                        "1.48 s, x 311.2 ft, y -3.5 ft, sink 2.96 ft/s"}) < all.size());
  CHECK(line_with(all, {"Core size: no configuration assembled for the 1819A"}) < all.size());
  CHECK(line_with(all, {"a<b>&\"c',d", "fixed: INTEGC, INTEGG; 1819: LATINT"}) < all.size());
  // The failure leads its table, with "-" where the document has null.
  const auto header = line_with(all, {"pair", "cell", "no.", "status"});
  REQUIRE(header + 2 < all.size());
  CHECK(all[header + 2] ==
        "  fixed vs a<b>&\"c',d  I<PH>COM    -  deg   0.01098     1.00  0.001     0.09       7.50            "
        " 7.50     0.00  FAIL");
  const auto trajectories = line_with(all, {"Trajectory divergence: 2 comparisons, 1 failing"});
  REQUIRE(trajectories + 3 < all.size());
  CHECK(all[trajectories + 3] ==
        "  float vs fixed  phi       deg   0.25   0.01          -             1.20        0.1  250.0%  FAIL");
  // The configuration without routine timings gets no routine table.
  CHECK(line_with(all, {"Routines, configuration fixed"}) == all.size());
}

TEST_CASE("a lockstep comparison names the configuration that flies") {
  auto doc = sample_document(2);
  doc["scenario"]["mode"] = "lockstep";
  doc["scenario"]["flying"] = "1819";
  CHECK(terminal_summary(doc).find("  mode         lockstep: 1819 flies, the others get its inputs every frame\n") !=
        std::string::npos);
  doc["scenario"]["flying"] = "1819A";
  CHECK_THROWS_WITH(terminal_summary(doc), Catch::Contains("/scenario/flying: \"1819A\" is not one of the configurations"));
}

TEST_CASE("the terminal lists every failing cell and at most 20 others") {
  auto doc = sample_document(2);
  doc["divergence"] = json::array();
  for (int i = 0; i < 30; ++i) doc["divergence"].push_back(cell(fmt::format("P{:02}", i), 0.01 * i, true));
  auto all = lines(terminal_summary(doc));
  CHECK(line_with(all, {"Worst 20 of 30 cells (all in divergence.csv)"}) < all.size());
  CHECK(line_with(all, {"P29"}) < line_with(all, {"P28"}));
  CHECK(line_with(all, {"P10"}) < all.size());
  CHECK(line_with(all, {"P09"}) == all.size());

  for (int i = 0; i < 25; ++i) doc["divergence"].push_back(cell(fmt::format("F{:02}", i), 0.5, false));
  all = lines(terminal_summary(doc));
  CHECK(line_with(all, {"Worst 25 of 55 cells (all in divergence.csv)"}) < all.size());
  CHECK(line_with(all, {"F24"}) < all.size());
  CHECK(line_with(all, {"P29"}) == all.size());
}

TEST_CASE("names cannot break the terminal: control characters are shown as '?'") {
  auto doc = sample_document(2);
  doc["scenario"]["name"] = "evil\n\x1b[31mred";
  doc["verdict"]["failures"] = {"tab\there"};
  const auto text = terminal_summary(doc);
  CHECK(text.find('\x1b') == std::string::npos);
  CHECK(lines(text)[0] == "SHARP comparison report: evil??[31mred");
  CHECK(text.find("  - tab?here\n") != std::string::npos);
}

TEST_CASE("text tables align by code point, numbers to the right") {
  sharp::report::Table t({{"name"}, {"value", true}});
  t.add({"\xce\xb8 theta", "1.5"});
  t.add({"x", "12345"});
  CHECK(sharp::report::render_text(t, "> ") ==
        "> name     value\n"
        "> -------  -----\n"
        "> \xce\xb8 theta    1.5\n"
        "> x        12345\n");
}

TEST_CASE("the summary is the same bytes for the same document") {
  const auto doc = sample_document();
  CHECK(terminal_summary(doc) == terminal_summary(doc));
  CHECK(terminal_summary(json::parse(doc.dump())) == terminal_summary(doc));
}
