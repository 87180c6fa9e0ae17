// TESXAN (docs/navigation.md, "TESXAN: the elevation function SBLGSN takes"): its truth table and its
// margin in the three forms, every run the fixed form against the 1819A listing word for word; and in
// the closed loop over the EL2 antenna (examples/navigation/el2-overflight.toml), the height from EL3
// after the switch where EL2 alone would hold it, and EL2 only with the switch off.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "aircraft/environment/airfield.hpp"
#include "avionics-fixed/navcom.hpp"
#include "avionics-fixed/program.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kSet = -1;
constexpr double kMarginFt = 952;  // BLOCK DATA's IELMRG
constexpr double kCountFt = 4;     // IXMLS's and IELMRG's count

struct Case {
  bool on, el3, el2;
  double x;  // the last fix's IXMLS, ft
};

// What TESXAN must select: EL3 only switched on, with EL3 valid, less than the margin before EL2.
int expected(const Case& c, double xmel, double margin) {
  return c.on && c.el3 && xmel - c.x < margin ? fx::kEl3Function : fx::kEl2Function;
}

Block with_case(const Case& c) {
  Block b = block_data();
  set(b, cell::IELSW.number, c.on ? kSet : 0);
  set(b, cell::IE3VAL.number, c.el3 ? kSet : 0);
  set(b, cell::IELVAL.number, c.el2 ? kSet : 0);
  set(b, cell::IXMLS.number, c.x);
  set(b, cell::IELMLS.number, 5.25);
  set(b, cell::IE3MLS.number, 2.5);
  return b;
}

// The five cells SBLGSN reads are the selected function's, in the fixed and the float form.
void check_selected(const Ran& r, int function) {
  const bool el3 = function == fx::kEl3Function;
  const fx::detail::ElevationCells& from = el3 ? fx::detail::kEl3Cells : fx::detail::kEl2Cells;
  const fx::detail::ElevationCells& to = fx::detail::kSelectedCells;
  CHECK(r.at(cell::IELFN.number) == function);
  CHECK(r.float_at(cell::IELFN.number) == function);
  for (const auto& [a, b] : {std::pair{to.angle.number, from.angle.number}, {to.valid.number, from.valid.number},
                            {to.x.number, from.x.number}, {to.y.number, from.y.number}, {to.h.number, from.h.number}}) {
    CAPTURE(a, b);
    CHECK(r.at(a) == r.at(b));
    CHECK(r.float_at(a) == r.float_at(b));
  }
}

}  // namespace

TEST_CASE("TESXAN's BLOCK DATA: the switch on, the margin, the EL3 site the aircraft side's") {
  const Block b = block_data();
  const Eigen::Vector3d el3 = env::stoland_airfield().mls.elevation[env::kEl3].position_ft;
  const Eigen::Vector3d el2 = env::stoland_airfield().mls.elevation[env::kEl2].position_ft;
  CHECK(physical(b, cell::IELSW.number) == kSet);
  CHECK(physical(b, cell::IELMRG.number) == kMarginFt);
  CHECK(physical(b, cell::IXME3.number) == Approx(el3.x()).margin(0.25));
  CHECK(physical(b, cell::IYME3.number) == Approx(el3.y()).margin(0.25));
  CHECK(physical(b, cell::IHME3.number) == Approx(-el3.z()).margin(0.25));
  // Until TESXAN first runs SBLGSN sees EL2's site, as before TESXAN.
  CHECK(physical(b, cell::IELFN.number) == fx::kEl2Function);
  CHECK(physical(b, cell::IXELS.number) == Approx(el2.x()).margin(0.25));
  CHECK(physical(b, cell::IYELS.number) == Approx(el2.y()).margin(0.25));
  CHECK(physical(b, cell::IHELS.number) == Approx(-el2.z()).margin(0.25));
}

TEST_CASE("TESXAN's truth table and margin, in every form, the listing to the bit") {
  Emulated emulated;
  const double xmel = physical(block_data(), cell::IXMEL.number);
  // Far out, a count before the switch point, on it, a count beyond, over the runway.
  const std::vector<double> xs{-6000, xmel - kMarginFt - kCountFt, xmel - kMarginFt, xmel - kMarginFt + kCountFt,
                               500};
  int el3_taken = 0;
  for (bool on : {true, false})
    for (bool el3 : {true, false})
      for (bool el2 : {true, false})
        for (double x : xs) {
          const Case c{on, el3, el2, x};
          CAPTURE(on, el3, el2, x);
          const Ran r = run(emulated, "TESXAN", with_case(c));
          const int function = expected(c, xmel, kMarginFt);
          check_selected(r, function);
          if (function == fx::kEl3Function) ++el3_taken;
        }
  // EL3 on the switch's two last points, only with the switch and EL3's flag, whatever EL2's.
  CHECK(el3_taken == 2 * 2);
}

TEST_CASE("TESXAN's margin is a cell: a deck's IELMRG moves the switch point") {
  Emulated emulated;
  for (double margin : {0.0, 400.0, 2000.0}) {
    for (double x : {-margin - kCountFt, -margin + kCountFt}) {
      Block in = with_case({true, true, true, x});
      set(in, cell::IELMRG.number, margin);
      CAPTURE(margin, x);
      check_selected(run(emulated, "TESXAN", in), x > -margin ? fx::kEl3Function : fx::kEl2Function);
    }
  }
}

