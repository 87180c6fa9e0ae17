// `sharp emu` and `sharp debug` run end to end on the assembled LATINT.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/support/avionics_1819.hpp"
#include "tests/support/sharp_process.hpp"

namespace fs = std::filesystem;
using Catch::Contains;
using sharp::test::Run;
using sharp::test::Scratch;
using sharp::test::source_path;

namespace {

// A scratch folder with the report's LATINT assembled into latint.img.
class Workdir : public Scratch {
 public:
  Workdir() : Scratch("emu-cli") {
    const Run r = sharp(fmt::format("asm '{}' '{}' {} -o '{}'", source_path("avionics-1819/constants.s").string(),
                                    source_path("avionics-1819/latint.s").string(),
                                    sharp::test::stl_include_argument(*this), image().string()));
    REQUIRE(r.exit_code == 0);
  }
  fs::path image() const { return path("latint.img"); }
};

}  // namespace

TEST_CASE("sharp emu calls LATINT and prints its outputs, time and profile") {
  const Workdir w;
  const std::string sets = "--set ZG5=300 --set LATD2=-2000 --set PHICOM=-1000 --set HORNAV=0 --set AL=77";
  const Run text = w.sharp(fmt::format("emu '{}' --call LATINT {}", w.image().string(), sets));
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Contains("LATINT: returned after 70 us, 15 instructions (budget 50000 us)"));
  CHECK_THAT(text.out, Contains("  PHICOM         012003  776027   -1000 -> 774677   -1600"));
  CHECK_THAT(text.out, Contains("  LATINT       calls      1  instructions       14          66 us"));
  const Run js = w.sharp(fmt::format("emu '{}' --call LATINT {} --json", w.image().string(), sets));
  REQUIRE(js.exit_code == 0);
  const auto j = nlohmann::json::parse(js.out);
  CHECK(j["stop"] == "returned");
  CHECK(j["micros"] == 70.0);
  CHECK(j["instructions"] == 15);
  CHECK(j["registers"]["AL"]["value"] == 0);
  CHECK(j["fault"].is_null());
  REQUIRE(j["changed"].size() == 1);
  CHECK(j["changed"][0]["name"] == "PHICOM");
  CHECK(j["changed"][0]["after"]["value"] == -1600);
  CHECK(j["routines"][0]["name"] == "LATINT");
  CHECK(j["routines"][0]["micros"] == 66.0);
}

TEST_CASE("sharp emu reports a fault, a runaway budget and bad arguments with a non-zero exit") {
  const Workdir w;
  const Run fault = w.sharp(fmt::format("emu '{}' --call LATINT --set D1000=0 --json", w.image().string()));
  CHECK(fault.exit_code == 1);
  const auto j = nlohmann::json::parse(fault.out);
  CHECK(j["fault"]["kind"] == "divide by zero");
  CHECK(j["fault"]["address"] == "012344");
  CHECK_THAT(fault.err, Contains("sharp: error: divide by zero at 012344 in LATINT (26 4230  DIVAL'D1000)"));

  const Run runaway = w.sharp(fmt::format("emu '{}' --call LATINT --max-us 20", w.image().string()));
  CHECK(runaway.exit_code == 1);
  CHECK_THAT(runaway.err, Contains("runaway at"));
  CHECK_THAT(runaway.out, Contains("last instructions:"));

  CHECK(w.sharp(fmt::format("emu '{}' --call NOSUCH", w.image().string())).exit_code == 1);
  CHECK_THAT(w.sharp(fmt::format("emu '{}' --call LATINT --set ZG5", w.image().string())).err,
             Contains("--set 'ZG5' is not SYMBOL=VALUE"));
  CHECK(w.sharp("emu /nonexistent.img --call LATINT").exit_code == 1);
}

TEST_CASE("sharp emu --trace writes the executed instructions") {
  const Workdir w;
  const fs::path trace = w.write("trace.txt", "");
  REQUIRE(w.sharp(fmt::format("emu '{}' --call LATINT --trace '{}'", w.image().string(), trace.string())).exit_code == 0);
  const std::string t = sharp::test::read_file(trace);
  CHECK_THAT(t, Contains("012341  44 1161  STRAL'DZG5"));
  CHECK_THAT(t, Contains("012356  55 2340  IJP'LATINT"));
}

TEST_CASE("sharp debug runs a command file, then standard input") {
  const Workdir w;
  const fs::path script = w.write("steps.cmd", "break CLRLIN\ncall LATINT HORNAV=0\nregisters\n");
  const Run r = w.sharp(fmt::format("debug '{}' -f '{}'", w.image().string(), script.string()),
                           "step 2\ncycles\nquit\nexamine AL\n");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Breakpoint, P: 012355 (CLRLIN)  STRZ'DZG5"));
  CHECK_THAT(r.out, Contains("Returned: 68 us"));  // the two steps finish the call
  CHECK_THAT(r.out, Contains("  LATINT "));
  CHECK(r.out.find("AL:") == std::string::npos);

  const Run bad = w.sharp(fmt::format("debug '{}'", w.image().string()), "bogus\nexamine ZG5\n");
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.out, Contains("error: unknown command 'bogus'"));
  CHECK_THAT(bad.out, Contains("011255 (ZG5)"));
  CHECK_THAT(bad.err, Contains("1 command failed"));
}
