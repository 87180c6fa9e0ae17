// The disassembler: listing form through the instruction table, and the round trip
// assemble -> disassemble -> assemble giving the same image, for every listing in the tree.
#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "isa/isa.hpp"
#include "tests/support/avionics_1819.hpp"
#include "tests/support/sharp_process.hpp"

namespace as = sharp::assembler;
namespace image = sharp::image;
namespace fs = std::filesystem;
using sharp::word::Word;

namespace {

const sharp::isa::MachineConfig kMachine;

std::vector<fs::path> sources_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".s") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string source_of(const image::Image& im) {
  std::ostringstream out;
  as::print_source(out, as::disassemble(im, kMachine));
  return out.str();
}

image::Image reassemble(const std::string& source) {
  as::Options o;
  o.memory_files["disassembled.s"] = source;
  return as::assemble({"disassembled.s"}, o).image;
}

// Everything but the source map, which names the file the words came from.
void check_same_image(const image::Image& a, const image::Image& b) {
  CHECK(a.words == b.words);
  CHECK(a.kinds == b.kinds);
  CHECK(a.symbols == b.symbols);
  CHECK(a.routines == b.routines);
}

void check_round_trip(const image::Image& original) {
  const std::string source = source_of(original);
  INFO(source);
  const image::Image again = reassemble(source);
  check_same_image(original, again);
  CHECK(source_of(again) == source);  // a fixed point
}

}  // namespace

TEST_CASE("round trip: the avionics-1819 listings, assembled as one program") {
  const auto files = sources_in(sharp::test::source_path("avionics-1819"));
  REQUIRE_FALSE(files.empty());
  check_round_trip(as::assemble(files, sharp::test::avionics_1819_options()).image);
}

TEST_CASE("round trip: each of the tests' own listings") {
  const auto files = sources_in(sharp::test::source_path("tests/asm/sources"));
  REQUIRE_FALSE(files.empty());
  for (const auto& file : files) {
    INFO(file.string());
    check_round_trip(as::assemble({file}).image);
  }
}

TEST_CASE("round trip: random words of every kind, labels and routines") {
  std::mt19937 rng(1819);
  std::uniform_int_distribution<std::uint32_t> any_word(0, sharp::word::kWordMask);
  image::Image im;
  for (std::uint32_t a = 010000; a < 010000 + 3000; ++a) {
    if (rng() % 7 == 0) continue;  // gaps, so ORG is exercised
    im.words[a] = Word::from_bits(any_word(rng));
    const auto kind = rng() % 10;
    if (kind == 0) im.kinds[a] = image::WordKind::constant;
    if (kind == 1) im.kinds[a] = image::WordKind::data;
  }
  im.words[020000] = Word::from_bits(0);  // a second bank
  // A routine is contiguous (an ORG ends it), and is followed by more words in its section.
  for (std::uint32_t a = 010100; a <= 010151; ++a) im.words.try_emplace(a, Word::from_bits(any_word(rng)));
  im.symbols.push_back({"ENTRY", 010100, image::SymbolKind::code});
  im.words[010100] = Word::from_bits(0);
  im.kinds.erase(010100);
  im.routines.push_back({"ENTRY", 010100, 010150, 0, 0, 0});
  im.routines.back().code_words = im.count_words(010100, 010150).code;
  im.routines.back().constant_words = im.count_words(010100, 010150).constant;
  im.routines.back().data_words = im.count_words(010100, 010150).data;
  im.symbols.push_back({"SEVEN", 7, image::SymbolKind::equate});
  // The assembler records symbols sorted by name; so must the original for an equal image.
  std::sort(im.symbols.begin(), im.symbols.end(), [](auto& x, auto& y) { return x.name < y.name; });
  check_round_trip(im);
}

TEST_CASE("a word as a statement, named by the image's symbols") {
  const auto a = as::assemble({sharp::test::source_path("avionics-1819/constants.s"),
                               sharp::test::source_path("avionics-1819/latint.s")},
                              sharp::test::avionics_1819_options());
  const auto text = [&](std::uint32_t address) {
    return as::statement_text(a.image.words.at(address), address, &a.image, kMachine);
  };
  CHECK(text(012340) == "0'0");
  CHECK(text(012341) == "STRAL'DZG5");
  CHECK(text(012344) == "DIVAL'D1000");
  CHECK(text(012347) == "JPALP'LOK+2");
  CHECK(text(012350) == "CPAL");
  CHECK(text(012351) == "ADDALK'-1800");
  CHECK(text(012352) == "JPALP'CLRLIN");
  CHECK(text(012356) == "IJP'LATINT");
  const auto plain = [](unsigned bits, std::uint32_t address) {
    return as::statement_text(Word::from_bits(bits), address, nullptr, kMachine);
  };
  CHECK(plain(0441161, 012341) == "STRAL'011161");
  CHECK(plain(0340100, 010000) == "JP'010100");
  CHECK(plain(0340100, 010077) == "JP'LOK+1");
  CHECK(plain(0340100, 010100) == "JP'LOK");
  CHECK(plain(0717777, 0) == "ADDALK'-0");
  CHECK(plain(0506105, 0) == "050'06105");  // CPAL with a k it does not use
  CHECK(plain(0507700, 0) == "050'07700");  // an unassigned minor code
  CHECK(plain(0770001, 0) == "077'01");
  CHECK(plain(0504203, 0) == "RSHAL'3");
  CHECK(text(012343) == "MULAL'LATD2");
  CHECK(as::statement_text(Word::from_bits(0144231), 012344, &a.image, kMachine) == "ADDAL'D1000+1");
  CHECK(as::statement_text(Word::from_bits(0144241), 012344, &a.image, kMachine) == "ADDAL'014241");
  sharp::isa::MachineConfig small;
  small.bank_words = 04000;
  CHECK(as::statement_text(Word::from_bits(0124000), 0, nullptr, small) == "012'04000");
}
