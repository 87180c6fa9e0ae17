// Through the built `sharp`: one campaign flown serially, on two threads, and in two shards merged
// writes the same CSV and JSON, byte for byte (mpi.cpp adds `mpirun -n 2` when MPI is built).
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "tests/montecarlo/cli_campaign.hpp"

using sharp::test::read_file;
using sharp::test::Scratch;

TEST_CASE("serial, threaded, and sharded-and-merged campaigns write the same statistics, byte for byte",
          "[montecarlo][cli][agreement]") {
  Scratch dir("montecarlo-agreement");
  const std::string scenario = dir.write("short.toml", sharp::test::kShortCampaign).string();
  const auto outputs = [&](const std::string& name) {
    return fmt::format("--csv '{}' --json '{}'", dir.path(name + ".csv").string(), dir.path(name + ".json").string());
  };
  const auto campaign = [&](const std::string& more) { return fmt::format("montecarlo '{}' --quiet {}", scenario, more); };

  REQUIRE(dir.sharp(campaign("--threads 1 " + outputs("serial"))).exit_code == 0);
  const std::string csv = read_file(dir.path("serial.csv")), json = read_file(dir.path("serial.json"));
  REQUIRE(csv.find("fixed,altitude,ft,2.95,s,20,") != std::string::npos);  // every run reached the last point
  REQUIRE(json.find("\"folded\": 20") != std::string::npos);

  REQUIRE(dir.sharp(campaign("--threads 2 " + outputs("threads"))).exit_code == 0);
  CHECK(read_file(dir.path("threads.csv")) == csv);
  CHECK(read_file(dir.path("threads.json")) == json);

  for (int i = 0; i < 2; ++i)
    REQUIRE(dir.sharp(campaign(fmt::format("--threads 2 --shard {}/2 --db '{}'", i, dir.path(fmt::format("s{}.db", i)).string())))
                .exit_code == 0);
  const auto merged = dir.sharp(fmt::format("merge '{}' '{}' {}", dir.path("s0.db").string(), dir.path("s1.db").string(),
                                            outputs("merged")));
  REQUIRE(merged.exit_code == 0);
  CHECK(read_file(dir.path("merged.csv")) == csv);
  CHECK(read_file(dir.path("merged.json")) == json);
}
