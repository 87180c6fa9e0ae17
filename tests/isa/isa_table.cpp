// The instruction table is consistent and decodes the words of the report's LATINT listing.
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "isa/isa.hpp"

namespace isa = sharp::isa;
using sharp::word::Word;

TEST_CASE("every code and mnemonic is defined once") {
  std::set<unsigned> codes;
  std::set<std::string> names;
  for (const auto& in : isa::table()) {
    const unsigned code = in.minor >= 0 ? 0100u + static_cast<unsigned>(in.minor) : in.f;
    CHECK(codes.insert(code).second);
    CHECK(names.insert(std::string(in.mnemonic)).second);
    if (!in.alias.empty()) CHECK(names.insert(std::string(in.alias)).second);
    CHECK(isa::decode(isa::encode(in, 0)) == &in);
  }
}

TEST_CASE("the LATINT words decode to the listing's mnemonics") {
  const std::pair<unsigned, const char*> words[] = {
      {0441161, "STRAL"}, {0121255, "ENTAL"}, {0241770, "MULAL"},  {0264230, "DIVAL"},
      {0142003, "ADDAL"}, {0652351, "JPALP"}, {0506100, "CPAL"},   {0714367, "ADDALK"},
      {0631631 & 0, nullptr}, {0632356, "JPALNZ"}, {0401161, "STRZ"}, {0552340, "IJP"}};
  for (auto [bits, name] : words) {
    const auto* in = isa::decode(Word::from_bits(bits));
    if (!name) {
      CHECK(in == nullptr);  // 00 0000: the entry word is data
    } else {
      REQUIRE(in != nullptr);
      CHECK(in->mnemonic == name);
    }
  }
  CHECK(isa::find("CL") == isa::find("STRZ"));
  CHECK(isa::find("DIVA") == isa::find("DIVAL"));
  CHECK(isa::reference_micros(*isa::find("RSHA"), 9) == 8);
}
