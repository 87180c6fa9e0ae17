// The assembler: syntax, operands, directives, routines and the diagnostics of docs/assembler.md.
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/directives.hpp"
#include "isa/isa.hpp"

namespace as = sharp::assembler;
namespace isa = sharp::isa;
using sharp::word::Word;

namespace {

as::Options with_files(const std::string& main, const std::map<std::string, std::string>& more = {}) {
  as::Options o;
  o.memory_files["main.s"] = main;
  for (const auto& [name, text] : more) o.memory_files[name] = text;
  return o;
}

as::Assembly assemble(const std::string& text, const std::map<std::string, std::string>& more = {}) {
  return as::assemble({"main.s"}, with_files(text, more));
}

std::vector<std::string> errors_of(const std::string& text,
                                   const std::map<std::string, std::string>& more = {},
                                   as::Options options = {}) {
  const as::Options files = with_files(text, more);
  options.memory_files = files.memory_files;
  try {
    (void)as::assemble({"main.s"}, options);
  } catch (const as::AssemblyError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.emplace_back(d.what());
    return out;
  }
  return {};
}

std::string error_of(const std::string& text) {
  const auto errors = errors_of(text);
  return errors.size() == 1 ? errors.front() : "expected one error, got " + std::to_string(errors.size());
}

unsigned word_at(const as::Assembly& a, std::uint32_t address) { return a.image.words.at(address).bits(); }

}  // namespace

TEST_CASE("a line is label, statement and comment, and 3 and * start comment lines") {
  const auto a = assemble(
      "3***** a comment line, as in the report\n"
      "* another comment line\n"
      "\n"
      "START\tENTAL'X       load X\n"
      "         STRAL'X\n"
      "X        DATA'5        the variable\n");
  CHECK(a.image.words.size() == 3);
  CHECK(word_at(a, 0) == isa::encode(*isa::find("ENTAL"), 2).bits());
  CHECK(word_at(a, 1) == isa::encode(*isa::find("STRAL"), 2).bits());
  CHECK(word_at(a, 2) == 5);
  CHECK(a.image.find_symbol("START")->kind == sharp::image::SymbolKind::code);
  CHECK(a.image.find_symbol("X")->kind == sharp::image::SymbolKind::data);
  CHECK(a.image.source.at(1).line == 5);
  CHECK(a.image.source.at(1).column == 10);
  REQUIRE(a.listing.size() == 6);
  CHECK(a.listing[3].text == "START   ENTAL'X       load X");  // the tab expanded for the listing
  CHECK_FALSE(a.listing[0].address.has_value());
}

TEST_CASE("numbers: decimal, octal with a leading 0, signed, -0 and octal patterns") {
  const auto a = assemble(
      "         DATA'10,010,-10,-0,0777777,-131071,131071\n"
      "         CON'-010\n"
      "         ADDALK'-1800\n"
      "         ADDALK'-0\n"
      "         ENTALK'07777\n"
      "         ENTALK'2047\n"
      "         RSHAL'63\n");
  const unsigned expected[] = {10, 8, 0777765, 0777777, 0777777, 0400000, 0377777, 0777767};
  for (unsigned k = 0; k < 8; ++k) CHECK(word_at(a, k) == expected[k]);
  CHECK(word_at(a, 8) == isa::encode(*isa::find("ADDALK"), 04367).bits());
  CHECK(word_at(a, 9) == isa::encode(*isa::find("ADDALK"), 07777).bits());
  CHECK(sharp::word::sign_extend_constant(isa::y_field(a.image.words.at(9))) == Word::minus_zero());
  CHECK(word_at(a, 10) == isa::encode(*isa::find("ENTALK"), 07777).bits());
  CHECK(word_at(a, 11) == isa::encode(*isa::find("ENTALK"), 03777).bits());
  CHECK(isa::k_field(a.image.words.at(12)) == 63);
}

