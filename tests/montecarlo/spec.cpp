// A bad [montecarlo] table is a sharp::SourceError at the offending key, before any run.
#include <string>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "support/error.hpp"

namespace mc = sharp::montecarlo;

namespace {

constexpr const char* kHead = R"(duration_s = 2.0
[trim]
veq_kt = 80
height_ft = 1000
[environment]
wind_kt = 5
[montecarlo]
)";  // the [montecarlo] table starts on line 8

struct Bad {
  const char* table;  // from line 8 on
  int line, column;
  const char* message;
};

}  // namespace

TEST_CASE("a bad campaign is an error at its place in the file", "[montecarlo][spec]") {
  const Bad cases[] = {
      {"runs = 0\n", 8, 8, "'runs' must be at least 1"},
      {"runs = 1.5\n", 8, 8, "'runs' must be an integer"},
      {"walks = 3\n", 8, 1, "unknown key 'walks' in [montecarlo]"},
      {"variables = [\"altitude\", \"sink\"]\n", 8, 26, "unknown variable 'sink'"},
      {"points_s = [0.5, 0.2]\n", 8, 18, "increasing order"},
      {"points_s = [2.0]\n", 8, 13, "a point is a time in [0, 2) s"},
      {"points_s = [1.0]\npoints_x_ft = [0.0]\n", 9, 15, "not both"},
      {"points_x_ft = [10.0, -10.0]\n", 8, 22, "increasing order"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.mass\"\nsigma = 1\n", 9, 10, "unknown dispersion target 'trim.mass'"},
      {"[[montecarlo.dispersion]]\ntarget = \"stl.NOSUCH\"\nsigma = 1\n", 9, 10, "the STL common block has no cell NOSUCH"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\nsigma = 0\n", 10, 9, "needs sigma > 0"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\nsigma = 1\nmin = 3\nmax = 2\n", 12, 7,
       "impossible bounds: max 2 is not above min 3"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\nsigma = 1\nmin = 5\nmax = 6\n", 8, 1,
       "impossible bounds: [5, 6] holds"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\ndistribution = \"uniform\"\nmin = 1\n", 8, 1,
       "a uniform dispersion needs min and max"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.x_ft\"\ndistribution = \"uniform\"\nmin = 1\nmax = 2\nsigma = 1\n", 13, 1,
       "unknown key 'sigma' in a uniform dispersion"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.wind_kt\"\ndistribution = \"uniform\"\nmin = -6\nmax = 2\n", 8, 1,
       "environment.wind_kt = 5 -6 can go below 0; give min >= -5"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.wind_kt\"\nsigma = 2\n", 8, 1, "can go below 0"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.turbulence\"\ndistribution = \"choice\"\nvalues = [\"light\", \"gale\"]\n",
       11, 20, "none, light, moderate or severe"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.turbulence\"\nsigma = 1\n", 8, 1, "takes distribution = \"choice\""},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.y_ft\"\ndistribution = \"choice\"\nvalues = [\"a\"]\n", 8, 1,
       "takes a normal or uniform distribution"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.y_ft\"\ndistribution = \"lognormal\"\n", 10, 16,
       "distribution is normal, uniform or choice"},
      {"[[montecarlo.dispersion]]\ntarget = \"trim.y_ft\"\nsigma = 1\n[[montecarlo.dispersion]]\ntarget = \"trim.y_ft\"\nsigma = 2\n",
       12, 10, "trim.y_ft is dispersed twice"},
      // The navaid and sensor error terms, and the noise factors.
      {"[[montecarlo.dispersion]]\ntarget = \"environment.mls.azimuth.bias_dg\"\nsigma = 0.1\n", 9, 10,
       "unknown dispersion target 'environment.mls.azimuth.bias_dg'"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.mls.nois1\"\nsigma = 1\n", 9, 10,
       "unknown dispersion target 'environment.mls.nois1'"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.mls.dme.white_sigma_ft\"\nsigma = 5\n", 8, 1,
       "environment.mls.dme.white_sigma_ft = 20 -inf can go below 0; give min >= -20"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.tacan.dmeb_ft\"\ndistribution = \"uniform\"\nmin = -150\nmax = 0\n", 8, 1,
       "environment.tacan.dmeb_ft = 120 -150 can go below 0; give min >= -120"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.tacan.bearing.noise_scale\"\nmean = 1\nsigma = 0.2\n", 8, 1,
       "environment.tacan.bearing.noise_scale is a factor on the noise sigmas and can go below 0"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.sensors.p.noise_scale\"\ndistribution = \"choice\"\nvalues = [\"a\"]\n", 8, 1,
       "takes a normal or uniform distribution"},
      {"[[montecarlo.dispersion]]\ntarget = \"environment.radar.noise_scale\"\nsigma = 1\nmin = 0\n", 9, 10,
       "unknown dispersion target 'environment.radar.noise_scale'"},
      // Transition times.
      {"transitions = [\"NOSUCH\"]\n", 8, 16, "the STL common block has no cell NOSUCH"},
      {"transitions = [\"IPMODE\", \"IPMODE\"]\n", 8, 26, "IPMODE is timed twice"},
      {"transitions = \"IPMODE\"\n", 8, 15, "'transitions' is a non-empty array"},
      {"transitions = [\"IPMODE=eight\"]\n", 8, 16, "a transition is CELL or CELL=VALUE, VALUE a number"},
      {"transitions = [\"NOSUCH=1\"]\n", 8, 16, "the STL common block has no cell NOSUCH"},
      // The touchdown zone of the `landed` scalar.
      {"touchdown_zone = 600\n", 8, 18, "touchdown_zone is a table"},
      {"touchdown_zone = { x_min_ft = 0, x_max_ft = 600 }\n", 8, 18, "touchdown_zone needs 'sink_max_fps'"},
      {"touchdown_zone = { x_min_ft = 0, x_max_ft = 600, sink_max_fps = 5, sink = 1 }\n", 8, 68,
       "unknown key 'sink' in touchdown_zone"},
      {"touchdown_zone = { x_min_ft = 600, x_max_ft = 0, sink_max_fps = 5 }\n", 8, 47, "x_max_ft is above x_min_ft"},
      {"touchdown_zone = { x_min_ft = 0, x_max_ft = 600, sink_max_fps = 0 }\n", 8, 65, "sink_max_fps is above 0"},
      {"touchdown_zone = { x_min_ft = 0, x_max_ft = 600, sink_max_fps = 5, first_contact = 1 }\n", 8, 84,
       "first_contact is true or false"},
  };
  for (const Bad& b : cases) {
    const std::string text = std::string(kHead) + b.table;
    INFO(b.table);
    try {
      mc::parse_campaign(text, "bad.toml", sharp::stoland::program());
      FAIL("no error");
    } catch (const sharp::SourceError& e) {
      CHECK(e.pos().file == "bad.toml");
      CHECK(e.pos().line == b.line);
      CHECK(e.pos().column == b.column);
      CHECK_THAT(e.message(), Catch::Contains(b.message));
    }
  }
}

TEST_CASE("a campaign without a [montecarlo] table has the STAT defaults", "[montecarlo][spec]") {
  const mc::Campaign c = mc::parse_campaign(std::string(kHead, std::string(kHead).find("[montecarlo]")), "plain.toml",
                                            sharp::stoland::program());
  CHECK(c.spec.runs == 100);
  CHECK(c.spec.seed == c.scenario.seed);
  REQUIRE(c.spec.variables.size() == mc::kStatVariables);
  CHECK(mc::kVariables[c.spec.variables[0]].name == "along_track");
  CHECK(mc::kVariables[c.spec.variables[4]].name == "airspeed_rate");
  REQUIRE(c.spec.points.size() == 10);
  CHECK(c.spec.points.back() == Approx(1.95));
  CHECK(c.spec.dispersions.empty());
}
