// Issue 8's full-automatic flights (docs/ap4d.md, "The full-auto flight"): examples/guidance/
// full-auto-tacan.toml from the report's Example 4 state in the TACAN region and full-auto-mls.toml
// from its Example 5 state in the MLS region, FULL AUTO pressed in the thirtieth cycle after the MLS
// button in the tenth, to touchdown in all three forms: the 4D modes engage on every axis and fly
// without a stall, the guidance follows the trajectory, the glide slope and the lateral MLS mode take
// over on the final, the flare lands below 5 ft/s, the fixed form and the listing fly to the bit, and
// the verdict's touchdowns agree within the examples' [tolerance] touchdown.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/ap4d.hpp"
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/ap4d.hpp"
#include "avionics-float/block.hpp"
#include "avionics-float/g4dbeg.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;
namespace cell = sharp::stl;
namespace mode = sharp::avionics_fixed::mode;

namespace {

// docs/approach.md's touchdown zone (the threshold to 600 ft past it) and the sink rate.
constexpr double kZoneStartFt = 0, kZoneEndFt = 600, kSinkLimitFps = 5;

std::size_t column(const RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

const ConfigRun& config(const RunResult& r, const std::string& name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const ConfigRun& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

std::size_t first_frame(const RunResult& r, const ConfigRun& c, int cell_number, double value, std::size_t from = 0) {
  const std::size_t j = column(r, cell_number), n = r.cells.size();
  for (std::size_t k = from; k < c.frames; ++k)
    if (c.at(k, j, n) == value) return k;
  return c.frames;
}

// The largest |cell| over [from, to).
double largest(const RunResult& r, const ConfigRun& c, int cell_number, std::size_t from, std::size_t to) {
  const std::size_t j = column(r, cell_number), n = r.cells.size();
  double worst = 0;
  for (std::size_t k = from; k < std::min(to, c.frames); ++k) worst = std::max(worst, std::abs(c.at(k, j, n)));
  return worst;
}

// The lowest of a trajectory variable (kTrajectory's name) over [from, to).
double lowest(const ConfigRun& c, std::string_view name, std::size_t from, std::size_t to) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != kTrajectory.end());
  const auto j = static_cast<std::size_t>(it - kTrajectory.begin());
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t k = from; k < std::min(to, c.frames); ++k) low = std::min(low, c.trajectory[k * kTrajectory.size() + j]);
  return low;
}

// G4DBEG's errors once engaged (from 30 s after it, to the approach modes' take-over). Regression
// bounds of the present flight, not the tracking a 4D system needs: in the TACAN region the
// navigation estimate is 100-400 ft off and the 4D laws follow it (docs/ap4d.md, "The full-auto
// flight"); 502 ft and 121 ft are flown.
struct Bounds {
  double cross_ft, height_ft;
};

