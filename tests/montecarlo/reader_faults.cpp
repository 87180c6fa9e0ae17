// The [montecarlo] reader's other faults (spec.cpp's every r.fail, beyond spec.cpp's cases), and the
// inputs the fuzzer found (tests/fuzz/montecarlo_fuzz.cpp, kept in tests/fuzz/corpus/montecarlo):
// each a sharp::SourceError at its file:line:column, before any run.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "support/error.hpp"

namespace mc = sharp::montecarlo;

namespace {

constexpr const char* kScenario = R"(duration_s = 2.0
[trim]
veq_kt = 80
height_ft = 1000
[environment]
wind_kt = 5
)";
const std::string kHead = std::string(kScenario) + "[montecarlo]\n";  // the table starts on line 8

struct Bad {
  std::string text;  // the whole file
  int line, column;
  const char* message;
};

void check(const Bad& b) {
  INFO(b.text);
  try {
    mc::parse_campaign(b.text, "bad.toml", sharp::stoland::program());
    FAIL("no error");
  } catch (const sharp::SourceError& e) {
    CHECK(e.pos().file == "bad.toml");
    CHECK(e.pos().line == b.line);
    CHECK(e.pos().column == b.column);
    CHECK_THAT(e.message(), Catch::Contains(b.message));
  }
}

std::string dispersion(const char* keys) { return kHead + "[[montecarlo.dispersion]]\n" + keys; }

}  // namespace

TEST_CASE("every fault of the [montecarlo] reader is an error at its place", "[montecarlo][spec]") {
  const Bad cases[] = {
      {"montecarlo = 3\n" + std::string(kScenario), 1, 14, "'montecarlo' must be a table"},
      {kHead + "seed = -1\n", 8, 8, "'seed' must be at least 0"},
      {kHead + "seed = \"x\"\n", 8, 8, "'seed' must be an integer"},
      {kHead + "variables = []\n", 8, 13, "'variables' is a non-empty array"},
      {kHead + "variables = [3]\n", 8, 14, "a variable is a string"},
      {kHead + "points_s = 1.0\n", 8, 12, "'points_s' is a non-empty array"},
      {kHead + "points_s = [\"a\"]\n", 8, 13, "a point is a time in seconds"},
      {kHead + "points_x_ft = [nan]\n", 8, 16, "a point is a position along x in feet"},
      {kHead + "dispersion = 3\n", 8, 14, "'dispersion' is a non-empty array"},
      {kHead + "dispersion = [1]\n", 8, 15, "each [[montecarlo.dispersion]] is a table"},
      {kHead + "transitions = [1]\n", 8, 16, "a transition is a string"},
      // A cell of the STL block that no routine of the program reads or writes.
      {kHead + "transitions = [\"IAHICF\"]\n", 8, 16, "no routine reads or writes IAHICF: a run does not record it"},
      {dispersion("sigma = 1\n"), 8, 1, "a dispersion needs target = \"trim.x_ft\""},
      {dispersion("target = 5\nsigma = 1\n"), 9, 10, "target is a string"},
      {dispersion("target = \"trim.x_ft\"\ndistribution = 1\n"), 10, 16, "distribution is a string"},
      {dispersion("target = \"trim.x_ft\"\n"), 8, 1, "a normal dispersion needs sigma > 0"},
      {dispersion("target = \"trim.x_ft\"\nsigma = inf\n"), 10, 9, "'sigma' must be a finite number"},
      {dispersion("target = \"trim.x_ft\"\nmean = \"a\"\nsigma = 1\n"), 10, 8, "'mean' must be a finite number"},
      {dispersion("target = \"trim.x_ft\"\nsigma = 1\nvalues = [\"a\"]\n"), 11, 1,
       "unknown key 'values' in a normal dispersion"},
      {dispersion("target = \"environment.turbulence\"\ndistribution = \"choice\"\n"), 8, 1,
       "a choice dispersion needs values = [...]"},
      {dispersion("target = \"environment.turbulence\"\ndistribution = \"choice\"\nvalues = []\n"), 11, 10,
       "'values' is a non-empty array"},
      {dispersion("target = \"environment.turbulence\"\ndistribution = \"choice\"\nvalues = [1]\n"), 11, 11,
       "a choice value is a string"},
      {dispersion("target = \"environment.turbulence\"\ndistribution = \"choice\"\nvalues = [\"light\"]\nsigma = 1\n"), 12,
       1, "unknown key 'sigma' in a choice dispersion"},
  };
  for (const Bad& b : cases) check(b);
}

