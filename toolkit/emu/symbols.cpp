#include "emu/symbols.hpp"

#include <fmt/format.h>

#include "asm/fields.hpp"
#include "support/error.hpp"

namespace sharp::emu {
namespace {

// The assembler's parser reports a column in a SourceError; here the text is one argument, so the
// message names it instead.
template <class F>
auto with_plain_errors(std::string_view text, F&& f) {
  try {
    const assembler::Field field{std::string(text), 1};
    const SourcePos where{};
    const assembler::Expression e = assembler::parse_expression(field, where);
    return f(e, where);
  } catch (const SourceError& e) {
    throw Error(fmt::format("'{}': {}", text, e.message()));
  }
}

}  // namespace

SymbolTable::SymbolTable(const std::vector<image::Symbol>& symbols) {
  for (const image::Symbol& s : symbols) {
    const bool address = s.kind != image::SymbolKind::equate;
    by_name_.insert_or_assign(s.name, assembler::Value{s.value, address, !address, false});
  }
  // Equates first, so a code/data/constant symbol at the same address replaces them.
  for (const image::Symbol& s : symbols)
    if (s.kind == image::SymbolKind::equate) by_address_.try_emplace(s.value, s.name);
  for (const image::Symbol& s : symbols)
    if (s.kind != image::SymbolKind::equate) by_address_.insert_or_assign(s.value, s.name);
}

const assembler::Value* SymbolTable::find(std::string_view name) const {
  const auto it = by_name_.find(std::string(name));
  return it == by_name_.end() ? nullptr : &it->second;
}

const std::string* SymbolTable::name_at(std::uint32_t address) const {
  const auto it = by_address_.find(address);
  return it == by_address_.end() ? nullptr : &it->second;
}

std::string SymbolTable::describe(std::uint32_t address) const {
  constexpr std::uint32_t kNearby = 0777;
  auto it = by_address_.upper_bound(address);
  if (it != by_address_.begin()) {
    --it;
    const std::uint32_t offset = address - it->first;
    if (offset == 0) return it->second;
    if (offset <= kNearby) return fmt::format("{}+0{:o}", it->second, offset);
  }
  return fmt::format("{:06o}", address);
}

std::uint32_t parse_address(std::string_view text, const SymbolTable& symbols, std::uint32_t location) {
  return with_plain_errors(text, [&](const assembler::Expression& e, const SourcePos& where) {
    const assembler::Value v = assembler::evaluate(e, location, symbols, where);
    if (v.minus_zero || v.number < 0 || v.number > word::kWordMask)
      throw Error(fmt::format("'{}' is not an address (0..0777777)", text));
    return static_cast<std::uint32_t>(v.number);
  });
}

word::Word parse_word(std::string_view text, const SymbolTable& symbols, std::uint32_t location) {
  return with_plain_errors(text, [&](const assembler::Expression& e, const SourcePos& where) {
    const assembler::Value v = assembler::evaluate(e, location, symbols, where);
    return word::Word::from_bits(assembler::word_field(v, e, where));
  });
}

}  // namespace sharp::emu