namespace {

using harness::ConfigRun;
using harness::RunResult;

std::size_t column(const RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

double truth(const ConfigRun& c, std::size_t frame, std::string_view name) {
  const auto it = std::find_if(harness::kTrajectory.begin(), harness::kTrajectory.end(),
                               [&](const harness::TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != harness::kTrajectory.end());
  return c.trajectory[frame * harness::kTrajectory.size() + static_cast<std::size_t>(it - harness::kTrajectory.begin())];
}

harness::Scenario overflight() {
  return harness::load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/navigation/el2-overflight.toml");
}

// The noise-free height's error bound with EL3: SBLGSN's own, under 4 ft in single calls along the
// approach (navigation.cpp). The recorded trajectory is the fix's own time (the float form, on the
// same signals, is within 1e-7 ft of it), so the fix's age adds nothing. A held height leaves the
// aircraft by the descent's 12.7 ft/s (72 kt at -6 deg).
constexpr double kHeightBoundFt = 4;

}  // namespace

TEST_CASE("TESXAN in the closed loop over the EL2 antenna: after the switch the height comes from EL3",
          "[navigation loop]") {
  const harness::Scenario s = overflight();
  const RunResult r = harness::run(stoland::program(), s);
  const std::size_t columns = r.cells.size();
  const std::size_t fn = column(r, cell::IELFN.number), el2 = column(r, cell::IELVAL.number);
  const std::size_t ds14 = column(r, cell::IDS14.number), hmls = column(r, cell::IHMLS.number);
  const std::size_t xmls = column(r, cell::IXMLS.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    REQUIRE(c.stop.empty());
    std::size_t first = c.frames, el2_lost_after = 0;
    double worst = 0;
    for (std::size_t k = 1; k < c.frames; ++k) {
      INFO(fmt::format("frame {}: x {}", k, truth(c, k, "x")));
      if (c.at(k, fn, columns) != fx::kEl3Function) {
        CHECK(first == c.frames);  // once switched, EL3 for the rest of the pass
        continue;
      }
      if (first == c.frames) {
        first = k;
        // The switch on the frame after the fix crossed IXMEL - IELMRG.
        CHECK(c.at(k - 1, xmls, columns) > -kMarginFt);
        if (k >= 2) CHECK(c.at(k - 2, xmls, columns) <= -kMarginFt);
      }
      CHECK(c.at(k, ds14, columns) == kSet);  // not held
      if (c.at(k, el2, columns) == 0) ++el2_lost_after;
      if (k > first) worst = std::max(worst, std::abs(c.at(k, hmls, columns) - truth(c, k, "height")));
    }
    INFO("switch at frame " << first << "; worst height error with EL3 " << worst << " ft; EL2 lost on "
                            << el2_lost_after << " of those frames");
    REQUIRE(first < c.frames);
    CHECK(el2_lost_after > 40);  // where EL2 alone would hold the height (the switch-off case below)
    CHECK(worst < kHeightBoundFt);
    CHECK(worst > 0);  // (not vacuous)
  }
}

TEST_CASE("TESXAN switched off (IELSW 0) is the EL2-only navigation: the height held once EL2 is lost",
          "[navigation loop]") {
  harness::Scenario s = overflight();
  s.cells.push_back({"IELSW", 0, {}});
  std::erase_if(s.configs, [](const harness::Configuration& c) { return c.name != "1819"; });
  REQUIRE(s.configs.size() == 1);
  s.mode = harness::CompareMode::independent;
  s.flying.clear();
  const RunResult r = harness::run(stoland::program(), s);
  const std::size_t columns = r.cells.size();
  const std::size_t fn = column(r, cell::IELFN.number), el2 = column(r, cell::IELVAL.number);
  const std::size_t sel = column(r, cell::IELSEL.number), elmls = column(r, cell::IELMLS.number);
  const std::size_t ds14 = column(r, cell::IDS14.number), hmls = column(r, cell::IHMLS.number);
  const ConfigRun& c = r.configs.front();
  REQUIRE(c.stop.empty());
  std::size_t lost = c.frames;
  double worst = 0;
  for (std::size_t k = 1; k < c.frames; ++k) {
    INFO(fmt::format("frame {}: x {}", k, truth(c, k, "x")));
    CHECK(c.at(k, fn, columns) == fx::kEl2Function);
    CHECK(c.at(k, sel, columns) == c.at(k, elmls, columns));
    CHECK(c.at(k, ds14, columns) == c.at(k, el2, columns));
    if (c.at(k, el2, columns) == 0 && c.at(k - 1, el2, columns) == 0) {
      CHECK(c.at(k, hmls, columns) == c.at(k - 1, hmls, columns));
      lost = std::min(lost, k - 1);
    }
    worst = std::max(worst, std::abs(c.at(k, hmls, columns) - truth(c, k, "height")));
  }
  REQUIRE(lost < c.frames);
  INFO("EL2 lost at frame " << lost << ", x " << truth(c, lost, "x") << " ft, height " << truth(c, lost, "height")
                            << " ft; worst held height error " << worst << " ft");
  // The held height leaves the descending aircraft: many times TESXAN's bound with EL3.
  CHECK(worst > 10 * kHeightBoundFt);
}
