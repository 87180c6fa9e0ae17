// The NEWFI stage's estimate of core and time against the 1819A listings (docs/budget.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <set>
#include <string>

#include "avionics-fixed/program.hpp"
#include "harness/budget.hpp"
#include "harness/equiv.hpp"
#include "isa/isa.hpp"
#include "tests/support/sharp_process.hpp"

using namespace sharp;
using namespace sharp::harness;
using nlohmann::json;

namespace {

const json& routine_table() {
  static const json doc = [] {
    EquivOptions o;
    o.random_vectors = 40;
    return routine_budget(equivalence(stoland::program(), {}, o));
  }();
  return doc;
}

const json& row(const json& doc, const std::string& name) {
  for (const json& r : doc.at("routines"))
    if (r.at("name") == name) return r;
  FAIL("no row for " << name);
  throw;
}

}  // namespace

TEST_CASE("the core estimate takes, per instruction, the most one call executed", "[budget]") {
  const auto index = [](const char* mnemonic) { return static_cast<std::size_t>(isa::find(mnemonic) - isa::table().data()); };
  const std::size_t add = index("ADDAL"), load = index("ENTAL");
  InstructionCounts counts{};
  CoreEstimate core;
  InstructionCounts before = counts;
  counts[load] += 1;
  counts[add] += 2;
  core.add_call(before, counts);  // a call through two adds
  before = counts;
  counts[load] += 2;
  counts[add] += 1;
  core.add_call(before, counts);  // another path: two loads, one add
  CHECK(core.calls() == 2);
  CHECK(core.words() == 4);
}

TEST_CASE("every routine with a listing has an estimate and a measurement", "[budget]") {
  const json& doc = routine_table();
  std::set<std::string> rows;
  for (const json& r : doc.at("routines")) rows.insert(r.at("name").get<std::string>());
  for (const RoutineSpec& r : stoland::program().routines) {
    if (!r.has(Form::emulated)) continue;
    INFO(r.name);
    REQUIRE(rows.count(std::string(r.name)) == 1);
    const json& x = row(doc, std::string(r.name));
    CHECK(x.at("calls").get<std::uint64_t>() > 0);
    CHECK(x.at("code_words").at("estimate").get<std::uint64_t>() > 0);
    CHECK(x.at("code_words").at("measured").get<std::uint64_t>() > 0);
    CHECK(x.at("time_us").at("measured").at("mean").get<double>() > 0);
    CHECK(x.at("time_us").at("estimate").at("worst").get<double>() >= x.at("time_us").at("estimate").at("mean").get<double>());
    CHECK(std::isfinite(x.at("code_words").at("error_pct").get<double>()));
    CHECK(std::isfinite(x.at("time_us").at("error_pct").at("mean").get<double>()));
    CHECK(std::isfinite(x.at("time_us").at("error_pct").at("worst").get<double>()));
  }
  CHECK(doc.at("accuracy").at("code_words").at("routines").get<std::size_t>() == rows.size());
}

TEST_CASE("the estimate of a routine without loops is close to its listing", "[budget]") {
  // LATINT is Fig. 2.2: straight-line code, so every word is an instruction some call executes. The
  // harness enters it through LATINC (4 words: AL = IAL, RJP LATINT), then its 15 words.
  const json& latint = row(routine_table(), "LATINT");
  CHECK(latint.at("code_words").at("listing").at("routines") == json::array({"LATINC", "LATINT"}));
  CHECK(latint.at("code_words").at("measured").get<std::uint64_t>() == 19);
  CHECK(std::fabs(latint.at("code_words").at("error_pct").get<double>()) <= 25);
  CHECK(std::fabs(latint.at("time_us").at("error_pct").at("worst").get<double>()) <= 25);
}

TEST_CASE("the equivalence document carries each listed routine's stage report", "[budget]") {
  EquivOptions o;
  o.random_vectors = 20;
  const json doc = equivalence(stoland::program(), {"LATINT"}, o);
  const json& b = doc.at("routines").at(0).at("budget");
  CHECK(b.at("cycle_us").get<double>() == isa::kReferenceCycleMicros);
  // The measured time per call is the equivalence run's own 1819A time.
  CHECK(b.at("time_us").at("measured").at("worst").get<double>() == doc.at("routines").at(0).at("cycles_us").at("max_us").get<double>());
  CHECK(b.at("code_words").at("listing").at("total").get<std::uint32_t>() >= b.at("code_words").at("measured").get<std::uint32_t>());
  CHECK(equivalence_markdown(doc).find("NEWFI estimate against the 1819A listing") != std::string::npos);
}

TEST_CASE("docs/budget.md's table has a sane row for every routine with a listing", "[budget][docs]") {
  const std::string doc = test::read_file(test::source_path("docs/budget.md"));
  REQUIRE(!doc.empty());
  const std::regex line(R"(\| ([A-Z0-9]+) \| (\d+) \| (\d+) \| (\d+) \| ([+-]\d+) % \| ([\d.]+) \| ([\d.]+) \| ([+-]\d+) % \|)");
  std::set<std::string> found;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), line); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    INFO(m.str());
    CHECK(std::stoul(m[2]) > 0);   // calls
    CHECK(std::stoul(m[4]) > 0);   // listing words
    CHECK(std::stod(m[7]) > 0);    // measured µs
    CHECK(std::isfinite(std::stod(m[5])));
    found.insert(m[1]);
  }
  for (const RoutineSpec& r : stoland::program().routines)
    if (r.has(Form::emulated)) CHECK(found.count(std::string(r.name)) == 1);
}
