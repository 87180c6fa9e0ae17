// The STOLAND STL table of Appendix B: the report's cells, scales and addresses, the OCR decisions,
// and the typed NEWFI cells generated from the same .def lines.
#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "avionics-fixed/stl.hpp"
#include "common/common_block.hpp"
#include "fixed/fixed.hpp"

namespace fx = sharp::fixed;
namespace stl = sharp::stl;
using sharp::common::CellSpec;
using sharp::word::Word;

namespace {

const CellSpec& spec(std::string_view name) {
  const CellSpec* s = stl::table().find(name);
  INFO(name);
  REQUIRE(s != nullptr);
  return *s;
}

// Every word the table names, each once.
std::vector<std::uint32_t> named_words() {
  std::vector<std::uint32_t> words;
  for (const CellSpec& c : stl::table().cells())
    for (int k = 0; k < c.count; ++k) words.push_back(c.address + static_cast<std::uint32_t>(k));
  return words;
}

}  // namespace

TEST_CASE("the report's 1819A addresses of Fig. 2.2 are kept") {
  CHECK(spec("IDZG5").address == 011161);
  CHECK(spec("IZG5").address == 011255);
  CHECK(spec("IHRNAV").address == 011631);
  CHECK(spec("ILATD2").address == 011770);
  CHECK(spec("IPHCOM").address == 012003);
  CHECK(spec("DZG5").name == "IDZG5");
  CHECK(spec("PHICOM").name == "IPHCOM");
  CHECK(spec("HORNAV").name == "IHRNAV");
  // The arrays take their base from the element the listing addresses.
  CHECK(spec("IDZG").address == 011155);
  CHECK(spec("IZG").address == 011251);
  CHECK(stl::table().address(534) == 011161);
  CHECK(stl::table().address(651) == 011255);
  for (const char* name : {"IDZG5", "IZG5", "IHRNAV", "ILATD2", "IPHCOM", "IDZG", "IZG"})
    CHECK(spec(name).address_from_report);
  CHECK_FALSE(spec("IAL").address_from_report);
}

TEST_CASE("every named word has its own address, allocated in bank 1 below LATINT or in the second or third window") {
  const std::vector<std::uint32_t> words = named_words();
  const std::set<std::uint32_t> distinct(words.begin(), words.end());
  CHECK(distinct.size() == words.size());
  for (std::uint32_t a : words) {
    CAPTURE(a);
    // LATINT is stored at 12340 (Fig. 2.3); the second window lies between the lateral and speed areas,
    // the third (tesxan) between ILS.S's code and its storage.
    CHECK(((a >= 010100 && a <= 012337) || (a >= 016200 && a <= 016377) || (a >= 014100 && a <= 014167)));
  }
  // First fit in cell order from the window's first word.
  CHECK(spec("IACCXB").address == 010100);
  CHECK(spec("IACCYB").address == 010101);
  CHECK(spec("IACCZB").address == 010102);

  // Rebuilt from the same specs in any order, the table allocates the same words.
  std::vector<CellSpec> specs;
  for (const auto group : {stl::table().cells(), stl::table().aliases()})
    for (CellSpec c : group) {
      if (c.is_array() || !c.address_from_report) c.address = 0;  // as the .def gives them
      c.address_from_report = false;
      specs.push_back(c);
    }
  std::mt19937 rng(1819);
  std::shuffle(specs.begin(), specs.end(), rng);
  const sharp::common::CommonBlock again("STL", stl::kCells, specs, stl::table().plan(), stl::table().declaration());
  for (const CellSpec& c : stl::table().cells()) {
    CAPTURE(c.name);
    CHECK(again.find(c.name)->address == c.address);
  }
  CHECK(again.assembler_include() == stl::table().assembler_include());
}

