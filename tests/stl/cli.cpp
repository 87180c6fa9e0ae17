// `sharp stl`, run as a user runs it: the table, JSON, one cell, the include file.
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "avionics-fixed/stl.hpp"
#include "tests/support/sharp_process.hpp"

using Catch::Contains;
using sharp::test::Run;
using sharp::test::Scratch;

TEST_CASE("sharp stl prints the table") {
  const Scratch s("stl-table");
  const Run r = s.sharp("stl");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("COMMON /STL/ IA(1600):"));
  CHECK_THAT(r.out, Contains("CELL       NAME                 LABEL    ADDRESS SCALE      UNIT      DESCRIPTION\n"));
  CHECK_THAT(r.out, Contains("220        IPHCOM               PHICOM   012003  360        deg       Roll command\n"));
  CHECK_THAT(r.out, Contains("534        IDZG5=IDZG(5)        DZG5     011161  360        deg"));
  CHECK_THAT(r.out, Contains("321        ITHDOT               THDOT    "));
  CHECK_THAT(r.out, Contains("41253/2    rad/s     Pitch rate\n"));
}

TEST_CASE("sharp stl --json gives every cell and alias with its scale and address") {
  const Scratch s("stl-json");
  const Run r = s.sharp("stl --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["block"] == "STL");
  CHECK(j["size"] == 1600);
  CHECK(j["plan"]["windows"][0]["first"] == "000100");
  CHECK(j["plan"]["windows"][1]["last"] == "006377");
  CHECK(j["cells"].size() == sharp::stl::table().cells().size());
  CHECK(j["aliases"].size() == sharp::stl::table().aliases().size());
  bool found = false;
  for (const auto& c : j["cells"]) {
    if (c["name"] != "ITHDOT") continue;
    found = true;
    CHECK(c["cell"] == 321);
    CHECK(c["scale_num"] == 41253);
    CHECK(c["scale_den"] == 2);
    CHECK(c["unit"] == "rad/s");
    CHECK(c["scale_known"] == true);
    CHECK(c["alias_of"].is_null());
    CHECK(c["address"] == sharp::stl::table().find("ITHDOT")->address);
  }
  CHECK(found);
  const auto& first_alias = j["aliases"][0];
  CHECK(first_alias["alias_of"].is_string());
}

TEST_CASE("sharp stl --find shows one cell by name, alias, element, label or number") {
  const Scratch s("stl-find");
  const Run alias = s.sharp("stl --find IDZG5");
  REQUIRE(alias.exit_code == 0);
  CHECK_THAT(alias.out, Contains("name         IDZG5=IDZG(5)\n"));
  CHECK_THAT(alias.out, Contains("address      011161 (from the report)\n"));
  CHECK_THAT(alias.out, Contains("scale        360 counts per deg"));
  const Run element = s.sharp("stl --find 'IZG(5)' --json");
  REQUIRE(element.exit_code == 0);
  const auto j = nlohmann::json::parse(element.out);
  CHECK(j["name"] == "IZG");
  CHECK(j["element_cell"] == 651);
  CHECK(j["element_address_octal"] == "011255");
  const Run number = s.sharp("stl --find 1307");
  REQUIRE(number.exit_code == 0);
  CHECK_THAT(number.out, Contains("element ID(7) is cell 1307"));
  const Run label = s.sharp("stl --find HORNAV");
  REQUIRE(label.exit_code == 0);
  CHECK_THAT(label.out, Contains("name         IHRNAV\n"));
  CHECK_THAT(label.out, Contains("scale        discrete: the word is the flag\n"));
  const Run unscaled = s.sharp("stl --find IKAG");
  CHECK_THAT(unscaled.out, Contains("scale        not given: counts\n"));

  const Run missing = s.sharp("stl --find NOPE");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err == "sharp: error: the STL common has no cell, alias or label 'NOPE'\n");
  const Run gap = s.sharp("stl --find 73");
  CHECK(gap.exit_code == 1);
  CHECK(gap.err == "sharp: error: no named cell of the STL common covers IA(73)\n");
}

TEST_CASE("sharp stl --include writes the include the library generates") {
  const Scratch s("stl-include");
  const Run r = s.sharp("stl --include '" + s.path("stl.inc").string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(sharp::test::read_file(s.path("stl.inc")) == sharp::stl::assembler_include());
  const Run bad = s.sharp("stl --include '" + s.path("no/such/dir/stl.inc").string() + "'");
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Contains("cannot write"));
}
