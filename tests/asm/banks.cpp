// SR data banks in the assembler (docs/assembler.md, "Routines in another bank"): SRBANK declares the
// bank data instructions address, the ENTSR or STRSR that makes it true is checked, calls and returns
// keep SR off, IRJP through an address constant calls across banks, and the disassembler declares SR
// again so its source assembles to the same words.
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/calls.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "isa/isa.hpp"
#include "tests/support/sharp_process.hpp"

namespace as = sharp::assembler;
namespace isa = sharp::isa;
namespace image = sharp::image;
using sharp::word::Word;

namespace {

const isa::MachineConfig kMachine;

as::Assembly assemble(const std::string& text, isa::MachineConfig machine = {}) {
  as::Options o;
  o.machine = machine;
  o.memory_files["main.s"] = text;
  return as::assemble({"main.s"}, o);
}

std::vector<std::string> errors_of(const std::string& text, isa::MachineConfig machine = {}) {
  try {
    (void)assemble(text, machine);
  } catch (const as::AssemblyError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.emplace_back(d.what());
    return out;
  }
  return {};
}

std::string error_of(const std::string& text, isa::MachineConfig machine = {}) {
  const auto errors = errors_of(text, machine);
  return errors.size() == 1 ? errors.front() : "expected one error, got " + std::to_string(errors.size());
}

// A bank-4 routine over a cell of bank 1 (STL-like) and a constant of its own, lines numbered from 1.
const std::string kCells =
    "         BANK'1\n"          // 1
    "CELL     DATA'0\n"          // 2
    "         BANK'4\n"          // 3
    "         ROUTINE\n"         // 4
    "WORK     0'0\n"             // 5
    "K4       CON'5\n";          // 6

std::string source_of(const image::Image& im) {
  std::ostringstream out;
  as::print_source(out, as::disassemble(im, kMachine));
  return out.str();
}

image::Image reassemble(const std::string& source) { return assemble(source).image; }

unsigned y_at(const as::Assembly& a, std::uint32_t address) { return isa::y_field(a.image.words.at(address)); }

}  // namespace

TEST_CASE("SRBANK'N checks data operands against bank N, and jumps against the bank of P") {
  const auto a = assemble(kCells +
                          "         SRBANK'1\n"
                          "         ENTSR'011\n"
                          "HERE     ENTAL'CELL\n"
                          "         STRAL'CELL\n"
                          "         JPALP'HERE\n"
                          "         SRBANK'P\n"
                          "         ENTSR'0\n"
                          "         ADDAL'K4\n");
  CHECK(y_at(a, 040003) == 0);        // CELL, offset 0 of bank 1
  CHECK(y_at(a, 040004) == 0);
  CHECK(y_at(a, 040005) == 3);        // HERE, offset 3 of bank 4
  CHECK(y_at(a, 040007) == 1);        // K4 in bank 4 again
  CHECK(isa::k_field(a.image.words.at(040002)) == 011);

  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         ENTAL'K4\n") ==
        "main.s:9:16: the address K4 (040001) is in bank 4, outside the window of bank 1 (010000-017777) "
        "that this word addresses (its data bank, as SRBANK'1 at main.s:7 declares data bank 1)");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\nL        JP'CELL\n") ==
        "main.s:9:13: the address CELL (010000) is in bank 1, outside the window of bank 4 (040000-047777) "
        "that this word addresses");
  CHECK(error_of(kCells + "         ENTAL'CELL\n") ==
        "main.s:7:16: the address CELL (010000) is in bank 1, outside the window of bank 4 (040000-047777) "
        "that this word addresses");
}

