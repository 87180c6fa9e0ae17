#include "asm/disassembler.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "asm/directives.hpp"
#include "asm/syntax.hpp"
#include "isa/isa.hpp"

namespace sharp::assembler {
namespace {

// An octal literal in the assembler's convention: a leading 0 (and plain 0 for zero).
std::string octal(std::uint32_t v) { return v == 0 ? "0" : fmt::format("0{:o}", v); }

std::string signed_decimal(word::Word w) {
  return w.is_minus_zero() ? "-0" : std::to_string(w.value());
}

bool is_placement(const image::Symbol& s) { return s.kind != image::SymbolKind::equate; }

// The name for an absolute address: a label if one is there, else an equate of that value.
const image::Symbol* name_for(const image::Image& image, std::uint32_t address) {
  const image::Symbol* equate = nullptr;
  for (const image::Symbol& s : image.symbols) {
    if (s.value != address) continue;
    if (is_placement(s)) return &s;
    if (!equate) equate = &s;
  }
  return equate;
}

std::string numeric_word(word::Word w) {
  return octal(isa::function_code(w)) + "'" + octal(isa::y_field(w));
}

constexpr std::int64_t kNear = 8;  // how far LOK+n and LABEL+n reach

bool is_near(std::uint32_t target, std::uint32_t from) {
  const std::int64_t distance = std::int64_t{target} - from;
  return distance <= kNear && distance >= -kNear;
}

// A short jump as the listing writes it: JPALP'LOK+2.
std::string location_relative(std::uint32_t target, std::uint32_t address) {
  if (target == address) return std::string(kLocationSymbol);
  return fmt::format("{}{:+}", kLocationSymbol, std::int64_t{target} - address);
}

// The closest label a few words below `target` in its bank, for operands like TABLE+1.
const image::Symbol* label_below(const image::Image& image, std::uint32_t target,
                                 const isa::MachineConfig& machine) {
  const image::Symbol* best = nullptr;
  for (const image::Symbol& s : image.symbols) {
    if (!is_placement(s) || s.value > target || !is_near(target, s.value)) continue;
    if (s.value / machine.bank_words != target / machine.bank_words) continue;
    if (!best || s.value > best->value) best = &s;
  }
  return best;
}

std::string with_operand(const isa::Instruction& in, const std::string& operand) {
  return std::string(in.mnemonic) + "'" + operand;
}

std::string_view directive(Directive d) {
  for (const DirectiveInfo& info : kDirectives)
    if (info.directive == d) return info.name;
  return "?";
}

class Disassembler {
 public:
  Disassembler(const image::Image& image, const isa::MachineConfig& machine)
      : image_(image), machine_(machine) {}

  std::vector<ListingLine> run() {
    label_words();
    for (const auto& [address, w] : image_.words) word_line(address, w);
    return std::move(lines_);
  }

 private:
  // The label of each word, and equates for every other symbol (they must survive a round trip).
  void label_words() {
    for (const image::Routine& r : image_.routines)
      if (image_.words.contains(r.entry)) labels_.emplace(r.entry, r.name);
    for (const image::Symbol& s : image_.symbols) {
      const bool labels_word = is_placement(s) && image_.words.contains(s.value) &&
                               labels_.emplace(s.value, s.name).first->second == s.name;
      if (!labels_word) equate(s.name, s.value);
    }
  }

  void equate(const std::string& name, std::uint32_t value) {
    directive_line(name, directive(Directive::EQU), octal(value));
  }

  void directive_line(std::string_view label, std::string_view name, const std::string& operand) {
    const std::string statement = operand.empty() ? std::string(name) : fmt::format("{}'{}", name, operand);
    lines_.push_back({std::nullopt, std::nullopt, source_text(label, statement, "")});
  }

  void word_line(std::uint32_t address, word::Word w) {
    place(address);
    if (is_routine_entry(address)) {
      directive_line("", directive(Directive::ROUTINE), "");
      sr_bank_.reset();
    }
    const std::string text = statement(address, w);
    const auto label = labels_.find(address);
    lines_.push_back({address, w, source_text(label == labels_.end() ? "" : label->second, text, "")});
    next_ = address + 1;
    routine_ended_ = false;
    for (const image::Routine& r : image_.routines)
      if (r.last == address) routine_ended_ = true;
  }

