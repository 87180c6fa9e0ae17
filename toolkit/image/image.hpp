#pragma once
// A loadable 1819A memory image: what the assembler writes, the emulator loads and the disassembler
// reads. Its text form is documented in docs/assembler.md (read/write in toolkit/asm/image_io).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "support/error.hpp"
#include "word/word.hpp"

namespace sharp::image {

enum class SymbolKind : std::uint8_t { code, data, constant, equate };

struct Symbol {
  std::string name;
  std::uint32_t value = 0;  // an address, or the value of an equate
  SymbolKind kind = SymbolKind::code;
};

// A routine: an entry word reached by RJP, and the words up to the next routine or the end of its
// section. Sizes feed the core-size report.
struct Routine {
  std::string name;
  std::uint32_t entry = 0;
  std::uint32_t last = 0;  // inclusive
  std::uint32_t code_words = 0;
  std::uint32_t constant_words = 0;
  std::uint32_t data_words = 0;
};

struct Image {
  std::map<std::uint32_t, word::Word> words;       // address -> contents (sparse)
  std::vector<Symbol> symbols;
  std::vector<Routine> routines;
  std::map<std::uint32_t, SourcePos> source;        // address -> the source line it came from
};

}  // namespace sharp::image