TEST_CASE("SRBANK takes a bank SR can select in this machine, or P") {
  CHECK(error_of("         SRBANK'8\n") == "main.s:1:17: the SR data bank 8 is outside 0..7 (07)");
  CHECK(error_of("         SRBANK'-1\n") == "main.s:1:17: the SR data bank -1 is outside 0..7 (07)");
  CHECK(error_of("         SRBANK\n") == "main.s:1:10: SRBANK needs an operand: SRBANK'N (or SRBANK'P: SR off)");
  CHECK(error_of("L        SRBANK'1\n") == "main.s:1:1: SRBANK takes no label");
  CHECK(error_of("L        DATA'0\n         SRBANK'L\n") ==
        "main.s:2:17: the SR data bank must be a number, not an address");
  CHECK(error_of("         SRBANK'Q\nQ        EQU'1\n") ==
        "main.s:1:17: 'Q' must be defined above this line (ORG, BANK, SRBANK, RES and EQU are evaluated where they stand)");
  isa::MachineConfig big;
  big.memory_words = 32 * 4096;
  CHECK(error_of("         SRBANK'16\n", big) == "main.s:1:17: the SR data bank 16 is outside 0..15 (017)");
  const auto a = assemble("         BANK'15\n         SRBANK'15\n         ENTSR'037\n         ENTAL'0170000\n", big);
  CHECK(y_at(a, 0170001) == 0);
  CHECK(isa::sr_selecting(15) == 037);  // bit 4 is bank bit 3
  CHECK(isa::sr_data_bank(037) == 15u);
  CHECK(isa::sr_data_bank(031) == 9u);
  CHECK_FALSE(isa::sr_data_bank(021).has_value());
  // A faulty SRBANK is one fault: the lines below it are not checked against a guess.
  CHECK(errors_of(kCells + "         SRBANK'9\n         ENTSR'011\n         ENTAL'CELL\n").size() == 1);
}

TEST_CASE("the ENTSR or STRSR must make the declaration true before a data word relies on it") {
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTAL'CELL\n") ==
        "main.s:8:10: ENTAL addresses data bank 1 as SRBANK'1 at main.s:7 declares data bank 1, but no "
        "ENTSR'011 comes between that line and this one");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'013\n") ==
        "main.s:8:10: ENTSR'013 selects data bank 3, but SRBANK'1 at main.s:7 declares data bank 1; "
        "write SRBANK'3 above it");
  CHECK(error_of(kCells + "         ENTSR'011\n") ==
        "main.s:7:10: ENTSR'011 selects data bank 1, but SR is off here (every file, BANK, ORG and ROUTINE "
        "starts with SR off); write SRBANK'1 above it");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         STRSR'K4\n") ==
        "main.s:9:10: STRSR'K4 turns SR off, but SRBANK'1 at main.s:7 declares data bank 1; write SRBANK'P "
        "above it");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         ENTSR'0\n") ==
        "main.s:9:10: ENTSR'0 turns SR off, but SRBANK'1 at main.s:7 declares data bank 1; write SRBANK'P "
        "above it");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         SRBANK'P\n         ENTAL'K4\n") ==
        "main.s:10:10: ENTAL addresses the bank of P as SRBANK'P at main.s:9 declares SR off, but no STRSR "
        "or ENTSR with SR bit 3 clear comes between that line and this one");
  // A wrong ENTSR is one fault, not one more for every data word after it.
  CHECK(errors_of(kCells + "         SRBANK'1\n         ENTSR'013\n         ENTAL'CELL\n         STRAL'CELL\n")
            .size() == 1);
  // Declaring what SR already is needs nothing more; ENTSR with bit 3 clear is SR off in any bank.
  CHECK(errors_of(kCells + "         SRBANK'P\n         ENTAL'K4\n         ENTSR'07\n         ADDAL'K4\n")
            .empty());
}

TEST_CASE("every file, BANK, ORG and ROUTINE starts with SR off") {
  const std::string open = kCells + "         SRBANK'1\n         ENTSR'011\n";  // lines 7-8
  CHECK(error_of(open + "         ROUTINE\nNEXT     ENTAL'CELL\n") ==
        "main.s:10:16: the address CELL (010000) is in bank 1, outside the window of bank 4 (040000-047777) "
        "that this word addresses");
  CHECK(error_of(open + "         ORG'0100\n         ENTAL'CELL\n") ==
        "main.s:10:16: the address CELL (010000) is in bank 1, outside the window of bank 4 (040000-047777) "
        "that this word addresses");
  CHECK(errors_of(open + "         BANK'1\n         ORG'0100\n         ENTAL'CELL\n").empty());
  as::Options o;
  o.memory_files["main.s"] = open + "         INCLUDE'more.s\n";
  o.memory_files["more.s"] = "         ENTAL'K4\n";
  CHECK_NOTHROW(as::assemble({"main.s"}, o));
}

