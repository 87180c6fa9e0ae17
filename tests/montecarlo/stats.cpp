// The per-run statistics beyond the points: touchdown point and sink rate of a run that really lands,
// mode-transition times, the navaid and sensor error targets reaching the runs, and the HTML page.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/program.hpp"
#include "harness/run.hpp"
#include "montecarlo/campaign.hpp"
#include "montecarlo/results.hpp"
#include "tests/support/fpa_hold_landing.hpp"

namespace mc = sharp::montecarlo;

namespace {

// Example 2's FPA hold to the runway (tests/support/fpa_hold_landing.hpp) from dispersed initial
// conditions.
const std::string kLanding = std::string(sharp::test::kFpaHoldLanding) + R"toml(
[configs]
float = "float"
fixed = "fixed"

[montecarlo]
runs = 6
seed = 3
points_s = [10.0, 30.0, 50.0]
variables = ["altitude", "airspeed"]

[[montecarlo.dispersion]]
target = "trim.x_ft"
distribution = "uniform"
min = -300.0
max = 300.0

[[montecarlo.dispersion]]
target = "trim.height_ft"
sigma = 10.0
min = -30.0
max = 30.0
)toml";

mc::Statistics serial(const mc::Campaign& c) {
  mc::CampaignOptions o;
  o.threads = 1;
  return mc::run_campaign(c, o).statistics;
}

const mc::Cell& cell(const mc::Statistics& s, const std::string& config, const std::string& quantity) {
  for (const mc::Cell& c : s.cells())
    if (c.config == config && c.quantity == quantity && !c.point) return c;
  FAIL("no cell " << config << " " << quantity);
  throw;
}

}  // namespace

TEST_CASE("a campaign that lands: touchdown point and sink rate per run", "[montecarlo][touchdown]") {
  const mc::Campaign c = mc::parse_campaign(kLanding, "landing.toml", sharp::stoland::program());
  const mc::Layout layout(c);
  const mc::RunRecord r = mc::fly(c, 0);
  INFO("stop: " << r.stop);
  // The run ends at the stop height, the main wheels on the runway, well before the 75 s.
  CHECK_THAT(r.stop, Catch::Contains("stop height"));
  for (std::size_t k = 0; k < layout.configs; ++k) {
    const double x = r.values[layout.scalar(k, mc::kTouchdownX)];
    const double y = r.values[layout.scalar(k, mc::kTouchdownY)];
    const double sink = r.values[layout.scalar(k, mc::kSinkRate)];
    const double flown = r.values[layout.scalar(k, 2)];
    INFO("touchdown x " << x << " y " << y << " sink " << sink << " flown " << flown);
    // -6 deg from 632 ft: the runway is reached some 6000 ft on, near x = 0, at 72 kt x sin 6 deg =
    // 12.7 ft/s of sink (less if the gear touches first with the nose up).
    CHECK(std::abs(x) < 1500);
    CHECK(std::abs(y) < 100);
    CHECK(sink > 3);
    CHECK(sink < 20);
    CHECK(flown > 40);
    CHECK(flown < 75);
  }
  const mc::Statistics s = serial(c);
  for (const char* config : {"float", "fixed"}) {
    INFO(config);
    const mc::Streaming x = cell(s, config, "touchdown_x").exact();
    const mc::Streaming sink = cell(s, config, "sink_rate").exact();
    CHECK(x.count() == 6);
    CHECK(sink.count() == 6);
    // The dispersed start (+-300 ft along x, 10 ft of height) moves the touchdown by tens of feet.
    CHECK(std::sqrt(x.variance()) > 10);
    CHECK(sink.max() > sink.min());
    // Each touchdown is a wheel contact (0) or the stop at the stop height before one (1).
    const mc::Streaming at_stop = cell(s, config, "touchdown_at_stop").exact();
    CHECK(at_stop.count() == 6);
    CHECK(at_stop.min() >= 0);
    CHECK(at_stop.max() <= 1);
  }
  // Paired: the float form lands where the fixed form does, within some feet.
  const mc::Streaming dx = cell(s, "float-fixed", "touchdown_x").exact();
  CHECK(dx.count() == 6);
  CHECK(std::abs(dx.mean()) < 100);
  REQUIRE(s.touchdowns().size() == 12);
  CHECK(s.touchdowns()[1].config == 1);
  CHECK(s.touchdowns()[1].run == 0);
  CHECK(s.touchdowns()[1].x_ft == r.values[layout.scalar(1, mc::kTouchdownX)]);
  CHECK_THAT(mc::statistics_csv(s), Catch::Contains("fixed,sink_rate,ft/s,,,6,"));
}