void lands(const std::string& example, Bounds bounds) {
  const Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/" + example);
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& fixed = config(r, "fixed");
  const ConfigRun& emulated = config(r, "1819");
  REQUIRE(fixed.frames == emulated.frames);
  CHECK(fixed.bits == emulated.bits);
  CHECK(fixed.trajectory == emulated.trajectory);
  for (const ConfigRun& c : r.configs) {
    INFO(example << ", " << c.name);
    // FULL AUTO engages 4D on both axes once WPINTZ and G4DBEG are valid, in the press's frames.
    const std::size_t pitch_4d = first_frame(r, c, cell::IPMODE.number, avionics_fixed::fourd::kFullAuto);
    const std::size_t roll_4d = first_frame(r, c, cell::IRMODE.number, avionics_fixed::fourd::kFullAuto);
    CHECK(pitch_4d < 40);
    CHECK(roll_4d < 40);
    // (The MLS button's press engaged the glide slope before; 4D replaced it and keeps it armed.)
    // Then the glide slope, the lateral MLS mode and the flare take over, in that order or with the
    // lateral first, and the flight lands.
    const std::size_t glideslope = first_frame(r, c, cell::IPMODE.number, mode::kGlideslope, pitch_4d);
    const std::size_t lateral = first_frame(r, c, cell::IRMODE.number, mode::kLateralMls, roll_4d);
    const std::size_t flare = first_frame(r, c, cell::IPMODE.number, mode::kFlare, pitch_4d);
    CHECK(glideslope < flare);
    CHECK(lateral < flare);
    REQUIRE(flare < c.frames);
    const double cross = largest(r, c, cell::IG4EY.number, pitch_4d + 600, std::min(glideslope, lateral));
    const double height = largest(r, c, cell::IG4EH.number, pitch_4d + 600, glideslope);
    UNSCOPED_INFO(fmt::format("{} {}: 4D from {:.2f} s, glide slope {:.2f} s, lateral MLS {:.2f} s, flare {:.2f} s; "
                              "largest cross-track {:.1f} ft, height {:.1f} ft; touchdown x {:.1f} ft, y {:.1f} ft, "
                              "sink {:.2f} ft/s at {:.2f} s",
                              example, c.name, static_cast<double>(pitch_4d) * r.frame_s,
                              static_cast<double>(glideslope) * r.frame_s, static_cast<double>(lateral) * r.frame_s,
                              static_cast<double>(flare) * r.frame_s, cross, height, c.touchdown.x_ft, c.touchdown.y_ft,
                              c.touchdown.sink_rate_fps, c.touchdown.time_s));
    CHECK(cross < bounds.cross_ft);
    CHECK(height < bounds.height_ft);
    // Controlled flight in 4D: the backside's elevator holds the 4D speed (docs/ap4d.md, "The
    // backside"), no stall (the flaps-40 power-off stall is 65 kt; the frontside law stalled at 104 s,
    // theta to -51 deg).
    const std::size_t approach = std::min(glideslope, lateral);
    CHECK(lowest(c, "airspeed", pitch_4d, approach) > 60);
    CHECK(lowest(c, "theta", pitch_4d, approach) > -18);  // the pitch command limit ITHCML 15 deg
    REQUIRE(c.touchdown.occurred);
    CHECK(c.touchdown.x_ft >= kZoneStartFt);
    CHECK(c.touchdown.x_ft <= kZoneEndFt);
    CHECK(std::abs(c.touchdown.y_ft) < 30);
    // The first wheel on the runway (the nose wheel, at a negative pitch attitude) lands too.
    REQUIRE(c.first_contact.occurred);
    CHECK(c.first_contact.x_ft >= kZoneStartFt);
    CHECK(c.first_contact.sink_rate_fps < kSinkLimitFps);
    // The fixed forms are stopped by INPUT's cut-off IZ while they float a few tenths of a foot above
    // the runway, still rising (docs/ap4d.md, "The full-auto flight"): no sink at the stop.
    CHECK(c.touchdown.sink_rate_fps > -1);
    CHECK(c.touchdown.sink_rate_fps < kSinkLimitFps);
  }
  // The verdict's touchdowns: every pair within the example's [tolerance] touchdown (the float form's
  // against the others', derived in the example), fixed and 1819A exactly; and in mode both the lockstep
  // cells of fixed and 1819A to the bit.
  REQUIRE(s.mode == CompareMode::both);
  const nlohmann::json doc = comparison_document(r);
  REQUIRE(doc["touchdown_divergence"].size() == 3);
  for (const auto& t : doc["touchdown_divergence"]) {
    INFO(t.dump());
    CHECK(t["judged"] == true);
    CHECK(t["pass"] == true);
  }
  std::size_t exact = 0;
  for (const auto& d : doc["divergence"])
    if ((d["a"] == "fixed" && d["b"] == "1819") || (d["a"] == "1819" && d["b"] == "fixed")) {
      INFO(d["name"]);
      CHECK(d["max_abs"] == 0.0);
      CHECK(d["pass"] == true);
      ++exact;
    }
  CHECK(exact == r.cells.size());
  // The three-way verdict: every lockstep cell within its bound or explained, the trajectories in the
  // air within the example's measured [tolerance] trajectory (docs/harness.md, "Trajectory tolerances").
  INFO(doc["verdict"]["failures"].dump(1));
  CHECK(doc["verdict"]["pass"] == true);
}

// AP4DLT's float form with the cross-track rate's sign reversed, as a slip would write it: the command
// adds K_ydot IG4EYD where the law subtracts it (the bank limit kept).
void reversed_rate_ap4dlt(FloatBlock c) {
  avionics_float::ap4dlt(c);
  if (at(c, cell::IRMODE) != avionics_fixed::fourd::kFullAuto || at(c, cell::IAPEN) == 0) return;
  const double rate_term = at(c, cell::IKG4YD) * avionics_float::limited(at(c, cell::IG4EYD), 200.0);
  at(c, cell::IPHCOM) = avionics_float::limited(at(c, cell::IPHCOM) + 2 * rate_term, at(c, cell::IPHHDL));
}

