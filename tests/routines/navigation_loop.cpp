// The navigation routines in the closed loop with UTIL2's navaid pickups (docs/navigation.md,
// "UTIL2's navaid pickups"): section 5.2 (1)'s regression flown over the MLS EL2 antenna in all
// three forms (examples/navigation/el2-overflight.toml), and the TACAN station the same on both sides
// in the loop: the avionics' TACAN fix follows the aircraft's own position.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"

using namespace sharp;
using namespace sharp::harness;
namespace cell = sharp::stl;

namespace {

std::size_t column(const RunResult& r, int cell_number) {
  const auto it = std::find(r.cells.begin(), r.cells.end(), cell_number);
  REQUIRE(it != r.cells.end());
  return static_cast<std::size_t>(it - r.cells.begin());
}

// The aircraft's true position (the trajectory's, a frame's motion of 6 ft apart from the fix's time).
double truth(const ConfigRun& c, std::size_t frame, std::string_view name) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  REQUIRE(it != kTrajectory.end());
  return c.trajectory[frame * kTrajectory.size() + static_cast<std::size_t>(it - kTrajectory.begin())];
}

}  // namespace

TEST_CASE("IAZVAL stays valid over the EL2 antenna in the closed loop, in every form", "[navigation loop]") {
  const Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/navigation/el2-overflight.toml");
  const RunResult r = run(stoland::program(), s);
  const std::size_t columns = r.cells.size();
  const std::size_t az = column(r, cell::IAZVAL.number), el = column(r, cell::IELVAL.number);
  const std::size_t navaid = column(r, cell::INAVSL.number);
  const std::size_t xmls = column(r, cell::IXMLS.number), ymls = column(r, cell::IYMLS.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    REQUIRE(c.stop.empty());
    bool passed_over = false, el2_lost = false;
    for (std::size_t k = 0; k < c.frames; ++k) {
      INFO(fmt::format("frame {}: x {}", k, truth(c, k, "x")));
      CHECK(c.at(k, az, columns) == -1);
      if (k >= 40) CHECK(c.at(k, navaid, columns) == avionics_fixed::kMls);  // after MLSTRY's 2 s
      if (truth(c, k, "x") > 0) passed_over = true;
      if (c.at(k, el, columns) == 0) el2_lost = true;
      if (k >= 1) {
        // The noise-free fix follows the aircraft (a frame's motion and SBLGSN's counts); a held fix
        // would leave it by 121 ft/s.
        CHECK(std::abs(c.at(k, xmls, columns) - truth(c, k, "x")) < 40);
        CHECK(std::abs(c.at(k, ymls, columns) - truth(c, k, "y")) < 20);
      }
    }
    CHECK(passed_over);
    CHECK(el2_lost);  // EL2 behind the aircraft: its own flag drops, the azimuth's does not
  }
}

TEST_CASE("the TACAN fix in the closed loop is the aircraft's own position", "[navigation loop]") {
  // Section 5.2 (2): the station the avionics resolve from is the one the aircraft side's VORTC
  // transmits from, so the noise-free fix lands on the aircraft (within the 16 ft counts of TACAN's
  // squares and the bearing word), in every form.
  const Scenario s = load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/navigation/el2-overflight.toml");
  const RunResult r = run(stoland::program(), s);
  const std::size_t columns = r.cells.size();
  const std::size_t xtcn = column(r, cell::IXTCN.number), ytcn = column(r, cell::IYTCN.number);
  for (const ConfigRun& c : r.configs) {
    INFO(c.name);
    double worst = 0;
    for (std::size_t k = 1; k < c.frames; ++k)
      worst = std::max({worst, std::abs(c.at(k, xtcn, columns) - truth(c, k, "x")),
                        std::abs(c.at(k, ytcn, columns) - truth(c, k, "y"))});
    INFO(fmt::format("worst TACAN fix error {} ft", worst));
    CHECK(worst < 40);
  }
}