TEST_CASE("a landing campaign keeps the touchdown's attitude and which wheel touched first", "[montecarlo][touchdown]") {
  const mc::Campaign c = mc::parse_campaign(kLanding, "landing.toml", sharp::stoland::program());
  const mc::Layout layout(c);
  const mc::RunRecord r = mc::fly(c, 0);
  for (std::size_t k = 0; k < layout.configs; ++k) {
    const double theta = r.values[layout.scalar(k, mc::kTouchdownTheta)];
    INFO("touchdown theta " << theta << " deg");
    // Unflared, the FPA hold arrives at theta -5..-10 deg: the nose wheel, 25.4 ft ahead of the CG,
    // touches first and pitches the aircraft up a few degrees before the mains touch (or the stop).
    CHECK(theta < 0);
    CHECK(theta > -10);
    CHECK(r.values[layout.scalar(k, mc::kNoseFirst)] == 1);
  }
  const mc::Statistics s = serial(c);
  for (const char* config : {"float", "fixed"}) {
    INFO(config);
    const mc::Streaming theta = cell(s, config, "touchdown_theta").exact();
    const mc::Streaming nose = cell(s, config, "nose_first").exact();
    CHECK(theta.count() == 6);
    CHECK(theta.max() > theta.min());
    CHECK(nose.count() == 6);
    CHECK(nose.mean() == 1);  // every unflared landing: the fraction of nose-first landings is 1
  }
  // The forms' difference, run by run, is kept as for the touchdown point.
  CHECK(cell(s, "float-fixed", "touchdown_theta").exact().count() == 6);
  CHECK(cell(s, "float-fixed", "nose_first").exact().mean() == 0);
  const std::string csv = mc::statistics_csv(s);
  CHECK_THAT(csv, Catch::Contains("fixed,touchdown_theta,deg,,,6,"));
  CHECK_THAT(csv, Catch::Contains("fixed,nose_first,,,,6,1,0,1,0,1,1"));
  CHECK(mc::statistics_json(c, s).dump().find("\"quantity\":\"nose_first\"") != std::string::npos);
  CHECK_THAT(mc::statistics_html(c, s), Catch::Contains("nose_first"));
}

TEST_CASE("landed: the touchdown zone counts the runs that meet it, the first wheel's sink with them",
          "[montecarlo][touchdown]") {
  const auto campaign = [](const std::string& zone) {
    std::string text = kLanding;
    const std::string variables = "variables = [\"altitude\", \"airspeed\"]\n";
    text.insert(text.find(variables) + variables.size(), "touchdown_zone = " + zone + "\n");
    return mc::parse_campaign(text, "landing.toml", sharp::stoland::program());
  };
  const mc::Campaign wide = campaign("{ x_min_ft = -1e6, x_max_ft = 1e6, sink_max_fps = 100 }");
  const mc::Layout layout(wide);
  const mc::RunRecord r = mc::fly(wide, 0);
  for (std::size_t k = 0; k < layout.configs; ++k) CHECK(r.values[layout.scalar(k, mc::kLanded)] == 1);
  // Unflared, the nose wheel meets the runway harder than the mains after it (the strut pitches the
  // aircraft up): a limit just above the mains' sinks lands every run on the mains alone, not every
  // run with both.
  const mc::Statistics s = serial(wide);
  const mc::Streaming mains = cell(s, "fixed", "sink_rate").exact();
  const auto between = [&](std::string_view more) {
    return fmt::format("{{ x_min_ft = -1e6, x_max_ft = 1e6, sink_max_fps = {}{} }}", mains.max() + 0.01, more);
  };
  const mc::Statistics both = serial(campaign(between("")));
  const mc::Statistics alone = serial(campaign(between(", first_contact = false")));
  CHECK(cell(alone, "fixed", "landed").exact().mean() == 1);
  CHECK(cell(both, "fixed", "landed").exact().mean() < 1);
  CHECK(cell(both, "fixed", "landed").exact().count() == 6);
  // Outside the zone along x: none.
  const mc::Statistics far = serial(campaign("{ x_min_ft = 1e5, x_max_ft = 2e5, sink_max_fps = 100 }"));
  CHECK(cell(far, "fixed", "landed").exact().mean() == 0);
  // The summary: the count and its exact 95 % interval (6 of 6: 54.1 % to 100 %).
  CHECK_THAT(mc::landing_summary(wide, s), Catch::Contains("fixed        6 of 6 (100.0 %, 95 % interval 54.1 to 100.0 %)"));
  CHECK(mc::landing_summary(mc::parse_campaign(kLanding, "landing.toml", sharp::stoland::program()), s).empty());
  CHECK(mc::statistics_json(wide, s)["touchdown_zone"]["first_contact"] == true);
}

