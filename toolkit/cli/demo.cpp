// `sharp demo`: the main job until the closed-loop comparison exists: the 1819A arithmetic at work,
// then the report's LATINT (Fig. 2.3) in NEWFI form with its overflow trace, ranges and op counts.
#include <cstdio>

#include <fmt/format.h>

#include "avionics-fixed/latint.hpp"
#include "avionics-fixed/stl.hpp"
#include "cli/commands.hpp"
#include "fixed/fixed.hpp"
#include "word/word.hpp"

namespace sharp::cli {
namespace {

void print_word(const char* what, word::Word w, bool overflow = false) {
  std::printf("  %-34s %06o  %8d%s\n", what, w.bits(), w.value(), overflow ? "  (overflow)" : "");
}

void print_arithmetic() {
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

// One call of LATINT, its inputs in physical units (SCALN'd into the STL cells).
struct LatintFrame {
  const char* what;
  double al_deg, phicom_deg, zg5_deg, latd2, hrnav;
};

constexpr LatintFrame kLatintFrames[] = {
    {"roll command -2.78 deg, HORNAV on", 0.25, -2.7778, 0.8333, 2.0, 1},
    {"PHICOM reaches exactly 5 deg", 0.25, 4.1667, 0.8333, 1.0, 1},
    {"HORNAV off", 0.25, 1.0, 0.5, 1.0, 0},
    {"PHICOM driven beyond the word", 0.25, 361.1, 83.333, 1.0, 1},
};

std::string counts_and_degrees(const fixed::Variable<avionics_fixed::RollAngle>& v) {
  return fmt::format("{:>7} ({:8.3f} deg)", v.word().value(), v.uscal());
}

void print_latint() {
  namespace cell = stl;
  std::puts("\nLATINT (Fig. 2.3) in NEWFI form, recording policy; angles are deg x 360 (Appendix B)");
  stl::StlCommon block{};
  auto IAL = fixed::bind<fixed::untraced>(cell::IAL, block);
  auto IDZG5 = fixed::bind<fixed::untraced>(cell::IDZG5, block);
  auto IPHCOM = fixed::bind<fixed::untraced>(cell::IPHCOM, block);
  auto IZG5 = fixed::bind<fixed::untraced>(cell::IZG5, block);
  auto ILATD2 = fixed::bind<fixed::untraced>(cell::ILATD2, block);
  auto IHRNAV = fixed::bind<fixed::untraced>(cell::IHRNAV, block);

  fixed::Context trace;
  const fixed::Scope scope(trace);
  for (std::size_t i = 0; i < std::size(kLatintFrames); ++i) {
    const LatintFrame& f = kLatintFrames[i];
    IAL.scaln(f.al_deg);
    IPHCOM.scaln(f.phicom_deg);
    IZG5.scaln(f.zg5_deg);
    ILATD2.scaln(f.latd2);
    IHRNAV.scaln(f.hrnav);
    fmt::print("frame {}: {}\n  in:  IPHCOM {}  IZG5 {:>6}  ILATD2 {:>5}  IHRNAV {}  IAL {}\n", i + 1, f.what,
               counts_and_degrees(IPHCOM), IZG5.word().value(), ILATD2.word().value(), IHRNAV.word().value(),
               IAL.word().value());
    trace.set_frame(i + 1);
    avionics_fixed::latint<fixed::recording>(block);
    fmt::print("  out: IPHCOM {}  IAL {}  IDZG5 {}\n", counts_and_degrees(IPHCOM), counts_and_degrees(IAL),
               IDZG5.word().value());
  }
  std::puts("  (frame 2: the FORTRAN's .GT. keeps DZG5 at |PHICOM| = 1800; the 1819A listing's JPALP also\n"
            "   jumps on +0 and clears it. The NEWFI follows the FORTRAN: a documented fixed-vs-1819A exception.)");
  std::puts("\nOverflow trace:");
  std::fputs(trace.overflow_report().c_str(), stdout);
  std::puts("\nRanges (the data for a scaling audit):");
  std::fputs(trace.range_report().c_str(), stdout);
  std::puts("\nOperation counts and 1819A time estimate (ISA table timings):");
  std::fputs(trace.count_report().c_str(), stdout);
}

void run_demo() {
  print_arithmetic();
  print_latint();
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto* demo = app.add_subcommand("demo", "demonstrate the toolkit (the README's main job)");
  demo->callback(run_demo);
}

}  // namespace sharp::cli
