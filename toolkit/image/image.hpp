#pragma once
// A loadable 1819A memory image: what the assembler writes, the emulator loads and the disassembler
// reads. Its text form is documented in docs/assembler.md (read/write in image/image_io.hpp).

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "support/error.hpp"
#include "word/word.hpp"

namespace sharp::image {

enum class SymbolKind : std::uint8_t { code, data, constant, equate };

// The names of the kinds, as the image text, the listings and the JSON output write them.
inline constexpr std::array<std::pair<SymbolKind, std::string_view>, 4> kSymbolKindNames{{
    {SymbolKind::code, "code"},
    {SymbolKind::data, "data"},
    {SymbolKind::constant, "constant"},
    {SymbolKind::equate, "equate"},
}};

struct Symbol {
  std::string name;
  std::uint32_t value = 0;  // an absolute address, or the value (18-bit pattern) of an equate
  SymbolKind kind = SymbolKind::code;
  friend bool operator==(const Symbol&, const Symbol&) = default;
};

// What a word that is not code holds; the core-size summary counts the three classes apart and the
// disassembler prints constants and data as CON and DATA words again.
enum class WordKind : std::uint8_t { constant, data };

inline constexpr std::array<std::pair<WordKind, std::string_view>, 2> kWordKindNames{{
    {WordKind::constant, "constant"},
    {WordKind::data, "data"},
}};

template <class Kind, std::size_t N>
constexpr std::string_view kind_name(const std::array<std::pair<Kind, std::string_view>, N>& names, Kind k) {
  for (const auto& [kind, name] : names)
    if (kind == k) return name;
  return "?";
}
constexpr std::string_view name_of(SymbolKind k) { return kind_name(kSymbolKindNames, k); }
constexpr std::string_view name_of(WordKind k) { return kind_name(kWordKindNames, k); }

// A routine: an entry word reached by RJP, and the words up to the next routine or the end of its
// section. Sizes feed the core-size report.
struct Routine {
  std::string name;
  std::uint32_t entry = 0;
  std::uint32_t last = 0;  // inclusive
  std::uint32_t code_words = 0;
  std::uint32_t constant_words = 0;
  std::uint32_t data_words = 0;
  bool contains(std::uint32_t address) const { return address >= entry && address <= last; }
  friend bool operator==(const Routine&, const Routine&) = default;
};

struct WordCounts {
  std::uint32_t code = 0;
  std::uint32_t constant = 0;
  std::uint32_t data = 0;
  std::uint32_t total() const { return code + constant + data; }
};

struct Image {
  std::map<std::uint32_t, word::Word> words;       // address -> contents (sparse)
  std::map<std::uint32_t, WordKind> kinds;         // the words that are constants or data; others are code
  std::vector<Symbol> symbols;
  std::vector<Routine> routines;
  std::map<std::uint32_t, SourcePos> source;        // address -> the source line it came from

  const Symbol* find_symbol(std::string_view name) const {
    const auto it = std::find_if(symbols.begin(), symbols.end(),
                                 [&](const Symbol& s) { return s.name == name; });
    return it == symbols.end() ? nullptr : &*it;
  }
  // The routine whose words include `address`, or null.
  const Routine* routine_at(std::uint32_t address) const {
    const auto it = std::find_if(routines.begin(), routines.end(),
                                 [&](const Routine& r) { return r.contains(address); });
    return it == routines.end() ? nullptr : &*it;
  }

  // The words in [first, last] by class; routine sizes and the core-size summary count with this.
  WordCounts count_words(std::uint32_t first, std::uint32_t last) const {
    WordCounts n;
    for (auto it = words.lower_bound(first); it != words.end() && it->first <= last; ++it) {
      const auto k = kinds.find(it->first);
      if (k == kinds.end()) ++n.code;
      else if (k->second == WordKind::constant) ++n.constant;
      else ++n.data;
    }
    return n;
  }

  friend bool operator==(const Image& a, const Image& b) {
    const auto same_pos = [](const auto& x, const auto& y) {
      return x.first == y.first && x.second.file == y.second.file &&
             x.second.line == y.second.line && x.second.column == y.second.column;
    };
    return a.words == b.words && a.kinds == b.kinds && a.symbols == b.symbols &&
           a.routines == b.routines &&
           std::equal(a.source.begin(), a.source.end(), b.source.begin(), b.source.end(), same_pos);
  }
};

}  // namespace sharp::image
