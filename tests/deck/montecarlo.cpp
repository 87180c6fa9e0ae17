// The Monte Carlo deck (LOOP, STAT, DISP and the IMDSWT mode schedule: docs/decks.md): Example 8
// and its converted scenario give the same statistics, bit for bit, in the library and through the
// CLI (resumed and merged too); the mode schedule engages its mode at its iteration; every fault of
// the option's cards is an error at its file:line:column.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <string>

#include "avionics-fixed/program.hpp"
#include "deck/campaign.hpp"
#include "deck/deck.hpp"
#include "harness/cells.hpp"
#include "harness/run.hpp"
#include "tests/support/sharp_process.hpp"

namespace {

namespace mc = sharp::montecarlo;
using sharp::test::Scratch;
using sharp::test::source_path;

const std::string kExample = "examples/decks/example8-montecarlo.deck";

sharp::deck::Conversion convert(const std::string& text, const std::string& file) {
  return sharp::deck::to_scenario(sharp::deck::parse_deck(text, file), sharp::stoland::program());
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void require_identical(const mc::Statistics& a, const mc::Statistics& b) {
  REQUIRE(a.runs() == b.runs());
  REQUIRE(a.cells().size() == b.cells().size());
  for (std::size_t i = 0; i < a.cells().size(); ++i) {
    const mc::Cell& x = a.cells()[i];
    const mc::Cell& y = b.cells()[i];
    INFO(x.config << " " << x.quantity << " at " << x.point.value_or(-1));
    CHECK(x.quantity == y.quantity);
    const auto ex = x.exact().state(), ey = y.exact().state();
    CHECK(ex.n == ey.n);
    CHECK(same_bits(ex.mean, ey.mean));
    CHECK(same_bits(ex.m2, ey.m2));
    CHECK(same_bits(ex.min, ey.min));
    CHECK(same_bits(ex.max, ey.max));
    CHECK(x.report.count() == y.report.count());
    CHECK(same_bits(x.report.mean(), y.report.mean()));
    CHECK(same_bits(x.report.variance(), y.report.variance()));
  }
}

mc::Statistics fly_runs(mc::Campaign c, std::uint64_t runs) {
  c.spec.runs = runs;
  mc::CampaignOptions o;
  o.threads = 2;
  return mc::run_campaign(c, o).statistics;
}

const mc::Cell& cell(const mc::Statistics& s, const std::string& quantity, double point) {
  const auto it = std::find_if(s.cells().begin(), s.cells().end(), [&](const mc::Cell& c) {
    return !c.difference && c.quantity == quantity && c.point && *c.point == point;
  });
  REQUIRE(it != s.cells().end());
  return *it;
}

// The faults of a deck: the SourceError that parsing, converting or making its campaign throws.
sharp::SourceError fault(const std::string& text) {
  try {
    (void)sharp::deck::to_campaign(convert(text, "bad.deck"), sharp::stoland::program());
  } catch (const sharp::SourceError& e) {
    return e;
  }
  FAIL("no error for the deck:\n" << text);
  return {{}, ""};
}

// A short Monte Carlo deck with `cards` after its UDAT block (at line kCardsLine).
constexpr int kCardsLine = 11;
std::string short_deck(const std::string& cards) {
  return "DATA\n"
         "1 238 72.15 VEQIC\n"
         "1 233 -6.0 GAMVIC\n"
         "1 239 -6036 XIC\n"
         "1 241 632 HIC\n"
         "/\n"
         "UDAT\n"
         "1 38 40.0 DFIC\n"
         "3 1309 -1 FPA HOLD\n"
         "/\n" +
         cards +
         "ICRN 20\n"
         "TRIM\n"
         "OPRN 2.0\n"
         "END\n";
}

}  // namespace

TEST_CASE("the Monte Carlo deck and its converted scenario give the same statistics, bit for bit", "[deck][montecarlo]") {
  const std::string text = sharp::test::read_file(source_path(kExample));
  const sharp::deck::Conversion conversion = convert(text, kExample);
  REQUIRE(conversion.montecarlo);
  const mc::Campaign deck = sharp::deck::to_campaign(conversion, sharp::stoland::program());
  CHECK(deck.spec.runs == 30);
  CHECK(deck.spec.points == std::vector<double>{5.0, 10.0, 15.0, 19.95});
  REQUIRE(deck.spec.dispersions.size() == 5);
  CHECK(deck.spec.dispersions[3].target == "environment.wind_kt");  // VOS in ft/s, the target in kt
  CHECK(deck.spec.dispersions[4].values == std::vector<std::string>{"none", "light"});
  const std::string converted = sharp::deck::converted_text(conversion).text;
  CHECK(converted.find("[montecarlo]\nruns = 30\npoints_s = [5.0, 10.0, 15.0, 19.95]") != std::string::npos);
  const mc::Campaign scenario = mc::parse_campaign(converted, "example8.toml", sharp::stoland::program());

  const mc::Statistics a = fly_runs(deck, 6), b = fly_runs(scenario, 6);
  require_identical(a, b);
  // The dispersions act: the altitude error spreads, with STAT's estimator and the exact one.
  const mc::Cell& h = cell(a, "altitude", 5.0);
  CHECK(h.exact().state().n == 6);
  CHECK(h.report.variance() > 1.0);
  CHECK(h.exact().variance() > h.report.variance());
}

TEST_CASE("the deck's IMDSWT schedule engages altitude hold at the tenth iteration", "[deck][montecarlo]") {
  const std::string text = sharp::test::read_file(source_path(kExample));
  sharp::harness::Scenario s = convert(text, kExample).scenario;
  s.duration_s = 1.0;
  const sharp::harness::RunResult r = sharp::harness::run(sharp::stoland::program(), s);
  const auto& block = *sharp::stoland::program().block;
  const int mode = *sharp::harness::find_cell(block, "IPMODE");
  const int count = *sharp::harness::find_cell(block, "ICOUNT");
  const auto column = [&](int c) {
    const auto it = std::find(r.cells.begin(), r.cells.end(), c);
    REQUIRE(it != r.cells.end());
    return static_cast<std::size_t>(it - r.cells.begin());
  };
  const sharp::harness::ConfigRun& run = r.configs.front();
  const std::size_t n = r.cells.size();
  // FPA hold (mode 8) until INPUT counts iteration 10 and presses ID(7), which MODEIL takes at once.
  std::size_t engaged = run.frames;
  bool fpa_hold = false;
  for (std::size_t k = 0; k < run.frames && engaged == run.frames; ++k) {
    if (run.at(k, column(mode), n) == 6) engaged = k;
    fpa_hold = fpa_hold || run.at(k, column(mode), n) == 8;
  }
  REQUIRE(engaged < run.frames);
  CHECK(fpa_hold);
  UNSCOPED_INFO("altitude hold engaged in frame " << engaged);
  CHECK(run.at(engaged, column(count), n) == 10);
}

TEST_CASE("sharp montecarlo flies the deck and its `sharp convert` file to the same CSV", "[deck][montecarlo][cli]") {
  const Scratch s("deck-montecarlo");
  const std::string deck = fmt::format("'{}'", source_path(kExample).string());
  const auto a = s.sharp(fmt::format("montecarlo {} --runs 3 --threads 2 --quiet --csv '{}'", deck, s.path("deck.csv").string()));
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  CHECK(a.err.find("LOOP 30: `sharp run` flies the nominal flight once") != std::string::npos);
  REQUIRE(s.sharp(fmt::format("convert {} -o '{}'", deck, s.path("converted.toml").string())).exit_code == 0);
  const auto b = s.sharp(fmt::format("montecarlo '{}' --runs 3 --threads 1 --quiet --csv '{}'", s.path("converted.toml").string(),
                                     s.path("converted.csv").string()));
  INFO(b.err);
  REQUIRE(b.exit_code == 0);
  const std::string csv = sharp::test::read_file(s.path("deck.csv"));
  CHECK(csv.size() > 100);
  CHECK(csv == sharp::test::read_file(s.path("converted.csv")));
  // A deck's campaign database keeps the converted text: an interrupted deck campaign resumes, and
  // `sharp merge` reads it back, to the same statistics.
  const std::string db = s.path("deck.db").string();
  REQUIRE(s.sharp(fmt::format("montecarlo {} --runs 3 --db '{}' --max-runs 1 --quiet", deck, db)).exit_code == 0);
  REQUIRE(s.sharp(fmt::format("montecarlo {} --runs 3 --db '{}' --resume --quiet --csv '{}'", deck, db,
                              s.path("resumed.csv").string())).exit_code == 0);
  CHECK(sharp::test::read_file(s.path("resumed.csv")) == csv);
  REQUIRE(s.sharp(fmt::format("merge '{}' --csv '{}'", db, s.path("merged.csv").string())).exit_code == 0);
  CHECK(sharp::test::read_file(s.path("merged.csv")) == csv);
  // `sharp run` flies the nominal flight once, with the deck's print-outs.
  const auto r = s.sharp(fmt::format("run {}", deck));
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("TRIM IS SUCCESSFUL AFTER") != std::string::npos);
}