// Found with the fuzzer's checks (every draw finite and inside its bounds, the dispersed scenario one
// that reads again); the inputs are in tests/fuzz/corpus/montecarlo.
TEST_CASE("bounds that would draw or make an infinity are errors at their place", "[montecarlo][spec][fuzz]") {
  const Bad cases[] = {
      // uniform-wider-than-double.toml: max - min overflowed, and every draw was an infinity.
      {dispersion("target = \"trim.x_ft\"\ndistribution = \"uniform\"\nmin = -1e308\nmax = 1e308\n"), 12, 7,
       "impossible bounds: [-1e+308, 1e+308] is wider than the largest double"},
      // trim-sum-overflows.toml: the start plus a draw overflowed to an infinite x.
      {"duration_s = 2.0\n[trim]\nveq_kt = 80\nheight_ft = 1000\nx_ft = 1.7e308\n[montecarlo]\n"
       "[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\ndistribution = \"uniform\"\nmin = 0.0\nmax = 1.7e308\n",
       7, 1, "impossible bounds: trim.x_ft = 1.7e+308 plus a draw in [0, 1.7e+308] overflows a double"},
      // noise-scale-overflows.toml: the DME's 20 ft white noise sigma times 1e308.
      {dispersion("target = \"environment.mls.dme.noise_scale\"\ndistribution = \"uniform\"\nmin = 0.0\nmax = 1e308\n"),
       8, 1, "impossible bounds: environment.mls.dme.noise_scale up to 1e+308 makes mls.dme.white_sigma_ft overflow a double"},
      // A normal's draws reach 40 sigma from its mean at most.
      {dispersion("target = \"environment.mls.dme.noise_scale\"\nmean = 1e307\nsigma = 1.0\nmin = 0.0\n"), 8, 1,
       "impossible bounds: environment.mls.dme.noise_scale up to 1e+307 makes mls.dme.white_sigma_ft overflow a double"},
  };
  for (const Bad& b : cases) check(b);
}

TEST_CASE("a normal noise factor needs no max", "[montecarlo][spec][fuzz]") {
  // The overflow check scales the sigmas by the largest draw, 40 sigma above the mean, not by an infinite max.
  const mc::Campaign c = mc::parse_campaign(
      dispersion("target = \"environment.mls.dme.noise_scale\"\nmean = 1.0\nsigma = 0.2\nmin = 0.0\n"), "normal.toml",
      sharp::stoland::program());
  REQUIRE(c.spec.dispersions.size() == 1);
  CHECK(c.spec.dispersions[0].max == std::numeric_limits<double>::infinity());
}

TEST_CASE("a normal dispersion with a sigma near the largest double draws finite values", "[montecarlo][spec][fuzz]") {
  // normal-sigma-near-largest.toml: mean + sigma * n overflowed for |n| > 1.06, an infinite draw the
  // unbounded max let through (and the mass check, sigma * sqrt(2) infinite, refused it as empty).
  const mc::Campaign c =
      mc::parse_campaign(dispersion("target = \"trim.y_ft\"\nsigma = 1.7e308\n"), "wide.toml", sharp::stoland::program());
  for (std::uint64_t run = 0; run < 200; ++run) {
    const std::vector<double> drawn = mc::draw(c.spec, sharp::random::derive(sharp::random::Seed{c.spec.seed}, run));
    REQUIRE(drawn.size() == 1);
    REQUIRE(std::isfinite(drawn[0]));
  }
}

TEST_CASE("a [montecarlo] table that is not TOML is an error at its place", "[montecarlo][spec]") {
  // parse_campaign reads the scenario first, which finds it; parse_spec on its own finds it too.
  const sharp::harness::Scenario scenario = sharp::harness::parse_scenario(kScenario, "good.toml");
  try {
    mc::parse_spec(kHead + "runs = \n", "broken.toml", scenario, sharp::stoland::program());
    FAIL("no error");
  } catch (const sharp::SourceError& e) {
    CHECK(e.pos().file == "broken.toml");
    CHECK(e.pos().line == 8);
    CHECK(e.pos().column >= 1);
  }
}