TEST_CASE("a run that does not touch down has no touchdown", "[montecarlo][touchdown]") {
  std::string text = kLanding;
  text.replace(text.find("duration_s = 75.0"), 17, "duration_s = 5.0");
  text.replace(text.find("points_s = [10.0, 30.0, 50.0]"), 29, "points_s = [1.0]");
  mc::Campaign c = mc::parse_campaign(text, "short.toml", sharp::stoland::program());
  c.spec.runs = 2;
  const mc::Statistics s = serial(c);
  CHECK(cell(s, "float", "touchdown_x").exact().count() == 0);
  CHECK(cell(s, "fixed", "sink_rate").exact().count() == 0);
  CHECK(cell(s, "fixed", "touchdown_theta").exact().count() == 0);
  CHECK(cell(s, "fixed", "nose_first").exact().count() == 0);  // no wheel touched: no sample
  CHECK(cell(s, "fixed", "landed").exact().count() == 0);      // no touchdown zone given: no sample
  CHECK(s.touchdowns().empty());
  CHECK_THAT(mc::statistics_html(c, s), Catch::Contains("no run touched down"));
}

TEST_CASE("mode-transition times: the first change of a cell in operate", "[montecarlo][transitions]") {
  // At 2160 ft the mode logic engages its defaults (altitude hold, IPMODE 6) at operate; FPA hold
  // pressed at 1 s engages IPMODE 8; heading select (IRMODE 11) is never engaged.
  const std::string text = R"toml(
duration_s = 2.0
ic_frames = 4
[trim]
veq_kt = 69.8
height_ft = 2160
gamma_deg = 0
flaps_deg = 40
[stl]
IDS07 = -1
IDS06 = -1
[[event]]
time_s = 1.0
press = [8]
[configs]
float = "float"
fixed = "fixed"
[montecarlo]
runs = 3
points_s = [0.5]
transitions = ["IPMODE", "IPMODE=8", "IRMODE=11"]
[[montecarlo.dispersion]]
target = "trim.veq_kt"
sigma = 1.0
min = -2.0
max = 2.0
)toml";
  const mc::Campaign c = mc::parse_campaign(text, "modes.toml", sharp::stoland::program());
  REQUIRE(c.spec.transitions.size() == 3);
  const mc::Statistics s = serial(c);
  for (const char* config : {"float", "fixed"}) {
    INFO(config);
    const mc::Streaming first = cell(s, config, "transition.IPMODE").exact();
    CHECK(first.count() == 3);
    CHECK(first.max() < 1.0);  // the default engagement, before the press
    const mc::Streaming fpa = cell(s, config, "transition.IPMODE=8").exact();
    CHECK(fpa.count() == 3);
    CHECK(fpa.min() >= 1.0);
    CHECK(fpa.max() <= 1.1);
    CHECK(cell(s, config, "transition.IPMODE=8").unit == "s");
    CHECK(cell(s, config, "transition.IRMODE=11").exact().count() == 0);  // never
  }
  CHECK(cell(s, "float-fixed", "transition.IPMODE=8").exact().max() == 0);
  const auto json = mc::statistics_json(c, s);
  CHECK(json["transitions"] == nlohmann::json::array({"IPMODE", "IPMODE=8", "IRMODE=11"}));
}