TEST_CASE("calls and returns are made with SR off") {
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         IJP'WORK\n") ==
        "main.s:9:10: IJP is a call or return, but SRBANK'1 at main.s:7 declares data bank 1: routines are "
        "entered and left with SR off; turn it off above this line (SRBANK'P, then STRSR or ENTSR'0)");
  CHECK(error_of(kCells + "         SRBANK'1\n         ENTSR'011\n         SRBANK'P\n         RJP'WORK\n") ==
        "main.s:10:10: RJP is a call or return, but SRBANK'P at main.s:9 declares SR off and no STRSR or "
        "ENTSR with SR bit 3 clear has come since: routines are entered and left with SR off; turn it off "
        "above this line (SRBANK'P, then STRSR or ENTSR'0)");
  CHECK(errors_of(kCells + "         SRBANK'1\n         ENTSR'011\nP        CON'WORK\n         IRJP'P\n").size() == 1);
  CHECK(errors_of(kCells + "         SRBANK'1\n         ENTSR'011\n         SRBANK'P\n         ENTSR'0\n"
                           "         IJP'WORK\n")
            .empty());
}

TEST_CASE("IRJP through an address constant calls a routine in another bank, and the call graph follows it") {
  const auto a = as::assemble({sharp::test::source_path("tests/asm/sources/cross_bank.s")});
  const std::uint32_t caller = a.image.find_symbol("CALLER")->value;
  const std::uint32_t scale = a.image.find_symbol("SCALE")->value;
  CHECK(caller / kMachine.bank_words == 1);
  CHECK(scale / kMachine.bank_words == 4);
  CHECK(a.image.words.at(a.image.find_symbol("SCALEP")->value).bits() == scale);  // CON'SCALE
  CHECK(as::call_target(a.image, caller + 1, kMachine) == scale);
  CHECK_FALSE(as::call_target(a.image, caller + 2, kMachine).has_value());  // a STRAL
  const auto rjp = assemble("         ROUTINE\nA        0'0\n         RJP'B\n         IRJPB'P\n"
                            "P        CON'B\n         ROUTINE\nB        0'0\n");
  CHECK(as::call_target(rjp.image, 1, kMachine) == 4u);
  CHECK_FALSE(as::call_target(rjp.image, 2, kMachine).has_value());  // IRJPB: the word depends on B
  CHECK_FALSE(as::call_target(rjp.image, 3, kMachine).has_value());  // a constant word
}

TEST_CASE("the disassembler declares SR where an ENTSR or STRSR changes it and names operands in that bank") {
  const auto a = as::assemble({sharp::test::source_path("tests/asm/sources/cross_bank.s")});
  const std::string source = source_of(a.image);
  INFO(source);
  CHECK(source.find("         SRBANK'1\n         ENTSR'9\n         ENTAL'INPUT\n") != std::string::npos);
  CHECK(source.find("         SRBANK'P\n         STRSR'SAVESR\n         DIVAL'D1000\n") != std::string::npos);
  CHECK(source.find("         STRAL'OUTPUT\n         SRBANK'P\n         ENTSR'0\n") != std::string::npos);
}

TEST_CASE("round trip: random words after ENTSR words selecting every bank") {
  // Random code after an ENTSR of each SR value: calls and returns under SR on and banks SRBANK
  // cannot name come back as numeric words, everything else as statements under SRBANK.
  std::mt19937 rng(1219);
  std::uniform_int_distribution<std::uint32_t> any_word(0, sharp::word::kWordMask);
  image::Image im;
  std::uint32_t a = 010000;
  for (unsigned sr = 0; sr < 040; ++sr) {
    im.words[a++] = isa::encode(*isa::find("ENTSR"), sr);
    for (int n = 0; n < 40; ++n) im.words[a++] = Word::from_bits(any_word(rng));
  }
  const std::string source = source_of(im);
  INFO(source);
  const image::Image again = reassemble(source);
  CHECK(again.words == im.words);
  CHECK(source_of(again) == source);
  CHECK(source.find("SRBANK'7") != std::string::npos);
  CHECK(source.find("050'07330") != std::string::npos);  // ENTSR'030 selects bank 8 of 8 banks
}