TEST_CASE("expressions: LOK, symbol plus or minus a number, distances") {
  const auto a = assemble(
      "         ORG'0100\n"
      "A        JP'LOK+2\n"
      "         JP'LOK-1\n"
      "         JP'B-1\n"
      "B        DATA'B-A,LOK,A\n"
      "N        EQU'B-A+1\n"
      "         ENTALK'N\n"
      "         ENTALK'-N\n");
  CHECK(isa::y_field(a.image.words.at(0100)) == 0102);
  CHECK(isa::y_field(a.image.words.at(0101)) == 0100);
  CHECK(isa::y_field(a.image.words.at(0102)) == 0102);
  CHECK(word_at(a, 0103) == 3);
  CHECK(word_at(a, 0104) == 0104);  // LOK is the word's own address in a list
  CHECK(word_at(a, 0105) == 0100);
  CHECK(a.image.find_symbol("N")->value == 4);
  CHECK(isa::y_field(a.image.words.at(0106)) == 4);
  CHECK(isa::y_field(a.image.words.at(0107)) == 07773);
}

TEST_CASE("every mnemonic of the table assembles to its own code, with its operand") {
  for (const isa::Instruction& in : isa::table()) {
    for (std::string_view spelling : {in.mnemonic, in.alias}) {
      if (spelling.empty()) continue;
      std::string statement(spelling);
      unsigned field = 0;
      switch (in.operand) {
        case isa::Operand::memory: statement += "'0123", field = 0123; break;
        case isa::Operand::constant: statement += "'-5", field = 07772; break;
        case isa::Operand::count: statement += "'17", field = 17; break;
        case isa::Operand::none: break;
      }
      INFO(statement);
      const auto a = assemble("         " + statement + "\n");
      const Word w = a.image.words.at(0);
      CHECK(isa::decode(w) == &in);
      CHECK((in.minor >= 0 ? isa::k_field(w) : isa::y_field(w)) == field);
    }
  }
}

TEST_CASE("no directive is spelled like a mnemonic") {
  for (const auto& d : as::kDirectives) CHECK(isa::find(d.name) == nullptr);
}

TEST_CASE("memory operands lie in the window of the instruction's bank") {
  const auto a = assemble(
      "         BANK'2\n"
      "         ORG'0100\n"
      "HERE     JP'HERE\n"
      "         ENTAL'020005\n"
      "         ENTAL'5\n"
      "         ENTALB'0\n");
  CHECK(a.image.words.count(020100) == 1);
  CHECK(isa::y_field(a.image.words.at(020100)) == 0100);
  CHECK(isa::y_field(a.image.words.at(020101)) == 5);  // an absolute address in the window
  CHECK(isa::y_field(a.image.words.at(020102)) == 5);  // a plain offset in the window
  CHECK(isa::y_field(a.image.words.at(020103)) == 0);

  CHECK(error_of("         BANK'1\nFAR      DATA'0\n         BANK'2\n         ENTAL'FAR\n") ==
        "main.s:4:16: the address FAR (010000) is in bank 1, outside the window of bank 2 "
        "(020000-027777) that this word addresses");
  CHECK(error_of("         BANK'1\n         ENTAL'030000\n") ==
        "main.s:2:16: the address 030000 (030000) is in bank 3, outside the window of bank 1 "
        "(010000-017777) that this word addresses");
  CHECK(error_of("         ENTAL'0100000\n") ==
        "main.s:1:16: the address 0100000 (0100000) is beyond the memory of 32768 words");
  CHECK(error_of("         ENTAL'-1\n") == "main.s:1:16: the address -1 is negative");
}

TEST_CASE("constants and counts are range checked") {
  CHECK(error_of("         ADDALK'2048\n") ==
        "main.s:1:17: the K constant 2048 is outside the 12-bit range -2047..2047");
  CHECK(error_of("         ADDALK'-18000\n") ==
        "main.s:1:17: the K constant -18000 is outside the 12-bit range -2047..2047");
  CHECK(error_of("         ADDALK'010000\n") ==
        "main.s:1:17: the octal constant 010000 does not fit in 12 bits");
  CHECK(error_of("X        DATA'0\n         ENTALK'X\n") ==
        "main.s:2:17: a K constant must be a number, but 'X' is an address");
  CHECK(error_of("         RSHAL'64\n") == "main.s:1:16: the count 64 is outside 0..63 (077)");
  CHECK(error_of("         DATA'131072\n") ==
        "main.s:1:15: the value 131072 is outside the 18-bit range -131071..131071 (use an octal "
        "pattern for raw bits)");
  CHECK(error_of("         DATA'01000000\n") ==
        "main.s:1:15: 01000000 (01000000) does not fit in an 18-bit word");
  CHECK(error_of("         ENTAL'089\n") ==
        "main.s:1:16: '089' is not an octal number (a leading 0 means octal)");
  CHECK(error_of("         ENTAL'12X\n") == "main.s:1:16: '12X' is not a number");
  CHECK(error_of("         ENTAL'1*2\n") == "main.s:1:17: expected '+' or '-' in the operand, not '*'");
  CHECK(error_of("         ENTAL'1+\n") ==
        "main.s:1:18: expected a number or a symbol at the end of the operand");
}