TEST_CASE("the B-1 interface cells have B-1's cells and scale factors exactly") {
  struct Row {
    const char* name;
    int cell;
    std::intmax_t num, den;
    const char* unit;
  };
  const Row b1[] = {
      {"IACCXB", 1, 1000, 1, "g"},         {"IACCYB", 2, 1000, 1, "g"},      {"IACCZB", 3, 250, 1, "g"},
      {"ITHETA", 323, 360, 1, "deg"},      {"IPSI", 233, 360, 1, "deg"},      {"IPHI", 1249, 360, 1, "deg"},
      {"IDLFLP", 58, 900, 1, "deg"},       {"ITHRTE", 327, 73431, 1000, "deg/s"},
      {"ITHDOT", 321, 41253, 2, "rad/s"},  {"IPHDOT", 232, 41253, 2, "rad/s"}, {"IPSDOT", 245, 41253, 2, "rad/s"},
      {"IPSIA", 247, 360, 1, "deg"},       {"IZCG", 1246, 4, 1, "ft"},        {"IYCG", 1248, 1, 4, "ft"},
      {"IHCG", 1265, 4, 1, "ft"},          {"IXCG", 1247, 1, 4, "ft"},        {"IRNALT", 1261, 4, 1, "ft"},
      {"IDS45", 77, 1, 1, "discrete"},     {"IDS23", 79, 1, 1, "discrete"},   {"IDS411", 435, 1, 1, "discrete"},
      {"IMODE", 1300, 1, 1, "discrete"},   {"IDELCS", 47, 50000, 827, "deg"}, {"IDLACS", 55, 100000, 4893, "deg"},
      {"IDLRCS", 60, 3125, 54, "deg"},     {"IDLTQC", 62, 25, 1, "deg/s"},
  };
  for (const Row& r : b1) {
    const CellSpec& c = spec(r.name);
    CAPTURE(r.name);
    CHECK(c.cell == r.cell);
    CHECK(c.scale_num == r.num);
    CHECK(c.scale_den == r.den);
    CHECK(c.unit == r.unit);
    CHECK(c.scale_known);
  }
  // The factors as B-1 prints them.
  CHECK(1.0 / spec("ITHDOT").lsb() == 20626.5);
  CHECK(1.0 / spec("ITHRTE").lsb() == Approx(73.431).epsilon(1e-15));
  CHECK(spec("IDELCS").lsb() == 0.01654);  // outputs are given in degrees per count
  CHECK(spec("IDLACS").lsb() == 0.04893);
  CHECK(spec("IDLRCS").lsb() == 0.01728);
  CHECK(spec("IDLTQC").lsb() == 0.04);
  CHECK(spec("IACCZB").lsb() == 0.004);  // 1000 per 4 g
  CHECK(spec("IXCG").lsb() == 4.0);
  // The typed cells are the same numbers, as std::ratio reduced them.
  CHECK(stl::ITHDOT.scale_num == 41253);
  CHECK(stl::ITHDOT.scale_den == 2);
  CHECK(stl::IDELCS.scale_num == 50000);
  CHECK(stl::IDELCS.scale_den == 827);
  STATIC_REQUIRE(std::is_same_v<stl::quantity_t<stl::IPHDOT>, fx::Scaled<std::ratio<41253, 2>, fx::unit::rad_per_s>>);
  STATIC_REQUIRE(std::is_same_v<stl::quantity_t<stl::IXCG>, fx::Scaled<std::ratio<1, 4>, fx::unit::ft>>);
}

TEST_CASE("B-3's discretes, Monte Carlo cells and unscaled directory cells") {
  for (int k = 1; k <= 16; ++k) CHECK(stl::table().covering(1300 + k) == &spec("ID"));
  CHECK(spec("ID").unit == "discrete");
  CHECK(stl::table().address(1307) == spec("ID").address + 6);  // ID(7), altitude hold (section 4.3)
  CHECK(spec("IMDSWT").cell == 1325);
  CHECK(spec("IMDSWT").count == 10);
  CHECK(spec("IZ").cell == 1297);
  CHECK(spec("IZ").scale_num == 4);
  CHECK(spec("IABIAS").cell == 1350);
  for (const char* name : {"IDS01", "IDS02", "IDS06", "IDS07", "IDS08", "IDS12", "IDS13", "IDS14", "IDS16", "IDS18",
                           "IDS112", "IDS113", "IDS214", "IDS44"})
    CHECK(spec(name).unit == "discrete");
  CHECK(spec("IKAG").unit == "counts");
  CHECK_FALSE(spec("IKAG").scale_known);
  CHECK(spec("IKAG").lsb() == 1.0);
  CHECK(spec("IHRNAV").unit == "discrete");
  CHECK(spec("ILATD2").scale_num == 1000);
}

