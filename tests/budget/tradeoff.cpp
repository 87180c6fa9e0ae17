// `sharp budget`'s trade-offs as library calls: core by bank, the worst frame at several memory-cycle
// times, a memory too small for the program, the document's schema.
#include <catch2/catch.hpp>

#include <string>

#include "avionics-fixed/program.hpp"
#include "common/common_block.hpp"
#include "harness/budget.hpp"
#include "support/error.hpp"
#include "tests/support/sharp_process.hpp"

using namespace sharp;
using namespace sharp::harness;
using nlohmann::json;

namespace {

Scenario short_attitude_hold() {
  Scenario s = load_scenario(test::source_path("examples/attitude-hold.toml"));
  s.duration_s = 6;  // through the pitch step at 5 s
  return s;
}

const json& at_cycles(const std::vector<double>& cycles) {
  static std::map<std::vector<double>, json> docs;
  auto it = docs.find(cycles);
  if (it == docs.end()) {
    BudgetOptions o;
    o.cycles_us = cycles;
    it = docs.emplace(cycles, program_budget(stoland::program(), short_attitude_hold(), o)).first;
  }
  return it->second;
}

}  // namespace

TEST_CASE("a slower memory cycle scales every frame in proportion", "[budget]") {
  // The emulator counts time in the table's reference microseconds; the cycle only converts them,
  // and the program's path does not depend on its speed, so the worst frame is the same frame.
  const json& doc = at_cycles({2.0, 1.5, 3.0});
  const json& f = doc.at("frames");
  REQUIRE(f.size() == 3);
  const double base = f[0].at("worst_us").get<double>();
  CHECK(base > 0);
  CHECK(f[1].at("worst_us").get<double>() == base * 0.75);
  CHECK(f[2].at("worst_us").get<double>() == base * 1.5);
  CHECK(f[1].at("mean_us").get<double>() == Approx(f[0].at("mean_us").get<double>() * 0.75).epsilon(1e-12));
  CHECK(f[1].at("worst_frame") == f[0].at("worst_frame"));
  CHECK(f[2].at("margin_us").get<double>() == 50000.0 - base * 1.5);
  CHECK(doc.at("fits").get<bool>());
  const std::string md = program_budget_markdown(doc);
  CHECK(md.find("At a 1.5 µs cycle the worst frame is") != std::string::npos);
}

TEST_CASE("a cycle too slow for the frame is an overrun, not a crash", "[budget]") {
  const json& base = at_cycles({2.0});
  const double worst = base.at("frames")[0].at("worst_us").get<double>();
  const double slow = 2.0 * 60000.0 / worst;  // the worst frame would take 60 ms
  const json& doc = at_cycles({slow});
  const json& f = doc.at("frames")[0];
  CHECK_FALSE(f.at("fits").get<bool>());
  CHECK_FALSE(doc.at("fits").get<bool>());
  CHECK(program_budget_markdown(doc).find("does not keep to the frame") != std::string::npos);
}

TEST_CASE("core is totalled by bank against the capacity", "[budget]") {
  const json& doc = at_cycles({2.0});
  const json& core = doc.at("core");
  std::uint32_t used = 0;
  for (const json& b : core.at("banks")) {
    CHECK(b.at("used").get<std::uint32_t>() == b.at("program").get<std::uint32_t>() + b.at("constants").get<std::uint32_t>() +
                                                   b.at("data").get<std::uint32_t>() + b.at("common").get<std::uint32_t>());
    CHECK(b.at("free").get<std::uint32_t>() == b.at("capacity").get<std::uint32_t>() - b.at("used").get<std::uint32_t>());
    used += b.at("used").get<std::uint32_t>();
  }
  const json& total = core.at("total");
  CHECK(total.at("used").get<std::uint32_t>() == used);
  CHECK(total.at("capacity").get<std::uint32_t>() == 32768);
  CHECK(total.at("program").get<std::uint32_t>() > 0);
  int cells = 0;
  for (const common::CellSpec& s : stoland::program().block->cells()) cells += s.count;
  CHECK(total.at("common").get<int>() == cells);
}

TEST_CASE("a memory too small for the program is refused with a message", "[budget]") {
  BudgetOptions o;
  o.machine.memory_words = 4096;  // bank 0 only: the program is in bank 1
  try {
    program_budget(stoland::program(), short_attitude_hold(), o);
    FAIL("a 4096-word memory was accepted");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("does not fit a memory of 4096 words in banks of 4096"));
  }
  BudgetOptions odd;
  odd.machine.memory_words = 5000;  // not whole banks: no 1819A the emulator can be
  CHECK_THROWS_WITH(program_budget(stoland::program(), short_attitude_hold(), odd),
                    Catch::Contains("memory size 5000 is not a whole number of 4096-word banks"));
  BudgetOptions small_banks;
  small_banks.machine.bank_words = 2048;  // the listings' ORG offsets are for 4096-word banks
  CHECK_THROWS_WITH(program_budget(stoland::program(), short_attitude_hold(), small_banks),
                    Catch::Contains("does not fit a memory of 32768 words in banks of 2048"));
}

TEST_CASE("the budget document's schema", "[budget]") {
  const json& doc = at_cycles({1.5, 2.0});
  CHECK(doc.at("tool") == "sharp");
  CHECK(doc.at("report") == "budget");
  CHECK(doc.at("scenario").at("name") == "attitude-hold");
  CHECK(doc.at("machine").at("memory_words") == 32768);
  CHECK(doc.at("machine").at("bank_words") == 4096);
  CHECK(doc.at("machine").at("banks") == 8);
  CHECK(doc.at("frame_budget_us").get<double>() == 50000.0);
  for (const char* key : {"bank", "program", "constants", "data", "common", "used", "capacity", "free"})
    CHECK(doc.at("core").at("total").contains(key));
  for (const json& f : doc.at("frames")) {
    for (const char* key : {"cycle_us", "frames", "mean_us", "worst_us", "worst_frame", "worst_time_s", "margin_us",
                            "margin_pct", "fits", "error"})
      CHECK(f.contains(key));
    CHECK(f.at("frames").get<std::uint64_t>() > 100);
    CHECK(f.at("error").is_null());
  }
}
