// The lateral MLS approach (docs/approach.md, "Lateral approach: RMLS, LOCT, DECRAB") in its three
// forms: LOCT's signs and gains (right of the centre line banks left), LATINT called with the
// report's IHRNAV/5-degree rule, the bank limits, RMLS's intercept capture, DECRAB's rudder to the
// runway heading, APEXEC's arm and engage; and the closed loop: the glide-slope-and-flare flight
// started 200 ft right of the centre line captures, tracks and lands on it, aligned; the example
// itself on the line; the offset flight in a crosswind, decrabbed.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/program.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace mode = sharp::avionics_fixed::mode;

namespace {

constexpr double kSet = -1;
constexpr double kDegLsb = 1.0 / 360;

// LOCT or RMLS in its three forms: the listing equals the fixed form in every cell (run() REQUIREs
// it), the float form within the declared LSBs (program_locapp.cpp: 4 counts of IPHCOM).
Ran frame(Emulated& emulated, std::string_view routine, const Block& in) {
  Ran r = run(emulated, routine, in);
  CHECK(r.float_at(cell::IPHCOM.number) == Approx(r.at(cell::IPHCOM.number)).margin(4 * kDegLsb + 1e-9));
  CHECK(r.float_at(cell::IDLRAP.number) == Approx(r.at(cell::IDLRAP.number)).margin(kDegLsb + 1e-9));
  return r;
}

// Tracking (the deviation valid, from the navigation estimate) at 300 ft with BLOCK DATA's gains.
Block tracking(double deviation_ft, double rate_fps) {
  Block b = block_data();
  set(b, cell::ILCVLD.number, kSet);
  set(b, cell::IHRNAV.number, kSet);
  set(b, cell::ILCDEV.number, deviation_ft);
  set(b, cell::IYDNAV.number, rate_fps);
  set(b, cell::IHCG.number, 300);
  return b;
}

// RMLS with the autopilot on, the navigation filter initialised, in lateral mode `lateral`.
Block approaching(double lateral, double y_ft, double rate_fps) {
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IRMODE.number, lateral);
  set(b, cell::INAVIN.number, kSet);
  set(b, cell::IYNAV.number, y_ft);
  set(b, cell::IYDNAV.number, rate_fps);
  set(b, cell::IHCG.number, 300);
  return b;
}

double gain(const auto& c) { return physical(block_data(), c.number); }

}  // namespace

TEST_CASE("LOCT banks toward the centre line with gnc-notes C9's gains", "[locapp]") {
  Emulated emulated;
  const double k_y = gain(cell::IKLCY), k_ydot = gain(cell::IKLCYD);
  REQUIRE(k_y == Approx(0.03).margin(1e-6));
  REQUIRE(k_ydot == Approx(0.8).margin(1e-3));
  // Right of the centre line (+y): bank left; left of it: bank right; moving right: bank left.
  CHECK(frame(emulated, "LOCT", tracking(100, 0)).at(cell::IPHCOM.number) == Approx(-k_y * 100).margin(2 * kDegLsb));
  CHECK(frame(emulated, "LOCT", tracking(-100, 0)).at(cell::IPHCOM.number) == Approx(k_y * 100).margin(2 * kDegLsb));
  CHECK(frame(emulated, "LOCT", tracking(0, 10)).at(cell::IPHCOM.number) == Approx(-k_ydot * 10).margin(2 * kDegLsb));
  // Closing on the line at the rate the deviation term asks for: wings level.
  const double balanced = -k_y * 100 / k_ydot;
  CHECK(std::abs(frame(emulated, "LOCT", tracking(100, balanced)).at(cell::IPHCOM.number)) < 0.1);
}