TEST_CASE("the Monte Carlo cards' faults are errors at their file:line:column", "[deck][montecarlo]") {
  struct Case {
    std::string cards;
    int line, column;
    std::string message;
  };
  const Case cases[] = {
      {"LOOP 2.5\n", kCardsLine, 6, "'2.5' is not a loop count"},
      {"LOOP thirty\n", kCardsLine, 6, "'thirty' is not a loop count"},
      {"LOOP\n", kCardsLine, 5, "expected the number of runs after LOOP"},
      {"LOOP 3\nLOOP 4\n", kCardsLine + 1, 1, "a second LOOP card (the first is at line 11)"},
      {"UDAT\n3 1326 31 IMDSWT(2,1)\n/\nLOOP 3\n", kCardsLine + 1, 1,
       "IMDSWT(2,1) = 31: the present limit on iteration number is 30"},
      {"UDAT\n3 1333 16\n/\nLOOP 3\n", kCardsLine + 1, 1, "IMDSWT(1,5) = 16 is not a mode number"},
      {"LOOP 3\nDISP\nA(999) NORMAL 1.0\n/\n", kCardsLine + 2, 1, "A(999) is not a cell the report names"},
      {"LOOP 3\nDISP\nA(180) NORMAL 1.0\n/\n", kCardsLine + 2, 1, "A(180) AREA cannot vary from run to run"},
      {"LOOP 3\nDISP\nIST(9999) NORMAL 1.0\n/\n", kCardsLine + 2, 1, "IST(9999) is not a cell of the STL common block"},
      {"LOOP 3\nDISP\nHIC NORMAL 1.0\n/\n", kCardsLine + 2, 1, "'HIC' is not a cell"},
      {"LOOP 3\nDISP\nA(241) TRIANGLE 1.0\n/\n", kCardsLine + 2, 8, "'TRIANGLE' is not a distribution"},
      {"LOOP 3\nDISP\nA(241) NORMAL 10.0 5.0 FT\n/\n", kCardsLine + 2, 24, "expected NORMAL sigma [min max]"},
      {"LOOP 3\nDISP\nA(241) UNIFORM 1.0\n/\n", kCardsLine + 2, 19, "expected UNIFORM min max"},
      {"LOOP 3\nDISP\nA(241) CHOICE 0 1\n/\n", kCardsLine + 2, 1, "varies by NORMAL or UNIFORM"},
      {"LOOP 3\nDISP\nA(241) NORMAL 1.0\nA(241) NORMAL 2.0\n/\n", kCardsLine + 3, 1, "A(241) varies twice"},
      {"LOOP 3\nDISP\nA(241) NORMAL 1.0\n", kCardsLine + 3, 1, "expected '/' to end the DISP block begun at line 12"},
      {"LOOP 3\nDISP\nBT(49) NORMAL 1.0 -1.0 1.0\n/\n", kCardsLine + 2, 1, "IWIND IB(13) is not 2"},
      {"STAT 1.0\n", kCardsLine, 1, "STAT without LOOP"},
      {"DISP\nA(241) NORMAL 1.0 -3.0 3.0\n/\n", kCardsLine, 1, "DISP without LOOP"},
      {"LOOP 3\nSTAT 1.0 x\n", kCardsLine + 1, 10, "'x' is not a point"},
      // Found by the campaign in the converted [montecarlo] table, reported at the card.
      {"LOOP 3\nSTAT 1.0 2.5\n", kCardsLine + 1, 1, "a point is a time in [0, 2) s"},
      {"LOOP 3\nDISP\nA(241) NORMAL 10.0\n/\n", kCardsLine + 2, 1, "impossible bounds: trim.height_ft"},
      {"LOOP 3\nDISP\nA(240) UNIFORM -1E308 1E308\n/\n", kCardsLine + 2, 1, "is wider than the largest double"},
  };
  for (const Case& c : cases) {
    INFO(c.cards);
    const sharp::SourceError e = fault(short_deck(c.cards));
    CHECK(e.pos().file == "bad.deck");
    CHECK(e.pos().line == c.line);
    CHECK(e.pos().column == c.column);
    CHECK_THAT(e.message(), Catch::Matchers::Contains(c.message));
  }
}
