// The landing campaign example (examples/montecarlo/full-auto-landing.toml): Example 5's full-auto
// MLS flight over the turbulence's seeds, paired in the fixed and 1819A forms, flown for a few runs.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "montecarlo/campaign.hpp"
#include "montecarlo/results.hpp"
#include "tests/support/sharp_process.hpp"

namespace mc = sharp::montecarlo;

namespace {

const mc::Cell& scalar_cell(const mc::Statistics& s, const std::string& config, const std::string& quantity) {
  for (const mc::Cell& c : s.cells())
    if (c.config == config && c.quantity == quantity && !c.point) return c;
  FAIL("no cell " << config << " " << quantity);
  throw;
}

constexpr const char* kTouchdown[] = {"touchdown_x", "touchdown_y", "sink_rate", "touchdown_at_stop", "touchdown_theta",
                                      "nose_first"};

}  // namespace

TEST_CASE("the full-auto landing campaign: the forms land alike, with finite touchdown statistics",
          "[montecarlo][touchdown][example]") {
  mc::Campaign c = mc::load_campaign(sharp::test::source_path("examples/montecarlo/full-auto-landing.toml"),
                                     sharp::stoland::program());
  CHECK(c.spec.runs == 50);  // the example's default
  CHECK(c.spec.axis == mc::PointAxis::x);
  CHECK(c.spec.dispersions.empty());  // the runs differ by their streams alone
  c.spec.runs = 4;
  mc::CampaignOptions o;
  o.threads = 2;
  const mc::Statistics s = mc::run_campaign(c, o).statistics;
  REQUIRE(s.runs() == 4);
  for (const char* quantity : kTouchdown) {
    INFO(quantity);
    const mc::Streaming fixed = scalar_cell(s, "fixed", quantity).exact();
    const mc::Streaming emulated = scalar_cell(s, "1819", quantity).exact();
    // Every run lands (the avionics' cut-off or the stop height, not the 420 s).
    CHECK(fixed.count() == 4);
    CHECK(std::isfinite(fixed.mean()));
    CHECK(std::isfinite(fixed.variance()));
    CHECK(std::isfinite(fixed.min()));
    CHECK(std::isfinite(fixed.max()));
    // Paired: the same streams, and in these runs the two forms fly the same bits (in some of the
    // 50 runs LATINT's documented JPALP at |PHICOM| = 1800 separates them: docs/montecarlo.md).
    CHECK(emulated.count() == fixed.count());
    CHECK(emulated.mean() == fixed.mean());
    CHECK(emulated.variance() == fixed.variance());
    CHECK(emulated.min() == fixed.min());
    CHECK(emulated.max() == fixed.max());
    const mc::Streaming difference = scalar_cell(s, "fixed-1819", quantity).exact();
    CHECK(difference.count() == 4);
    CHECK(difference.min() == 0);
    CHECK(difference.max() == 0);
  }
  // The turbulence moves the touchdown from run to run.
  CHECK(scalar_cell(s, "fixed", "touchdown_x").exact().variance() > 0);
  const mc::Streaming nose = scalar_cell(s, "fixed", "nose_first").exact();
  CHECK(nose.min() >= 0);
  CHECK(nose.max() <= 1);
}