TEST_CASE("LOCT's bank limits: the heading modes' 25 deg, 5 deg below 20 ft of wheel height", "[locapp]") {
  Emulated emulated;
  const double limit = gain(cell::IPHHDL), low_limit = gain(cell::ILCPHL);
  REQUIRE(low_limit == 5);
  CHECK(frame(emulated, "LOCT", tracking(1500, 0)).at(cell::IPHCOM.number) == Approx(-limit));
  Block low = tracking(1500, 0);
  set(low, cell::IHCG.number, 20);  // wheels 12 ft up (IZ = -8 ft)
  CHECK(frame(emulated, "LOCT", low).at(cell::IPHCOM.number) == Approx(-low_limit));
  // Not valid: wings level, the integrator stopped.
  Block invalid = tracking(100, 0);
  set(invalid, cell::ILCVLD.number, 0);
  set(invalid, cell::IDZG5.number, 1);
  const Ran r = frame(emulated, "LOCT", invalid);
  CHECK(r.at(cell::IPHCOM.number) == 0);
  CHECK(r.at(cell::IDZG5.number) == 0);
}

TEST_CASE("LOCT calls LATINT: the integral within 5 deg of bank and with IHRNAV only", "[locapp]") {
  Emulated emulated;
  const double k_i = gain(cell::ILATD1), k_out = gain(cell::ILATD2);
  // 100 ft right: 3 deg of bank, within 5: LATINT stores the increment -K_i e (deg of IZG5 per frame).
  const Ran within = frame(emulated, "LOCT", tracking(100, 0));
  CHECK(within.at(cell::IDZG5.number) == Approx(-k_i * 100).margin(kDegLsb));
  CHECK(within.at(cell::IDZG5.number) < 0);
  // 200 ft right: 6 deg of bank, beyond 5: no integration.
  CHECK(frame(emulated, "LOCT", tracking(200, 0)).at(cell::IDZG5.number) == 0);
  // Without IHRNAV (the raw azimuth): no integration.
  Block raw = tracking(100, 0);
  set(raw, cell::IHRNAV.number, 0);
  CHECK(frame(emulated, "LOCT", raw).at(cell::IDZG5.number) == 0);
  // The integrator's output: IZG5 ILATD2 added to the command.
  Block integrated = tracking(0, 0);
  set(integrated, cell::IZG5.number, -10);
  CHECK(frame(emulated, "LOCT", integrated).at(cell::IPHCOM.number) == Approx(-10 * k_out).margin(kDegLsb));
  // The FORTRAN's IAL is LATINT's argument, and the cell is left as it was (the listing's register).
  Block marked = tracking(100, 0);
  set(marked, cell::IAL.number, 7);
  CHECK(frame(emulated, "LOCT", marked).at(cell::IAL.number) == 7);
}

TEST_CASE("RMLS captures by C9's intercept test while armed, and only then", "[locapp]") {
  Emulated emulated;
  auto captured = [&](double y_ft, double rate_fps) {
    Block b = approaching(mode::kHeadingHold, y_ft, rate_fps);
    set(b, cell::ILCARM.number, kSet);
    const Ran r = frame(emulated, "RMLS", b);
    CHECK(r.at(cell::ILCDEV.number) == Approx(y_ft).margin(4));
    CHECK(r.at(cell::ILCVLD.number) == kSet);
    CHECK(r.at(cell::IHRNAV.number) == kSet);
    CHECK(r.at(cell::ILCARM.number) == (r.at(cell::ILCPFG.number) != 0 ? 0 : kSet));
    return r.at(cell::ILCPFG.number) != 0;
  };
  // Closing at 31 ft/s (15 deg at 72 kt): reach 31^2/23.5 + 2 x 31 + 20 = 123 ft.
  CHECK_FALSE(captured(200, -31));
  CHECK(captured(116, -31));
  CHECK(captured(-116, 31));
  CHECK_FALSE(captured(-200, 31));
  // Parallel: the 20 ft band; opening: the band only.
  CHECK(captured(16, 0));
  CHECK_FALSE(captured(32, 0));
  CHECK_FALSE(captured(100, 31));
  // Not armed, or the autopilot off: no capture.
  Block idle = approaching(mode::kHeadingHold, 0, 0);
  CHECK(frame(emulated, "RMLS", idle).at(cell::ILCPFG.number) == 0);
  set(idle, cell::ILCARM.number, kSet);
  set(idle, cell::IAPEN.number, 0);
  set(idle, cell::ILCPFG.number, kSet);
  const Ran off = frame(emulated, "RMLS", idle);
  CHECK(off.at(cell::ILCPFG.number) == 0);
  CHECK(off.at(cell::ILCARM.number) == kSet);  // the arm waits for the autopilot, as APEXEC's do
}

