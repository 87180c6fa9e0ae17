// `sharp budget`, and the estimate columns of `sharp equiv` and `sharp audit`, as a user runs them.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "tests/support/sharp_process.hpp"

using sharp::test::Scratch;
using sharp::test::source_path;

namespace {
const std::string kExample = source_path("examples/attitude-hold.toml").string();
}

TEST_CASE("sharp budget gives a trade-off table over memory-cycle times", "[budget][cli]") {
  const Scratch s("budget");
  const auto r = s.sharp("budget '" + kExample + "' --cycle-us 1.5,2 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.at("frames").size() == 2);
  CHECK(doc.at("frames")[0].at("worst_us").get<double>() == doc.at("frames")[1].at("worst_us").get<double>() * 0.75);
  const auto md = s.sharp("budget '" + kExample + "' --cycle-us 1.5");
  CHECK(md.exit_code == 0);
  CHECK(md.out.find("At a 1.5 µs cycle the worst frame is") != std::string::npos);
}

TEST_CASE("sharp budget refuses a memory the program does not fit", "[budget][cli]") {
  const Scratch s("budget-memory");
  const auto r = s.sharp("budget '" + kExample + "' --memory-words 4096");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("sharp: error: the STOLAND program does not fit a memory of 4096 words") != std::string::npos);
  const auto bad = s.sharp("budget '" + kExample + "' --cycle-us 0");
  CHECK(bad.exit_code != 0);
}

TEST_CASE("sharp equiv and sharp audit show the estimate next to the listing", "[budget][cli]") {
  const Scratch s("budget-stage");
  const auto e = s.sharp("equiv LATINT --vectors 20");
  INFO(e.err);
  CHECK(e.exit_code == 0);
  CHECK(e.out.find("NEWFI estimate against the 1819A listing") != std::string::npos);
  const auto a = s.sharp("audit LATINT --scenario '" + kExample + "' --json");
  INFO(a.err);
  CHECK(a.exit_code == 0);
  const auto doc = nlohmann::json::parse(a.out);
  REQUIRE(doc.at("budget").size() == 1);
  CHECK(doc.at("budget")[0].at("name") == "LATINT");
  CHECK(doc.at("budget")[0].at("budget").at("calls").get<std::uint64_t>() > 0);
  const auto t = s.sharp("budget --routines --vectors 10");
  INFO(t.err);
  CHECK(t.exit_code == 0);
  CHECK(t.out.find("| LATINT |") != std::string::npos);
  CHECK(t.out.find("Accuracy of the estimate") != std::string::npos);
}
