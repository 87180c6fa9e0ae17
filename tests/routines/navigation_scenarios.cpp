// Issue 7's navigation scenarios in all three forms (docs/navigation.md, "Navigation errors" and "The
// TACAN-to-MLS switch-over"): examples/navigation/mls-straight-in.toml and tacan-to-mls.toml pass their
// comparison (the fixed form and the listing to the bit, float within the declared tolerances), and
// the estimate's errors and its switch-over transient stay within the figures the docs give.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/program.hpp"
#include "avionics-fixed/program_navfilter.hpp"
#include "avionics-fixed/stl.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;
namespace cell = sharp::stl;

namespace {

RunResult fly(std::string_view example) {
  static Scenario s;  // the result points to its scenario
  s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/navigation/" + std::string(example));
  return run(stoland::program(), s);
}

std::size_t column(const RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

double truth(const ConfigRun& c, std::size_t frame, std::string_view name) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != kTrajectory.end());
  return c.trajectory[frame * kTrajectory.size() + static_cast<std::size_t>(it - kTrajectory.begin())];
}

void passes(const nlohmann::json& doc) {
  INFO(doc["verdict"].dump(1));
  CHECK(doc["verdict"]["pass"].get<bool>());
}

// The horizontal estimate's error (estimate minus truth) at a frame.
struct Error2 {
  double x, y;
};
Error2 horizontal_error(const RunResult& r, const ConfigRun& c, std::size_t k) {
  const std::size_t n = r.cells.size();
  return {c.at(k, column(r, cell::IXNAV.number), n) - truth(c, k, "x"),
          c.at(k, column(r, cell::IYNAV.number), n) - truth(c, k, "y")};
}

}  // namespace

TEST_CASE("the MLS straight-in passes in every form, its navigation errors within the documented bounds",
          "[navigation][scenario]") {
  const RunResult r = fly("mls-straight-in.toml");
  const nlohmann::json doc = comparison_document(r);
  passes(doc);
  const nlohmann::json& nav = doc["navigation_error"];
  REQUIRE(nav.is_object());
  CHECK(nav["from_s"] == 10.0);
  REQUIRE(nav["configs"].size() == 3);
  // docs/navigation.md's table: |mean| + 3 sigma and max |error| per axis (along, cross, height).
  const double spread[] = {40.0, 15.0, 15.0}, largest[] = {40.0, 15.0, 15.0};
  for (const auto& c : nav["configs"])
    for (std::size_t a = 0; a < 3; ++a) {
      const nlohmann::json& axis = c["axes"][a];
      INFO(fmt::format("{} {}: mean {}, sigma {}, max {}", c["config"].get<std::string>(),
                       axis["name"].get<std::string>(), axis["mean"].dump(), axis["sigma"].dump(),
                       axis["max_abs"].dump()));
      CHECK(std::fabs(axis["mean"].get<double>()) + 3 * axis["sigma"].get<double>() < spread[a]);
      CHECK(axis["max_abs"].get<double>() < largest[a]);
    }
}

TEST_CASE("the TACAN-to-MLS switch-over passes in every form, its transient within the documented bounds",
          "[navigation][scenario]") {
  const RunResult r = fly("tacan-to-mls.toml");
  const nlohmann::json doc = comparison_document(r);
  passes(doc);
  const std::size_t n = r.cells.size(), navaid = column(r, cell::INAVSL.number);
  std::map<std::string, std::size_t> switched;
  for (std::size_t i = 0; i < r.configs.size(); ++i) {
    const ConfigRun& c = r.configs[i];
    INFO(c.name);
    REQUIRE(c.stop.empty());
    // TACAN from MLSTRY's first frames until the azimuth's coverage; then the MLS, once, for good.
    std::size_t k = 40;
    CHECK(c.at(k, navaid, n) == avionics_fixed::kTacan);
    while (k < c.frames && c.at(k, navaid, n) == avionics_fixed::kTacan) ++k;
    REQUIRE(k < c.frames);
    switched[c.name] = k;
    for (std::size_t j = k; j < c.frames; ++j) {
      INFO(fmt::format("{:.2f} s", static_cast<double>(j) * r.frame_s));
      CHECK(c.at(j, navaid, n) == avionics_fixed::kMls);
    }
    const double t_switch = static_cast<double>(k) * r.frame_s;
    CHECK(t_switch > 8.0);
    CHECK(t_switch < 20.0);
    // `sharp compare`'s record of it (docs/reports.md, "Navigation error"): the last change of the
    // selection, TACAN to MLS at that frame, measured over the 20 s after it.
    const nlohmann::json& switches = doc["navigation_error"]["configs"][i]["switches"];
    REQUIRE(!switches.empty());
    const nlohmann::json& s = switches.back();
    INFO(s.dump());
    CHECK(s["time_s"].get<double>() == Approx(t_switch));
    CHECK(s["from"] == avionics_fixed::kTacan);
    CHECK(s["to"] == avionics_fixed::kMls);
    CHECK(s["window_s"].get<double>() == Approx(20.0));
    // Checked against the error's own history: its distance before the switch from where it settles.
    const Error2 before = horizontal_error(r, c, k - 1);
    CHECK(s["error_before_ft"][0].get<double>() == Approx(before.x));
    CHECK(s["error_before_ft"][1].get<double>() == Approx(before.y));
    // docs/navigation.md's figures: the estimate moves from the TACAN's error to the MLS's, overshooting
    // as the filter's step response may (at most its position peak gain, 1.47, times the step) plus the
    // MLS noise, the hold and the fade keep each frame's step small
    // (a fifth of the step between the fixes' errors taken at once), and it comes onto the MLS: 20 s after the switch the error left is the MLS's own (under the straight-in's
    // 40 ft along-track bound), not the TACAN's. The MLS's own error wanders by some 25 ft over tens
    // of seconds, so the time to come within 10 ft of the window's end value is reported, not held.
    const double step_between = s["step_ft"].get<double>();
    CHECK(s["moved_ft"].get<double>() < stoland::peak_gains(0.25, 800).position * step_between + 30.0);
    CHECK(s["largest_step_ft"].get<double>() < 0.2 * step_between);
    const Error2 settled{s["settled_ft"][0].get<double>(), s["settled_ft"][1].get<double>()};
    CHECK(std::hypot(settled.x, settled.y) < 40.0);
    CHECK(std::hypot(before.x, before.y) > 4 * std::hypot(settled.x, settled.y));
  }
  // The fixed form and the listing fly the same aircraft to the bit: the same switch frame.
  CHECK(switched.at("fixed") == switched.at("1819"));
}
