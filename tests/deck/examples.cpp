// The report's example decks run by the built `sharp` (docs/decks.md): Example 1's trim print-out
// and Example 2's dynamic print against the values the report prints, `sharp convert` round trips,
// Examples 4 and 5 engaging full auto on the stored trajectory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "avionics-fixed/program.hpp"
#include "deck/convert.hpp"
#include "deck/deck.hpp"
#include "harness/scenario.hpp"
#include "tests/support/sharp_process.hpp"

namespace {

using sharp::test::Scratch;
using sharp::test::source_path;

std::string deck(const std::string& name) { return fmt::format("'{}'", source_path("examples/decks/" + name).string()); }

// The next number as the print-outs write it: 72.15, -1483, 0.8218E 03, -0.8260E-01.
bool fortran_number(std::istream& in, double& out) {
  std::string token;
  if (!(in >> token)) return false;
  const std::size_t e = token.find('E');
  out = std::stod(token.substr(0, e));
  if (e == std::string::npos) return true;
  std::string exponent = token.substr(e + 1);
  if (exponent.empty()) in >> exponent;
  out *= std::pow(10.0, std::stoi(exponent));
  return true;
}

// The number after "NAME" in the n-th (0-based) C-8 print-out of the output.
double printed(const std::string& out, const std::string& name, int which) {
  std::size_t at = 0;
  for (int i = 0; i <= which; ++i) {
    at = out.find("C-8 INITIAL CONDITION PRINTOUT", at);
    REQUIRE(at != std::string::npos);
    ++at;
  }
  const std::size_t key = out.find(name, at);
  REQUIRE(key != std::string::npos);
  std::istringstream in(out.substr(out.find('=', key) + 1, 16));
  double v = 0;
  REQUIRE(fortran_number(in, v));
  return v;
}

std::vector<std::vector<double>> dynamic_rows(const std::string& out) {
  std::vector<std::vector<double>> rows;
  const std::size_t at = out.find("DYNAMIC PRINT");
  REQUIRE(at != std::string::npos);
  std::istringstream in(out.substr(at));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);  // the header
  while (std::getline(in, line) && !line.empty() && line.find("PRINTOUT") == std::string::npos) {
    std::istringstream f(line);
    std::vector<double> v;
    double x = 0;
    while (fortran_number(f, x)) v.push_back(x);
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

TEST_CASE("Example 1 trims to the report's trim print-out", "[deck][cli]") {
  const Scratch s("deck-example1");
  const auto r = s.sharp(fmt::format("run {}", deck("example1-trim.deck")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("DATA INPUT TO A(238)     COMMON =  0.7215E 02  VEQIC") != std::string::npos);
  CHECK(r.out.find("I.C. RUN OF 200 CYCLES") != std::string::npos);
  CHECK(r.out.find("TRIM IS SUCCESSFUL AFTER") != std::string::npos);
  CHECK(r.err.find("job-control card LOGON skipped") != std::string::npos);
  // Table 4.1 (Card 28) and Table 4.2's last row; tolerances in docs/decks.md.
  CHECK(printed(r.out, "THET =", 1) == Approx(-8.257).margin(0.05));
  CHECK(printed(r.out, "PCLP =", 1) == Approx(21.73).margin(0.5));
  CHECK(printed(r.out, "THP  =", 1) == Approx(819.4).epsilon(0.01));
  CHECK(printed(r.out, "CL   =", 1) == Approx(1.952).margin(0.01));
  CHECK(printed(r.out, "CD   =", 1) == Approx(0.3034).margin(0.002));
  CHECK(printed(r.out, "UB   =", 1) == Approx(122.9).margin(0.3));
  CHECK(printed(r.out, "DELTRIM", 1) == Approx(0.056).margin(0.005));  // Table 4.2
}

TEST_CASE("Example 2 holds the flight-path angle as Table 4.3's dynamic print", "[deck][cli]") {
  const Scratch s("deck-example2");
  const auto r = s.sharp(fmt::format("run {} --out '{}'", deck("example2-fpa-hold.deck"), s.path("out").string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = dynamic_rows(r.out);
  REQUIRE(rows.size() == 5);
  // Table 4.3 (continued), at 1.05 .. 5.10 s: XC, THET, YC, GAMV, ALFA, airspeed, THS.
  const double report[5][7] = {{-1483, -8.252, -3, -5.99, 2.27, 72.76, 821}, {-1452, -8.152, -3, -5.97, 2.17, 72.75, 819},
                               {-1422, -7.953, -3, -5.87, 2.09, 72.69, 813}, {-1391, -7.945, -3, -5.80, 2.19, 72.61, 803},
                               {-1361, -8.054, -3, -5.84, 2.21, 72.53, 800}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("second " << i + 1);
    REQUIRE(rows[i].size() == 13);
    CHECK(rows[i][0] == Approx(static_cast<double>(i + 1)));
    CHECK(rows[i][2] == Approx(report[i][0]).margin(12));     // XC, counts of 4 ft
    CHECK(rows[i][3] == Approx(report[i][1]).margin(0.35));   // THET, deg
    CHECK(rows[i][4] == Approx(report[i][2]).margin(1));      // YC
    CHECK(rows[i][8] == Approx(report[i][3]).margin(0.25));   // GAMV, deg
    CHECK(std::abs(rows[i][9]) == Approx(report[i][4]).margin(0.2));  // ALFA, deg (sign: docs/decks.md)
    CHECK(rows[i][10] == Approx(report[i][5]).margin(0.8));   // airspeed, kt
    CHECK(rows[i][12] == Approx(report[i][6]).epsilon(0.04)); // THS, lb
  }
}

TEST_CASE("sharp convert gives a scenario that runs to identical results", "[deck][cli]") {
  const Scratch s("deck-convert");
  for (const char* name : {"example1-trim", "example2-fpa-hold"}) {
    INFO(name);
    const auto c = s.sharp(fmt::format("convert {} -o '{}'", deck(fmt::format("{}.deck", name)), s.path("s.toml").string()));
    REQUIRE(c.exit_code == 0);
    const auto a = s.sharp(fmt::format("run {}", deck(fmt::format("{}.deck", name))));
    const auto b = s.sharp(fmt::format("run '{}'", s.path("s.toml").string()));
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    CHECK(a.out == b.out);
  }
}

namespace {

int occurrences(const std::string& out, const std::string& text) {
  int n = 0;
  for (std::size_t at = out.find(text); at != std::string::npos; at = out.find(text, at + 1)) ++n;
  return n;
}

// The value the last 1819A print-out (PRNT 4) gives a cell: "NAME  cell  value  octal".
double avionics(const std::string& out, const std::string& name) {
  const std::size_t print = out.rfind("1819A VARIABLES");
  REQUIRE(print != std::string::npos);
  std::size_t at = out.find(name + " ", print);
  while (at != std::string::npos && out[at - 1] != ' ' && out[at - 1] != '\n') at = out.find(name + " ", at + 1);
  REQUIRE(at != std::string::npos);
  std::istringstream in(out.substr(at + name.size(), 40));
  double cell = 0, value = 0;
  in >> cell >> value;
  return value;
}

// The waypoint cells a scenario sets (INWP, IWPTI(1), IWPXI(i) ...), by name.
std::map<std::string, double> waypoint_cells(const sharp::harness::Scenario& s) {
  std::map<std::string, double> out;
  for (const sharp::harness::CellValue& c : s.cells)
    if (c.cell.starts_with("IWP") || c.cell == "INWP") out[c.cell] = c.value;
  return out;
}

}  // namespace

TEST_CASE("Examples 4 and 5 fly full auto on the stored trajectory, capturing waypoints 4 and 3", "[deck][cli]") {
  const Scratch s("deck-4d");
  const std::string print = "\n[[print]]\nwhat = \"avionics\"\nphase = \"operate\"\ntime_s = 4\n";
  for (const auto& [name, waypoint] : {std::pair{"example4-4d-tacan", 4}, std::pair{"example5-4d-mls", 3}}) {
    INFO(name);
    const auto c = s.sharp(fmt::format("convert {} -o '{}'", deck(fmt::format("{}.deck", name)), s.path("s.toml").string()));
    REQUIRE(c.exit_code == 0);
    const auto a = s.sharp(fmt::format("run {}", deck(fmt::format("{}.deck", name))));
    const auto b = s.sharp(fmt::format("run '{}'", s.path("s.toml").string()));
    INFO(a.err);
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    CHECK(a.out == b.out);  // the deck and its scenario: the same flight, the same print-outs
    CHECK(a.err.find("the 4D guidance flies EBLOCK's stored trajectory (5 waypoints") != std::string::npos);
    CHECK(a.out.find(fmt::format("DATA INPUT TO IST(389)   COMMON =  0.{}000E 01  ICP", waypoint)) != std::string::npos);
    CHECK(a.out.find("DATA INPUT TO IST(144)   COMMON =  0.7000E 01  IG4DCP") != std::string::npos);
    CHECK(a.out.find("DATA INPUT TO IST(1580)  COMMON =  0.5000E 01  INWP") != std::string::npos);
    // PRNT 3 after the I.C. cycles and after OPRN 4.0.
    CHECK(occurrences(a.out, "C-8 INITIAL CONDITION PRINTOUT") == 2);
    // FULL AUTO pressed at MODEIL's tenth cycle: 4D on both axes and the speed, on the line arriving
    // at the waypoint captured, the report's rule met.
    const std::string t = sharp::test::read_file(s.path("s.toml")) + print;
    const auto p = s.sharp(fmt::format("run '{}'", s.write("p.toml", t).string()));
    REQUIRE(p.exit_code == 0);
    CHECK(avionics(p.out, "IPMODE") == 1);
    CHECK(avionics(p.out, "IRMODE") == 1);
    CHECK(avionics(p.out, "IATENG") == 4);
    CHECK(avionics(p.out, "ICP") == waypoint);
    CHECK(avionics(p.out, "IG4WP") == waypoint);
    CHECK(avionics(p.out, "IG4CPF") == 0);
    CHECK(std::abs(avionics(p.out, "IG4DS")) < 150);  // the phantom started at the aircraft
  }
}

TEST_CASE("the stored trajectory passes the [[waypoint]] reader's checks and ends on the -6 deg final", "[deck]") {
  const std::vector<sharp::harness::Waypoint>& stored = sharp::stoland::program().stored_trajectory;
  REQUIRE(stored.size() == 5);
  std::string text = "name = \"stored\"\nduration_s = 1\n[trim]\nveq_kt = 72\nheight_ft = 2150\n";
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const sharp::harness::Waypoint& w = stored[i];
    text += fmt::format("\n[[waypoint]]\nx_ft = {}\ny_ft = {}\nh_ft = {}\nspeed_kt = {}\nvmin_kt = {}\nvmax_kt = {}\n", w.x_ft,
                        w.y_ft, w.h_ft, w.speed_kt, w.vmin_kt, w.vmax_kt);
    if (i == 0) text += "time_s = 0\n";
    else if (i + 1 < stored.size()) text += fmt::format("radius_ft = {}\n", w.radius_ft);
  }
  const auto parsed = sharp::harness::parse_scenario(text, "stored.toml");  // a fault throws at its waypoint
  CHECK(waypoint_cells(parsed).size() == 2 + 7 * stored.size());
  // The last two: the centreline, the glide-path intercept point of full-auto-tacan.toml, and the
  // height of the -6 deg path over the path between them (the turn's half arc and the straight).
  const sharp::harness::Trajectory t = sharp::harness::trajectory(stored, 0);
  REQUIRE(t.fault == sharp::harness::WaypointFault::none);
  const auto& last = stored.back();
  const auto& fix = stored[stored.size() - 2];
  CHECK(last.x_ft == -23);
  CHECK(last.y_ft == 0);
  CHECK(last.h_ft == 0);
  CHECK(fix.y_ft == 0);
  const double path = t.points.back().along_ft - t.points[stored.size() - 2].along_ft;
  CHECK(fix.h_ft == Approx(path * std::tan(6 * 3.14159265358979 / 180)).margin(1));
  // Section 4.2's rule for both decks' starts: Example 5 (ICP 3) 1000 ft behind waypoint 2 along the
  // line 2-3, Example 4 (ICP 4) behind waypoint 3 along 3-4.
  const auto behind = [&](double x, double y, int w) {
    const auto& a = stored[static_cast<std::size_t>(w - 2)];
    const auto& b = stored[static_cast<std::size_t>(w - 1)];
    const double length = std::hypot(b.x_ft - a.x_ft, b.y_ft - a.y_ft);
    return -((x - a.x_ft) * (b.x_ft - a.x_ft) + (y - a.y_ft) * (b.y_ft - a.y_ft)) / length;
  };
  CHECK(behind(-15000, -11100, 3) >= 1000);
  CHECK(behind(-13970, -22600, 4) >= 1000);
}

TEST_CASE("a deck that flies 4D without waypoints gets the stored trajectory; one with its own keeps them", "[deck]") {
  const auto cells = [](const std::string& text) {
    return waypoint_cells(sharp::deck::to_scenario(sharp::deck::parse_deck(text, "d.deck"), sharp::stoland::program()).scenario);
  };
  const double x1 = sharp::stoland::program().stored_trajectory[0].x_ft;
  for (const std::string deck : {"QUALIFY MODEIL$$; AT 10; IF %=10; SET ID(2)=-1\n", "UDAT\n3 389 3\n/\n",
                                 "UDAT\n3 144 7\n/\n"}) {
    INFO(deck);
    const auto c = cells(deck);
    CHECK(c.at("INWP") == 5);
    CHECK(c.at("IWPXI(1)") == x1);
  }
  const auto own = cells("UDAT\n3 389 2\n3 1580 2\n/\n");
  CHECK(own.at("INWP") == 2);
  CHECK(!own.contains("IWPXI(1)"));
  CHECK(cells("UDAT\n3 1309 -1\n/\n").empty());
}

TEST_CASE("a bad deck exits non-zero with file:line:column", "[deck][cli]") {
  const Scratch s("deck-errors");
  const auto bad = s.write("bad.deck", "DATA\n1 238 72.15\nICRN 20\n");
  const auto r = s.sharp(fmt::format("run '{}'", bad.string()));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("bad.deck:3:1: expected '/' to end the DATA block") != std::string::npos);
  const auto stall = s.write("stall.deck", "DATA\n1 238 30\n1 241 600\n/\nUDAT\n1 38 40\n/\nTRIM 500\nEND\n");
  const auto t = s.sharp(fmt::format("run '{}'", stall.string()));
  CHECK(t.exit_code == 1);
  CHECK(t.err.find("stall.deck:8:1: trim: VEQ 30 kt is below the stall") != std::string::npos);
  const auto short_trim = s.write("short.deck", "DATA\n1 238 72.15\n1 241 600\n/\nUDAT\n1 38 40\n/\nTRIM 1\nEND\n");
  const auto n = s.sharp(fmt::format("run '{}'", short_trim.string()));
  CHECK(n.exit_code == 1);
  CHECK(n.err.find("short.deck:8:1: cannot trim at VEQ 72.15 kt, height 600 ft, gamma 0 deg, flaps 40 deg: no "
                   "convergence in 1 iterations") != std::string::npos);
  const auto unknown = s.write("unknown.deck", "UDAT\n2 99 1\n/\n");
  const auto u = s.sharp(fmt::format("run '{}'", unknown.string()));
  CHECK(u.exit_code == 1);
  CHECK(u.err.find("unknown.deck:2:1: IB(99) is not a cell the report names") != std::string::npos);
}

TEST_CASE("a run that ends early keeps what it printed and wrote", "[deck][cli]") {
  const Scratch s("deck-partial");
  // IZ (cell 1297, -4 x feet) = 620 ft: INPUT sets the touchdown cut-off about 1 s into the descent.
  const auto d = s.write("cut.deck",
                         "DATA\n1 238 72.15\n1 233 -6.0\n1 239 -6036\n1 241 632\n/\nUDAT\n1 38 40.0\n3 1297 -620\n"
                         "2 8 1 IDYNTP\n/\nMESG DESCENT TO THE CUT-OFF\nOPRN 5.0\nPRNT 2\nPRNT 4\nDYNC\nEND\n");
  const auto r = s.sharp(fmt::format("run '{}' --out '{}'", d.string(), s.path("out").string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("MESSAGE: DESCENT TO THE CUT-OFF") != std::string::npos);
  const std::size_t ended = r.out.find("OPERATE ENDED: the avionics set the touchdown cut-off at 1.00 s");
  REQUIRE(ended != std::string::npos);
  CHECK(r.out.find("BASIC COMMONS", ended) != std::string::npos);
  CHECK(r.out.find("1819A VARIABLES (fixed, 1.00 s)", ended) != std::string::npos);
  CHECK(r.out.find("IDELCS", ended) != std::string::npos);
  CHECK(r.out.find("DYNAMIC CHECK", ended) != std::string::npos);
  const std::string csv = sharp::test::read_file(s.path("out/cut-history.csv"));
  CHECK(csv.rfind("time_s,PHI,XC,THET,YC,PSI,DELCS,HC,GAMV,ALFA,VCAS,THRTE,THS\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 21);  // the header and 20 cycles, 0.05 .. 1.00 s
}

// [output] history_cells (docs/scenarios.md): the time history carries the named STL cells in physical
// units after the dynamic print's columns; a name the block does not have is refused at its line.
TEST_CASE("the time history adds the scenario's history cells", "[deck][cli]") {
  const Scratch s("deck-history-cells");
  const std::string head =
      "name = \"watch\"\nduration_s = 0.5\n[trim]\nveq_kt = 72.15\nheight_ft = 2000\nflaps_deg = 40\n"
      "[output]\ntime_history_s = 0.0\n";
  const auto good = s.write("watch.toml", head + "history_cells = [\"ICAS\", \"IZCG\", \"ID(7)\"]\n");
  const auto r = s.sharp(fmt::format("run '{}' --out '{}'", good.string(), s.path("out").string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string csv = sharp::test::read_file(s.path("out/watch-history.csv"));
  REQUIRE(csv.rfind("time_s,PHI,XC,THET,YC,PSI,DELCS,HC,GAMV,ALFA,VCAS,THRTE,THS,ICAS,IZCG,ID(7)\n", 0) == 0);
  // The first row's cells: the trimmed 72.15 kt and 2000 ft (IZCG at 4 per ft) in their units.
  std::istringstream rows(csv);
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  std::vector<std::string> fields;
  std::stringstream split(first);
  for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
  REQUIRE(fields.size() == 16);
  CHECK(std::abs(std::stod(fields[13]) - 72.15) < 0.5);
  CHECK(std::abs(std::stod(fields[14]) - 2000) < 2);
  const auto bad = s.write("bad.toml", head + "history_cells = [\"ICAS\", \"INOPE\"]\n");
  const auto b = s.sharp(fmt::format("run '{}' --out '{}'", bad.string(), s.path("out2").string()));
  CHECK(b.exit_code == 1);
  CHECK(b.err.find("bad.toml:9:17: history_cells: the program's STL common block has no cell INOPE") !=
        std::string::npos);
  const auto mistyped = s.write("mistyped.toml", head + "history_cells = \"ICAS\"\n");
  const auto m = s.sharp(fmt::format("run '{}'", mistyped.string()));
  CHECK(m.exit_code == 1);
  CHECK(m.err.find("mistyped.toml:9:17: 'history_cells' is a list of STL cell names") != std::string::npos);
}