TEST_CASE("numeric F'Y words") {
  const auto a = assemble("         0'0\n         044'01161\n         077'-1\nX        0'X\n");
  CHECK(word_at(a, 0) == 0);
  CHECK(word_at(a, 1) == 0441161);
  CHECK(word_at(a, 2) == 0777776);
  CHECK(word_at(a, 3) == 3);
  CHECK(error_of("         0100'0\n") == "main.s:1:10: the function code 0100 is outside 0..63 (077)");
  CHECK(error_of("         0'010000\n") == "main.s:1:12: the operand field 010000 does not fit in 12 bits");
  CHECK(error_of("         0\n") == "main.s:1:10: a numeric word is written F'Y, e.g. 0'0, not '0'");
}

TEST_CASE("operands are required, or refused, by the operand form") {
  CHECK(error_of("         STRAL\n") == "main.s:1:10: STRAL needs an address: STRAL'ADDRESS");
  CHECK(error_of("         ADDALK\n") == "main.s:1:10: ADDALK needs a constant: ADDALK'CONSTANT");
  CHECK(error_of("         RSHA\n") == "main.s:1:10: RSHA needs a count: RSHA'COUNT");
  CHECK(error_of("         CPAL'1\n") == "main.s:1:15: CPAL takes no operand");
  CHECK(error_of("         STRAL'\n") == "main.s:1:16: 'STRAL' has an empty operand after '''");
}

TEST_CASE("ORG, BANK, EQU, RES and the location counter") {
  const auto a = assemble(
      "         BANK'1\n"
      "         ORG'02340\n"
      "T        RES'3\n"
      "         ORG'T+5\n"
      "U        CON'7\n"
      "C        EQU'U\n"
      "         JP'C\n");
  CHECK(a.image.words.at(012340) == Word::plus_zero());
  CHECK(a.image.kinds.at(012342) == sharp::image::WordKind::data);
  CHECK(word_at(a, 012345) == 7);
  CHECK(a.image.kinds.at(012345) == sharp::image::WordKind::constant);
  CHECK(isa::y_field(a.image.words.at(012346)) == 02345);
  CHECK(a.image.find_symbol("C")->value == 012345);
  REQUIRE(a.listing.size() == 7);
  CHECK(a.listing[2].address == 012340u);
  CHECK_FALSE(a.listing[2].word.has_value());  // RES lists its address only

  CHECK(error_of("         ORG'010000\n") == "main.s:1:14: ORG offset 010000 is outside 0..4095 (07777)");
  CHECK(error_of("         BANK'8\n") == "main.s:1:15: the bank 8 is outside 0..7 (07)");
  CHECK(error_of("         ORG'L\nL        DATA'0\n") ==
        "main.s:1:14: 'L' must be defined above this line (ORG, BANK, SRBANK, RES and EQU are "
        "evaluated where they stand)");
  CHECK(error_of("         EQU'1\n") == "main.s:1:10: EQU needs a label: NAME EQU'VALUE");
  CHECK(error_of("X        ORG'1\n") == "main.s:1:1: ORG takes no label");
  CHECK(error_of("         RES'0\n") == "main.s:1:14: RES reserves at least one word");
  CHECK(error_of("         ORG\n") == "main.s:1:10: ORG needs an operand: ORG'OFFSET");
  CHECK(error_of("         ORG'07777\n         DATA'1,2\n") ==
        "main.s:2:10: the word at 010000 runs past the end of bank 0 (07777); start a new BANK");
  CHECK(error_of("         DATA'1,2\n         ORG'1\n         DATA'3\n") ==
        "main.s:3:10: address 01 already holds a word from main.s:1");
}

