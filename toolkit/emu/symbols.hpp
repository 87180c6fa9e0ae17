#pragma once
// The symbols of a loaded image, and addresses and values typed at the console or on the command
// line. Both are written in the assembler's expression syntax (docs/assembler.md): decimal, octal
// with a leading 0 (an octal literal is a raw 18-bit pattern, so 0777777 is -0), -0 for minus
// zero, SYMBOL, SYMBOL+n, and LOK for the current P.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "asm/syntax.hpp"
#include "image/image.hpp"
#include "word/word.hpp"

namespace sharp::emu {

class SymbolTable final : public assembler::SymbolLookup {
 public:
  SymbolTable() = default;
  explicit SymbolTable(const std::vector<image::Symbol>& symbols);

  const assembler::Value* find(std::string_view name) const override;
  // The name for an address: a code, data or constant symbol there, else an equate with that value.
  const std::string* name_at(std::uint32_t address) const;
  // "NAME" or "NAME+n" (octal n, from the nearest symbol at most 0777 below), else the octal address.
  std::string describe(std::uint32_t address) const;

 private:
  std::unordered_map<std::string, assembler::Value> by_name_;
  std::map<std::uint32_t, std::string> by_address_;
};

// An address expression, with LOK = `location`. Throws sharp::Error with a clear message.
std::uint32_t parse_address(std::string_view text, const SymbolTable& symbols, std::uint32_t location);

// A word value expression: a signed value, an octal pattern, -0, or an address. Throws sharp::Error.
word::Word parse_word(std::string_view text, const SymbolTable& symbols, std::uint32_t location);

}  // namespace sharp::emu
