// Acceptance: the report's LATINT (Fig. 2.2) assembles from avionics-1819/ to exactly its 15 words,
// and the listing lines carry the report's columns.
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/listing.hpp"
#include "tests/support/avionics_1819.hpp"
#include "tests/support/sharp_process.hpp"

namespace as = sharp::assembler;

namespace {

as::Assembly assemble_latint() {
  return as::assemble({sharp::test::source_path("avionics-1819/constants.s"),
                       sharp::test::source_path("avionics-1819/latint.s")},
                      sharp::test::avionics_1819_options());
}

std::string collapse_blanks(const std::string& s) {
  std::istringstream in(s);
  std::string word, out;
  while (in >> word) out += (out.empty() ? "" : " ") + word;
  return out;
}

std::vector<std::string> listing_lines(const as::Assembly& a) {
  std::ostringstream out;
  as::print_lines(out, a.listing, sharp::isa::MachineConfig{});
  std::vector<std::string> lines;
  std::istringstream in(out.str());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("LATINT assembles to the 15 words of Fig. 2.2") {
  const as::Assembly a = assemble_latint();
  const unsigned expected[15] = {0000000, 0441161, 0121255, 0241770, 0264230, 0142003, 0442003, 0652351,
                                 0506100, 0714367, 0652355, 0121631, 0632356, 0401161, 0552340};
  for (unsigned k = 0; k < 15; ++k) {
    INFO("address 0" << std::oct << 012340 + k);
    REQUIRE(a.image.words.count(012340 + k) == 1);
    CHECK(a.image.words.at(012340 + k).bits() == expected[k]);
  }
  CHECK(a.image.words.at(014230).value() == 1000);  // D1000
  CHECK(a.image.words.size() == 16);
  REQUIRE(a.image.routines.size() == 1);
  CHECK(a.image.routines.front() == sharp::image::Routine{"LATINT", 012340, 012356, 15, 0, 0});
  REQUIRE(a.image.find_symbol("CLRLIN") != nullptr);
  CHECK(a.image.find_symbol("CLRLIN")->value == 012355);
  CHECK(a.image.find_symbol("D1000")->kind == sharp::image::SymbolKind::constant);
  CHECK(a.image.find_symbol("DZG5")->kind == sharp::image::SymbolKind::equate);
}

TEST_CASE("the LATINT listing has the report's columns") {
  // Fig. 2.2 with the two OCR faults mended (UJVAL for DIVAL, -18000 for -1800; see
  // docs/assembler.md): bank, octal address, function code, operand, label and source.
  const std::vector<std::string> report = {
      "3*****",
      "3",
      "3 THIS ROUTINE LOADS THE LATERAL INTEGRATOR",
      "3",
      "1 2340 00 0000 LATINT 0'0 LATERAL INTEGRATOR LOAD",
      "1 2341 44 1161 STRAL'DZG5",
      "1 2342 12 1255 ENTAL'ZG5",
      "1 2343 24 1770 MULAL'LATD2",
      "1 2344 26 4230 DIVAL'D1000",
      "1 2345 14 2003 ADDAL'PHICOM",
      "1 2346 44 2003 STRAL'PHICOM",
      "1 2347 65 2351 JPALP'LOK+2",
      "1 2350 50 6100 CPAL",
      "1 2351 71 4367 ADDALK'-1800",
      "1 2352 65 2355 JPALP'CLRLIN",
      "1 2353 12 1631 ENTAL'HORNAV",
      "1 2354 63 2356 JPALNZ'LOK+2",
      "1 2355 40 1161 CLRLIN STRZ'DZG5",
      "1 2356 55 2340 IJP'LATINT",
      "3*****",
  };
  const as::Assembly a = assemble_latint();
  const std::vector<std::string> lines = listing_lines(a);
  // The report's lines appear in order (the listing also has the directives and the included STL
  // equates the figure does not print) ...
  std::size_t next = 0;
  std::size_t first_code = 0;
  for (std::size_t i = 0; i < lines.size() && next < report.size(); ++i) {
    if (collapse_blanks(lines[i]) != report[next]) continue;
    if (report[next].rfind("1 2340", 0) == 0) first_code = i;
    ++next;
  }
  CHECK(next == report.size());
  // ... and the 15 words are 15 consecutive listing lines.
  REQUIRE(first_code + 15 <= lines.size());
  for (std::size_t k = 0; k < 15; ++k) CHECK(collapse_blanks(lines[first_code + k]) == report[4 + k]);

  // Fixed columns: bank in 1, address 3-6, function code 8-9, operand 11-14, label from 16.
  bool found = false;
  for (const std::string& line : lines) {
    if (line.rfind("1 2340", 0) != 0) continue;
    found = true;
    CHECK(line.substr(0, 21) == "1 2340 00 0000 LATINT");
  }
  CHECK(found);
}