TEST_CASE("INCLUDE reads a file next to the includer, then in the include directories") {
  const auto a = assemble("         INCLUDE'inc/stl.inc\n         ENTAL'CELL\n",
                          {{"inc/stl.inc", "         INCLUDE'more.inc\n"},
                           {"inc/more.inc", "CELL     EQU'0100\n"}});
  CHECK(isa::y_field(a.image.words.at(0)) == 0100);
  CHECK(a.image.find_symbol("CELL")->kind == sharp::image::SymbolKind::equate);
  CHECK(a.listing.size() == 4);

  as::Options o = with_files("         INCLUDE'lib.inc\n", {{"libdir/lib.inc", "X        DATA'1\n"}});
  o.include_dirs = {"libdir"};
  CHECK(as::assemble({"main.s"}, o).image.find_symbol("X") != nullptr);

  CHECK(error_of("         INCLUDE'nothere.inc\n") == "main.s:1:18: cannot read 'nothere.inc'");
  CHECK(error_of("         INCLUDE'main.s\n") == "main.s:1:18: 'main.s' includes itself");
  CHECK(error_of("         INCLUDE\n") == "main.s:1:10: INCLUDE needs a file: INCLUDE'PATH");
  CHECK(error_of("X        INCLUDE'a.inc\n") == "main.s:1:1: INCLUDE takes no label");
  CHECK(errors_of("", {}, {}).empty());
}

TEST_CASE("ROUTINE: the next word is an entry, and the routine ends at ROUTINE, ORG, BANK or its file's end") {
  const auto a = assemble(
      "         ROUTINE\n"
      "ONE      0'0\n"
      "         IJP'ONE\n"
      "K        CON'5\n"
      "V        DATA'0\n"
      "         ROUTINE\n"
      "TWO      0'0\n"
      "         ORG'0100\n"
      "POOL     CON'1\n"
      "         INCLUDE'three.s\n"
      "AFTER    DATA'0\n",
      {{"three.s", "         ROUTINE\nTHREE    0'0\n"}});
  REQUIRE(a.image.routines.size() == 3);
  using sharp::image::Routine;
  CHECK(a.image.routines[0] == Routine{"ONE", 0, 3, 2, 1, 1});
  CHECK(a.image.routines[1] == Routine{"TWO", 4, 4, 1, 0, 0});         // the ORG ends it before POOL
  CHECK(a.image.routines[2] == Routine{"THREE", 0101, 0101, 1, 0, 0});  // its file's end, before AFTER
  CHECK(a.image.routine_at(0100) == nullptr);
  CHECK(a.image.routine_at(0102) == nullptr);

  CHECK(error_of("         ROUTINE\n         0'0\n") ==
        "main.s:2:10: a routine's entry word needs a label naming the routine");
  CHECK(error_of("         ROUTINE\n         ROUTINE\nA        0'0\n") ==
        "main.s:2:10: ROUTINE follows the ROUTINE of line 1 with no word between");
  CHECK(error_of("         ROUTINE\n") == "main.s:1:10: ROUTINE is not followed by a word in its file");
  CHECK(error_of("         ROUTINE'X\nX        0'0\n") == "main.s:1:18: ROUTINE takes no operand");
}

TEST_CASE("symbols: duplicates, undefined names and bad labels") {
  CHECK(error_of("A        DATA'0\nA        DATA'1\n") ==
        "main.s:2:1: duplicate symbol 'A' (first defined at main.s:1:1)");
  CHECK(error_of("         JP'NOWHERE\n") == "main.s:1:13: undefined symbol 'NOWHERE'");
  CHECK(error_of("1A       DATA'0\n") ==
        "main.s:1:1: bad label '1A': a label is a letter followed by letters and digits");
  CHECK(error_of("LOK      DATA'0\n") == "main.s:1:1: 'LOK' is the location counter and cannot be a label");
  CHECK(error_of("ALONE\n") == "main.s:1:1: the label 'ALONE' has no statement on its line");
  CHECK(error_of("STRAL'X\n") ==
        "main.s:1:1: 'STRAL'X' starts in column 1, where only a label may; indent the statement");
  CHECK(error_of("         UJVAL'D1000\n") == "main.s:1:10: unknown operation 'UJVAL'");
  CHECK(error_of("A        DATA'0\nB        DATA'A+A\n") == "main.s:2:17: cannot add two addresses");
  CHECK(error_of("A        DATA'0\nB        DATA'1-A\n") ==
        "main.s:2:17: cannot subtract the address 'A' from a number");
  CHECK(error_of("A        DATA'-A\n") == "main.s:1:16: cannot negate the address 'A'");
}

