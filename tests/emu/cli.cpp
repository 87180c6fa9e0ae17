// `sharp emu` and `sharp debug` run end to end on the assembled LATINT.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Catch::Contains;

namespace {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A folder of its own, with the report's LATINT assembled into latint.img.
class Workdir {
 public:
  Workdir() : dir_(fs::temp_directory_path() / fmt::format("sharp-emu-cli-{}", getpid())) {
    fs::create_directories(dir_);
    const fs::path src = fs::path(SHARP_SOURCE_DIR) / "avionics-1819";
    const Result r = sharp(fmt::format("asm '{}' '{}' -o '{}'", (src / "constants.s").string(),
                                       (src / "latint.s").string(), image().string()));
    REQUIRE(r.status == 0);
  }
  ~Workdir() { fs::remove_all(dir_); }
  fs::path image() const { return dir_ / "latint.img"; }
  fs::path file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  Result sharp(const std::string& args, const std::string& input = "") const {
    const fs::path in = file("stdin", input);
    const std::string command = fmt::format("'{}' {} <'{}' >'{}' 2>'{}'", SHARP_BINARY, args, in.string(),
                                            (dir_ / "stdout").string(), (dir_ / "stderr").string());
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"), slurp(dir_ / "stderr")};
  }

 private:
  fs::path dir_;
};

}  // namespace

TEST_CASE("sharp emu calls LATINT and prints its outputs, time and profile") {
  const Workdir w;
  const std::string sets = "--set ZG5=300 --set LATD2=-2000 --set PHICOM=-1000 --set HORNAV=0 --set AL=77";
  const Result text = w.sharp(fmt::format("emu '{}' --call LATINT {}", w.image().string(), sets));
  CHECK(text.status == 0);
  CHECK_THAT(text.out, Contains("LATINT: returned after 70 us, 15 instructions (budget 50000 us)"));
  CHECK_THAT(text.out, Contains("  PHICOM         012003  776027   -1000 -> 774677   -1600"));
  CHECK_THAT(text.out, Contains("  LATINT       calls      1  instructions       14          66 us"));
  const Result js = w.sharp(fmt::format("emu '{}' --call LATINT {} --json", w.image().string(), sets));
  REQUIRE(js.status == 0);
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
  const Result fault = w.sharp(fmt::format("emu '{}' --call LATINT --set D1000=0 --json", w.image().string()));
  CHECK(fault.status == 1);
  const auto j = nlohmann::json::parse(fault.out);
  CHECK(j["fault"]["kind"] == "divide by zero");
  CHECK(j["fault"]["address"] == "012344");
  CHECK_THAT(fault.err, Contains("sharp: error: divide by zero at 012344 in LATINT (26 4230  DIVAL'D1000)"));

  const Result runaway = w.sharp(fmt::format("emu '{}' --call LATINT --max-us 20", w.image().string()));
  CHECK(runaway.status == 1);
  CHECK_THAT(runaway.err, Contains("runaway at"));
  CHECK_THAT(runaway.out, Contains("last instructions:"));

  CHECK(w.sharp(fmt::format("emu '{}' --call NOSUCH", w.image().string())).status == 1);
  CHECK_THAT(w.sharp(fmt::format("emu '{}' --call LATINT --set ZG5", w.image().string())).err,
             Contains("--set 'ZG5' is not SYMBOL=VALUE"));
  CHECK(w.sharp("emu /nonexistent.img --call LATINT").status == 1);
}

TEST_CASE("sharp emu --trace writes the executed instructions") {
  const Workdir w;
  const fs::path trace = w.file("trace.txt", "");
  REQUIRE(w.sharp(fmt::format("emu '{}' --call LATINT --trace '{}'", w.image().string(), trace.string())).status == 0);
  const std::string t = slurp(trace);
  CHECK_THAT(t, Contains("012341  44 1161  STRAL'DZG5"));
  CHECK_THAT(t, Contains("012356  55 2340  IJP'LATINT"));
}

TEST_CASE("sharp debug runs a command file, then standard input") {
  const Workdir w;
  const fs::path script = w.file("steps.cmd", "break CLRLIN\ncall LATINT HORNAV=0\nregisters\n");
  const Result r = w.sharp(fmt::format("debug '{}' -f '{}'", w.image().string(), script.string()),
                           "step 2\ncycles\nquit\nexamine AL\n");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("Breakpoint, P: 012355 (CLRLIN)  STRZ'DZG5"));
  CHECK_THAT(r.out, Contains("Returned: 68 us"));  // the two steps finish the call
  CHECK_THAT(r.out, Contains("  LATINT "));
  CHECK(r.out.find("AL:") == std::string::npos);

  const Result bad = w.sharp(fmt::format("debug '{}'", w.image().string()), "bogus\nexamine ZG5\n");
  CHECK(bad.status == 1);
  CHECK_THAT(bad.out, Contains("error: unknown command 'bogus'"));
  CHECK_THAT(bad.out, Contains("011255 (ZG5)"));
  CHECK_THAT(bad.err, Contains("1 command failed"));
}
