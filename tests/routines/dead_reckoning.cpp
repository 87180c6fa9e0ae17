// The loss of every navaid for 60 s in a steady wind (examples/navigation/dead-reckoning.toml,
// docs/navigation.md "Dead reckoning"), flown in the closed loop in all three forms: the outage
// reaches VLDNAV (dead reckoning over exactly the window, MLS again 2 s after it), AIRACC's air
// velocity plus the STOLAND wind is the aircraft's ground velocity, COMFIL's estimate drifts by what
// WIND's frozen estimate lacks of the wind, the comparison passes (the fixed form and the listing to
// the bit, float within the declared tolerances).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/wind.hpp"
#include "aircraft/units.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kOutageStart = 180, kOutageEnd = 240;

const harness::ConfigRun& config(const harness::RunResult& r, std::string_view name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const auto& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

std::size_t column(const harness::RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

std::size_t trajectory(std::string_view name) {
  const auto it = std::find_if(harness::kTrajectory.begin(), harness::kTrajectory.end(),
                               [&](const auto& v) { return v.name == name; });
  REQUIRE(it != harness::kTrajectory.end());
  return static_cast<std::size_t>(it - harness::kTrajectory.begin());
}

double flown(const harness::ConfigRun& c, std::size_t frame, std::string_view name) {
  return c.trajectory[frame * harness::kTrajectory.size() + trajectory(name)];
}

// The cells whose words differ between two configurations in any frame, named.
std::string differing_cells(const harness::RunResult& r, const harness::ConfigRun& a, const harness::ConfigRun& b) {
  std::string names;
  const std::size_t columns = r.cells.size();
  for (std::size_t j = 0; j < columns; ++j)
    for (std::size_t k = 0; k < std::min(a.frames, b.frames); ++k)
      if (a.bits[k * columns + j] != b.bits[k * columns + j]) {
        names += r.cell_names[j] + " (from " + std::to_string(static_cast<double>(k) * r.frame_s) + " s) ";
        break;
      }
  UNSCOPED_INFO("cells that differ: " << names);
  return names;
}

// The mean wind the aircraft flies in at `height_ft`, runway axes.
Eigen::Vector2d true_wind(const harness::Scenario& s, double height_ft) {
  const env::WindModel model(env::WindConfig::altitude_variable(env::stoland_wind(
                                 s.environment.wind_kt * aircraft::kFpsPerKt, s.environment.wind_from_deg / aircraft::kDegPerRad)),
                             env::stoland_airfield().runway_heading_mag_rad);
  return model.at(height_ft).wind_fps.head<2>();
}

struct Sample {
  double t, ex, ey, wx, wy;
};

// The estimate's error (IXNAV, IYNAV less the flown position) and WIND's estimate, each frame, as
// the configuration's COMFIL and WIND computed them in the frame.
std::vector<Sample> estimates(const harness::RunResult& r, const harness::ConfigRun& c) {
  const std::size_t columns = r.cells.size();
  const std::size_t x = column(r, cell::IXNAV.number), y = column(r, cell::IYNAV.number);
  const std::size_t wx = column(r, cell::IWNDX.number), wy = column(r, cell::IWNDY.number);
  std::vector<Sample> out;
  for (std::size_t k = 0; k < c.frames; ++k) {
    const double* row = &c.cells[k * columns];
    out.push_back({static_cast<double>(k) * r.frame_s, row[x] - flown(c, k, "x"), row[y] - flown(c, k, "y"), row[wx],
                   row[wy]});
  }
  return out;
}

const Sample& at_time(const std::vector<Sample>& s, double t) {
  const auto k = static_cast<std::size_t>(std::llround(t / 0.05));
  REQUIRE(k < s.size());
  return s[k];
}

}  // namespace

TEST_CASE("dead reckoning: 60 s without navaids in a steady wind, in every form", "[navigation][dead-reckoning]") {
  const harness::Scenario s = harness::load_scenario(std::string(SHARP_SOURCE_DIR) +
                                                     "/examples/navigation/dead-reckoning.toml");
  REQUIRE(s.environment.navaid_outage_s);
  CHECK((*s.environment.navaid_outage_s)[0] == kOutageStart);
  CHECK((*s.environment.navaid_outage_s)[1] == kOutageEnd);
  const harness::RunResult r = harness::run(program(), s);
  CHECK(differing_cells(r, config(r, "fixed"), config(r, "1819")).empty());
  {
    const nlohmann::json doc = harness::comparison_document(r);
    INFO(doc["verdict"].dump(1));
    CHECK(doc["verdict"]["pass"].get<bool>());
  }
  CHECK(config(r, "fixed").trajectory == config(r, "1819").trajectory);
  const std::size_t navsl = column(r, cell::INAVSL.number), drflg = column(r, cell::IDRFLG.number);
  const std::size_t vx = column(r, cell::IVXAIR.number), vy = column(r, cell::IVYAIR.number);
  const std::size_t columns = r.cells.size();
  for (const harness::ConfigRun& c : r.configs) {
    INFO("config " << c.name);
    REQUIRE(c.stop.empty());
    REQUIRE(c.frames == 5200);
    double worst_air = 0, worst_at = 0;
    for (std::size_t k = 0; k + 1 < c.frames; ++k) {
      const double t = static_cast<double>(k) * r.frame_s;
      const double selected = c.cells[k * columns + navsl];
      INFO("t " << t << " s");
      if (t >= 2.1 && t < kOutageStart) CHECK(selected == 2);
      if (t >= kOutageStart && t < kOutageEnd) {
        CHECK(selected == 0);
        CHECK(c.cells[k * columns + drflg] == -1);
      }
      if (t >= kOutageEnd + 2.1) CHECK(selected == 2);
      // AIRACC: the air velocity plus the mean wind is the ground velocity the aircraft flies.
      const Eigen::Vector2d ground{(flown(c, k + 1, "x") - flown(c, k, "x")) / r.frame_s,
                                   (flown(c, k + 1, "y") - flown(c, k, "y")) / r.frame_s};
      const Eigen::Vector2d air{c.cells[k * columns + vx], c.cells[k * columns + vy]};
      // Trimmed in the wind, the aircraft flies steady from the start (AIRACC's first frames precede
      // its filter's).
      if (t < 1) continue;
      const double miss = (air + true_wind(s, flown(c, k, "height")) - ground).norm();
      if (miss > worst_air) {
        worst_air = miss;
        worst_at = t;
      }
    }
    UNSCOPED_INFO(c.name << ": AIRACC + wind against the ground velocity: worst " << worst_air << " ft/s at " << worst_at << " s");
    CHECK(worst_air < 0.25);
  }

  const Eigen::Vector2d wind = true_wind(s, 2160);
  for (const harness::ConfigRun& c : r.configs) {
    const std::vector<Sample> estimate = estimates(r, c);
    const std::string& form = c.name;
    INFO(form << "; true wind x " << wind.x() << ", y " << wind.y() << " ft/s");
    const Sample& lost = at_time(estimate, kOutageStart);
    const Sample& back = at_time(estimate, kOutageEnd - 0.05);
    for (double t = kOutageStart - 20; t <= kOutageEnd + 15; t += 5) {
      const Sample& p = at_time(estimate, t);
      UNSCOPED_INFO(form << " t " << t << " s: error x " << p.ex << ", y " << p.ey << " ft; wind x " << p.wx << ", y "
                         << p.wy << " ft/s");
    }
    // 4.5 time constants of learning: the estimate within 1 ft/s of the wind on each axis.
    CHECK(std::abs(lost.wx - wind.x()) < 1);
    CHECK(std::abs(lost.wy - wind.y()) < 1);
    // Frozen through the outage.
    CHECK(back.wx == lost.wx);
    CHECK(back.wy == lost.wy);
    // The drift over the 60 s: the wind estimate's error times the time, and the air data's.
    const double drift_x = back.ex - lost.ex, drift_y = back.ey - lost.ey;
    UNSCOPED_INFO(form << " drift over the outage: x " << drift_x << ", y " << drift_y << " ft");
    // Measured: fixed x +36.7, y -15.1 ft; float x +32.3, y -15.7 ft (docs/navigation.md).
    CHECK(std::abs(drift_x) < 50);
    CHECK(std::abs(drift_y) < 30);
    // What the frozen estimate lacks of the wind, integrated over the 60 s: 0.5 ft/s of lag
    // (e**-4.5 of 45.6 ft/s) is 30 ft; the rest is the air velocity's own error (sideslip, counts).
    const double outage = kOutageEnd - kOutageStart;
    CHECK(drift_x == Approx((lost.wx - wind.x()) * outage).margin(12));
    CHECK(drift_y == Approx((lost.wy - wind.y()) * outage).margin(12));
    // 15 s after the MLS is back, the fix has pulled the estimate in again.
    const Sample& after = at_time(estimate, kOutageEnd + 15);
    CHECK(std::hypot(after.ex, after.ey) < std::hypot(back.ex, back.ey) + 20);
  }
}