TEST_CASE("every bad line is reported, in source order, and the good lines still assemble") {
  const auto errors = errors_of(
      "         ENTAL'MISSING\n"
      "         BOGUS'1\n"
      "         STRAL'X\n"
      "X        DATA'0\n"
      "         ADDALK'5000\n"
      "X        DATA'1\n"
      "         INCLUDE'gone.inc\n");
  REQUIRE(errors.size() == 5);
  CHECK(errors[0] == "main.s:1:16: undefined symbol 'MISSING'");
  CHECK(errors[1] == "main.s:2:10: unknown operation 'BOGUS'");
  CHECK(errors[2] == "main.s:5:17: the K constant 5000 is outside the 12-bit range -2047..2047");
  CHECK(errors[3] == "main.s:6:1: duplicate symbol 'X' (first defined at main.s:4:1)");
  CHECK(errors[4] == "main.s:7:18: cannot read 'gone.inc'");
  // A list that does not parse still takes its words.
  const auto list = errors_of("         DATA'1,2*3\n         ORG'1\n         DATA'5\n");
  REQUIRE(list.size() == 2);
  CHECK(list[0] == "main.s:1:18: expected '+' or '-' in the operand, not '*'");
  CHECK(list[1] == "main.s:3:10: address 01 already holds a word from main.s:1");
  try {
    (void)assemble("         BOGUS\n         ENTAL'NONE\n");
    FAIL("no error");
  } catch (const as::AssemblyError& e) {
    CHECK(std::string(e.what()) ==
          "main.s:1:10: unknown operation 'BOGUS'\nmain.s:2:16: undefined symbol 'NONE'");
  }
}

TEST_CASE("the bank size comes from the machine configuration") {
  as::Options o = with_files("         BANK'1\nHERE     JP'HERE\n         ENTAL'04000\n");
  o.machine.bank_words = 04000;
  o.machine.memory_words = 16 * 04000;
  const auto a = as::assemble({"main.s"}, o);
  CHECK(isa::y_field(a.image.words.at(04000)) == 0);
  CHECK(isa::y_field(a.image.words.at(04001)) == 0);
  as::Options bad;
  bad.machine.bank_words = 010001;
  CHECK_THROWS_WITH(as::assemble({"x.s"}, bad),
                    "bank size 4097 is outside 1..4096 words (the 12-bit y window)");
  CHECK(errors_of("", {}, {}).empty());
  CHECK_THROWS_AS(as::assemble({"/nonexistent/x.s"}), as::AssemblyError);
}

TEST_CASE("any text assembles or fails with diagnostics, and nothing else") {
  std::mt19937 rng(1975);
  const std::string alphabet = "ABDLOKRGSTNX0123789'+-,* \t";
  const std::string words[] = {"ORG'", "BANK'", "EQU'", "DATA'", "CON'", "RES'", "ROUTINE", "LOK",
                               "STRAL'", "ADDALK'", "RSHA'", "CPAL", "0'", "         "};
  for (int n = 0; n < 3000; ++n) {
    std::string text;
    for (auto lines = rng() % 8; lines > 0; --lines) {
      for (auto pieces = rng() % 6; pieces > 0; --pieces) {
        if (rng() % 3 == 0) text += words[rng() % std::size(words)];
        else text += alphabet[rng() % alphabet.size()];
      }
      text += '\n';
    }
    INFO(text);
    try {
      (void)assemble(text);
    } catch (const as::AssemblyError& e) {
      CHECK_FALSE(e.diagnostics().empty());
    }
  }
}
