// The image text format reads back to the identical image, and a malformed image is reported at
// file:line:column.
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "image/image_io.hpp"

namespace image = sharp::image;
using sharp::word::Word;

namespace {

image::Image sample_image() {
  image::Image im;
  im.words[012340] = Word::from_bits(0);
  im.words[012341] = Word::from_bits(0441161);
  im.words[014230] = Word::from_bits(01750);
  im.words[014231] = Word::minus_zero();
  im.kinds[014230] = image::WordKind::constant;
  im.kinds[014231] = image::WordKind::data;
  im.symbols = {{"LATINT", 012340, image::SymbolKind::code},
                {"D1000", 014230, image::SymbolKind::constant},
                {"DZG5", 011161, image::SymbolKind::equate},
                {"CELL", 014231, image::SymbolKind::data}};
  im.routines = {{"LATINT", 012340, 012341, 2, 0, 0}};
  im.source[012340] = {"avionics-1819/latint.s", 12, 1};
  im.source[012341] = {"dir with \"quotes\" and \\ back\nslash.s", 13, 10};
  return im;
}

std::string error_of(const std::string& text) {
  try {
    (void)image::parse(text, "bad.img");
  } catch (const sharp::SourceError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("an image round-trips exactly through its text form") {
  const image::Image im = sample_image();
  const std::string text = image::to_text(im);
  const image::Image back = image::parse(text, "x.img");
  CHECK(back == im);
  CHECK(image::to_text(back) == text);
  CHECK(text.find("word 012341 441161\n") != std::string::npos);
  CHECK(text.find("word 014230 001750 constant\n") != std::string::npos);
  CHECK(text.find("symbol DZG5 011161 equate\n") != std::string::npos);
  CHECK(text.find("routine LATINT 012340 012341 2 0 0\n") != std::string::npos);
  CHECK(text.rfind(std::string(image::kFormatHeader) + "\n", 0) == 0);
}

TEST_CASE("an image differs after any field changes") {
  const image::Image im = sample_image();
  image::Image other = im;
  other.source[012340].column = 2;
  CHECK_FALSE(other == im);
  other = im;
  other.kinds.erase(014231);
  CHECK_FALSE(other == im);
  other = im;
  other.routines[0].data_words = 1;
  CHECK_FALSE(other == im);
}

TEST_CASE("the reader accepts comments, blank lines and any record order") {
  const auto im = image::parse(
      "# an image by hand\n\nsharp-1819a-image 1\n  symbol A 000001 data  # trailing\n"
      "word 1 777777 data\r\n",
      "hand.img");
  REQUIRE(im.words.size() == 1);
  CHECK(im.words.at(1) == Word::minus_zero());
  CHECK(im.kinds.at(1) == image::WordKind::data);
  REQUIRE(im.find_symbol("A") != nullptr);
  CHECK(im.find_symbol("B") == nullptr);
}

TEST_CASE("a malformed image is a SourceError at file:line:column") {
  const std::string h = "sharp-1819a-image 1\n";
  CHECK(error_of("word 1 2\n") ==
        "bad.img:1:1: not a SHARP image: expected the header 'sharp-1819a-image 1'");
  CHECK(error_of("") == "bad.img:1:1: not a SHARP image: expected the header 'sharp-1819a-image 1'");
  CHECK(error_of(h + "word 012348 0\n") ==
        "bad.img:2:6: the address must be an octal number of at most 6 digits, not '012348'");
  CHECK(error_of(h + "word 1 1000000\n") ==
        "bad.img:2:8: the word must be an octal number of at most 6 digits, not '1000000'");
  CHECK(error_of(h + "word 1 2\nword 1 3\n") == "bad.img:3:6: address 000001 is given twice");
  CHECK(error_of(h + "word 1 2 code\n") ==
        "bad.img:2:10: unknown kind 'code' (expected constant, data)");
  CHECK(error_of(h + "word 1\n") == "bad.img:2:1: expected 'word ADDRESS CONTENTS [constant|data]'");
  CHECK(error_of(h + "symbol A 1 code extra\n") == "bad.img:2:17: expected 'symbol NAME VALUE KIND'");
  CHECK(error_of(h + "symbol A 1 code\nsymbol A 2 data\n") ==
        "bad.img:3:8: symbol 'A' is defined twice");
  CHECK(error_of(h + "routine R 10 7 1 0 0\n") ==
        "bad.img:2:14: the routine's last address is before its entry");
  CHECK(error_of(h + "routine R 10 17 x 0 0\n") ==
        "bad.img:2:17: the code word count must be a decimal count, not 'x'");
  CHECK(error_of(h + "source 1 2 3 a.s\n") == "bad.img:2:14: the source file name must be quoted");
  CHECK(error_of(h + "source 1 2 3 \"a.s\n") == "bad.img:2:14: unterminated quoted string");
  CHECK(error_of(h + "source 1 2 3 \"a\\t\"\n") == "bad.img:2:16: unknown escape '\\t'");
  CHECK(error_of(h + "words 1 2\n") ==
        "bad.img:2:1: unknown record 'words' (expected word, symbol, routine or source)");
}

TEST_CASE("an image that cannot be written is refused") {
  image::Image im;
  im.kinds[5] = image::WordKind::data;
  CHECK_THROWS_WITH(image::to_text(im), "image: address 000005 has a kind but no word");
  im = {};
  im.symbols.push_back({"TWO WORDS", 1, image::SymbolKind::code});
  CHECK_THROWS_WITH(image::to_text(im),
                    "image: symbol name 'TWO WORDS' cannot be written (empty, blanks or quotes)");
  CHECK_THROWS_AS(image::load("/nonexistent/x.img"), sharp::Error);
}

TEST_CASE("any corruption of an image is read or refused with a SourceError") {
  const std::string text = image::to_text(sample_image());
  std::mt19937 rng(1819);
  const std::string junk = "0179 \"\\\nwordsymbolx#";
  for (int n = 0; n < 3000; ++n) {
    std::string bad = text;
    for (auto edits = 1 + rng() % 4; edits > 0; --edits)
      bad[rng() % bad.size()] = junk[rng() % junk.size()];
    try {
      (void)image::parse(bad, "bad.img");
    } catch (const sharp::SourceError&) {
    }
  }
}