  // BANK and ORG where the words jump, and an ORG that ends a routine followed by other words.
  void place(std::uint32_t address) {
    const std::uint32_t bank = address / machine_.bank_words;
    const std::uint32_t offset = address % machine_.bank_words;
    if (bank != bank_) {
      bank_ = bank;
      directive_line("", directive(Directive::BANK), std::to_string(bank));
      if (offset != 0) directive_line("", directive(Directive::ORG), octal(offset));
      sr_bank_.reset();
    } else if (address != next_ || (routine_ended_ && !is_routine_entry(address))) {
      directive_line("", directive(Directive::ORG), octal(offset));
      sr_bank_.reset();
    }
  }

  bool is_routine_entry(std::uint32_t address) const {
    for (const image::Routine& r : image_.routines)
      if (r.entry == address) return true;
    return false;
  }

  std::string statement(std::uint32_t address, word::Word w) {
    const auto kind = image_.kinds.find(address);
    if (kind == image_.kinds.end()) return code_statement(address, w);
    const Directive d = kind->second == image::WordKind::constant ? Directive::CON : Directive::DATA;
    return fmt::format("{}'{}", directive(d), signed_decimal(w));
  }

  // A code word under the SR the disassembly has declared, in address order as the assembler reads
  // it: an ENTSR or STRSR that changes SR gets an SRBANK line above it, and data operands are named
  // in the declared bank. A word the assembler's SR rules cannot express (an ENTSR of a bank SRBANK
  // cannot name, a call or return with SR on) is kept as a numeric word, so its bits survive.
  std::string code_statement(std::uint32_t address, word::Word w) {
    const isa::Instruction* in = isa::decode(w);
    if (!in) return statement_text(w, address, &image_, machine_);
    if (in->op == isa::Op::ENTSR || in->op == isa::Op::STRSR) {
      const std::optional<unsigned> selected =
          in->op == isa::Op::ENTSR ? isa::sr_data_bank(isa::k_field(w)) : std::optional<unsigned>();
      if (selected && *selected >= std::min(machine_.banks(), std::uint32_t{isa::kSrBanks})) return numeric_word(w);
      if (selected != sr_bank_)
        directive_line("", directive(Directive::SRBANK), selected ? std::to_string(*selected) : std::string(kSrOff));
      sr_bank_ = selected;
    } else if (sr_bank_ && isa::is_linkage(in->op)) {
      return numeric_word(w);
    }
    const bool in_sr_bank = sr_bank_ && in->bank == isa::Bank::data;
    const std::uint32_t context =
        in_sr_bank ? *sr_bank_ * machine_.bank_words + address % machine_.bank_words : address;
    return statement_text(w, context, &image_, machine_);
  }

  const image::Image& image_;
  const isa::MachineConfig& machine_;
  std::optional<unsigned> sr_bank_;  // the data bank declared (SRBANK) at the word being printed
  std::map<std::uint32_t, std::string> labels_;
  std::vector<ListingLine> lines_;
  std::optional<std::uint32_t> bank_;
  std::uint32_t next_ = 0;
  bool routine_ended_ = false;
};

}  // namespace

std::string statement_text(word::Word w, std::uint32_t address, const image::Image* image,
                           const isa::MachineConfig& machine) {
  const isa::Instruction* in = isa::decode(w);
  if (!in) return numeric_word(w);
  switch (in->operand) {
    case isa::Operand::none:
      return isa::k_field(w) == 0 ? std::string(in->mnemonic) : numeric_word(w);
    case isa::Operand::count: return with_operand(*in, std::to_string(isa::k_field(w)));
    case isa::Operand::constant:
      return with_operand(*in, signed_decimal(word::sign_extend_constant(isa::y_field(w))));
    case isa::Operand::memory: break;
  }
  const std::uint32_t y = isa::y_field(w);
  if (y >= machine.bank_words) return numeric_word(w);  // beyond a window smaller than 12 bits
  const std::uint32_t target = address / machine.bank_words * machine.bank_words + y;
  if (const image::Symbol* name = image ? name_for(*image, target) : nullptr)
    return with_operand(*in, name->name);
  if (in->bank == isa::Bank::program && is_near(target, address))
    return with_operand(*in, location_relative(target, address));
  if (const image::Symbol* below = image ? label_below(*image, target, machine) : nullptr)
    return with_operand(*in, fmt::format("{}+{}", below->name, target - below->value));
  return with_operand(*in, octal(target));
}

std::vector<ListingLine> disassemble(const image::Image& image, const isa::MachineConfig& machine) {
  return Disassembler(image, machine).run();
}

}  // namespace sharp::assembler
