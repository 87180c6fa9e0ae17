// The deck parser and the conversion's errors: each with file:line:column and what was expected.
#include <catch2/catch.hpp>

#include <string>

#include "aircraft/environment/airfield.hpp"
#include "avionics-fixed/program.hpp"
#include "deck/convert.hpp"
#include "deck/deck.hpp"
#include "support/error.hpp"

namespace {

using namespace sharp;

std::string parse_fault(const std::string& text) {
  try {
    (void)deck::parse_deck(text, "d.deck");
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

std::string convert_fault(const std::string& text) {
  try {
    (void)deck::to_scenario(deck::parse_deck(text, "d.deck"), stoland::program());
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a deck parses into typed items with their positions", "[deck]") {
  const deck::Deck d = deck::parse_deck(
      "LOGON X\nMMSG\nPLEASE MOUNT\nQUALIFY MODEIL$$; AT 10; IF %=30; SET ID(2)=-1, ID(15) = -1\nRUN DRIVER\n"
      "DATA\n1 238 72.15 VEQIC IN KNOTS\n2 10 1 IWEEL\n/\nUDAT\n3 1307 0\n/\nICRN 200\nTRIM\nOPRN 5.0\nPRNT 3\nEND\nLOGOFF\n",
      "d.deck");
  REQUIRE(d.items.size() == 12);
  const auto& q = std::get<deck::Qualify>(d.items[2]);
  CHECK(q.routine == "MODEIL");
  CHECK(q.label == "10");
  CHECK(q.count == 30);
  REQUIRE(q.set.size() == 2);
  CHECK(q.set[1].cell == "ID(15)");
  CHECK(q.set[1].value == -1);
  const auto& data = std::get<deck::DataBlock>(d.items[4]);
  REQUIRE(data.cards.size() == 2);
  CHECK(data.cards[0].common == deck::Common::A);
  CHECK(data.cards[0].index == 238);
  CHECK(data.cards[0].value == 72.15);
  CHECK(data.cards[0].comment == "VEQIC IN KNOTS");
  CHECK(data.cards[0].pos.line == 7);
  CHECK(std::get<deck::DataBlock>(d.items[5]).cards[0].common == deck::Common::IST);
  const auto& trim = std::get<deck::Command>(d.items[7]);
  CHECK(trim.kind == deck::CommandKind::trim);
  CHECK_FALSE(trim.has_argument);
  CHECK(std::get<deck::Command>(d.items[8]).argument == 5.0);
  CHECK(std::get<deck::JobCard>(d.items[1]).text == "PLEASE MOUNT");
}

TEST_CASE("deck syntax errors name the place and what was expected", "[deck]") {
  CHECK(has(parse_fault("DATA\n1 238 72.15\nICRN 200\n"), "d.deck:3:1: expected '/' to end the DATA block begun at line 1"));
  CHECK(has(parse_fault("UDAT\n1 35 21.0\n"), "d.deck:1:1: expected '/' to end the UDAT block"));
  CHECK(has(parse_fault("DATA\n1 238 7.2.1\n/\n"), "d.deck:2:7: '7.2.1' is not a number"));
  CHECK(has(parse_fault("DATA\n3 238 1\n/\n"), "d.deck:2:1: a DATA type is 1 (A) or 2 (IA)"));
  CHECK(has(parse_fault("FROB 3\n"), "d.deck:1:1: unknown command 'FROB'"));
  CHECK(has(parse_fault("1 238 72.15\n"), "d.deck:1:1: a data card outside a DATA or UDAT block"));
  CHECK(has(parse_fault("ICRN 3\n/\n"), "d.deck:2:1: '/' with no DATA or UDAT block open"));
  CHECK(has(parse_fault("ICRN\n"), "expected the number of I.C. cycles after ICRN"));
  CHECK(has(parse_fault("OPRN -1\n"), "d.deck:1:6: '-1' is not an operate time"));
  CHECK(has(parse_fault("PRNT 7\n"), "d.deck:1:6: PRNT 7 is not a print-out"));
  CHECK(has(parse_fault("END\nICRN 3\n"), "d.deck:2:1: a card after END"));
  CHECK(has(parse_fault("ICRN 3\nRUN DRIVER\n"), "d.deck:1:1: the DRIVER command ICRN comes before RUN DRIVER"));
  CHECK(has(parse_fault("RUN DRIVER\nQUALIFY MODEIL$$; AT 10; IF %=3; SET ID(2)=-1\n"),
            "d.deck:2:1: QUALIFY is a TSS card: it comes before RUN DRIVER"));
  CHECK(has(parse_fault("QUALIFY MODEIL$$; AT 10; IF %=x; SET ID(2)=-1\n"), "d.deck:1:26: 'X' is not an execution count"));
  CHECK(has(parse_fault("QUALIFY MODEIL$$; AT 10\n"), "expected IF %=N"));
}

TEST_CASE("deck conversion errors name the cell, the routine or the card", "[deck]") {
  CHECK(has(convert_fault("DATA\n1 999 1\n/\n"), "d.deck:2:1: A(999) is not a cell the report names"));
  CHECK(has(convert_fault("UDAT\n1 10 800\n/\n"), "d.deck:2:1: BT(10) THP (port engine thrust (lb)) is computed by the model"));
  CHECK(has(convert_fault("UDAT\n3 390 4\n/\n"), "d.deck:2:1: IST(390) is not a cell of the STL common block"));
  CHECK(has(convert_fault("QUALIFY NOSUCH$$; AT 1; IF %=2; SET ID(2)=-1\n"),
            "d.deck:1:9: QUALIFY names NOSUCH, which is not a routine of the program (known: "));
  CHECK(has(convert_fault("QUALIFY MODEIL$$; AT 1; IF %=2; SET IFOO=-1\n"), "d.deck:1:37: the STL common block has no cell IFOO"));
  CHECK(has(convert_fault("OPRN 5\nICRN 3\n"), "d.deck:2:1: ICRN after OPRN"));
  CHECK(has(convert_fault("OPRN 5\nDATA\n1 238 72\n/\n"), "d.deck:3:1: A(238) VEQIC is part of the initial condition"));
  CHECK(has(convert_fault("DATA\n2 10 1.5\n/\n"), "IA(10) IWEEL is an integer cell"));
  // Every fault at once, each at its place.
  const std::string all = convert_fault("DATA\n1 999 1\n1 180 945\n/\n");
  CHECK(has(all, "d.deck:2:1: A(999)"));
  CHECK(has(all, "\nd.deck:3:1: A(180) AREA"));
}

TEST_CASE("the conversion maps the cells to the trim, the STL block and the outputs", "[deck]") {
  const deck::Conversion c = deck::to_scenario(
      deck::parse_deck("DATA\n1 238 72.15\n1 241 632\n2 10 0\n/\nUDAT\n1 38 40.0\n3 1309 -1\n1 44 -12\n/\nICRN 20\n"
                       "TRIM 50\nUDAT\n2 7 1\n2 8 1\n/\nOPRN 2.5\nUDAT\n3 1307 -1\n2 9 1\n/\nOPRN 3\nPRNT 4\nEND\n",
                       "d.deck"),
      stoland::program());
  const harness::Scenario& s = c.scenario;
  CHECK(s.trim.veq_kt == 72.15);
  CHECK(s.trim.height_ft == 632);
  CHECK(s.trim.flaps_deg == 40);
  CHECK(s.trim.gear_down == false);
  CHECK(s.trim.limits.theta_min_deg == -12);
  CHECK(s.trim.max_iterations == 50);
  CHECK(s.trim_pos.line == 12);
  CHECK(s.ic_frames == 20);
  CHECK(s.duration_s == 3);
  REQUIRE(s.cells.size() == 1);
  CHECK(s.cells[0].cell == "ID(9)");
  REQUIRE(s.events.size() == 1);
  CHECK(s.events[0].time_s == 2.5);
  CHECK(s.events[0].set[0].cell == "ID(7)");
  CHECK(s.outputs.dynamic_print_s == 0.0);
  CHECK(s.outputs.time_history_s == 0.0);
  CHECK(s.outputs.time_history_end_s == 2.5);
  REQUIRE(s.outputs.prints.size() == 2);
  CHECK(s.outputs.prints[1].kind == harness::PrintKind::avionics);
  CHECK(s.outputs.prints[1].time_s == 3);
}

// Appendix B-2's navaid noise parameters (BT 51-62), the wind's direction (BT 48, 50), the runway's
// height HRWYIC A(170) and the horizontal path angle GAMHIC A(234) of Tables 4.5/4.6.
TEST_CASE("the navaid noise parameters, the wind's direction and the field's height map to the scenario", "[deck]") {
  const auto convert = [](const std::string& cards) {
    return deck::to_scenario(deck::parse_deck("DATA\n1 238 72.15\n1 241 600\n" + cards + "/\n", "d.deck"),
                             stoland::program())
        .scenario;
  };
  const harness::Scenario s = convert("1 170 100\n1 234 -2.7\n");
  CHECK(s.environment.runway_elevation_ft == 100);
  CHECK(s.trim.gamma_h_deg == -2.7);
  const harness::Scenario n = deck::to_scenario(deck::parse_deck("UDAT\n1 51 12\n1 54 0.1\n1 62 0.5\n1 61 80\n1 48 "
                                                                 "1.5707963267948966\n/\n",
                                                                 "d.deck"),
                                                stoland::program())
                                  .scenario;
  const auto& terms = n.environment.errors.terms;
  CHECK(terms.at("mls.dme.bias_ft") == 12);
  CHECK(terms.at("mls.azimuth.bias_deg") == 0.1);
  CHECK(terms.at("tacan.sigc_deg") == 0.5);
  CHECK(terms.at("tacan.dmeb_ft") == 80);
  CHECK(n.environment.wind_from_deg == Approx(270));  // blowing to the east: from the west
  const harness::Scenario a = deck::to_scenario(deck::parse_deck("UDAT\n1 50 0.5235987755982988\n/\n", "d.deck"),
                                                stoland::program())
                                  .scenario;
  CHECK(a.environment.wind_from_deg ==
        Approx(30 + aircraft::environment::stoland_airfield().runway_heading_mag_rad * 180 / 3.141592653589793));
  CHECK(has(convert_fault("UDAT\n1 62 -0.5\n/\n"),
            "d.deck:2:1: BT(62) SIGC = -0.5: TACAN noise parameter: sigma of the bearing noise (deg) is at least 0 deg"));
  CHECK(has(convert_fault("UDAT\n1 48 1\n1 50 1\n/\n"),
            "d.deck:3:1: BT(50) AMWP gives the wind's direction again (the first at line 2)"));
  CHECK(has(convert_fault("DATA\n1 170 20000\n/\n"),
            "d.deck:2:1: A(170) HRWYIC = 20000: the runway is -1400 to 15000 ft above sea level"));
}

// Appendix A's ZNG A(189), ZRG A(192) and ZLG A(195): the wheels' heights below the CG, the scenario's
// [aircraft] (docs/aircraft-model.md, "The ground attitude").
TEST_CASE("the wheels' heights ZNG, ZRG and ZLG map to the scenario's [aircraft]", "[deck]") {
  const harness::Scenario s =
      deck::to_scenario(deck::parse_deck("DATA\n1 238 72.15\n1 241 600\n1 189 6.5\n1 192 8.2\n1 195 8.2\n/\n", "d.deck"),
                        stoland::program())
          .scenario;
  CHECK(s.aircraft.nose_wheel_z_ft == 6.5);
  CHECK(s.aircraft.main_wheel_z_ft == 8.2);
  CHECK(has(convert_fault("DATA\n1 192 8\n1 195 7\n/\n"),
            "d.deck:3:1: A(195) ZLG = 7: the main wheels share one height here, and the other main's is 8"));
  CHECK(has(convert_fault("DATA\n1 189 -8\n/\n"),
            "d.deck:2:1: A(189) ZNG = -8: the wheel's height below the CG is above 0 and at most 30 ft"));
}

TEST_CASE("a converted scenario reads back to the same scenario", "[deck]") {
  const harness::Scenario s =
      deck::to_scenario(deck::load_deck(std::string(SHARP_SOURCE_DIR) + "/examples/decks/example2-fpa-hold.deck"),
                        stoland::program())
          .scenario;
  const std::string toml = harness::write_scenario(s);
  const harness::Scenario back = harness::parse_scenario(toml, "back.toml");
  CHECK(harness::write_scenario(back) == toml);
  CHECK(back.trim.veq_kt == s.trim.veq_kt);
  CHECK(back.ic_frames == s.ic_frames);
  CHECK(back.outputs.prints.size() == s.outputs.prints.size());
}