TEST_CASE("RMLS: the deviation from the MLS azimuth when the filter is not initialised", "[locapp]") {
  Emulated emulated;
  Block b = approaching(mode::kHeadingHold, 500, 0);
  set(b, cell::INAVIN.number, 0);
  set(b, cell::IMLSOK.number, kSet);
  set(b, cell::IDMMLS.number, 6000);
  set(b, cell::ITANAZ.number, 0.02);
  const Ran r = frame(emulated, "RMLS", b);
  CHECK(r.at(cell::ILCDEV.number) == Approx(physical(b, cell::IYMAZ.number) + 120).margin(4));
  CHECK(r.at(cell::ILCVLD.number) == kSet);
  CHECK(r.at(cell::IHRNAV.number) == 0);
  set(b, cell::IMLSOK.number, 0);
  CHECK(frame(emulated, "RMLS", b).at(cell::ILCVLD.number) == 0);
}

TEST_CASE("DECRAB below its height: the rudder yaws the heading to the runway's", "[locapp]") {
  Emulated emulated;
  const double k = gain(cell::IKRDCB), runway = physical(block_data(), cell::IRWHDG.number);
  REQUIRE(k == 2);
  auto decrabbing = [&](double height_ft, double heading_deg) {
    Block b = approaching(mode::kLateralMls, 0, 0);
    set(b, cell::ILCPFG.number, kSet);
    set(b, cell::IHCG.number, height_ft);
    set(b, cell::IPSIA.number, std::fmod(runway + heading_deg + 360, 360));
    return frame(emulated, "RMLS", b);
  };
  // Above 40 ft of wheel height: no decrab, no rudder term.
  const Ran high = decrabbing(60, 5);
  CHECK(high.at(cell::IDCRAB.number) == 0);
  CHECK(high.at(cell::IDLRAP.number) == 0);
  // Below: the nose 5 deg right of the runway gets 10 deg of nose-left rudder; 3 deg left, 6 right.
  const Ran right = decrabbing(40, 5);
  CHECK(right.at(cell::IDCRAB.number) == kSet);
  CHECK(right.at(cell::IDLRAP.number) == Approx(-k * 5).margin(2 * kDegLsb));
  CHECK(decrabbing(30, -3).at(cell::IDLRAP.number) == Approx(k * 3).margin(2 * kDegLsb));
  // The error is limited to 15 deg before the gain.
  CHECK(decrabbing(30, 40).at(cell::IDLRAP.number) == Approx(-k * 15).margin(2 * kDegLsb));
}

TEST_CASE("APEXEC: the MLS button arms the lateral MLS mode, its capture engages 14, the go-around clears it",
          "[locapp]") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IONSTB.number, -1);
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::IRMODE.number, mode::kHeadingHold);
  set(b, cell::IPARM.number, mode::kGlideslope);
  Ran r = run(emulated, "APEXEC", b);
  CHECK(r.at(cell::IPMODE.number) == mode::kGlideslope);
  CHECK(r.at(cell::ILCARM.number) == kSet);
  CHECK(r.at(cell::IRMODE.number) == mode::kHeadingHold);  // armed: the heading mode flies the intercept
  Block captured = r.fixed;
  set(captured, cell::ILCPFG.number, kSet);
  set(captured, cell::ILCARM.number, 0);
  r = run(emulated, "APEXEC", captured);
  CHECK(r.at(cell::IRMODE.number) == mode::kLateralMls);
  Block go_around = r.fixed;
  set(go_around, cell::IGAARM.number, kSet);
  r = run(emulated, "APEXEC", go_around);
  CHECK(r.at(cell::IRMODE.number) == mode::kGoAround);
  CHECK(r.at(cell::ILCPFG.number) == 0);
  CHECK(r.at(cell::ILCARM.number) == 0);
  // A lateral press replaces it.
  Block pressed = captured;
  set(pressed, cell::IRARM.number, mode::kHeadingSelect);
  r = run(emulated, "APEXEC", pressed);
  CHECK(r.at(cell::IRMODE.number) == mode::kHeadingSelect);
  CHECK(r.at(cell::ILCPFG.number) == 0);
}

