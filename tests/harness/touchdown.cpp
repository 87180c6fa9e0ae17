// The first wheel contact carried from the aircraft through the run result into the comparison
// document: the glide-slope flare (examples/guidance/glideslope-flare.toml), whose nose wheel touches
// before the mains, and Example 2's unflared FPA hold, whose run ends at its cut-off before the mains touch.
#include <catch2/catch.hpp>

#include <vector>
#include <string>

#include "aircraft/units.hpp"
#include "avionics-fixed/program.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/support/fpa_hold_landing.hpp"
#include "tests/support/sharp_process.hpp"

using namespace sharp;
using namespace sharp::harness;
using nlohmann::json;

namespace {

// The scenario in the fixed form alone (the forms' touchdowns are compared elsewhere).
Scenario fixed_only(Scenario s) {
  std::erase_if(s.configs, [](const Configuration& c) { return c.name != "fixed"; });
  REQUIRE(s.configs.size() == 1);
  return s;
}

// The document's record of a contact holds the run's, in degrees for the attitude.
void check_contact(const json& j, const aircraft::TouchdownRecord& t) {
  CHECK(j["time_s"].get<double>() == t.time_s);
  CHECK(j["x_ft"].get<double>() == t.x_ft);
  CHECK(j["y_ft"].get<double>() == t.y_ft);
  CHECK(j["sink_rate_fps"].get<double>() == t.sink_rate_fps);
  CHECK(j["theta_deg"].get<double>() == aircraft::deg(t.theta_rad));
}

void check_document(const RunResult& r) {
  const ConfigRun& c = r.configs.front();
  const json touchdown = comparison_document(r)["configs"][0]["touchdown"];
  check_contact(touchdown, c.touchdown);
  REQUIRE(touchdown["first_contact"].is_object());
  check_contact(touchdown["first_contact"], c.first_contact);
  CHECK(touchdown["first_contact"]["gear"] == (c.first_contact.nose_first ? "nose" : "main"));
}

}  // namespace

TEST_CASE("the glide-slope flare lands nose wheel first, a few tenths of a second before the mains",
          "[touchdown]") {
  const Scenario s = fixed_only(load_scenario(test::source_path("examples/guidance/glideslope-flare.toml")));
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& c = r.configs.front();
  REQUIRE(c.touchdown.occurred);
  REQUIRE(c.first_contact.occurred);
  CHECK_FALSE(c.touchdown_at_stop);
  INFO("nose " << c.first_contact.time_s << " s, x " << c.first_contact.x_ft << " ft, theta "
               << aircraft::deg(c.first_contact.theta_rad) << " deg; mains " << c.touchdown.time_s << " s, x "
               << c.touchdown.x_ft << " ft, theta " << aircraft::deg(c.touchdown.theta_rad) << " deg");
  // Measured: the nose wheel at 75.88 s, x 269 ft, theta -3.19 deg; the mains at 76.23 s, x 301 ft,
  // theta -1.71 deg, the nose strut having pitched the aircraft up onto them.
  CHECK(c.first_contact.nose_first);
  CHECK(c.touchdown.time_s - c.first_contact.time_s > 0.1);
  CHECK(c.touchdown.time_s - c.first_contact.time_s < 1);
  CHECK(c.first_contact.x_ft < c.touchdown.x_ft);
  CHECK(aircraft::deg(c.first_contact.theta_rad) < -2);
  CHECK(aircraft::deg(c.touchdown.theta_rad) < 0);
  CHECK(c.touchdown.theta_rad > c.first_contact.theta_rad);
  check_document(r);
}

TEST_CASE("a run stopped at its touchdown cut-off keeps the nose wheel's contact before the stop", "[touchdown]") {
  const Scenario s = parse_scenario(test::fpa_hold_cut_off_above_the_mains(), "fpa-hold-landing.toml");
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& c = r.configs.front();
  CHECK(c.stop.find("touchdown cut-off") != std::string::npos);
  REQUIRE(c.touchdown_at_stop);
  REQUIRE(c.first_contact.occurred);
  // Unflared (theta about -8 deg), the nose wheel is 3.9 ft below the mains: it touches at some 11.5 ft
  // of CG height, then the CG reaches the 9 ft cut-off with the mains still a foot up, and the stop
  // is the run's touchdown.
  CHECK(c.first_contact.nose_first);
  CHECK(c.first_contact.time_s < c.touchdown.time_s);
  CHECK(aircraft::deg(c.first_contact.theta_rad) < -5);
  CHECK(c.touchdown.theta_rad > c.first_contact.theta_rad);
  check_document(r);
}
