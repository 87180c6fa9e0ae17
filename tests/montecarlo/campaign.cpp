// Campaigns: the same statistics, bit for bit, serial, threaded, sharded and merged, and after an
// interruption and a resume; a replayed run is the campaign's run; the draws; the memory of the
// statistics does not depend on the number of runs.
#include <cstring>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "montecarlo/database.hpp"
#include "montecarlo/results.hpp"
#include "tests/support/sharp_process.hpp"

namespace mc = sharp::montecarlo;

namespace {

// Two seconds of the attitude holds in two forms, with every kind of dispersion.
constexpr const char* kScenario = R"(
name = "short"
duration_s = 2.0
ic_frames = 4
seed = 7

[trim]
veq_kt = 69.8
height_ft = 2160
gamma_deg = 0
flaps_deg = 40

[environment]
wind_kt = 5

[stl]
IDS07 = -1
IDS06 = -1

[configs]
float = "float"
fixed = "fixed"

[montecarlo]
runs = 37
seed = 11
points_s = [0.0, 0.5, 1.95]
variables = ["along_track", "cross_track", "altitude", "airspeed", "airspeed_rate", "theta"]

[[montecarlo.dispersion]]
target = "trim.height_ft"
sigma = 20.0
min = -40.0
max = 40.0

[[montecarlo.dispersion]]
target = "trim.veq_kt"
distribution = "uniform"
min = -3.0
max = 3.0

[[montecarlo.dispersion]]
target = "environment.wind_kt"
distribution = "uniform"
min = -5.0
max = 5.0

[[montecarlo.dispersion]]
target = "environment.turbulence"
distribution = "choice"
values = ["none", "light", "moderate"]
)";