namespace {

using namespace sharp::harness;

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

// The trajectory's heading (deg from the runway axis) at the last recorded frame.
double last_heading(const ConfigRun& c) {
  const auto psi = static_cast<std::size_t>(
      std::find_if(kTrajectory.begin(), kTrajectory.end(), [](const TrajectoryVariable& v) { return v.name == "psi"; }) -
      kTrajectory.begin());
  return c.trajectory[(c.frames - 1) * kTrajectory.size() + psi];
}

// docs/approach.md, "Lateral approach": examples/guidance/glideslope-flare.toml from 500 ft on the
// path, 200 ft right of the centre line on a 15 deg intercept heading (heading hold flies it until
// the capture); LIB.GLID's PAMLS (no below-600-ft check) so that the glide slope arms too. Trimmed in
// the example's headwind, it lands about 60 s after the start: 75 s leaves the cut-off room.
Scenario offset_approach() {
  Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/glideslope-flare.toml");
  s.trim.height_ft = 500;
  s.trim.x_ft = -500 / std::tan(6 * 3.14159265358979 / 180);
  s.trim.y_ft = 200;
  s.trim.psi_deg = -15;
  s.duration_s = 75;
  s.cells.push_back({"IGSMNH", 0, {}});
  return s;
}

// The drift angle that holds the ground track along the runway at a height: the scenario's
// crosswind there over the airspeed (the trajectory's calibrated one: within 0.1 % of the true
// airspeed near the ground).
double drift_deg(const Scenario& s, double height_ft, double airspeed_kt) {
  return aircraft::deg(std::asin(std::abs(mean_wind_fps(s, height_ft).y()) / (airspeed_kt * aircraft::kFpsPerKt)));
}

constexpr double kCentreLineFt = 30, kAlignedDeg = 2, kSinkLimitFps = 5;
// Float against fixed: the laws' declared counts over a 60 s flight (docs/approach.md).
constexpr double kFloatYFt = 5, kFloatHeadingDeg = 0.5;

}  // namespace

TEST_CASE("started 200 ft right of the centre line, the lateral MLS mode captures and lands on it aligned",
          "[locapp]") {
  const RunResult r = run(stoland::program(), offset_approach());
  const std::size_t n = r.cells.size();
  const std::size_t rmode = column(r, cell::IRMODE.number), decrab = column(r, cell::IDCRAB.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    std::size_t engaged = c.frames;
    for (std::size_t k = 0; k < c.frames && engaged == c.frames; ++k)
      if (c.at(k, rmode, n) == mode::kLateralMls) engaged = k;
    REQUIRE(engaged < c.frames);
    CHECK(engaged > 10);  // armed with the MLS button, then captured on the intercept
    for (std::size_t k = engaged; k < c.frames; ++k) CHECK(c.at(k, rmode, n) == mode::kLateralMls);
    CHECK(c.at(c.frames - 1, decrab, n) == kSet);
    REQUIRE(c.touchdown.occurred);
    INFO(fmt::format("touchdown x {:.1f} ft, y {:.1f} ft, sink {:.2f} ft/s, heading {:.2f} deg, t {:.2f} s",
                     c.touchdown.x_ft, c.touchdown.y_ft, c.touchdown.sink_rate_fps, last_heading(c),
                     c.touchdown.time_s));
    CHECK(std::abs(c.touchdown.y_ft) <= kCentreLineFt);
    CHECK(std::abs(last_heading(c)) <= kAlignedDeg);
    CHECK(c.touchdown.sink_rate_fps < kSinkLimitFps);
    CHECK(c.touchdown.x_ft >= 0);
  }
  const ConfigRun& fixed = config(r, "fixed");
  const ConfigRun& emulated = config(r, "1819");
  const ConfigRun& floating = config(r, "float");
  REQUIRE(fixed.frames == emulated.frames);
  CHECK(fixed.bits == emulated.bits);
  CHECK(fixed.trajectory == emulated.trajectory);
  CHECK(std::abs(floating.touchdown.y_ft - fixed.touchdown.y_ft) <= kFloatYFt);
  CHECK(std::abs(last_heading(floating) - last_heading(fixed)) <= kFloatHeadingDeg);
}

