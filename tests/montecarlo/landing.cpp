// The landing campaign example (examples/montecarlo/full-auto-landing.toml): Example 5's full-auto
// MLS flight over the turbulence's seeds, paired in the fixed and 1819A forms, flown for a few runs.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "avionics-fixed/program.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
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

TEST_CASE("a campaign run's own scenario flies the run, its seed beyond TOML's integers written as digits",
          "[montecarlo][touchdown][example]") {
  const mc::Campaign c = mc::load_campaign(sharp::test::source_path("examples/montecarlo/full-auto-landing.toml"),
                                           sharp::stoland::program());
  constexpr std::uint64_t kRun = 9;  // its seed is above 2^63 - 1 (docs/montecarlo.md's outlier)
  const sharp::harness::Scenario own = mc::run_scenario(c, kRun);
  REQUIRE(own.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  const std::string text = sharp::harness::write_scenario(own);
  CHECK(text.find(fmt::format("seed = \"{}\"", own.seed)) != std::string::npos);
  const sharp::harness::Scenario read = sharp::harness::parse_scenario(text, "run-9.toml");
  CHECK(read.seed == own.seed);

  const mc::RunRecord record = mc::fly(c, kRun);
  const sharp::harness::RunResult flown = sharp::harness::run(sharp::stoland::program(), read);
  const mc::Layout layout(c);
  REQUIRE(flown.configs.size() == layout.configs);
  for (std::size_t k = 0; k < layout.configs; ++k) {
    INFO(flown.configs[k].name);
    REQUIRE(flown.configs[k].touchdown.occurred);
    CHECK(flown.configs[k].touchdown.x_ft == record.values[layout.scalar(k, mc::kTouchdownX)]);
    CHECK(flown.configs[k].touchdown.sink_rate_fps == record.values[layout.scalar(k, mc::kSinkRate)]);
  }
}

TEST_CASE("campaign run 9: below IG4GSH the glide slope takes over from 4D outside its band, and lands",
          "[montecarlo][touchdown][example]") {
  // 4D keeps this run 0.25..0.56 deg above the beam down the final: waiting for the 0.15 deg band
  // alone, the glide slope engaged below 600 ft, PAMLS's check refused it and the aircraft flew on
  // level past the runway (docs/ap4d.md, Limitations).
  const mc::Campaign c = mc::load_campaign(sharp::test::source_path("examples/montecarlo/full-auto-landing.toml"),
                                           sharp::stoland::program());
  sharp::harness::Scenario run9 = mc::run_scenario(c, 9);
  run9.configs = {sharp::harness::Configuration::uniform(sharp::harness::Form::fixed)};
  const sharp::harness::RunResult handed_over = sharp::harness::run(sharp::stoland::program(), run9);
  REQUIRE(handed_over.configs.front().touchdown.occurred);
  CHECK(handed_over.configs.front().touchdown.x_ft > 0);
  CHECK(handed_over.configs.front().touchdown.x_ft < 600);  // the touchdown zone

  run9.cells.push_back({"IG4GSH", 0, {}});  // wait for the band, as before IG4GSH
  const sharp::harness::RunResult waited = sharp::harness::run(sharp::stoland::program(), run9);
  const auto& late = waited.configs.front().touchdown;
  CHECK((!late.occurred || late.x_ft > 2000));  // past the 2000 ft runway
}
