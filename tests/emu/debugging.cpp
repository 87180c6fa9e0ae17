// The host API's debugging aids on the report's LATINT: breakpoints, watchpoints, the history
// ring, the trace file and the per-routine profile.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "emu/machine.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using emu::Access;
using emu::Machine;
using emu::Stop;
using emu::test::w;
using word::Word;

namespace {

// LATINT with inputs that take the longest path: negative PHICOM inside the limit, HORNAV off.
void load_latint(Machine& m) {
  m.load(emu::test::latint_image());
  m.write("ZG5", w(300));
  m.write("LATD2", w(-2000));
  m.write("PHICOM", w(-1000));
  m.write("HORNAV", w(0));
  m.set_al(w(77));
}

constexpr double kLongestPath = 70.0;

}  // namespace

TEST_CASE("a breakpoint stops before its instruction, and running on executes it and finishes the call") {
  Machine m;
  load_latint(m);
  m.set_breakpoint(m.address_of("CLRLIN"));
  const emu::CallResult first = m.call("LATINT");
  CHECK(first.stop == Stop::breakpoint);
  CHECK(m.in_call());
  CHECK(m.registers().p == m.address_of("CLRLIN"));
  CHECK(m.read("DZG5") == w(77));  // STRZ has not run
  CHECK(m.run() == Stop::returned);
  CHECK(m.read("DZG5") == w(0));
  CHECK(m.call_progress().micros == kLongestPath);
  CHECK(m.call_progress().stop == Stop::returned);
  CHECK(m.clear_breakpoint(m.address_of("CLRLIN")));
  CHECK_FALSE(m.clear_breakpoint(m.address_of("CLRLIN")));
  load_latint(m);
  CHECK(m.call("LATINT").stop == Stop::returned);
}

TEST_CASE("step executes from a breakpoint, and run resumes past the one it stopped at") {
  Machine m;
  load_latint(m);
  const std::uint32_t at = m.address_of("LATINT+3");
  m.set_breakpoint(at);
  m.begin_call(m.address_of("LATINT"));
  CHECK(m.run() == Stop::breakpoint);
  CHECK(m.registers().p == at);
  CHECK(m.step() == Stop::limit);
  CHECK(m.registers().p == at + 1);
  m.set_breakpoint(at + 2);
  CHECK(m.run() == Stop::breakpoint);
  CHECK(m.registers().p == at + 2);
  CHECK(m.run() == Stop::returned);
}

TEST_CASE("watchpoints stop after the instruction that writes or reads the word") {
  Machine m;
  load_latint(m);
  const std::uint32_t dzg5 = m.address_of("DZG5");
  m.set_watchpoint(dzg5, Access::write);
  CHECK(m.call("LATINT").stop == Stop::watchpoint);
  REQUIRE(m.watch_hit().has_value());
  CHECK(m.watch_hit()->address == dzg5);
  CHECK(m.watch_hit()->before == w(0));
  CHECK(m.watch_hit()->after == w(77));
  CHECK(m.watch_hit()->instruction_address == m.address_of("LATINT+1"));
  CHECK(m.registers().p == m.address_of("LATINT+2"));
  CHECK(m.run() == Stop::watchpoint);  // STRZ DZG5
  CHECK(m.watch_hit()->after == w(0));
  CHECK(m.run() == Stop::returned);

  load_latint(m);
  m.clear_watchpoint(dzg5);
  m.set_watchpoint(m.address_of("HORNAV"), Access::read);
  CHECK(m.call("LATINT").stop == Stop::watchpoint);
  CHECK(m.watch_hit()->access == Access::read);
  CHECK(m.registers().p == m.address_of("LATINT+014"));  // after ENTAL HORNAV
  CHECK(m.run() == Stop::returned);
  CHECK(m.call_progress().micros == kLongestPath);  // watching costs no emulated time

  load_latint(m);
  m.clear_watchpoint(m.address_of("HORNAV"));
  m.set_watchpoint(dzg5, Access::read);  // LATINT writes DZG5 but never reads it
  CHECK(m.call("LATINT").stop == Stop::returned);
}

TEST_CASE("the history ring keeps the most recent instructions, oldest first") {
  Machine m;
  load_latint(m);
  m.set_history(5);  // rounds up to 8
  CHECK(m.history_capacity() == 8);
  CHECK(m.call("LATINT").stop == Stop::returned);
  const auto all = m.history(100);
  REQUIRE(all.size() == 8);
  CHECK(all.back().address == m.address_of("LATINT+016"));  // the IJP
  CHECK(all.back().instruction == m.read("LATINT+016"));
  CHECK(all.back().ref_us == 70);
  const auto last3 = m.history(3);
  REQUIRE(last3.size() == 3);
  CHECK(last3[0].address == all[5].address);
  CHECK(m.trace_line(last3[2]).starts_with("012356  55 2340  IJP'LATINT"));
  m.set_history(0);
  CHECK(m.history(10).empty());
}

TEST_CASE("the trace file has one line per executed instruction") {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("sharp-emu-trace-" + std::to_string(getpid()));
  Machine m;
  load_latint(m);
  m.trace_to(file);
  CHECK(m.call("LATINT").stop == Stop::returned);
  m.stop_trace();
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::filesystem::remove(file);
  REQUIRE(lines.size() == 1 + 14);  // a header, then the routine's 14 instructions
  CHECK(lines[0].starts_with("#"));
  CHECK(lines[1].starts_with("012341  44 1161  STRAL'DZG5"));
  CHECK(lines[1].find("AL=000115") != std::string::npos);
  CHECK(lines.back().starts_with("012356  55 2340  IJP'LATINT"));
  CHECK_THROWS_AS(m.trace_to("/nonexistent-dir/trace"), Error);
}

TEST_CASE("profiling counts calls, instructions and self time per routine") {
  Machine m;
  load_latint(m);
  m.call("LATINT");
  CHECK(m.routines().at(1).calls == 0);  // off by default
  m.set_profiling(true);
  for (int i = 0; i < 3; ++i) {
    load_latint(m);  // load clears the counters
    m.set_profiling(true);
    m.call("LATINT");
  }
  const emu::RoutineStats& latint = m.routines().at(1);
  CHECK(latint.name == "LATINT");
  CHECK(latint.calls == 1);
  CHECK(latint.instructions == 14);
  CHECK(m.to_micros(latint.ref_us) == kLongestPath - 4);
  m.call("LATINT");
  CHECK(m.routines().at(1).calls == 2);
  m.reset_counters();
  CHECK(m.routines().at(1).calls == 0);
  CHECK(m.instructions() == 0);
}
