// `sharp asm`, `sharp disasm` and `sharp isa`, run end to end as a user runs them.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "image/image_io.hpp"
#include "tests/support/avionics_1819.hpp"
#include "tests/support/sharp_process.hpp"

namespace fs = std::filesystem;
using sharp::test::read_file;
using sharp::test::Run;
using sharp::test::Scratch;
using sharp::test::source_path;

namespace {

// The report's LATINT and the generated STL include it needs, in the scratch folder `s`.
std::string latint_files(const Scratch& s) {
  return fmt::format("'{}' '{}' {}", source_path("avionics-1819/constants.s").string(),
                     source_path("avionics-1819/latint.s").string(), sharp::test::stl_include_argument(s));
}

}  // namespace

TEST_CASE("sharp asm writes the image and the listing and prints the core size") {
  const Scratch s("asm");
  const Run r = s.sharp("asm " + latint_files(s) + " -o '" + s.path("l.img").string() + "' --listing '" +
                        s.path("l.lst").string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("LATINT     012340 012356     15      0      0     15") != std::string::npos);
  const auto im = sharp::image::load(s.path("l.img"));
  CHECK(im.words.size() == 16);
  CHECK(im.words.at(012344).bits() == 0264230);
  const std::string listing = read_file(s.path("l.lst"));
  CHECK(listing.find("1 2340 00 0000 LATINT   0'0") != std::string::npos);
  CHECK(listing.find("SYMBOLS\n") != std::string::npos);
  CHECK(listing.find("CORE SIZE (words)\n") != std::string::npos);
}

TEST_CASE("sharp asm --json summarises the assembly") {
  const Scratch s("json");
  const Run r = s.sharp("asm " + latint_files(s) + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["ok"] == true);
  CHECK(j["words"] == 16);
  CHECK(j["routines"][0]["name"] == "LATINT");
  CHECK(j["routines"][0]["entry"] == 012340);
  CHECK(j["routines"][0]["words"]["code"] == 15);
  CHECK(j["banks"][0]["bank"] == 1);
  CHECK(j["banks"][0]["capacity"] == 4096);
  CHECK(j["outside_routines"]["constant"] == 1);
}

TEST_CASE("sharp asm reports every error with file:line:column and exits 1") {
  const Scratch s("errors");
  const fs::path bad = s.write("bad.s",
                               "         ENTAL'NOWHERE\n"
                               "         ADDALK'-18000\n"
                               "         UJVAL'D1000\n"
                               "         STRAL'1\n");
  const std::string image = s.path("bad.img").string();
  const Run r = s.sharp("asm '" + bad.string() + "' -o '" + image + "'");
  CHECK(r.exit_code == 1);
  const std::string f = bad.string();
  CHECK(r.err == f + ":1:16: error: undefined symbol 'NOWHERE'\n" + f +
                     ":2:17: error: the K constant -18000 is outside the 12-bit range -2047..2047\n" + f +
                     ":3:10: error: unknown operation 'UJVAL'\n"
                     "sharp: error: 3 errors in the assembly; nothing written\n");
  CHECK(r.out.empty());
  CHECK_FALSE(fs::exists(image));

  const Run j = s.sharp("asm '" + bad.string() + "' --json");
  CHECK(j.exit_code == 1);
  const auto json = nlohmann::json::parse(j.out);
  CHECK(json["ok"] == false);
  REQUIRE(json["errors"].size() == 3);
  CHECK(json["errors"][1]["line"] == 2);
  CHECK(json["errors"][1]["column"] == 17);
  CHECK(json["errors"][2]["message"] == "unknown operation 'UJVAL'");

  const Run missing = s.sharp("asm '" + s.path("none.s").string() + "'");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find(s.path("none.s").string() + ": error: cannot read") == 0);
}

TEST_CASE("sharp disasm lists an image, as a listing, as source and as JSON") {
  const Scratch s("disasm");
  const std::string image = s.path("l.img").string();
  REQUIRE(s.sharp("asm " + latint_files(s) + " -o '" + image + "'").exit_code == 0);

  const Run listing = s.sharp("disasm '" + image + "'");
  REQUIRE(listing.exit_code == 0);
  CHECK(listing.out.find("1 2347 65 2351          JPALP'LOK+2\n") != std::string::npos);
  CHECK(listing.out.find("CORE SIZE (words)") != std::string::npos);

  const Run source = s.sharp("disasm '" + image + "' --source");
  REQUIRE(source.exit_code == 0);
  s.write("again.s", source.out);
  const std::string again = s.path("again.img").string();
  REQUIRE(s.sharp("asm '" + s.path("again.s").string() + "' -o '" + again + "'").exit_code == 0);
  CHECK(sharp::image::load(again).words == sharp::image::load(image).words);

  const Run json = s.sharp("disasm '" + image + "' --json");
  REQUIRE(json.exit_code == 0);
  const auto j = nlohmann::json::parse(json.out);
  bool found = false;
  for (const auto& line : j["lines"])
    if (line.contains("address") && line["address"] == 012350) {
      found = true;
      CHECK(line["word"] == 0506100);
      CHECK(line["text"] == "         CPAL");
    }
  CHECK(found);

  s.write("broken.img", "sharp-1819a-image 1\nword 012348 0\n");
  const Run broken = s.sharp("disasm '" + s.path("broken.img").string() + "'");
  CHECK(broken.exit_code == 1);
  CHECK(broken.err == "sharp: error: " + s.path("broken.img").string() +
                          ":2:6: the address must be an octal number of at most 6 digits, not '012348'\n");
}

TEST_CASE("docs/isa.md holds exactly the table that sharp isa --markdown generates") {
  const Scratch s("isa");
  const Run r = s.sharp("isa --markdown");
  REQUIRE(r.exit_code == 0);
  const std::string doc = read_file(source_path("docs/isa.md"));
  const std::string begin = "<!-- BEGIN GENERATED: sharp isa --markdown -->\n";
  const std::string end = "<!-- END GENERATED -->";
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  CHECK(doc.substr(b + begin.size(), e - b - begin.size()) == r.out);
  CHECK(r.out.find("| 26 | DIVAL | DIVA | memory |  | data | 14 | E |") != std::string::npos);

  const Run text = s.sharp("isa");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("CPAL") != std::string::npos);
}
