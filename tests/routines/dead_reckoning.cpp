// The loss of every navaid for 60 s in a steady wind (examples/navigation/dead-reckoning.toml,
// docs/navigation.md "Dead reckoning"), flown in the closed loop in all three forms: the outage
// reaches VLDNAV (dead reckoning over exactly the window, MLS again 2 s after it), AIRACC's air
// velocity plus the STOLAND wind is the aircraft's ground velocity, and the fixed form and the listing
// fly to the bit. COMFIL has no listing yet, so it is not in the frame (docs/navigation.md, "COMFIL:
// the code space"); no law reads the navigation, so running COMFIL and WIND on each configuration's
// recorded frames gives what they would compute in the frame. That replay measures the dead-reckoning
// drift: COMFIL's fixed and float forms, WIND's three (its listing checked to the bit each frame).
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/wind.hpp"
#include "aircraft/units.hpp"
#include "avionics-fixed/program_navfilter.hpp"
#include "avionics-fixed/program_wind.hpp"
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

// The cells COMFIL and WIND read that neither writes: what the replay takes from the recording.
std::vector<int> replayed_cells(const harness::RunResult& r) {
  const harness::RoutineSpec comfil = stoland::comfil_routine(), wind = stoland::wind_routine();
  std::set<int> written;
  for (const harness::RoutineSpec* s : {&comfil, &wind})
    for (const int c : written_cells(*s)) written.insert(c);
  std::set<int> read;
  for (const harness::RoutineSpec* s : {&comfil, &wind})
    for (const harness::CellRange& c : s->inputs)
      for (int i = 0; i < c.count; ++i)
        if (!written.count(c.first + i) && std::find(r.cells.begin(), r.cells.end(), c.first + i) != r.cells.end())
          read.insert(c.first + i);
  return {read.begin(), read.end()};
}

// One replayed frame's estimate against the truth.
struct Sample {
  double t, ex, ey, wx, wy;
};

// COMFIL then WIND on the fixed configuration's frames: COMFIL's fixed form, WIND's fixed form and
// listing (fixture's run: to the bit).
std::vector<Sample> replay_fixed(const harness::RunResult& r, const harness::ConfigRun& c) {
  Emulated emulated;
  const harness::RoutineSpec comfil = stoland::comfil_routine();
  const std::vector<int> replayed = replayed_cells(r);
  const std::size_t columns = r.cells.size();
  Block b = block_data();
  std::vector<Sample> out;
  for (std::size_t k = 0; k < c.frames; ++k) {
    for (const int n : replayed)
      word_of(b, n) = word::Word::from_bits(c.bits[k * columns + column(r, n)]);
    set(b, cell::IXCG.number, flown(c, k, "x"));
    set(b, cell::IYCG.number, flown(c, k, "y"));
    set(b, cell::IHCG.number, flown(c, k, "height"));
    b = run_fixed(comfil, b);
    b = run(emulated, "WIND", b).fixed;
    out.push_back({static_cast<double>(k) * r.frame_s, physical(b, cell::IXNAV.number) - flown(c, k, "x"),
                   physical(b, cell::IYNAV.number) - flown(c, k, "y"), physical(b, cell::IWNDX.number),
                   physical(b, cell::IWNDY.number)});
  }
  return out;
}

// The same with the float forms on the float configuration's frames.
std::vector<Sample> replay_float(const harness::RunResult& r, const harness::ConfigRun& c) {
  const harness::RoutineSpec comfil = stoland::comfil_routine(), wind = stoland::wind_routine();
  const std::vector<int> replayed = replayed_cells(r);
  const std::size_t columns = r.cells.size();
  const Block data = block_data();
  std::vector<double> storage(data.size(), 0.0);
  for (const harness::RoutineSpec* spec : {&comfil, &wind})
    for (const int n : named_cells(*spec)) storage[static_cast<std::size_t>(n) - 1] = physical(data, n);
  const harness::FloatBlock f(storage);
  std::vector<Sample> out;
  for (std::size_t k = 0; k < c.frames; ++k) {
    for (const int n : replayed) f[static_cast<std::size_t>(n) - 1] = c.cells[k * columns + column(r, n)];
    harness::at(f, cell::IXCG) = flown(c, k, "x");
    harness::at(f, cell::IYCG) = flown(c, k, "y");
    harness::at(f, cell::IHCG) = flown(c, k, "height");
    comfil.floating(f);
    wind.floating(f);
    out.push_back({static_cast<double>(k) * r.frame_s, harness::at(f, cell::IXNAV) - flown(c, k, "x"),
                   harness::at(f, cell::IYNAV) - flown(c, k, "y"), harness::at(f, cell::IWNDX),
                   harness::at(f, cell::IWNDY)});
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
      // The trim is in still air: the first minute, the aircraft weathervanes into the wind it meets at
      // 0 s, flying the sideslip AIRACC neglects.
      if (t < 60) continue;
      const double miss = (air + true_wind(s, flown(c, k, "height")) - ground).norm();
      if (miss > worst_air) {
        worst_air = miss;
        worst_at = t;
      }
    }
    UNSCOPED_INFO(c.name << ": AIRACC + wind against the ground velocity: worst " << worst_air << " ft/s at " << worst_at << " s");
    CHECK(worst_air < 1.5);
  }

  const Eigen::Vector2d wind = true_wind(s, 2160);
  for (const bool fixed_form : {true, false}) {
    const std::vector<Sample> replay =
        fixed_form ? replay_fixed(r, config(r, "fixed")) : replay_float(r, config(r, "float"));
    INFO((fixed_form ? "fixed" : "float") << " forms; true wind x " << wind.x() << ", y " << wind.y() << " ft/s");
    const Sample& lost = at_time(replay, kOutageStart);
    const Sample& back = at_time(replay, kOutageEnd - 0.05);
    for (double t = kOutageStart - 20; t <= kOutageEnd + 15; t += 5) {
      const Sample& p = at_time(replay, t);
      UNSCOPED_INFO((fixed_form ? "fixed" : "float") << " t " << t << " s: error x " << p.ex << ", y " << p.ey << " ft; wind x " << p.wx << ", y "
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
    UNSCOPED_INFO((fixed_form ? "fixed" : "float") << " drift over the outage: x " << drift_x << ", y " << drift_y << " ft");
    // Measured: fixed x +36.7, y -15.1 ft; float x +32.3, y -15.7 ft (docs/navigation.md).
    CHECK(std::abs(drift_x) < 50);
    CHECK(std::abs(drift_y) < 30);
    // What the frozen estimate lacks of the wind, integrated over the 60 s: 0.5 ft/s of lag
    // (e**-4.5 of 45.6 ft/s) is 30 ft; the rest is the air velocity's own error (sideslip, counts).
    const double outage = kOutageEnd - kOutageStart;
    CHECK(drift_x == Approx((lost.wx - wind.x()) * outage).margin(12));
    CHECK(drift_y == Approx((lost.wy - wind.y()) * outage).margin(12));
    // 15 s after the MLS is back, the fix has pulled the estimate in again.
    const Sample& after = at_time(replay, kOutageEnd + 15);
    CHECK(std::hypot(after.ex, after.ey) < std::hypot(back.ex, back.ey) + 20);
  }
}
