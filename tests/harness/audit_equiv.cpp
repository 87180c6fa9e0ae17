// `sharp equiv` and `sharp audit` as library calls: the STOLAND routines pass, the documented LATINT
// exception explains its one difference, and the fixtures' faults are caught.
#include <catch2/catch.hpp>

#include <string>

#include "avionics-fixed/program.hpp"
#include "fixtures.hpp"
#include "harness/audit.hpp"
#include "harness/compare.hpp"
#include "harness/equiv.hpp"
#include "harness/run.hpp"

using namespace sharp;
using namespace sharp::harness;
using nlohmann::json;

namespace {

Scenario approach(double seconds, const std::string& configs) {
  return parse_scenario("duration_s = " + std::to_string(seconds) + R"toml(
ic_frames = 2
[trim]
veq_kt = 69.8
height_ft = 2160
flaps_deg = 40
[stl]
IDS07 = -1
IDS06 = -1
[configs]
)toml" + configs,
                        "fixture.toml");
}

const json& routine(const json& doc, const std::string& name) {
  for (const json& r : doc["routines"])
    if (r["name"] == name) return r;
  FAIL("no routine " << name);
  throw;
}

}  // namespace

TEST_CASE("every STOLAND routine passes its equivalence test", "[equiv]") {
  EquivOptions o;
  o.random_vectors = 60;
  const json doc = equivalence(stoland::program(), {}, o);
  INFO(equivalence_markdown(doc));
  CHECK(doc["pass"] == true);
  CHECK(doc["routines"].size() == stoland::program().routines.size());
  for (const json& r : doc["routines"]) {
    INFO(r["name"]);
    CHECK(r["vectors"].get<std::size_t>() >= 60);
    CHECK(r["fixed_vs_1819"]["mismatches"] == 0);
    CHECK(r["undeclared_writes"].empty());
  }
}

TEST_CASE("recorded vectors come from the closed loop", "[equiv]") {
  EquivOptions o;
  o.random_vectors = 0;
  o.recorded = {approach(1.0, "fixed = \"fixed\"\n")};
  o.recorded_per_scenario = 10;
  const json doc = equivalence(stoland::program(), {"PITATT"}, o);
  o.recorded.clear();
  const json edges_only = equivalence(stoland::program(), {"PITATT"}, o);
  CHECK(routine(doc, "PITATT")["vectors"].get<std::size_t>() ==
        routine(edges_only, "PITATT")["vectors"].get<std::size_t>() + 10);
  CHECK(doc["recorded"].size() == 1);
  CHECK(doc["pass"] == true);
}

TEST_CASE("the LATINT exception explains fixed and 1819A differing at |PHICOM| = 1800", "[equiv]") {
  // PHICOM = 1800 (003410), ZG5 = 0, LATD2 = 1000, HORNAV = -1 (777776), IAL = 0: the FORTRAN keeps
  // DZG5, the listing clears it.
  const json kept = {{"routines",
                      {{{"name", "LATINT"},
                        {"worst",
                         {{{"origin", "the boundary"},
                           {"inputs",
                            {{"IPHCOM", "003410"}, {"IZG5", "000000"}, {"ILATD2", "001750"}, {"IHRNAV", "777776"}, {"IAL", "000144"}}}}}}}}}};
  const json doc = replay(stoland::program(), kept, {});
  const json& r = routine(doc, "LATINT");
  INFO(doc.dump(1));
  CHECK(r["vectors"] == 1);
  CHECK(r["fixed_vs_1819"]["mismatches"] == 0);
  CHECK(r["fixed_vs_1819"]["explained"].get<int>() >= 1);
  CHECK(doc["pass"] == true);
}

TEST_CASE("a routine that writes a cell it does not declare is caught", "[equiv]") {
  EquivOptions o;
  o.random_vectors = 20;
  const json doc = equivalence(fixtures::undeclared_output_program(), {"LATINT"}, o);
  const json& r = routine(doc, "LATINT");
  CHECK(doc["pass"] == false);
  REQUIRE_FALSE(r["undeclared_writes"].empty());
  CHECK(r["undeclared_writes"][0]["cell"] == "IDZG(5)");
}

TEST_CASE("a mis-scaled routine is caught by the overflow report", "[audit]") {
  const Scenario s = approach(1.0, "fixed = \"fixed\"\nfloat = \"float\"\n");
  const json doc = comparison_document(run(fixtures::misscaled_program(), s));
  CHECK(doc["verdict"]["pass"] == false);
  bool found = false;
  for (const json& o : doc["overflows"])
    if (o["config"] == "fixed" && o["routine"] == "PITMIS" && o["cell"] == "IMISCL") {
      found = true;
      CHECK(o["source"] == "newfi");
      CHECK(o["where"].get<std::string>().find("fixtures.cpp:") != std::string::npos);
      CHECK(o["count"].get<int>() > 10);
    }
  CHECK(found);
}

TEST_CASE("a mis-scaled routine is caught by the audit, with a scale that fits", "[audit]") {
  AuditOptions o;
  o.scenarios = {approach(1.0, "fixed = \"fixed\"\n")};
  const json doc = audit(fixtures::misscaled_program(), {"PITMIS"}, o);
  INFO(audit_markdown(doc));
  bool found = false;
  for (const json& c : doc["cells"])
    if (c["name"] == "IMISCL") {
      found = true;
      CHECK(c["overflows"].get<int>() > 10);
      CHECK(c["headroom_bits"].get<int>() < 0);
      REQUIRE_FALSE(c["suggestion"].is_null());
      CHECK(c["suggestion"]["scale"] == "23040");  // -3.95 deg needs one doubling less
    }
  CHECK(found);
  // ITHETA itself is read at its own scale and is fine.
  for (const json& c : doc["cells"])
    if (c["name"] == "ITHETA") CHECK(c["overflows"] == 0);
}

TEST_CASE("the audit of the STOLAND routines finds no overflow", "[audit]") {
  AuditOptions o;
  o.scenarios = {approach(2.0, "fixed = \"fixed\"\n")};
  const json doc = audit(stoland::program(), {}, o);
  CHECK_FALSE(doc["cells"].empty());
  for (const json& c : doc["cells"]) {
    INFO(c["name"]);
    CHECK(c["overflows"] == 0);
    CHECK(c["headroom_bits"].get<int>() >= 0);
  }
}
