// The MLS approach in the closed loop (docs/approach.md): examples/guidance/glideslope-flare.toml, the
// glide slope from 632 ft on -6 deg with the STOLAND wind to touchdown in all three forms, its steady
// start trimmed in that wind, PAMLS's below-600-ft check with and without LIB.GLID's version, and the
// example's three-way verdict (mode both) with its measured trajectory tolerances.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/block.hpp"
#include "avionics-float/locapp.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;
namespace cell = sharp::stl;
namespace mode = sharp::avionics_fixed::mode;

namespace {

// docs/approach.md, "Validation": the touchdown zone from the threshold (the EL2 antenna's x) to
// 600 ft past it, the sink rate below the 5 ft/s, and the float form's declared tolerances
// against the fixed one.
constexpr double kZoneStartFt = 0, kZoneEndFt = 600, kSinkLimitFps = 5;
constexpr double kFloatTouchdownXFt = 25, kFloatSinkFps = 0.5, kFloatTimeS = 0.2;

std::size_t column(const RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

Scenario glideslope_flare() {
  return load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/glideslope-flare.toml");
}

const ConfigRun& config(const RunResult& r, const std::string& name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const ConfigRun& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

// The frame the vertical mode word first holds `number`, or the frame count if it never does.
std::size_t first_frame_in(const RunResult& r, const ConfigRun& c, double number) {
  const std::size_t pmode = column(r, cell::IPMODE.number), n = r.cells.size();
  for (std::size_t k = 0; k < c.frames; ++k)
    if (c.at(k, pmode, n) == number) return k;
  return c.frames;
}

// RMLS's float form with LOCT's cross-rate term reversed, as a slip would write it: the command adds
// K_ydot IYDNAV where the law subtracts it (the bank limit kept).
void reversed_rate_rmls(FloatBlock c) {
  avionics_float::rmls(c);
  if (at(c, cell::IRMODE) != mode::kLateralMls || at(c, cell::IAPEN) == 0 || at(c, cell::ILCVLD) == 0) return;
  const double rate_term = at(c, cell::IKLCYD) * avionics_float::limited(at(c, cell::IYDNAV), 50.0);
  at(c, cell::IPHCOM) = avionics_float::limited(at(c, cell::IPHCOM) + 2 * rate_term, at(c, cell::IPHHDL));
}

}  // namespace

TEST_CASE("glide slope and flare from 632 ft in the STOLAND wind land in the zone in every form",
          "[approach]") {
  const RunResult r = run(stoland::program(), glideslope_flare());
  const std::size_t n = r.cells.size();
  const std::size_t captured = column(r, cell::IGSCPD.number), pmode = column(r, cell::IPMODE.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    // The MLS button in the tenth cycle engages the glide slope; PAMLS arms above 600 ft and captures.
    const std::size_t glideslope = first_frame_in(r, c, mode::kGlideslope);
    REQUIRE(glideslope < 20);
    REQUIRE(glideslope + 1 < c.frames);
    CHECK(c.at(glideslope + 1, captured, n) != 0);
    // The flare follows the glide slope, and nothing else engages on the way down.
    const std::size_t flare = first_frame_in(r, c, mode::kFlare);
    REQUIRE(flare < c.frames);
    for (std::size_t k = glideslope; k < c.frames; ++k) {
      const double m = c.at(k, pmode, n);
      CHECK((k < flare ? m == mode::kGlideslope : m == mode::kFlare));
    }
    // Touchdown: the run ends at INPUT's cut-off IZ, on the main wheels, in the zone, below 5 ft/s.
    REQUIRE(c.touchdown.occurred);
    CHECK(c.stop.find("stop height") != std::string::npos);
    CHECK(c.touchdown.x_ft >= kZoneStartFt);
    CHECK(c.touchdown.x_ft <= kZoneEndFt);
    CHECK(c.touchdown.sink_rate_fps > 0);
    CHECK(c.touchdown.sink_rate_fps < kSinkLimitFps);
    CHECK(c.touchdown.time_s > static_cast<double>(flare) * r.frame_s);
    // The nose wheel meets the runway first (the flare ends nose-low), below 5 ft/s too.
    REQUIRE(c.first_contact.occurred);
    CHECK(c.first_contact.x_ft >= kZoneStartFt);
    CHECK(c.first_contact.sink_rate_fps < kSinkLimitFps);
  }
}

// gnc-notes C9's pitch feed-forward: IFLFFC rises IFLFFR (0.1 deg) a frame from the flare's first
// frame to IFLFF (2 deg) and holds there; before the flare it is 0.
TEST_CASE("the flare's pitch feed-forward ramps 2 deg over its first second, in every form", "[approach]") {
  const RunResult r = run(stoland::program(), glideslope_flare());
  const std::size_t n = r.cells.size(), ramp = column(r, cell::IFLFFC.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    const std::size_t flare = first_frame_in(r, c, mode::kFlare);
    REQUIRE(flare + 30 < c.frames);
    CHECK(c.at(flare - 1, ramp, n) == 0);
    for (std::size_t k = 0; k < 30; ++k)
      CHECK(c.at(flare + k, ramp, n) == Approx(std::min(0.1 * static_cast<double>(k + 1), 2.0)).margin(1e-9));
  }
}

// docs/aircraft-model.md, "The ground attitude": the example's flare ends nose-low (theta -2.4 deg at
// the nose wheel's contact); with the nose wheel 1.46 ft higher, a 3 deg nose-up ground attitude, the
// mains meet the runway first.
TEST_CASE("with a nose-up ground attitude the glide-slope example lands on its mains first", "[approach]") {
  Scenario s = glideslope_flare();
  s.configs = {Configuration::uniform(Form::fixed)};
  s.mode = CompareMode::independent;
  const RunResult level = run(stoland::program(), s);
  s.aircraft.nose_wheel_z_ft = 8 - (25.42 + 2.5) * std::tan(3 * 3.14159265358979 / 180);
  const RunResult nose_up = run(stoland::program(), s);
  REQUIRE(level.configs.front().first_contact.occurred);
  REQUIRE(nose_up.configs.front().first_contact.occurred);
  CHECK(level.configs.front().first_contact.nose_first);
  CHECK_FALSE(nose_up.configs.front().first_contact.nose_first);
  CHECK(nose_up.configs.front().touchdown.sink_rate_fps < kSinkLimitFps);
}

TEST_CASE("trimmed in its wind the glide slope starts steady: no balloon, the pitch command inside its limit",
          "[approach]") {
  // Trimmed in still air the wind met the aircraft as a 25 kt step: a 7 ft balloon and ITHCOM at its
  // -15 deg limit for 11 s (docs/approach.md, "Validation"). A foot allows the trim's residue.
  constexpr double kBalloonFt = 1;
  const RunResult r = run(stoland::program(), glideslope_flare());
  const std::size_t n = r.cells.size();
  const std::size_t command = column(r, cell::ITHCOM.number), limit = column(r, cell::ITHCML.number);
  const auto height = static_cast<std::size_t>(
      std::find_if(kTrajectory.begin(), kTrajectory.end(), [](const TrajectoryVariable& v) { return v.name == "height"; }) -
      kTrajectory.begin());
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    REQUIRE(c.frames > 0);
    double highest_ft = c.trajectory[height], margin_deg = c.at(0, limit, n);
    for (std::size_t k = 0; k < c.frames; ++k) {
      highest_ft = std::max(highest_ft, c.trajectory[k * kTrajectory.size() + height]);
      margin_deg = std::min(margin_deg, c.at(k, limit, n) - std::abs(c.at(k, command, n)));
    }
    INFO(fmt::format("highest {:.1f} ft from {:.1f} ft; the pitch command's least margin {:.2f} deg", highest_ft,
                     c.trajectory[height], margin_deg));
    CHECK(highest_ft - c.trajectory[height] <= kBalloonFt);
    CHECK(margin_deg > 0);
  }
}

TEST_CASE("the glide slope and flare: fixed and 1819A identical in every cell, float within its tolerances",
          "[approach]") {
  const RunResult r = run(stoland::program(), glideslope_flare());
  const ConfigRun& fixed = config(r, "fixed");
  const ConfigRun& emulated = config(r, "1819");
  const ConfigRun& floating = config(r, "float");
  REQUIRE(fixed.frames == emulated.frames);
  CHECK(fixed.bits == emulated.bits);
  CHECK(fixed.trajectory == emulated.trajectory);
  CHECK(fixed.touchdown.x_ft == emulated.touchdown.x_ft);
  CHECK(fixed.touchdown.sink_rate_fps == emulated.touchdown.sink_rate_fps);
  CHECK(std::abs(floating.touchdown.x_ft - fixed.touchdown.x_ft) <= kFloatTouchdownXFt);
  CHECK(std::abs(floating.touchdown.sink_rate_fps - fixed.touchdown.sink_rate_fps) <= kFloatSinkFps);
  CHECK(std::abs(floating.touchdown.time_s - fixed.touchdown.time_s) <= kFloatTimeS);
}

TEST_CASE("PAMLS turns the glide slope off when armed below 600 ft, LIB.GLID's version does not",
          "[approach]") {
  // Section 4.3 (9): started on the path at 500 ft, the MLS button gives IPMODE 14 for a frame, then
  // PAMLS's check turns it off (APEXEC: pitch attitude hold, 0). IGSMNH = 0 is the version of PAMLS
  // without the check, and the glide slope is captured.
  for (const double check_ft : {600.0, 0.0}) {
    Scenario s = glideslope_flare();
    s.trim.height_ft = 500;
    s.trim.x_ft = -500 / std::tan(6 * 3.14159265358979 / 180);
    s.duration_s = 3;
    s.cells.push_back({"IGSMNH", check_ft, {}});
    const RunResult r = run(stoland::program(), s);
    const std::size_t n = r.cells.size();
    const std::size_t pmode = column(r, cell::IPMODE.number), off = column(r, cell::IGSOFF.number);
    const std::size_t captured = column(r, cell::IGSCPD.number);
    for (const ConfigRun& c : r.configs) {
      INFO(fmt::format("{}, IGSMNH {} ft", c.name, check_ft));
      const std::size_t glideslope = first_frame_in(r, c, mode::kGlideslope);
      REQUIRE(glideslope + 2 < c.frames);
      const std::size_t last = c.frames - 1;
      if (check_ft > 0) {
        CHECK(c.at(glideslope, off, n) != 0);
        CHECK(c.at(glideslope + 1, pmode, n) == 0);
        CHECK(c.at(last, pmode, n) == 0);
        CHECK(c.at(last, captured, n) == 0);
      } else {
        CHECK(c.at(glideslope, off, n) == 0);
        CHECK(c.at(last, pmode, n) == mode::kGlideslope);
        CHECK(c.at(last, captured, n) != 0);
      }
    }
  }
}

// The example in mode both: the lockstep cells within their bounds or explained, the trajectories in
// the air within the example's [tolerance] trajectory (measured over the seeds 1975-1990:
// docs/harness.md, "Trajectory tolerances"), the touchdowns within [tolerance] touchdown. The measured
// tolerance stays a bound a real difference meets: the float flight's height set to the fixed one's
// plus 1.05 times it over the ten seconds before the first wheel contact fails the verdict; 0.95 times
// it does not.
TEST_CASE("the glide-slope example's three-way verdict passes, a height beyond its measured tolerance fails",
          "[approach]") {
  const Scenario s = glideslope_flare();
  REQUIRE(s.mode == CompareMode::both);
  RunResult r = run(stoland::program(), s);
  {
    const nlohmann::json doc = comparison_document(r);
    INFO(doc["verdict"]["failures"].dump(1));
    CHECK(doc["verdict"]["pass"] == true);
  }
  const auto find = [&](const std::string& name) -> ConfigRun& {
    const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const ConfigRun& c) { return c.name == name; });
    REQUIRE(it != r.configs.end());
    return *it;
  };
  ConfigRun& floating = find("float");
  const ConfigRun& fixed = find("fixed");
  REQUIRE(fixed.first_contact.occurred);
  REQUIRE(floating.first_contact.occurred);
  const auto v = static_cast<std::size_t>(
      std::find_if(kTrajectory.begin(), kTrajectory.end(), [](const TrajectoryVariable& t) { return t.name == "height"; }) -
      kTrajectory.begin());
  const double tolerance = s.tolerances.trajectory.at("height");
  const auto end = static_cast<std::size_t>(
      std::min(fixed.first_contact.time_s, floating.first_contact.time_s) / r.frame_s);
  const std::vector<double> flown = floating.trajectory;
  const auto fails_on_height = [&](double times) {
    floating.trajectory = flown;
    for (std::size_t k = end - 200; k < end; ++k)
      floating.trajectory[k * kTrajectory.size() + v] = fixed.trajectory[k * kTrajectory.size() + v] + times * tolerance;
    const nlohmann::json doc = comparison_document(r);
    for (const auto& f : doc["verdict"]["failures"])
      if (f.get<std::string>().rfind("trajectory height differs between fixed and float", 0) == 0) return true;
    return false;
  };
  CHECK(fails_on_height(1.05));
  CHECK_FALSE(fails_on_height(0.95));
}

// RMLS's bank command is judged by its own bound in its mode (Tolerance::writer_mode), not by the 4D
// law's that precedes it in the program: LOCT's one call's 134 counts plus what the deviation, the
// cross rate and LATINT's integral carry frame by frame. With the float cross-rate term reversed the
// lockstep comparison fails on IPHCOM; the right form passes (264 counts at 58.8 s).
TEST_CASE("a sign error in the float lateral MLS law fails the glide-slope example's lockstep verdict", "[approach]") {
  Scenario s = glideslope_flare();
  s.mode = CompareMode::lockstep;
  harness::Program program = stoland::program();
  for (RoutineSpec& r : program.routines)
    if (r.name == "RMLS") r.floating = &reversed_rate_rmls;
  const auto fails_on_bank = [](const nlohmann::json& doc) {
    for (const auto& f : doc["verdict"]["failures"])
      if (f.get<std::string>().rfind("IPHCOM differs between fixed and float", 0) == 0) return true;
    return false;
  };
  CHECK_FALSE(fails_on_bank(comparison_document(run(stoland::program(), s))));
  CHECK(fails_on_bank(comparison_document(run(program, s))));
}