mc::Campaign campaign(std::uint64_t runs = 37) {
  mc::Campaign c = mc::parse_campaign(kScenario, "short.toml", sharp::stoland::program());
  c.spec.runs = runs;
  return c;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every cell, both estimators, bit for bit.
void require_identical(const mc::Statistics& a, const mc::Statistics& b) {
  REQUIRE(a.runs() == b.runs());
  REQUIRE(a.cells().size() == b.cells().size());
  for (std::size_t i = 0; i < a.cells().size(); ++i) {
    const mc::Cell& x = a.cells()[i];
    const mc::Cell& y = b.cells()[i];
    INFO(x.config << " " << x.quantity << " at " << x.point.value_or(-1));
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

// The campaign on two threads into `db`, stopping after `stop_after` runs if that is not 0.
mc::Outcome into(mc::Database& db, const mc::Campaign& c, std::uint64_t stop_after = 0) {
  mc::CampaignOptions o;
  o.threads = 2;
  o.db = &db;
  o.stop_after = stop_after;
  return mc::run_campaign(c, o);
}

mc::Statistics serial(const mc::Campaign& c) {
  mc::CampaignOptions o;
  o.threads = 1;
  return mc::run_campaign(c, o).statistics;
}

}  // namespace

TEST_CASE("a campaign is the same bits serial, threaded, and sharded then merged", "[montecarlo][campaign]") {
  const mc::Campaign c = campaign();
  const mc::Statistics one = serial(c);
  CHECK(one.runs() == 37);
  // The dispersions reach the runs: altitude errors spread, the float-fixed differences are small.
  const auto& cells = one.cells();
  const auto altitude = std::find_if(cells.begin(), cells.end(), [](const mc::Cell& x) {
    return x.config == "fixed" && x.quantity == "altitude" && x.point == 0.0;
  });
  REQUIRE(altitude != cells.end());
  CHECK(altitude->exact().count() == 37);
  CHECK(std::sqrt(altitude->exact().variance()) > 10);
  CHECK(std::sqrt(altitude->exact().variance()) < 30);

  SECTION("threads") {
    for (unsigned threads : {2u, 3u}) {
      mc::CampaignOptions o;
      o.threads = threads;
      require_identical(one, mc::run_campaign(c, o).statistics);
    }
  }
  SECTION("shards merged") {
    const sharp::test::Scratch dir("montecarlo-shards");
    std::vector<std::filesystem::path> files;
    for (std::uint64_t i = 0; i < 3; ++i) {
      files.push_back(dir.path("shard" + std::to_string(i) + ".db"));
      mc::Database db(files.back(), c, mc::fly_nominal(c));
      mc::CampaignOptions o;
      o.threads = 2;
      o.shard = {i, 3};
      o.db = &db;
      const mc::Outcome out = mc::run_campaign(c, o);
      CHECK(out.complete);
      CHECK(out.flown == o.shard.last(37) - o.shard.first(37));
    }
    std::reverse(files.begin(), files.end());  // the order of the files does not matter
    require_identical(one, mc::merge(files, sharp::stoland::program()).statistics);
    files.pop_back();
    CHECK_THROWS_WITH(mc::merge(files, sharp::stoland::program()), Catch::Contains("no shard holds run 0"));
  }
}

TEST_CASE("a campaign stopped after some runs and resumed gives the uninterrupted result", "[montecarlo][campaign]") {
  const mc::Campaign c = campaign(20);
  const mc::Statistics whole = serial(c);
  const sharp::test::Scratch dir("montecarlo-resume");
  const auto file = dir.path("resume.db");
  {
    mc::Database db(file, c, mc::fly_nominal(c));
    const mc::Outcome out = into(db, c, 7);
    CHECK_FALSE(out.complete);
    CHECK(out.flown == 7);
    CHECK(db.count() == 7);
  }
  mc::Database db(file, c, mc::fly_nominal(c));
  const mc::Outcome out = into(db, c);
  CHECK(out.complete);
  CHECK(out.flown == 13);
  CHECK(db.count() == 20);
  require_identical(whole, out.statistics);

  // The database refuses another campaign.
  mc::Campaign other = c;
  other.spec.seed = 12;
  CHECK_THROWS_WITH(mc::Database(file, other, mc::fly_nominal(other)), Catch::Contains("seed 11 against 12"));
}

TEST_CASE("a replayed run is the campaign's run, bit for bit", "[montecarlo][campaign]") {
  const mc::Campaign c = campaign(6);
  const sharp::test::Scratch dir("montecarlo-replay");
  const auto file = dir.path("replay.db");
  mc::Database db(file, c, mc::fly_nominal(c));
  into(db, c);
  for (std::uint64_t run : {0u, 5u, 3u}) {
    const mc::RunRecord alone = mc::fly(c, run);
    const auto stored = db.run(run);
    REQUIRE(stored);
    CHECK(alone.seed == stored->seed);
    REQUIRE(alone.values.size() == stored->values.size());
    CHECK(std::memcmp(alone.values.data(), stored->values.data(), alone.values.size() * sizeof(double)) == 0);
    CHECK(std::memcmp(alone.drawn.data(), stored->drawn.data(), alone.drawn.size() * sizeof(double)) == 0);
  }
  // Different runs are different.
  CHECK(mc::fly(c, 1).drawn != mc::fly(c, 2).drawn);
}

TEST_CASE("the statistics' size depends on the layout, not on the number of runs", "[montecarlo][campaign]") {
  const mc::Statistics few = serial(campaign(3));
  const mc::Statistics more = serial(campaign(40));
  CHECK(few.runs() == 3);
  CHECK(more.runs() == 40);
  CHECK(few.cells().size() == more.cells().size());
  // 2 configurations x 6 variables x 3 points, 10 per-run scalars each, 1 difference set of the
  // samples and the touchdown's seven.
  CHECK(few.cells().size() == 2 * (6 * 3 + 10) + 6 * 3 + 7);
  CHECK(few.axis() == mc::PointAxis::time);
}

TEST_CASE("draws depend on the seed, the run and the target alone, within their bounds", "[montecarlo][dispersion]") {
  mc::Campaign c = campaign();
  mc::Spec fewer = c.spec;
  fewer.dispersions.erase(fewer.dispersions.begin() + 1);  // without trim.veq_kt
  mc::Streaming height, speed;
  for (std::uint64_t run = 0; run < 2000; ++run) {
    const auto seed = sharp::random::derive(sharp::random::Seed{c.spec.seed}, run);
    const auto all = mc::draw(c.spec, seed);
    const auto some = mc::draw(fewer, seed);
    REQUIRE(all.size() == 4);
    CHECK(same_bits(all[0], some[0]));
    CHECK(same_bits(all[2], some[1]));
    CHECK(all[0] >= -40.0);
    CHECK(all[0] <= 40.0);
    CHECK(all[1] >= -3.0);
    CHECK(all[1] < 3.0);
    CHECK((all[3] == 0 || all[3] == 1 || all[3] == 2));
    height.add(all[0]);
    speed.add(all[1]);
  }
  // normal(0, 20) truncated at 2 sigma has sigma 0.88 x 20; uniform(-3, 3) has sigma sqrt(3).
  CHECK(std::abs(height.mean()) < 1.5);
  CHECK(std::sqrt(height.variance()) == Approx(0.8796 * 20).epsilon(0.05));
  CHECK(std::sqrt(speed.variance()) == Approx(std::sqrt(3.0)).epsilon(0.05));
}

TEST_CASE("statistics at positions along x: the arrival time, and values where the aircraft crosses", "[montecarlo][campaign]") {
  std::string text = kScenario;
  text.replace(text.find("points_s = [0.0, 0.5, 1.95]"), 27, "points_x_ft = [50.0, 150.0, 1e6]");
  text.replace(text.find("\"theta\"]"), 8, "\"time\"]");
  mc::Campaign c = mc::parse_campaign(text, "x.toml", sharp::stoland::program());
  c.spec.runs = 12;
  REQUIRE(c.spec.axis == mc::PointAxis::x);
  const mc::Statistics s = serial(c);
  const auto cell = [&](const std::string& quantity, double x) {
    const auto it = std::find_if(s.cells().begin(), s.cells().end(), [&](const mc::Cell& k) {
      return k.config == "fixed" && k.quantity == quantity && k.point == x;
    });
    REQUIRE(it != s.cells().end());
    return it->exact();
  };
  // Interpolated at the crossing, x is the station itself: no along-track error there.
  CHECK(cell("along_track", 50.0).count() == 12);
  CHECK(std::abs(cell("along_track", 50.0).mean()) < 1e-9);
  CHECK(std::abs(cell("along_track", 150.0).max()) < 1e-9);
  // The dispersed speed (+-3 kt of 70) moves the arrival at 150 ft by some hundredths of a second.
  CHECK(std::sqrt(cell("time", 150.0).variance()) > 0.005);
  CHECK(std::sqrt(cell("time", 150.0).variance()) < 0.2);
  // A station the two seconds never reach has no samples.
  CHECK(cell("altitude", 1e6).count() == 0);
  CHECK_THAT(mc::statistics_table(s), Catch::Contains("150 ft"));
}


TEST_CASE("a concept comparison: configurations that differ in their own cells fly identical conditions",
          "[montecarlo][campaign]") {
  // base and same differ only in a cell set to the value the scenario already gives it; soft halves
  // the pitch attitude gain (IKTHT: BLOCK DATA 3 deg of elevator per deg).
  std::string text = kScenario;
  const std::string configs = "[configs]\nfloat = \"float\"\nfixed = \"fixed\"\n";
  text.replace(text.find(configs), configs.size(),
               "[configs]\nbase = \"fixed\"\nsame = { default = \"fixed\", stl = { IDS07 = -1 } }\n"
               "soft = { default = \"fixed\", stl = { IKTHT = 1.5 } }\n");
  mc::Campaign c = mc::parse_campaign(text, "concept.toml", sharp::stoland::program());
  c.spec.runs = 12;
  const mc::Statistics s = serial(c);
  double same_spread = 0, soft_spread = 0;
  for (const mc::Cell& cell : s.cells()) {
    if (!cell.difference || cell.quantity != "theta" || !cell.point || *cell.point == 0) continue;
    const auto e = cell.exact().state();
    const double spread = std::max(std::abs(e.min), std::abs(e.max));
    if (cell.config == "same-base") same_spread = std::max(same_spread, spread);
    if (cell.config == "soft-base") soft_spread = std::max(soft_spread, spread);
  }
  CHECK(same_spread == 0);  // the same conditions, run by run
  CHECK(soft_spread > 0);   // the variant changes the flight
}
