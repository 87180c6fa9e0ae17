// `sharp bench` runs every benchmark briefly and reports each figure; the figures themselves are
// the benchmarks' business (docs/benchmarks.md), never a test's: nothing here is timed.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/sharp_process.hpp"

using Catch::Contains;
using sharp::test::Run;
using sharp::test::Scratch;

namespace {

// The keys issue 5 names, and the ones this toolkit adds.
const char* const kFigures[] = {
    "emu_instructions_per_s",     "aircraft_realtime_factor",          "loop_float_realtime_factor",
    "loop_fixed_realtime_factor", "loop_fixed_traced_realtime_factor", "loop_1819_realtime_factor",
    "lockstep_realtime_factor",
};

}  // namespace

TEST_CASE("sharp bench --json prints one object with every figure positive and finite", "[bench]") {
  const Scratch scratch("bench-json");
  const Run r = scratch.sharp("bench --json --seconds 0.2");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j.is_object());
  for (const char* key : kFigures) {
    INFO(key);
    REQUIRE(j.contains(key));
    REQUIRE(j[key].is_number());
    const double v = j[key].get<double>();
    CHECK(std::isfinite(v));
    CHECK(v > 0);
    CHECK(j["wall_clock"][key].get<double>() > 0);
    CHECK(j["spread"][key]["min"].get<double>() <= v);
    CHECK(j["spread"][key]["max"].get<double>() >= v);
  }
  CHECK(j["repetitions"].get<int>() >= 3);
  CHECK(j["hardware_concurrency"].is_number_unsigned());
  CHECK(j["seconds"].get<double>() == 0.2);
  for (const char* key : {"loop_float_realtime_factor", "loop_1819_realtime_factor", "lockstep_realtime_factor"})
    CHECK(j["targets"][key]["source"] == "issue 5");
}

TEST_CASE("sharp bench prints a table with each figure against its target", "[bench]") {
  const Scratch scratch("bench-table");
  const Run r = scratch.sharp("bench --seconds 0.2");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* key : kFigures) CHECK_THAT(r.out, Contains(key));
  CHECK_THAT(r.out, Contains("10000"));  // the all-float target
  CHECK((r.out.find("pass") != std::string::npos || r.out.find("MISS") != std::string::npos));
}

TEST_CASE("sharp bench refuses a time that is not positive", "[bench]") {
  const Scratch scratch("bench-bad");
  for (const char* seconds : {"0", "-1", "soon", "inf"}) {
    INFO(seconds);
    const Run r = scratch.sharp(std::string("bench --json --seconds ") + seconds);
    CHECK(r.exit_code != 0);
    CHECK_THAT(r.err, Contains("--seconds"));
    CHECK(r.out.empty());
  }
}
