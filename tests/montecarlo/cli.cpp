// `sharp montecarlo` and `sharp merge` as a user runs them: a campaign killed (SIGKILL) and resumed,
// and one flown in two shards and merged, write the same statistics as one uninterrupted campaign;
// --replay prints the run; a bad table fails before any run.
#include <chrono>
#include <csignal>
#include <string>
#include <thread>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "harness/scenario.hpp"
#include "montecarlo/database.hpp"
#include "tests/support/sharp_process.hpp"

using sharp::test::Scratch;

namespace {

const std::string kExample = sharp::test::source_path("examples/montecarlo/fpa-hold-dispersed.toml").string();
constexpr int kRuns = 24;

std::string campaign(const std::string& more) {
  return fmt::format("montecarlo '{}' --runs {} --threads 2 --quiet {}", kExample, kRuns, more);
}

std::uint64_t stored_runs(const std::filesystem::path& db) {
  try {
    return sharp::montecarlo::Database(db).count();
  } catch (const sharp::Error&) {
    return 0;  // not created yet
  }
}

}  // namespace

TEST_CASE("a killed campaign resumed, and a sharded one merged, give the uninterrupted statistics", "[montecarlo][cli]") {
  Scratch dir("montecarlo-cli");
  const auto whole = dir.sharp(campaign(fmt::format("--csv '{}'", dir.path("whole.csv").string())));
  REQUIRE(whole.exit_code == 0);
  const std::string expected = sharp::test::read_file(dir.path("whole.csv"));
  REQUIRE(expected.find("fixed,altitude,ft,") != std::string::npos);

  SECTION("kill -9 and --resume") {
    const auto db = dir.path("killed.db");
    const std::string command = fmt::format("'{}' {} >/dev/null 2>&1 & echo $! > '{}'", sharp::test::sharp_binary().string(),
                                            campaign(fmt::format("--db '{}'", db.string())), dir.path("pid").string());
    REQUIRE(std::system(command.c_str()) == 0);
    for (int i = 0; i < 3000 && stored_runs(db) < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const int pid = std::stoi(sharp::test::read_file(dir.path("pid")));
    REQUIRE(::kill(pid, SIGKILL) == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::uint64_t before = stored_runs(db);
    CHECK(before >= 2);
    CHECK(before < kRuns);  // the kill interrupted it

    const auto again = dir.sharp(campaign(fmt::format("--db '{}'", db.string())));
    CHECK(again.exit_code == 1);
    CHECK_THAT(again.err, Catch::Contains("--resume continues its campaign"));
    const auto resumed = dir.sharp(campaign(fmt::format("--db '{}' --resume --csv '{}'", db.string(), dir.path("resumed.csv").string())));
    REQUIRE(resumed.exit_code == 0);
    CHECK_THAT(resumed.out, Catch::Contains(fmt::format("{} flown here", kRuns - static_cast<int>(before))));
    CHECK(sharp::test::read_file(dir.path("resumed.csv")) == expected);
  }
  SECTION("--shard and merge") {
    for (int i = 0; i < 2; ++i)
      REQUIRE(dir.sharp(campaign(fmt::format("--shard {}/2 --db '{}'", i, dir.path(fmt::format("s{}.db", i)).string()))).exit_code == 0);
    const auto merged = dir.sharp(fmt::format("merge '{}' '{}' --csv '{}'", dir.path("s1.db").string(), dir.path("s0.db").string(),
                                              dir.path("merged.csv").string()));
    REQUIRE(merged.exit_code == 0);
    CHECK_THAT(merged.out, Catch::Contains(fmt::format("{} runs merged from 2 database(s)", kRuns)));
    CHECK(sharp::test::read_file(dir.path("merged.csv")) == expected);
  }
}

TEST_CASE("sharp montecarlo --replay flies one run alone, and a bad campaign fails before any run", "[montecarlo][cli]") {
  Scratch dir("montecarlo-cli-replay");
  const auto replay = dir.sharp(campaign("--replay 5"));
  REQUIRE(replay.exit_code == 0);
  CHECK_THAT(replay.out, Catch::Contains(fmt::format("run 5 of {}, seed ", kRuns)));
  CHECK_THAT(replay.out, Catch::Contains("trim.height_ft = "));
  CHECK(dir.sharp(campaign(fmt::format("--replay {}", kRuns))).exit_code == 1);

  // The run's own scenario: its seed (the one printed) and its draws, for sharp compare or run.
  const std::string own = dir.path("run5.toml").string();
  const auto written = dir.sharp(campaign(fmt::format("--replay 5 --write-scenario '{}'", own)));
  REQUIRE(written.exit_code == 0);
  CHECK(written.out == replay.out);
  const sharp::harness::Scenario s = sharp::harness::load_scenario(own);
  CHECK_THAT(replay.out, Catch::Contains(fmt::format("run 5 of {}, seed {}\n", kRuns, s.seed)));
  CHECK(dir.sharp(campaign(fmt::format("--write-scenario '{}'", own))).exit_code != 0);  // only with --replay

  std::string text = sharp::test::read_file(kExample);
  text.replace(text.find("\"airspeed_rate\"]"), 16, "\"sink_rate\"]");
  const auto bad = dir.sharp(fmt::format("montecarlo '{}' --runs 2", dir.write("bad.toml", text).string()));
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("bad.toml:38:"));
  CHECK_THAT(bad.err, Catch::Contains("unknown variable 'sink_rate'"));
  CHECK(bad.out.empty());
}