// G4DBEG's float form taking V**2 / g R for the reference bank itself, the small-angle slip (tan phi for
// phi: 0.85 deg more at 20 deg of bank).
void small_angle_bank_g4dbeg(FloatBlock c) {
  avionics_float::g4dbeg(c);
  if (at(c, cell::IG4PHR) == 0) return;
  at(c, cell::IG4PHR) = std::tan(at(c, cell::IG4PHR) * std::numbers::pi / 180) * 180 / std::numbers::pi;
}

bool fails_on(const nlohmann::json& doc, const std::string& cell) {
  for (const auto& f : doc["verdict"]["failures"])
    if (f.get<std::string>().rfind(cell + " differs between fixed and float", 0) == 0) return true;
  return false;
}

// Whether the lockstep comparison of an example's first `duration_s` fails on `cell`: with the program
// as it is, and with one routine's float form replaced by a slip.
std::pair<bool, bool> lockstep_fails_on(const std::string& example, double duration_s, std::string_view routine,
                                        void (*slip)(FloatBlock), const std::string& cell) {
  Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/" + example);
  s.mode = CompareMode::lockstep;
  s.duration_s = duration_s;
  harness::Program program = stoland::program();
  for (RoutineSpec& r : program.routines)
    if (r.name == routine) r.floating = slip;
  return {fails_on(comparison_document(run(stoland::program(), s)), cell), fails_on(comparison_document(run(program, s)), cell)};
}

}  // namespace

TEST_CASE("full auto from the Example 4 TACAN-region state lands in every form", "[full-auto]") {
  lands("full-auto-tacan.toml", {550, 150});
}

// Issue 8's second scenario: a gust brings it to the flare at 76 kt (docs/ap4d.md, "The full-auto
// flight"); the nose wheel meets the runway first, at 4.7 ft/s.
TEST_CASE("full auto from the Example 5 MLS-region state lands in every form", "[full-auto]") {
  lands("full-auto-mls.toml", {200, 100});  // 149 ft and 56 ft are flown
}

// Without the flare's pitch feed-forward (IFLFF 0, the flare as it was before it) the MLS start's nose
// wheel meets the runway at 6.4 ft/s, and its mains 42 ft past the touchdown zone.
TEST_CASE("without the flare's pitch feed-forward the MLS start lands nose wheel first too hard", "[full-auto]") {
  Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/full-auto-mls.toml");
  s.configs = {Configuration::uniform(Form::fixed)};
  s.mode = CompareMode::independent;
  s.cells.push_back({"IFLFF", 0, {}});
  const RunResult r = run(stoland::program(), s);
  const ConfigRun& c = r.configs.front();
  REQUIRE(c.first_contact.occurred);
  CHECK(c.first_contact.nose_first);
  CHECK(c.first_contact.sink_rate_fps > kSinkLimitFps);
  CHECK(c.touchdown.x_ft > kZoneEndFt);
}

// The derived closed-loop bounds stay tight enough to catch a slip in a float form: with AP4DLT's rate
// term reversed the lockstep comparison of the MLS start fails on IPHCOM within seconds of FULL AUTO.
TEST_CASE("a sign error in the float 4D lateral law fails the lockstep verdict", "[full-auto]") {
  const auto [good, bad] = lockstep_fails_on("full-auto-mls.toml", 10, "AP4DLT", &reversed_rate_ap4dlt, "IPHCOM");
  CHECK_FALSE(good);
  CHECK(bad);
}

// G4DBEG's reference bank carries only what IVGNAV's difference explains (Tolerance::carried): with the
// float form's bank the small-angle slip the lockstep comparison of the TACAN start fails on IG4PHR in
// its first turn (from 29.8 s), where the right form passes.
TEST_CASE("a slip in the float 4D guidance's reference bank fails the lockstep verdict", "[full-auto]") {
  const auto [good, bad] = lockstep_fails_on("full-auto-tacan.toml", 45, "G4DBEG", &small_angle_bank_g4dbeg, "IG4PHR");
  CHECK_FALSE(good);
  CHECK(bad);
}
