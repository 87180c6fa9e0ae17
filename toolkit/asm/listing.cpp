#include "asm/listing.hpp"

#include <algorithm>
#include <ostream>

#include <fmt/format.h>

#include "isa/isa.hpp"

namespace sharp::assembler {
namespace {

constexpr int kStatementColumn = 10;
constexpr int kCommentColumn = 30;

int octal_digits(std::uint32_t v) {
  int n = 1;
  while (v >>= 3) ++n;
  return n;
}

struct Widths {
  int bank;
  int offset;
};

Widths widths(const isa::MachineConfig& m) {
  return {octal_digits(m.banks() - 1), octal_digits(m.bank_words - 1)};
}

void pad_to(std::string& s, int column) {
  const auto want = static_cast<std::size_t>(column - 1);
  s.append(s.size() < want ? want - s.size() : 1, ' ');
}

}  // namespace

std::string source_text(std::string_view label, std::string_view statement, std::string_view comment) {
  std::string s(label);
  if (!statement.empty()) {
    pad_to(s, kStatementColumn);
    s += statement;
  }
  if (!comment.empty()) {
    pad_to(s, kCommentColumn);
    s += comment;
  }
  return s;
}

std::string listing_columns(const ListingLine& line, const isa::MachineConfig& machine) {
  const Widths w = widths(machine);
  std::string s;
  if (line.address)
    s = fmt::format("{:>{}o} {:0{}o}", *line.address / machine.bank_words, w.bank,
                    *line.address % machine.bank_words, w.offset);
  else
    s.assign(static_cast<std::size_t>(w.bank + 1 + w.offset), ' ');
  if (line.word)
    s += fmt::format(" {:02o} {:04o}", isa::function_code(*line.word), isa::y_field(*line.word));
  else
    s.append(8, ' ');
  return s;
}

void print_lines(std::ostream& out, std::span<const ListingLine> lines, const isa::MachineConfig& machine) {
  for (const ListingLine& line : lines) {
    std::string s = listing_columns(line, machine) + ' ' + line.text;
    while (!s.empty() && s.back() == ' ') s.pop_back();
    out << s << '\n';
  }
}

void print_source(std::ostream& out, std::span<const ListingLine> lines) {
  for (const ListingLine& line : lines) out << line.text << '\n';
}

void print_symbols(std::ostream& out, const image::Image& image) {
  std::vector<const image::Symbol*> sorted;
  for (const auto& s : image.symbols) sorted.push_back(&s);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
  out << "SYMBOLS\n";
  for (const image::Symbol* s : sorted)
    out << fmt::format("{:<8} {:06o}  {}\n", s->name, s->value, image::name_of(s->kind));
}

CoreSize core_size(const image::Image& image, const isa::MachineConfig& machine) {
  CoreSize size;
  size.memory_words = machine.memory_words;
  size.routines = image.routines;
  std::optional<std::uint32_t> last_bank;
  for (const auto& [address, w] : image.words) {
    if (!image.routine_at(address)) {
      const image::WordCounts n = image.count_words(address, address);
      size.outside.code += n.code;
      size.outside.constant += n.constant;
      size.outside.data += n.data;
    }
    const std::uint32_t b = address / machine.bank_words;
    if (b == last_bank) continue;
    last_bank = b;
    const std::uint32_t first = b * machine.bank_words;
    size.banks.push_back({b, image.count_words(first, first + machine.bank_words - 1), machine.bank_words});
  }
  return size;
}

void print_core_size(std::ostream& out, const CoreSize& size) {
  out << "CORE SIZE (words)\n";
  out << fmt::format("{:<10} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", "ROUTINE", "ENTRY", "LAST", "CODE",
                     "CONST", "DATA", "TOTAL");
  for (const image::Routine& r : size.routines)
    out << fmt::format("{:<10} {:06o} {:06o} {:>6} {:>6} {:>6} {:>6}\n", r.name, r.entry, r.last,
                       r.code_words, r.constant_words, r.data_words,
                       r.code_words + r.constant_words + r.data_words);
  if (size.outside.total() > 0)
    out << fmt::format("{:<10} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", "(other)", "", "",
                       size.outside.code, size.outside.constant, size.outside.data, size.outside.total());
  out << fmt::format("{:<10} {:>6} {:>6} {:>6} {:>6} {:>8} {:>6}\n", "BANK", "CODE", "CONST", "DATA",
                     "USED", "CAPACITY", "FREE");
  std::uint32_t used = 0;
  for (const CoreSize::Bank& b : size.banks) {
    used += b.words.total();
    out << fmt::format("{:<10o} {:>6} {:>6} {:>6} {:>6} {:>8} {:>6}\n", b.bank, b.words.code,
                       b.words.constant, b.words.data, b.words.total(), b.capacity,
                       b.capacity - b.words.total());
  }
  out << fmt::format("{:<10} {:>6} {:>6} {:>6} {:>6} {:>8} {:>6}\n", "MEMORY", "", "", "", used,
                     size.memory_words, size.memory_words - used);
}

void print_listing(std::ostream& out, std::span<const ListingLine> lines, const image::Image& image,
                   const isa::MachineConfig& machine) {
  print_lines(out, lines, machine);
  out << '\n';
  print_symbols(out, image);
  out << '\n';
  print_core_size(out, core_size(image, machine));
}

}  // namespace sharp::assembler
