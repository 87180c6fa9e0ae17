// `sharp compare`, `sharp equiv` and `sharp audit` as a user runs them.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support/sharp_process.hpp"

using sharp::test::Scratch;
using sharp::test::source_path;

namespace {
const std::string kExample = source_path("examples/attitude-hold.toml").string();
}

// The README's main job: the whole example, as `scripts/setup.sh run` runs it, must pass.
TEST_CASE("sharp compare runs the example and writes the report", "[cli]") {
  const Scratch s("compare");
  const auto r = s.sharp("compare '" + kExample + "' --out '" + s.path("report").string() + "'");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("VERDICT: PASS") != std::string::npos);
  for (const char* f : {"report.html", "report.json", "divergence.csv", "trajectories.csv", "cycles.csv", "core.csv"})
    CHECK(std::filesystem::exists(s.path("report") / f));
}

TEST_CASE("sharp compare picks configurations and modes", "[cli]") {
  const Scratch s("compare-configs");
  const auto r = s.sharp("compare '" + kExample + "' --duration 1 --configs fixed,1819 --mode lockstep --json");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("\"mode\": \"lockstep\"") != std::string::npos);
  CHECK(r.out.find("\"name\": \"float\"") == std::string::npos);
  const auto bad = s.sharp("compare '" + kExample + "' --configs fixed,asm");
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("unknown form 'asm'") != std::string::npos);
}

TEST_CASE("a faulty scenario is reported at its line and column", "[cli]") {
  const Scratch s("compare-fault");
  const auto file = s.write("bad.toml", "duration_s = 2\n[trim]\nveq_kt = 70\nheight_ft = 1000\nflaps = 40\n");
  const auto r = s.sharp("compare '" + file.string() + "'");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("bad.toml:5:1: unknown key 'flaps' in [trim]") != std::string::npos);
  const auto missing = s.sharp("compare '" + s.path("none.toml").string() + "'");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("cannot read the scenario") != std::string::npos);
}

TEST_CASE("sharp equiv and sharp audit write their reports", "[cli]") {
  const Scratch s("equiv");
  const auto e = s.sharp("equiv LATINT LIMIT --vectors 50 --out '" + s.path("out").string() + "'");
  INFO(e.err);
  CHECK(e.exit_code == 0);
  CHECK(e.out.find("| LATINT |") != std::string::npos);
  CHECK(std::filesystem::exists(s.path("out") / "equivalence.json"));
  const auto replay = s.sharp("equiv --replay '" + (s.path("out") / "equivalence.json").string() + "'");
  CHECK(replay.exit_code == 0);
  const auto a = s.sharp("audit PITATT PITSAS --scenario '" + kExample + "' --json");
  INFO(a.err);
  CHECK(a.exit_code == 0);
  CHECK(a.out.find("\"report\": \"audit\"") != std::string::npos);
  const auto unknown = s.sharp("equiv NOSUCH");
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.err.find("has no routine NOSUCH") != std::string::npos);
}