TEST_CASE("the OCR conflicts of B-3 are resolved as docs/stl.md records") {
  const auto& t = stl::table();
  CHECK(t.covering(47)->name == "IDELCS");  // not the directory's IDS23 47
  CHECK(spec("IDS23").cell == 79);           // B-1 and the discretes list
  CHECK(t.covering(73) == nullptr);          // the second 'IDS23 73': the name is lost
  CHECK(t.covering(127)->name == "IDS06");  // not IGNDPH
  CHECK(t.find("IGNDPH") == nullptr);
  CHECK(t.covering(177)->name == "IKPKPH");
  CHECK(spec("IGAARM").cell == 117);
  CHECK(t.covering(182)->name == "IKTHT");
  CHECK(spec("IKTMIL").cell == 183);
  CHECK(spec("IDELSC").alias_of == "IDLACS");  // 'IDLACS [IDELSC] 55'
  CHECK(spec("IDELSC").cell == 55);
  CHECK(spec("ICOSPH").alias_of == "ICSPHI");
  CHECK(spec("IASREF").alias_of == "IZC");     // 'IASREF [IZC18] 679'
  CHECK(spec("IASREF").alias_index == 18);
  CHECK(spec("IASREF").cell == 679);
  CHECK(spec("IDS50").alias_of == "IMODE");
  CHECK(spec("IDACMD").alias_of == "IGACMD");  // a D read as G in the IG column
  CHECK(spec("IYG").cell == 1168);             // 'IY (14) [ZG]'
  CHECK(spec("IYN").cell == 1182);
  CHECK(spec("IANM").is_array());              // the directory's scalar IANM 445 is not taken
  CHECK(t.covering(445) == nullptr);
  CHECK(spec("IBTAGS").label == "BETAGS");
  CHECK(spec("IAL").label == "IAL");  // AL names the register
}

TEST_CASE("the typed cells are the table's, and arrays bind element by element") {
  CHECK(stl::IPHCOM.number == 220);
  CHECK(stl::IDZG5.number == 534);
  CHECK(stl::IZG5.number == 651);
  CHECK(stl::IDZG.first() == 530);
  CHECK(stl::IDZG.last() == 543);
  STATIC_REQUIRE(decltype(stl::IDZG)::size == 14);
  STATIC_REQUIRE(std::is_same_v<stl::quantity_t<stl::IDZG5>, stl::quantity_t<stl::IDZG>>);
  for (const CellSpec& c : stl::table().cells()) {
    CAPTURE(c.name);
    REQUIRE(c.info != nullptr);
    CHECK(c.info->name == c.name);
    CHECK(c.info->number == c.cell);
    CHECK(c.info->scale_num == c.scale_num);
    CHECK(c.info->unit == c.unit);
  }
  for (const CellSpec& a : stl::table().aliases()) {
    CAPTURE(a.name);
    REQUIRE(a.info != nullptr);
    CHECK(a.info->number == a.cell);
  }

  stl::StlCommon block{};
  block[534 - 1] = *Word::from_int(-1234);
  const auto dzg = fx::bind_array<fx::untraced>(stl::IDZG, block);
  const auto dzg5 = fx::bind<fx::untraced>(stl::IDZG5, block);
  CHECK(dzg(5).word().value() == -1234);
  CHECK(&dzg(5).cell() == &stl::IDZG);
  dzg(14) = dzg5;
  CHECK(block[543 - 1].value() == -1234);
  CHECK_THROWS_WITH(dzg(15), "IDZG(15) is outside the array IDZG(1..14)");
  CHECK_THROWS_WITH(dzg(0), "IDZG(0) is outside the array IDZG(1..14)");
  std::array<Word, 540> small{};
  CHECK_THROWS_WITH(fx::bind_array<fx::untraced>(stl::IDZG, small),
                    "IDZG(14) is cells 530..543, outside the 540-word common block");

  // The elements of an array share its descriptor, so a trace keeps one range for the array.
  fx::Context ctx;
  const fx::Scope scope(ctx);
  const auto traced = fx::bind_array<fx::recording>(stl::IDZG, block);
  traced(1) = traced(5);
  traced(2) = traced(1);
  const fx::Range* range = ctx.range("IDZG");
  REQUIRE(range != nullptr);
  CHECK(range->writes == 2);
  CHECK(range->reads == 2);
  CHECK(range->min == -1234);
}
