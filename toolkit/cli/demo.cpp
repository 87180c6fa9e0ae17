// `sharp demo`: the main job until the closed-loop comparison exists: the 1819A arithmetic at work.
#include <cstdio>

#include "cli/commands.hpp"
#include "word/word.hpp"

namespace sharp::cli {
namespace {

void print_word(const char* what, word::Word w, bool overflow = false) {
  std::printf("  %-34s %06o  %8d%s\n", what, w.bits(), w.value(), overflow ? "  (overflow)" : "");
}

void run_demo() {
  using word::Word;
  std::puts("Sperry 1819A arithmetic: 18-bit ones' complement words (octal pattern, value)");
  const Word max = *Word::from_int(word::kWordMax);
  const Word one = *Word::from_int(1);
  print_word("+0 + -0", word::add(Word::plus_zero(), Word::minus_zero()).value);
  print_word("-0 + -0", word::add(Word::minus_zero(), Word::minus_zero()).value);
  print_word("-0 - +0", word::subtract(Word::minus_zero(), Word::plus_zero()).value);
  const auto wrapped = word::add(max, one);
  print_word("377777 + 1", wrapped.value, wrapped.overflow);
  print_word("complement(+0)", word::complement(Word::plus_zero()));
  print_word("ADDALK'-1800 constant", word::sign_extend_constant(*word::constant_field(-1800)));
  print_word("-1 >> 1 (truncates toward zero)", word::shift_right(*Word::from_int(-1), 1));
  const auto product = word::multiply(*Word::from_int(-1234), *Word::from_int(567));
  std::printf("  %-34s %012llo  %lld\n", "-1234 * 567 (36-bit AU:AL)",
              static_cast<unsigned long long>(product.bits()), static_cast<long long>(product.value()));
  const auto q = word::divide(product, *Word::from_int(1000));
  print_word("(-1234 * 567) / 1000, quotient", q.quotient());
  print_word("(-1234 * 567) / 1000, remainder", q.remainder());
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto* demo = app.add_subcommand("demo", "demonstrate the toolkit (the README's main job)");
  demo->callback(run_demo);
}

}  // namespace sharp::cli
