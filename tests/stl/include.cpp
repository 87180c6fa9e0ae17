// The generated 1819A include: it assembles, every label lands on its cell's address, and LATINT
// assembled with it is the listing and the words it was with the hand-written include of Fig. 2.2.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/listing.hpp"
#include "avionics-fixed/stl.hpp"
#include "tests/support/sharp_process.hpp"

namespace as = sharp::assembler;
namespace stl = sharp::stl;
using sharp::common::CellSpec;

namespace {

as::Options with_include() {
  as::Options o;
  o.memory_files["stl.inc"] = stl::assembler_include();
  return o;
}

as::Assembly assemble_latint() {
  return as::assemble({sharp::test::source_path("avionics-1819/constants.s"),
                       sharp::test::source_path("avionics-1819/latint.s")},
                      with_include());
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The listing of latint.s before the STL include was generated: the hand-written include of Fig.
// 2.2's five equates left out, everything else byte for byte.
constexpr const char* kLatintListing =
    "               3*****\n"
    "               3\n"
    "               3 THIS ROUTINE LOADS THE LATERAL INTEGRATOR\n"
    "               3\n"
    "                        INCLUDE'stl.inc\n"
    "                        BANK'1\n"
    "                        ORG'02340\n"
    "                        ROUTINE\n"
    "1 2340 00 0000 LATINT   0'0                LATERAL INTEGRATOR LOAD\n"
    "1 2341 44 1161          STRAL'DZG5\n"
    "1 2342 12 1255          ENTAL'ZG5\n"
    "1 2343 24 1770          MULAL'LATD2\n"
    "1 2344 26 4230          DIVAL'D1000\n"
    "1 2345 14 2003          ADDAL'PHICOM\n"
    "1 2346 44 2003          STRAL'PHICOM\n"
    "1 2347 65 2351          JPALP'LOK+2\n"
    "1 2350 50 6100          CPAL\n"
    "1 2351 71 4367          ADDALK'-1800\n"
    "1 2352 65 2355          JPALP'CLRLIN\n"
    "1 2353 12 1631          ENTAL'HORNAV\n"
    "1 2354 63 2356          JPALNZ'LOK+2\n"
    "1 2355 40 1161 CLRLIN   STRZ'DZG5\n"
    "1 2356 55 2340          IJP'LATINT\n"
    "               3*****\n";
constexpr std::ptrdiff_t kLinesBeforeInclude = 4;  // latint.s's comment banner

}  // namespace

TEST_CASE("the generated include assembles: every label is its cell's address") {
  as::Options o = with_include();
  o.memory_files["main.s"] = "         INCLUDE'stl.inc\n";
  const as::Assembly a = as::assemble({"main.s"}, o);
  CHECK(a.image.words.empty());  // equates only
  std::size_t labels = 0;
  for (const auto group : {stl::table().cells(), stl::table().aliases()})
    for (const CellSpec& c : group) {
      CAPTURE(c.name, c.label);
      const sharp::image::Symbol* s = a.image.find_symbol(c.label);
      REQUIRE(s != nullptr);
      CHECK(s->kind == sharp::image::SymbolKind::equate);
      CHECK(s->value == c.address);
      ++labels;
    }
  CHECK(a.image.symbols.size() == labels);
  CHECK(labels == stl::table().cells().size() + stl::table().aliases().size());
}

TEST_CASE("LATINT assembled with the generated include: the report's words and the same listing") {
  const as::Assembly a = assemble_latint();
  const unsigned expected[15] = {0000000, 0441161, 0121255, 0241770, 0264230, 0142003, 0442003, 0652351,
                                 0506100, 0714367, 0652355, 0121631, 0632356, 0401161, 0552340};
  for (unsigned k = 0; k < 15; ++k) CHECK(a.image.words.at(012340 + k).bits() == expected[k]);
  CHECK(a.image.words.count(012357) == 0);
  CHECK(a.image.words.at(014230).value() == 1000);  // D1000

  std::ostringstream out;
  as::print_lines(out, a.listing, sharp::isa::MachineConfig{});
  std::vector<std::string> lines = split_lines(out.str());
  // latint.s is listed last; the include's own lines follow its INCLUDE line.
  const auto include = std::find(lines.begin(), lines.end(), "                        INCLUDE'stl.inc");
  REQUIRE(include - lines.begin() >= kLinesBeforeInclude);
  const auto included = static_cast<std::ptrdiff_t>(split_lines(stl::assembler_include()).size());
  REQUIRE(lines.end() - include > included);
  std::string latint;
  for (auto line = include - kLinesBeforeInclude; line != lines.end(); ++line) {
    if (line == include + 1) line += included;
    latint += *line + '\n';
  }
  CHECK(latint == kLatintListing);
}

TEST_CASE("INCLUDE finds a memory file by the name written, after the folders") {
  const std::string source = "         INCLUDE'gen.inc\n         BANK'1\n         ORG'0100\n         ENTAL'CELL\n";
  as::Options o;
  o.memory_files["src/main.s"] = source;
  o.memory_files["gen.inc"] = "CELL     EQU'011234\n";
  const as::Assembly a = as::assemble({"src/main.s"}, o);
  CHECK(a.image.words.at(010100).bits() == 0121234);

  // A file next to the including one comes first.
  o.memory_files["src/gen.inc"] = "CELL     EQU'011235\n";
  CHECK(as::assemble({"src/main.s"}, o).image.words.at(010100).bits() == 0121235);

  // Found nowhere: the message names the path next to the including file.
  as::Options none;
  none.memory_files["src/main.s"] = source;
  CHECK_THROWS_WITH(as::assemble({"src/main.s"}, none), Catch::Contains("cannot read 'src/gen.inc'"));
}