TEST_CASE("navaid and sensor error targets reach the runs", "[montecarlo][dispersion]") {
  const std::string text = R"toml(
duration_s = 2.0
ic_frames = 4
[trim]
veq_kt = 69.8
height_ft = 2160
gamma_deg = 0
flaps_deg = 40
[stl]
IDS07 = -1
IDS06 = -1
[configs]
fixed = "fixed"
[environment.mls.dme]
bias_ft = 5
[montecarlo]
runs = 8
points_s = [1.95]
variables = ["theta", "altitude"]
[[montecarlo.dispersion]]
target = "environment.sensors.theta.bias_deg"
sigma = 1.0
[[montecarlo.dispersion]]
target = "environment.mls.dme.bias_ft"
distribution = "uniform"
min = -10.0
max = 10.0
[[montecarlo.dispersion]]
target = "environment.mls.azimuth.noise_scale"
distribution = "uniform"
min = 0.5
max = 2.0
[[montecarlo.dispersion]]
target = "environment.tacan.bearing.noise_scale"
mean = 1.0
sigma = 0.2
min = 0.0
max = 2.0
)toml";
  const mc::Campaign c = mc::parse_campaign(text, "errors.toml", sharp::stoland::program());
  const auto seed = sharp::random::derive(sharp::random::Seed{c.spec.seed}, 0);
  const std::vector<double> drawn = mc::draw(c.spec, seed);
  sharp::harness::Scenario s = c.scenario;
  mc::apply(c.spec, drawn, sharp::stoland::program(), s);
  const auto& terms = s.environment.errors.terms;
  CHECK(terms.at("sensors.theta.bias_deg") == drawn[0]);
  CHECK(terms.at("mls.dme.bias_ft") == 5 + drawn[1]);  // added to the scenario's own bias
  CHECK(terms.at("mls.azimuth.gm_sigma_deg") == Approx(0.05 * drawn[2]));
  CHECK(terms.at("mls.azimuth.white_sigma_deg") == Approx(0.03 * drawn[2]));
  CHECK(terms.at("tacan.sigc_deg") == Approx(0.3 * drawn[3]));
  // The avionics receive the biased pitch attitude: ITHETA of the run minus the unbiased one's.
  const auto theta_cell = [](const sharp::harness::Scenario& sc) {
    const sharp::harness::RunResult result = sharp::harness::run(sharp::stoland::program(), sc);
    const auto at = std::find(result.cell_names.begin(), result.cell_names.end(), "ITHETA");
    REQUIRE(at != result.cell_names.end());
    return result.configs[0].at(0, static_cast<std::size_t>(at - result.cell_names.begin()), result.cells.size());
  };
  CHECK(theta_cell(s) - theta_cell(c.scenario) == Approx(drawn[0]).margin(2.0 / 360));
}

TEST_CASE("the campaign page has a band per variable and the touchdown scatter", "[montecarlo][html]") {
  std::string text = kLanding;
  text.replace(text.find("runs = 6"), 8, "runs = 3");
  const mc::Campaign c = mc::parse_campaign(text, "landing.toml", sharp::stoland::program());
  const mc::Statistics s = serial(c);
  const std::string page = mc::statistics_html(c, s);
  CHECK_THAT(page, Catch::Contains("<h3>altitude</h3>"));
  CHECK_THAT(page, Catch::Contains("<h3>airspeed</h3>"));
  CHECK_THAT(page, Catch::Contains("touchdown points, every configuration"));
  CHECK_THAT(page, Catch::Contains("6 touchdowns of the first 3 runs"));
  CHECK_THAT(page, Catch::Contains("run 2, fixed: x "));
  CHECK_THAT(page, Catch::Contains("class=\"data band\""));
}
