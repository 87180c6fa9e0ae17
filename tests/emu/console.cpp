// The debugger console driven by scripts, as `sharp debug -f` and standard input drive it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "emu/console.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using Catch::Contains;

namespace {

struct Session {
  emu::Machine machine;
  std::ostringstream out;
  emu::Console console{machine, emu::test::latint_image(), out};
  Session() { machine.load(emu::test::latint_image()); }

  std::string run(const std::string& script) {
    out.str("");
    std::istringstream in(script);
    console.run_script(in, "script");
    return out.str();
  }
};

// Every line must appear in the console's output.
void expect(const std::string& out, std::initializer_list<std::string> lines) {
  for (const std::string& line : lines) CHECK_THAT(out, Contains(line));
}

}  // namespace

TEST_CASE("a script sets a breakpoint, calls LATINT, examines and deposits, and continues") {
  Session s;
  const std::string out = s.run(
      "; the long path of LATINT\n"
      "break CLRLIN\n"
      "call LATINT ZG5=300 LATD2=2000 PHICOM=1000 HORNAV=0 AL=77\n"
      "examine DZG5\n"
      "run\n"
      "examine PHICOM\n"
      "deposit PHICOM -0\n"
      "e PHICOM\n"
      "deposit AL -200\n"
      "e AL\n"
      "e A\n");
  CHECK(s.console.errors() == 0);
  expect(out, {"Breakpoint, P: 012355 (CLRLIN)  STRZ'DZG5",
              "011161 (DZG5)          000115       77  0'0115",
              "Returned: 68 us, 14 instructions; AU=000000 AL=000000",
              "012003 (PHICOM)        003100     1600  0'03100",
              "012003 (PHICOM)        777777       -0  077'07777",
              "AL: 777467  -200",
              "A: 000000777467  261943"});
}

TEST_CASE("the console shows registers, history, cycles, breakpoints and watchpoints") {
  Session s;
  const std::string out = s.run(
      "watch DZG5\n"
      "watch HORNAV r\n"
      "watch\n"
      "call LATINT ZG5=1 LATD2=1 PHICOM=5 HORNAV=1 AL=3\n"
      "registers\n"
      "unwatch all\n"
      "go\n"
      "history 2\n"
      "cycles\n"
      "break LATINT+3\n"
      "break\n"
      "unbreak all\n"
      "break\n"
      "deposit P LATINT+1\n"
      "step\n");
  CHECK(s.console.errors() == 0);
  expect(out, {"  011161 (DZG5) (write)",
              "  011631 (HORNAV) (read)",
              "Watchpoint: 011161 (DZG5) written by 012341 (LATINT+01): 000000 -> 000003",
              "AU=000000 AL=000003 B=000000 P=012342 SR=00 ICR=0",
              "state: in-call",
              "012354  63 2356  JPALNZ'LOK+2",
              "012356  55 2340  IJP'LATINT",
              "time 64 us, 13 instructions, 0 overflows",
              "  LATINT              1            12           60",
              "  012343 (LATINT+03)",
              "no breakpoints",
              "Step expired, P: 012342 (LATINT+02)  ENTAL'ZG5"});
}

TEST_CASE("bad commands are messages with their line, and the script carries on") {
  Session s;
  const std::string out = s.run(
      "bogus\n"
      "r\n"
      "examine NOSUCH\n"
      "deposit AL 9999999\n"
      "step 0\n"
      "watch DZG5 x\n"
      "unbreak 012340\n"
      "call\n"
      "examine 0777777\n"
      "exa AL\n");
  CHECK(s.console.errors() == 9);
  expect(out, {"script:1: error: unknown command 'bogus' (try help)",
              "script:2: error: 'r' is ambiguous: run registers reset",
              "script:3: error: 'NOSUCH': undefined symbol 'NOSUCH'",
              "script:4: error: '9999999': the value 9999999 is outside the 18-bit range",
              "script:5: error: '0' is not a positive count",
              "script:6: error: watch: 'x' is not r, w or rw",
              "script:7: error: no breakpoint at 012340 (LATINT)",
              "script:8: error: call needs a routine",
              "script:9: error: address 777777 is outside memory (32768 words)",
              "AL: 000000  0"});
}

TEST_CASE("help lists every command and explains one") {
  Session s;
  const std::string out = s.run("help\nhelp step\n? e\n");
  for (const char* name : {"step", "run", "break", "unbreak", "watch", "unwatch", "examine", "deposit",
                           "registers", "history", "cycles", "call", "do", "quit"})
    CHECK_THAT(out, Contains(std::string("  ") + name));
  CHECK_THAT(out, Contains("step [N]\n  execute N instructions"));
  CHECK_THAT(out, Contains("  also: e"));
}

TEST_CASE("command files nest with do, quit ends everything, and a runaway loop meets the run limit") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sharp-emu-console-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inner.cmd") << "examine NOSUCH\ndeposit ZG5 0144\n";
  std::ofstream(dir / "outer.cmd") << "do " << (dir / "inner.cmd").string() << "\nexamine ZG5\nquit\nexamine AL\n";
  std::ofstream(dir / "self.cmd") << "do " << (dir / "self.cmd").string() << "\n";
  Session s;
  CHECK_FALSE(s.console.run_file((dir / "outer.cmd").string()));
  CHECK(s.console.quit());
  const std::string out = s.out.str();
  CHECK_THAT(out, Contains((dir / "inner.cmd").string() + ":1: error: 'NOSUCH'"));
  CHECK_THAT(out, Contains("011255 (ZG5)           000144      100  0'0144"));
  CHECK(out.find("AL:") == std::string::npos);  // after quit

  Session loop;
  loop.run("do " + (dir / "self.cmd").string() + "\n");
  CHECK_THAT(loop.out.str(), Contains("nested more than 8 deep"));

  Session spin;
  const std::string out2 = spin.run(
      "deposit 01000 0341000\n"  // JP'01000
      "limit 500\n"
      "run 01000\n"
      "reset\n"
      "e 01000\n");
  expect(out2, {"run limit: 500 us",
               "Limit reached, P: 001000  JP'LOK",
               "001000                 000000        0  0'0"});
  std::filesystem::remove_all(dir);
}
