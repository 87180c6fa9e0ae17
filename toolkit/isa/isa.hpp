#pragma once
// The one instruction table of the 1819A (reconstructed as UNIVAC 1219-compatible; evidence in
// docs/isa.md, which is generated from this table). The assembler, disassembler, emulator and cycle
// estimator all read it: no function code is written anywhere else.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "word/word.hpp"

namespace sharp::isa {

// The semantic operation; the emulator dispatches on this, never on a number.
enum class Op : std::uint8_t {
  CMAL, SLSU, CMSK, ENTAU, ENTAL, ADDAL, SUBAL, ADDA, SUBA, MULAL, DIVA, IRJP, ENTB, JP, ENTBK, ENTBKB,
  STRZ, STRB, STRAL, STRAU, SLSET, SLCL, SLCP, IJPEI, IJP, BSK, ISK, JPAUZ, JPALZ, JPAUNZ, JPALNZ,
  JPAUP, JPALP, JPAUNG, JPALNG, ENTALK, ADDALK, STRICR, BJP, STRADR, STRSR, RJP,
  // Format III (f = 50)
  SIN, SOUT, SEXF, IN, OUT, EXF, RTC, INSTP, OUTSTP, EXFSTP, SRSM, SKPIIN, SKPOIN, SKPFIN, WTFI,
  OUTOV, EXFOV, RIL, RXL, SIL, SXL, RSHAU, RSHAL, RSHA, SF, LSHAU, LSHAL, LSHA, SKP, SKPNBO, SKPOV,
  SKPNOV, SKPODD, SKPEVN, STOP, SKPNR, RND, CPAL, CPAU, CPA, ENTICR, ENTSR,
};

// What the low 12 bits of the instruction word hold.
enum class Operand : std::uint8_t {
  memory,    // y: a 12-bit address (B-indexed in the odd "...B" codes)
  constant,  // y: a 12-bit ones' complement constant, sign-extended (the "...K" forms)
  count,     // f=50: k, a 6-bit shift count, channel, key or register value
  none,      // f=50 with k unused
};

// Which bank a memory operand is in (the 1219 rule): jump-class instructions address the bank of P;
// data instructions the bank selected by SR when SR enables it, otherwise the bank of P.
enum class Bank : std::uint8_t { unused, program, data };

// The evidence for an entry (docs/isa.md): E = code and meaning seen in the report's listing,
// A = UNIVAC 1219 by analogy, U = 1219 semantics themselves poorly documented.
enum class Basis : std::uint8_t { listing, analogy, uncertain };

inline constexpr std::uint8_t kFormatIII = 050;

struct Instruction {
  Op op;
  std::uint8_t f;      // function code, bits 17-12
  std::int8_t minor;   // m, bits 11-6, for f = 50; -1 otherwise
  std::string_view mnemonic;  // the 1819A spelling where the listing shows one
  std::string_view alias;     // the UNIVAC 1219 spelling where it differs, else empty
  Operand operand;
  bool indexed;        // effective address y + B
  Bank bank;
  std::uint8_t micros;  // time at the 1219's 2 us memory cycle; shifts add 2 us per 4 places
  bool shift_timing;
  Basis basis;
  std::string_view description;
};

inline constexpr double kReferenceCycleMicros = 2.0;  // the 1219 memory cycle the timings assume

namespace detail {
using enum Op;
using enum Operand;
using enum Bank;
using enum Basis;
inline constexpr std::int8_t kNoMinor = -1;
// clang-format off
inline constexpr Instruction kTable[] = {
  {CMAL,   002, kNoMinor, "CMAL",   "",     memory,   false, data,    4, false, analogy,   "compare AL with Y; the next JPxx tests equal / greater"},
  {CMAL,   003, kNoMinor, "CMALB",  "",     memory,   true,  data,    4, false, analogy,   "compare AL with Y(B)"},
  {SLSU,   004, kNoMinor, "SLSU",   "",     memory,   false, data,    4, false, analogy,   "selective substitute: AL <- (AL & ~AU) | (Y & AU)"},
  {SLSU,   005, kNoMinor, "SLSUB",  "",     memory,   true,  data,    4, false, analogy,   "selective substitute, B-indexed"},
  {CMSK,   006, kNoMinor, "CMSK",   "",     memory,   false, data,    4, false, analogy,   "masked compare (AL & AU) with (Y & AU)"},
  {CMSK,   007, kNoMinor, "CMSKB",  "",     memory,   true,  data,    4, false, analogy,   "masked compare, B-indexed"},
  {ENTAU,  010, kNoMinor, "ENTAU",  "",     memory,   false, data,    4, false, analogy,   "AU <- Y"},
  {ENTAU,  011, kNoMinor, "ENTAUB", "",     memory,   true,  data,    4, false, analogy,   "AU <- Y(B)"},
  {ENTAL,  012, kNoMinor, "ENTAL",  "",     memory,   false, data,    4, false, listing,   "AL <- Y"},
  {ENTAL,  013, kNoMinor, "ENTALB", "",     memory,   true,  data,    4, false, analogy,   "AL <- Y(B)"},
  {ADDAL,  014, kNoMinor, "ADDAL",  "",     memory,   false, data,    4, false, listing,   "AL <- AL + Y"},
  {ADDAL,  015, kNoMinor, "ADDALB", "",     memory,   true,  data,    4, false, analogy,   "AL <- AL + Y(B)"},
  {SUBAL,  016, kNoMinor, "SUBAL",  "",     memory,   false, data,    4, false, analogy,   "AL <- AL - Y"},
  {SUBAL,  017, kNoMinor, "SUBALB", "",     memory,   true,  data,    4, false, analogy,   "AL <- AL - Y(B)"},
  {ADDA,   020, kNoMinor, "ADDA",   "",     memory,   false, data,    6, false, analogy,   "A <- A + (Y+1:Y), 36-bit, even address"},
  {ADDA,   021, kNoMinor, "ADDAB",  "",     memory,   true,  data,    6, false, analogy,   "A <- A + (Y+1:Y)(B)"},
  {SUBA,   022, kNoMinor, "SUBA",   "",     memory,   false, data,    6, false, analogy,   "A <- A - (Y+1:Y), 36-bit, even address"},
  {SUBA,   023, kNoMinor, "SUBAB",  "",     memory,   true,  data,    6, false, analogy,   "A <- A - (Y+1:Y)(B)"},
  {MULAL,  024, kNoMinor, "MULAL",  "",     memory,   false, data,   14, false, listing,   "AU:AL <- AL * Y, integer product"},
  {MULAL,  025, kNoMinor, "MULALB", "",     memory,   true,  data,   14, false, analogy,   "AU:AL <- AL * Y(B)"},
  {DIVA,   026, kNoMinor, "DIVAL",  "DIVA", memory,   false, data,   14, false, listing,   "AL <- A / Y, AU <- remainder (sign of dividend)"},
  {DIVA,   027, kNoMinor, "DIVALB", "DIVAB", memory,  true,  data,   14, false, analogy,   "AL <- A / Y(B), AU <- remainder"},
  {IRJP,   030, kNoMinor, "IRJP",   "",     memory,   false, program, 6, false, analogy,   "indirect return jump: T <- Y; mem[T] <- P+1; P <- T+1"},
  {IRJP,   031, kNoMinor, "IRJPB",  "",     memory,   true,  program, 6, false, analogy,   "indirect return jump through Y(B)"},
  {ENTB,   032, kNoMinor, "ENTB",   "",     memory,   false, data,    4, false, analogy,   "B <- Y"},
  {ENTB,   033, kNoMinor, "ENTBB",  "",     memory,   true,  data,    4, false, analogy,   "B <- Y(B)"},
  {JP,     034, kNoMinor, "JP",     "",     memory,   false, program, 2, false, analogy,   "P <- y"},
  {JP,     035, kNoMinor, "JPB",    "",     memory,   true,  program, 2, false, analogy,   "P <- y + B"},
  {ENTBK,  036, kNoMinor, "ENTBK",  "",     constant, false, unused,    2, false, analogy,   "B <- K"},
  {ENTBKB, 037, kNoMinor, "ENTBKB", "",     constant, false,  unused,    2, false, analogy,   "B <- B + K"},
  {STRZ,   040, kNoMinor, "STRZ",   "CL",   memory,   false, data,    4, false, listing,   "Y <- +0"},
  {STRZ,   041, kNoMinor, "STRZB",  "CLB",  memory,   true,  data,    4, false, analogy,   "Y(B) <- +0"},
  {STRB,   042, kNoMinor, "STRB",   "",     memory,   false, data,    4, false, analogy,   "Y <- B"},
  {STRB,   043, kNoMinor, "STRBB",  "",     memory,   true,  data,    4, false, analogy,   "Y(B) <- B"},
  {STRAL,  044, kNoMinor, "STRAL",  "",     memory,   false, data,    4, false, listing,   "Y <- AL"},
  {STRAL,  045, kNoMinor, "STRALB", "",     memory,   true,  data,    4, false, analogy,   "Y(B) <- AL"},
  {STRAU,  046, kNoMinor, "STRAU",  "",     memory,   false, data,    4, false, analogy,   "Y <- AU"},
  {STRAU,  047, kNoMinor, "STRAUB", "",     memory,   true,  data,    4, false, analogy,   "Y(B) <- AU"},
  {SLSET,  051, kNoMinor, "SLSET",  "",     memory,   false, data,    4, false, analogy,   "AL <- AL | Y"},
  {SLCL,   052, kNoMinor, "SLCL",   "",     memory,   false, data,    4, false, uncertain, "AL <- AL & Y (as both 1219 emulators; the name suggests AL & ~Y)"},
  {SLCP,   053, kNoMinor, "SLCP",   "",     memory,   false, data,    4, false, analogy,   "AL <- AL ^ Y"},
  {IJPEI,  054, kNoMinor, "IJPEI",  "",     memory,   false, program, 4, false, analogy,   "P <- Y; enable interrupts"},
  {IJP,    055, kNoMinor, "IJP",    "",     memory,   false, program, 4, false, listing,   "P <- Y (indirect jump; subroutine return)"},
  {BSK,    056, kNoMinor, "BSK",    "",     memory,   false, data,    4, false, analogy,   "if B = Y skip, else B <- B + 1"},
  {ISK,    057, kNoMinor, "ISK",    "",     memory,   false, data,    6, false, analogy,   "if Y = 0 skip, else Y <- Y - 1"},
  {JPAUZ,  060, kNoMinor, "JPAUZ",  "",     memory,   false, program, 2, false, analogy,   "jump if AU = 0 (after a compare: if equal)"},
  {JPALZ,  061, kNoMinor, "JPALZ",  "",     memory,   false, program, 2, false, analogy,   "jump if AL = 0 (after a compare: if equal)"},
  {JPAUNZ, 062, kNoMinor, "JPAUNZ", "",     memory,   false, program, 2, false, analogy,   "jump if AU != 0 (after a compare: if not equal)"},
  {JPALNZ, 063, kNoMinor, "JPALNZ", "",     memory,   false, program, 2, false, listing,   "jump if AL != 0 (after a compare: if not equal)"},
  {JPAUP,  064, kNoMinor, "JPAUP",  "",     memory,   false, program, 2, false, analogy,   "jump if AU sign = 0 (after a compare: if greater or equal)"},
  {JPALP,  065, kNoMinor, "JPALP",  "",     memory,   false, program, 2, false, listing,   "jump if AL sign = 0, +0 included (after a compare: if greater or equal)"},
  {JPAUNG, 066, kNoMinor, "JPAUNG", "",     memory,   false, program, 2, false, analogy,   "jump if AU sign = 1 (after a compare: if less)"},
  {JPALNG, 067, kNoMinor, "JPALNG", "",     memory,   false, program, 2, false, analogy,   "jump if AL sign = 1 (after a compare: if less)"},
  {ENTALK, 070, kNoMinor, "ENTALK", "",     constant, false, unused,    2, false, analogy,   "AL <- K"},
  {ADDALK, 071, kNoMinor, "ADDALK", "",     constant, false, unused,    2, false, listing,   "AL <- AL + K"},
  {STRICR, 072, kNoMinor, "STRICR", "",     memory,   false, program, 4, false, analogy,   "low 6 bits of Y <- ICR"},
  {BJP,    073, kNoMinor, "BJP",    "",     memory,   false, program, 2, false, analogy,   "if B != 0: B <- B - 1 and jump"},
  {STRADR, 074, kNoMinor, "STRADR", "",     memory,   false, program, 4, false, analogy,   "low 12 bits of Y <- low 12 bits of AL"},
  {STRSR,  075, kNoMinor, "STRSR",  "",     memory,   false, program, 4, false, analogy,   "low 6 bits of Y <- SR; clear SR bit 3"},
  {RJP,    076, kNoMinor, "RJP",    "",     memory,   false, program, 4, false, analogy,   "return jump: mem[y] <- P+1; P <- y+1"},
  // Format III: f = 50, m = bits 11-6, k = bits 5-0.
  {SIN,    050, 001, "SIN",    "",     count, false, unused, 2, false, analogy,   "set input active on channel k"},
  {SOUT,   050, 002, "SOUT",   "",     count, false, unused, 2, false, analogy,   "set output active on channel k"},
  {SEXF,   050, 003, "SEXF",   "",     count, false, unused, 2, false, analogy,   "set external function active on channel k"},
  {IN,     050, 011, "IN",     "",     count, false, unused, 6, false, analogy,   "input transfer on channel k (control words at P+1, P+2)"},
  {OUT,    050, 012, "OUT",    "",     count, false, unused, 6, false, analogy,   "output transfer on channel k (control words at P+1, P+2)"},
  {EXF,    050, 013, "EXF",    "",     count, false, unused, 6, false, analogy,   "external function on channel k"},
  {RTC,    050, 014, "RTC",    "",     none,  false, unused, 2, false, analogy,   "enable the real-time clock"},
  {INSTP,  050, 015, "INSTP",  "",     count, false, unused, 2, false, analogy,   "stop input on channel k"},
  {OUTSTP, 050, 016, "OUTSTP", "",     count, false, unused, 2, false, analogy,   "stop output on channel k"},
  {EXFSTP, 050, 017, "EXFSTP", "",     count, false, unused, 2, false, analogy,   "stop external function on channel k"},
  {SRSM,   050, 020, "SRSM",   "",     none,  false, unused, 2, false, analogy,   "set resume flag"},
  {SKPIIN, 050, 021, "SKPIIN", "",     count, false, unused, 2, false, analogy,   "skip if input inactive on channel k"},
  {SKPOIN, 050, 022, "SKPOIN", "",     count, false, unused, 2, false, analogy,   "skip if output inactive on channel k"},
  {SKPFIN, 050, 023, "SKPFIN", "SKPEIN", count, false, unused, 2, false, analogy, "skip if external function inactive on channel k"},
  {WTFI,   050, 024, "WTFI",   "",     none,  false, unused, 2, false, analogy,   "wait for interrupt"},
  {OUTOV,  050, 026, "OUTOV",  "",     count, false, unused, 2, false, analogy,   "force output word on channel k"},
  {EXFOV,  050, 027, "EXFOV",  "",     count, false, unused, 2, false, analogy,   "force function word on channel k"},
  {RIL,    050, 030, "RIL",    "",     none,  false, unused, 2, false, analogy,   "remove interrupt lockout"},
  {RXL,    050, 032, "RXL",    "EXL",  none,  false, unused, 2, false, analogy,   "remove external lockout"},
  {SIL,    050, 034, "SIL",    "",     none,  false, unused, 2, false, analogy,   "set interrupt lockout"},
  {SXL,    050, 036, "SXL",    "",     none,  false, unused, 2, false, analogy,   "set external lockout"},
  {RSHAU,  050, 041, "RSHAU",  "",     count, false, unused, 4, true,  analogy,   "arithmetic right shift of AU by k"},
  {RSHAL,  050, 042, "RSHAL",  "",     count, false, unused, 4, true,  analogy,   "arithmetic right shift of AL by k"},
  {RSHA,   050, 043, "RSHA",   "",     count, false, unused, 4, true,  analogy,   "arithmetic right shift of A by k"},
  {SF,     050, 044, "SF",     "",     count, false, unused, 4, true,  uncertain, "scale factor: normalise A (not modelled by either 1219 emulator)"},
  {LSHAU,  050, 045, "LSHAU",  "",     count, false, unused, 4, true,  analogy,   "circular left shift of AU by k"},
  {LSHAL,  050, 046, "LSHAL",  "",     count, false, unused, 4, true,  analogy,   "circular left shift of AL by k"},
  {LSHA,   050, 047, "LSHA",   "",     count, false, unused, 4, true,  analogy,   "circular left shift of A by k"},
  {SKP,    050, 050, "SKP",    "",     count, false, unused, 2, false, analogy,   "skip if console key k is set"},
  {SKPNBO, 050, 051, "SKPNBO", "",     none,  false, unused, 2, false, uncertain, "skip if no borrow"},
  {SKPOV,  050, 052, "SKPOV",  "",     none,  false, unused, 2, false, uncertain, "skip if overflow"},
  {SKPNOV, 050, 053, "SKPNOV", "",     none,  false, unused, 2, false, uncertain, "skip if no overflow"},
  {SKPODD, 050, 054, "SKPODD", "",     none,  false, unused, 2, false, analogy,   "skip if the parity of AL & AU is odd"},
  {SKPEVN, 050, 055, "SKPEVN", "",     none,  false, unused, 2, false, analogy,   "skip if the parity of AL & AU is even"},
  {STOP,   050, 056, "STOP",   "",     count, false, unused, 2, false, analogy,   "stop if stop switch k is set (k = 40: unconditional)"},
  {SKPNR,  050, 057, "SKPNR",  "",     none,  false, unused, 2, false, analogy,   "skip if no resume"},
  {RND,    050, 060, "RND",    "",     none,  false, unused, 2, false, analogy,   "round A into AL"},
  {CPAL,   050, 061, "CPAL",   "",     none,  false, unused, 2, false, listing,   "AL <- complement of AL (+0 stays +0)"},
  {CPAU,   050, 062, "CPAU",   "",     none,  false, unused, 2, false, analogy,   "AU <- complement of AU"},
  {CPA,    050, 063, "CPA",    "",     none,  false, unused, 2, false, analogy,   "A <- complement of A"},
  {ENTICR, 050, 072, "ENTICR", "",     count, false, unused, 2, false, analogy,   "ICR <- k"},
  {ENTSR,  050, 073, "ENTSR",  "",     count, false, unused, 2, false, analogy,   "SR <- k"},
};
// clang-format on
}  // namespace detail

inline constexpr std::span<const Instruction> table() { return detail::kTable; }

// Instruction time at the reference cycle, including the shift-count term (4 + 2*floor(k/4) us).
constexpr unsigned reference_micros(const Instruction& in, unsigned k) {
  return in.micros + (in.shift_timing ? 2 * (k / 4) : 0);
}

namespace detail {
struct DecodeTables {
  std::array<const Instruction*, 64> by_f{};
  std::array<const Instruction*, 64> by_minor{};
};
constexpr DecodeTables make_decode_tables() {
  DecodeTables t;
  for (const Instruction& in : kTable) {
    if (in.minor >= 0) t.by_minor[static_cast<unsigned>(in.minor)] = &in;
    else t.by_f[in.f] = &in;
  }
  return t;
}
inline constexpr DecodeTables kDecode = make_decode_tables();
}  // namespace detail

constexpr unsigned function_code(word::Word w) { return w.bits() >> 12; }
constexpr unsigned y_field(word::Word w) { return w.bits() & 07777u; }
constexpr unsigned minor_code(word::Word w) { return (w.bits() >> 6) & 077u; }
constexpr unsigned k_field(word::Word w) { return w.bits() & 077u; }

// The instruction a word encodes, or null for a data word / unassigned code.
constexpr const Instruction* decode(word::Word w) {
  const unsigned f = function_code(w);
  return f == kFormatIII ? detail::kDecode.by_minor[minor_code(w)] : detail::kDecode.by_f[f];
}

// Lookup by mnemonic (either spelling), case-sensitive as in the listings.
constexpr const Instruction* find(std::string_view mnemonic) {
  for (const Instruction& in : detail::kTable)
    if (in.mnemonic == mnemonic || (!in.alias.empty() && in.alias == mnemonic)) return &in;
  return nullptr;
}

// The instruction word for an entry and its 12-bit operand field (y, or k for format III).
constexpr word::Word encode(const Instruction& in, unsigned field) {
  const unsigned low = in.minor >= 0 ? (static_cast<unsigned>(in.minor) << 6) | (field & 077u)
                                     : field & 07777u;
  return word::Word::from_bits((unsigned{in.f} << 12) | low);
}

// SR, the 5-bit data-bank register (docs/isa.md): bit 3 enables it; bits 2-0, with bit 4 as bank bit 3,
// number the bank the data instructions then address. The emulator and the assembler's SRBANK check
// both read SR through these.
inline constexpr unsigned kSrBanks = 16;
constexpr bool sr_enables(unsigned sr) { return (sr & 010u) != 0; }
constexpr unsigned sr_bank(unsigned sr) { return (sr & 07u) | ((sr & 020u) >> 1); }
// The SR value that selects `bank` (< kSrBanks) for data.
constexpr unsigned sr_selecting(unsigned bank) { return 010u | (bank & 07u) | ((bank & 010u) << 1); }
// The data bank an SR value selects, or none when SR is off (data in the bank of P).
constexpr std::optional<unsigned> sr_data_bank(unsigned sr) {
  return sr_enables(sr) ? std::optional<unsigned>(sr_bank(sr)) : std::nullopt;
}

// The instructions that enter or leave a routine (the calling convention of docs/assembler.md,
// "Routines in another bank": SR is off at every call and return).
constexpr bool is_linkage(Op op) {
  return op == Op::RJP || op == Op::IRJP || op == Op::IJP || op == Op::IJPEI;
}

std::string_view basis_name(Basis b);
std::string_view operand_name(Operand o);

}  // namespace sharp::isa
