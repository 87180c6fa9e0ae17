#include "asm/fields.hpp"

#include <fmt/format.h>

#include "word/word.hpp"

namespace sharp::assembler {
namespace {

constexpr std::uint32_t kField12 = 07777;
constexpr std::uint32_t kField6 = 077;

[[noreturn]] void fail(const Expression& e, const SourcePos& where, const std::string& message) {
  throw SourceError({where.file, where.line, e.column}, message);
}

void require_number(const Value& v, const Expression& e, const SourcePos& where, std::string_view what) {
  if (v.address) fail(e, where, fmt::format("{} must be a number, but '{}' is an address", what, e.text));
}

std::uint32_t small_field(const Value& v, const Expression& e, const SourcePos& where,
                          std::uint32_t max, std::string_view what) {
  require_number(v, e, where, what);
  if (v.minus_zero || v.number < 0 || v.number > max)
    fail(e, where, fmt::format("{} {} is outside 0..{} (0{:o})", what, e.text, max, max));
  return static_cast<std::uint32_t>(v.number);
}

}  // namespace

std::uint32_t word_field(const Value& v, const Expression& e, const SourcePos& where) {
  if (v.minus_zero) return word::kWordMask;
  if (v.address || v.pattern) {
    if (v.number > word::kWordMask)
      fail(e, where, fmt::format("{} (0{:o}) does not fit in an 18-bit word", e.text, v.number));
    return static_cast<std::uint32_t>(v.number);
  }
  const auto w = word::Word::from_int(v.number);
  if (!w)
    fail(e, where, fmt::format("the value {} is outside the 18-bit range -{}..{} (use an octal "
                               "pattern for raw bits)",
                               e.text, word::kWordMax, word::kWordMax));
  return w->bits();
}

std::uint32_t constant_field(const Value& v, const Expression& e, const SourcePos& where) {
  require_number(v, e, where, "a K constant");
  if (v.minus_zero) return kField12;
  if (v.pattern) {
    if (v.number > kField12)
      fail(e, where, fmt::format("the octal constant {} does not fit in 12 bits", e.text));
    return static_cast<std::uint32_t>(v.number);
  }
  const auto field = word::constant_field(v.number);
  if (!field)
    fail(e, where, fmt::format("the K constant {} is outside the 12-bit range -2047..2047", e.text));
  return *field;
}

std::uint32_t count_field(const Value& v, const Expression& e, const SourcePos& where) {
  return small_field(v, e, where, kField6, "the count");
}

std::uint32_t function_field(const Value& v, const Expression& e, const SourcePos& where) {
  return small_field(v, e, where, kField6, "the function code");
}

std::uint32_t memory_field(const Value& v, std::uint32_t bank, const isa::MachineConfig& machine,
                           const Expression& e, const SourcePos& where, std::string_view bank_reason) {
  if (v.minus_zero || v.number < 0)
    fail(e, where, fmt::format("the address {} is negative", e.text));
  const auto n = static_cast<std::uint64_t>(v.number);
  if (!v.address && n < machine.bank_words) return static_cast<std::uint32_t>(n);
  if (n >= machine.memory_words)
    fail(e, where, fmt::format("the address {} (0{:o}) is beyond the memory of {} words", e.text, n,
                               machine.memory_words));
  const std::uint64_t first = std::uint64_t{bank} * machine.bank_words;
  if (n / machine.bank_words != bank)
    fail(e, where,
         fmt::format("the address {} (0{:o}) is in bank {}, outside the window of bank {} "
                     "(0{:o}-0{:o}) that this word addresses{}",
                     e.text, n, n / machine.bank_words, bank, first, first + machine.bank_words - 1,
                     bank_reason.empty() ? std::string() : fmt::format(" ({})", bank_reason)));
  return static_cast<std::uint32_t>(n - first);
}

std::uint32_t raw_field(const Value& v, std::uint32_t bank, const isa::MachineConfig& machine,
                        const Expression& e, const SourcePos& where) {
  if (v.address) return memory_field(v, bank, machine, e, where);
  if (v.minus_zero || v.number < 0) return constant_field(v, e, where);
  if (v.number > kField12)
    fail(e, where, fmt::format("the operand field {} does not fit in 12 bits", e.text));
  return static_cast<std::uint32_t>(v.number);
}

}  // namespace sharp::assembler