TEST_CASE("the glide slope and flare scenario flies the lateral MLS mode from the MLS button to touchdown",
          "[locapp]") {
  // examples/guidance/glideslope-flare.toml starts on the centre line on the runway heading: the MLS
  // button arms the lateral mode beside the glide slope, the 20 ft band captures it at once.
  const RunResult r =
      run(stoland::program(), load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/glideslope-flare.toml"));
  const std::size_t n = r.cells.size(), rmode = column(r, cell::IRMODE.number);
  constexpr double kOnTheLineFt = 10, kAlongDeg = 1;
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    std::size_t engaged = c.frames;
    for (std::size_t k = 0; k < c.frames && engaged == c.frames; ++k)
      if (c.at(k, rmode, n) == mode::kLateralMls) engaged = k;
    CHECK(engaged < 20);  // the press in the tenth cycle, the capture and the engagement a frame each
    REQUIRE(c.touchdown.occurred);
    INFO(fmt::format("touchdown x {:.1f} ft, y {:.1f} ft, sink {:.2f} ft/s, heading {:.2f} deg, t {:.2f} s",
                     c.touchdown.x_ft, c.touchdown.y_ft, c.touchdown.sink_rate_fps, last_heading(c),
                     c.touchdown.time_s));
    CHECK(std::abs(c.touchdown.y_ft) <= kOnTheLineFt);
    CHECK(std::abs(last_heading(c)) <= kAlongDeg);
  }
}

TEST_CASE("in a crosswind DECRAB takes the crab out below 40 ft while LOCT holds the centre line", "[locapp]") {
  // The offset flight with the STOLAND wind from 30 deg right of the runway: 7.5 kt across at 20 ft,
  // the aircraft crabbed into it by the wind's drift angle on the final (7.1 deg at the decrab height).
  Scenario s = offset_approach();
  s.environment.wind_from_deg = 30;
  const RunResult r = run(stoland::program(), s);
  const std::size_t n = r.cells.size(), decrab = column(r, cell::IDCRAB.number);
  const auto variable = [](std::string_view name) {
    return static_cast<std::size_t>(
        std::find_if(kTrajectory.begin(), kTrajectory.end(), [&](const TrajectoryVariable& v) { return v.name == name; }) -
        kTrajectory.begin());
  };
  const std::size_t psi = variable("psi"), height = variable("height"), airspeed = variable("airspeed");
  constexpr double kDecrabbedDeg = 2.5;
  // The heading is the track's drift angle plus the sideslip of the bank LOCT holds against the
  // crosswind's shear (0.5..1 deg) and its weave (+-0.3 deg): docs/approach.md, "Lateral approach".
  constexpr double kCrabFromDriftDeg = 1;
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    std::size_t from = c.frames;
    for (std::size_t k = 0; k < c.frames && from == c.frames; ++k)
      if (c.at(k, decrab, n) != 0) from = k;
    REQUIRE(from < c.frames);
    const double* at_decrab = &c.trajectory[from * kTrajectory.size()];
    const double crab = at_decrab[psi], drift = drift_deg(s, at_decrab[height], at_decrab[airspeed]);
    REQUIRE(c.touchdown.occurred);
    INFO(fmt::format("crab {:.2f} deg at the decrab height (drift {:.2f} deg), {:.2f} deg at touchdown; y {:.1f} ft, "
                     "sink {:.2f} ft/s",
                     crab, drift, last_heading(c), c.touchdown.y_ft, c.touchdown.sink_rate_fps));
    CHECK(drift > 2 * kDecrabbedDeg);
    CHECK(std::abs(std::abs(crab) - drift) <= kCrabFromDriftDeg);
    CHECK(std::abs(last_heading(c)) <= kDecrabbedDeg);
    CHECK(std::abs(c.touchdown.y_ft) <= kCentreLineFt);
    CHECK(c.touchdown.sink_rate_fps < kSinkLimitFps);
  }
  CHECK(config(r, "fixed").bits == config(r, "1819").bits);
}
