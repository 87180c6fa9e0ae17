// Differential test: random straight-line and branching programs run on the emulator and on an
// independent reference model, and every result must agree: registers, memory, time, instruction
// count, overflow records and faults. Operands are biased to the corners (+0, -0, +-1, +-max, the
// sign bit) so the subtractive adder's zero rules and overflow are exercised on every run.
//
// The reference interprets the generator's own program form (a list of operations, not machine
// words), computes through toolkit/word, and takes each time from the 1219 values of
// 1819a-isa-notes.md section 3.5 rather than from the instruction table; it shares nothing with the
// emulator's decoding, addressing, dispatch or timing.
#include <array>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "emu/machine.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using word::Accumulator;
using word::Word;

namespace {

constexpr std::uint32_t kOrigin = 01000;
constexpr std::uint32_t kCells = 02000;  // 16 data cells
constexpr unsigned kCellCount = 16;
constexpr std::uint32_t kSub = 0600;  // SUB: entry, ADDAL cell 0, IJP SUB
constexpr std::uint32_t kBWord = 010;  // B0

enum class Kind {
  ENTAL, ENTAU, ADDAL, SUBAL, MULAL, DIVAL, STRAL, STRAU, STRZ, SLSET, SLCL, SLCP, CMAL,
  ENTALB, STRALB, ADDA, SUBA, ENTALK, ADDALK, ENTBK, STRB, CPAL, CPAU, CPA, RND,
  RSHAL, RSHAU, RSHA, LSHAL, LSHAU, LSHA, JP, JPALZ, JPALNZ, JPALP, JPALNG, JPAUZ, JPAUNZ, JPAUP,
  JPAUNG, BJP, CALL, HALT,
};

struct Spec {
  Kind kind;
  const char* mnemonic;
  int micros;  // 1219 timing, notes section 3.5; shifts add 2 per 4 places
  enum Form { cell, pair, constant, index, count, none, target } form;
};

// clang-format off
constexpr Spec kSpecs[] = {
  {Kind::ENTAL, "ENTAL", 4, Spec::cell},   {Kind::ENTAU, "ENTAU", 4, Spec::cell},
  {Kind::ADDAL, "ADDAL", 4, Spec::cell},   {Kind::SUBAL, "SUBAL", 4, Spec::cell},
  {Kind::MULAL, "MULAL", 14, Spec::cell},  {Kind::DIVAL, "DIVAL", 14, Spec::cell},
  {Kind::STRAL, "STRAL", 4, Spec::cell},   {Kind::STRAU, "STRAU", 4, Spec::cell},
  {Kind::STRZ, "STRZ", 4, Spec::cell},     {Kind::SLSET, "SLSET", 4, Spec::cell},
  {Kind::SLCL, "SLCL", 4, Spec::cell},     {Kind::SLCP, "SLCP", 4, Spec::cell},
  {Kind::CMAL, "CMAL", 4, Spec::cell},     {Kind::ENTALB, "ENTALB", 4, Spec::cell},
  {Kind::STRALB, "STRALB", 4, Spec::cell}, {Kind::ADDA, "ADDA", 6, Spec::pair},
  {Kind::SUBA, "SUBA", 6, Spec::pair},     {Kind::ENTALK, "ENTALK", 2, Spec::constant},
  {Kind::ADDALK, "ADDALK", 2, Spec::constant}, {Kind::ENTBK, "ENTBK", 2, Spec::index},
  {Kind::STRB, "STRB", 4, Spec::cell},     {Kind::CPAL, "CPAL", 2, Spec::none},
  {Kind::CPAU, "CPAU", 2, Spec::none},     {Kind::CPA, "CPA", 2, Spec::none},
  {Kind::RND, "RND", 2, Spec::none},       {Kind::RSHAL, "RSHAL", 4, Spec::count},
  {Kind::RSHAU, "RSHAU", 4, Spec::count},  {Kind::RSHA, "RSHA", 4, Spec::count},
  {Kind::LSHAL, "LSHAL", 4, Spec::count},  {Kind::LSHAU, "LSHAU", 4, Spec::count},
  {Kind::LSHA, "LSHA", 4, Spec::count},    {Kind::JP, "JP", 2, Spec::target},
  {Kind::JPALZ, "JPALZ", 2, Spec::target}, {Kind::JPALNZ, "JPALNZ", 2, Spec::target},
  {Kind::JPALP, "JPALP", 2, Spec::target}, {Kind::JPALNG, "JPALNG", 2, Spec::target},
  {Kind::JPAUZ, "JPAUZ", 2, Spec::target}, {Kind::JPAUNZ, "JPAUNZ", 2, Spec::target},
  {Kind::JPAUP, "JPAUP", 2, Spec::target}, {Kind::JPAUNG, "JPAUNG", 2, Spec::target},
  {Kind::BJP, "BJP", 2, Spec::target},     {Kind::CALL, "RJP", 4, Spec::none},
  {Kind::HALT, "STOP", 2, Spec::none},
};
// clang-format on

constexpr bool specs_in_order() {
  for (int i = 0; i < static_cast<int>(std::size(kSpecs)); ++i)
    if (static_cast<int>(kSpecs[i].kind) != i) return false;
  return true;
}
static_assert(specs_in_order());

const Spec& spec(Kind k) { return kSpecs[static_cast<int>(k)]; }

struct Operation {
  Kind kind;
  int operand = 0;  // cell index, pair index (even), constant, B value, shift count, or target index
};

struct Program {
  std::vector<Operation> ops;
  std::array<Word, kCellCount> cells{};
  Accumulator a;
};

// ---------------------------------------------------------------- generator

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  Program make(bool branching) {
    Program p;
    for (Word& c : p.cells) c = corner_word();
    p.a = Accumulator(corner_word(), corner_word());
    std::vector<std::size_t> block_starts;
    std::vector<std::size_t> jumps;
    const int blocks = pick(3, branching ? 10 : 4);
    for (int i = 0; i < blocks; ++i) {
      block_starts.push_back(p.ops.size());
      if (!branching) {
        straight(p, pick(2, 8));
        continue;
      }
      switch (pick(0, 5)) {
        case 0: case 1: straight(p, pick(1, 5)); break;
        case 2:
          jumps.push_back(p.ops.size());
          p.ops.push_back({jump_kind()});
          break;
        case 3:
          p.ops.push_back({Kind::CMAL, pick(0, kCellCount - 1)});
          jumps.push_back(p.ops.size());
          p.ops.push_back({jump_kind()});
          break;
        case 4: loop(p); break;
        case 5: p.ops.push_back({Kind::CALL}); break;
      }
    }
    const std::size_t end = p.ops.size();
    p.ops.push_back({Kind::HALT});
    // Forward jumps to a later block start or to the final STOP: every program terminates.
    for (const std::size_t j : jumps) {
      std::vector<std::size_t> later{end};
      for (const std::size_t s : block_starts)
        if (s > j) later.push_back(s);
      p.ops[j].operand = static_cast<int>(later[static_cast<std::size_t>(pick(0, static_cast<int>(later.size()) - 1))]);
    }
    return p;
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  Word corner_word() {
    switch (pick(0, 11)) {
      case 0: return Word::plus_zero();
      case 1: return Word::minus_zero();
      case 2: return Word::from_bits(1);
      case 3: return *Word::from_int(-1);
      case 4: return *Word::from_int(word::kWordMax);
      case 5: return *Word::from_int(-word::kWordMax);
      case 6: return *Word::from_int(word::kWordMax - 1);
      case 7: return *Word::from_int(pick(-1000, 1000));
      case 8: return *Word::from_int(pick(-40, 40));
      default: return Word::from_bits(static_cast<std::uint32_t>(pick(0, word::kWordMask)));
    }
  }

  int constant() {
    switch (pick(0, 5)) {
      case 0: return 0;
      case 1: return 07777;  // -0
      case 2: return *word::constant_field(2047);
      case 3: return *word::constant_field(-2047);
      case 4: return *word::constant_field(pick(-3, 3));
      default: return pick(0, 07777);
    }
  }

  Operation data_operation() {
    static constexpr Kind kData[] = {
        Kind::ENTAL, Kind::ENTAU, Kind::ADDAL, Kind::SUBAL, Kind::MULAL, Kind::DIVAL, Kind::STRAL,
        Kind::STRAU, Kind::STRZ, Kind::SLSET, Kind::SLCL, Kind::SLCP, Kind::ENTALB, Kind::STRALB,
        Kind::ADDA, Kind::SUBA, Kind::ENTALK, Kind::ADDALK, Kind::ENTBK, Kind::STRB, Kind::CPAL,
        Kind::CPAU, Kind::CPA, Kind::RND, Kind::RSHAL, Kind::RSHAU, Kind::RSHA, Kind::LSHAL,
        Kind::LSHAU, Kind::LSHA, Kind::ADDAL, Kind::ADDALK, Kind::ENTAL, Kind::SUBAL};
    const Kind k = kData[pick(0, static_cast<int>(std::size(kData)) - 1)];
    switch (spec(k).form) {
      case Spec::cell: return {k, pick(0, k == Kind::ENTALB || k == Kind::STRALB ? 7 : kCellCount - 1)};
      case Spec::pair: return {k, 2 * pick(0, kCellCount / 2 - 1) + pick(0, 1)};  // odd y: same pair
      case Spec::constant: return {k, constant()};
      case Spec::index: return {k, pick(0, 7)};
      case Spec::count: return {k, pick(0, 3) == 0 ? pick(0, 63) : pick(0, 19)};
      default: return {k};
    }
  }

  // A divide with a chance of fitting: a small AU first.
  void divide(Program& p) {
    p.ops.push_back({Kind::ENTALK, constant()});
    p.ops.push_back({Kind::ENTAU, pick(0, kCellCount - 1)});
    p.ops.push_back({Kind::RSHA, pick(17, 30)});
    p.ops.push_back({Kind::DIVAL, pick(0, kCellCount - 1)});
  }

  void straight(Program& p, int n) {
    for (int i = 0; i < n; ++i) {
      if (pick(0, 12) == 0) divide(p);
      else p.ops.push_back(data_operation());
    }
  }

  // ENTBK n; body; BJP body: the body runs n + 1 times and must leave B alone.
  void loop(Program& p) {
    p.ops.push_back({Kind::ENTBK, pick(1, 4)});
    const std::size_t body = p.ops.size();
    for (int i = pick(1, 4); i > 0; --i) {
      Operation o = data_operation();
      if (o.kind == Kind::ENTBK) o = {Kind::CPAL};
      p.ops.push_back(o);
    }
    p.ops.push_back({Kind::BJP, static_cast<int>(body)});
  }

  Kind jump_kind() {
    static constexpr Kind kJumps[] = {Kind::JP,    Kind::JPALZ, Kind::JPALNZ, Kind::JPALP,  Kind::JPALNG,
                                      Kind::JPAUZ, Kind::JPAUNZ, Kind::JPAUP, Kind::JPAUNG};
    return kJumps[pick(0, static_cast<int>(std::size(kJumps)) - 1)];
  }

  std::mt19937_64 rng_;
};

// ---------------------------------------------------------------- reference model

struct OverflowRecord {
  std::uint32_t address;
  std::uint64_t a, b, result;
};

struct Outcome {
  Accumulator a;
  Word b;
  std::array<Word, kCellCount> cells{};
  Word sub_entry;
  std::uint64_t instructions = 0;
  double micros = 0;
  std::optional<emu::FaultKind> fault;
  std::uint32_t stop_address = 0;  // the faulting instruction, or P after the STOP
  std::vector<OverflowRecord> overflows;
};

std::uint32_t address_of(std::size_t index) { return kOrigin + static_cast<std::uint32_t>(index); }

Outcome reference(const Program& prog) {
  Outcome s;
  s.a = prog.a;
  s.cells = prog.cells;
  bool compare_valid = false, equal = false, greater = false;
  std::size_t pc = 0;
  const auto al = [&] { return s.a.al(); };
  const auto au = [&] { return s.a.au(); };
  const auto note = [&](bool overflow, std::uint32_t where, std::uint64_t x, std::uint64_t y,
                        std::uint64_t r) {
    if (overflow) s.overflows.push_back({where, x, y, r});
  };
  const auto shift_time = [](int places) { return 2 * (places / 4); };
  for (;;) {
    const Operation& o = prog.ops[pc];
    const bool compared = compare_valid;
    compare_valid = false;
    std::size_t next = pc + 1;
    Word& cell = s.cells[static_cast<std::size_t>(o.operand) % kCellCount];
    const Word k12 = word::sign_extend_constant(static_cast<std::uint32_t>(o.operand));
    const auto cond = [&](bool if_compared, bool otherwise) { return compared ? if_compared : otherwise; };
    bool jump = false;
    int extra = 0;
    switch (o.kind) {
      case Kind::ENTAL: s.a = Accumulator(au(), cell); break;
      case Kind::ENTAU: s.a = Accumulator(cell, al()); break;
      case Kind::ADDAL: {
        const auto r = word::add(al(), cell);
        note(r.overflow, address_of(pc), al().bits(), cell.bits(), r.value.bits());
        s.a = Accumulator(au(), r.value);
        break;
      }
      case Kind::SUBAL: {
        const auto r = word::subtract(al(), cell);
        note(r.overflow, address_of(pc), al().bits(), cell.bits(), r.value.bits());
        s.a = Accumulator(au(), r.value);
        break;
      }
      case Kind::MULAL: s.a = word::multiply(al(), cell); break;
      case Kind::DIVAL: {
        const auto q = word::divide(s.a, cell);
        if (q.status != word::DivideStatus::ok) {
          s.fault = q.status == word::DivideStatus::overflow ? emu::FaultKind::divide_overflow
                                                             : emu::FaultKind::divide_by_zero;
          s.stop_address = address_of(pc);
          return s;
        }
        s.a = q.a;
        break;
      }
      case Kind::STRAL: cell = al(); break;
      case Kind::STRAU: cell = au(); break;
      case Kind::STRZ: cell = Word::plus_zero(); break;
      case Kind::SLSET: s.a = Accumulator(au(), word::bit_or(al(), cell)); break;
      case Kind::SLCL: s.a = Accumulator(au(), word::bit_and(al(), cell)); break;
      case Kind::SLCP: s.a = Accumulator(au(), word::bit_xor(al(), cell)); break;
      case Kind::CMAL:
        compare_valid = true;
        equal = al().value() == cell.value();
        greater = al().value() >= cell.value();
        break;
      case Kind::ENTALB: s.a = Accumulator(au(), s.cells[static_cast<std::size_t>(o.operand) + s.b.bits()]); break;
      case Kind::STRALB: s.cells[static_cast<std::size_t>(o.operand) + s.b.bits()] = al(); break;
      case Kind::ADDA:
      case Kind::SUBA: {
        const std::size_t low = static_cast<std::size_t>(o.operand) & ~std::size_t{1};
        const Accumulator y(s.cells[low + 1], s.cells[low]);
        const auto r = o.kind == Kind::ADDA ? word::add(s.a, y) : word::subtract(s.a, y);
        note(r.overflow, address_of(pc), s.a.bits(), y.bits(), r.value.bits());
        s.a = r.value;
        break;
      }
      case Kind::ENTALK: s.a = Accumulator(au(), k12); break;
      case Kind::ADDALK: {
        const auto r = word::add(al(), k12);
        note(r.overflow, address_of(pc), al().bits(), k12.bits(), r.value.bits());
        s.a = Accumulator(au(), r.value);
        break;
      }
      case Kind::ENTBK: s.b = word::sign_extend_constant(static_cast<std::uint32_t>(o.operand)); break;
      case Kind::STRB: cell = s.b; break;
      case Kind::CPAL: s.a = Accumulator(au(), word::complement(al())); break;
      case Kind::CPAU: s.a = Accumulator(word::complement(au()), al()); break;
      case Kind::CPA: s.a = word::complement(s.a); break;
      case Kind::RND: {
        const auto r = word::round_to_upper(s.a);
        note(r.overflow, address_of(pc), s.a.bits(), 0, r.value.bits());
        s.a = Accumulator(au(), r.value);
        break;
      }
      case Kind::RSHAL: s.a = Accumulator(au(), word::shift_right(al(), static_cast<unsigned>(o.operand))); extra = shift_time(o.operand); break;
      case Kind::RSHAU: s.a = Accumulator(word::shift_right(au(), static_cast<unsigned>(o.operand)), al()); extra = shift_time(o.operand); break;
      case Kind::RSHA: s.a = word::shift_right(s.a, static_cast<unsigned>(o.operand)); extra = shift_time(o.operand); break;
      case Kind::LSHAL: s.a = Accumulator(au(), word::rotate_left(al(), static_cast<unsigned>(o.operand))); extra = shift_time(o.operand); break;
      case Kind::LSHAU: s.a = Accumulator(word::rotate_left(au(), static_cast<unsigned>(o.operand)), al()); extra = shift_time(o.operand); break;
      case Kind::LSHA: s.a = word::rotate_left(s.a, static_cast<unsigned>(o.operand)); extra = shift_time(o.operand); break;
      case Kind::JP: jump = true; break;
      case Kind::JPALZ: jump = cond(equal, al().is_zero()); break;
      case Kind::JPALNZ: jump = cond(!equal, !al().is_zero()); break;
      case Kind::JPALP: jump = cond(greater, !al().negative()); break;
      case Kind::JPALNG: jump = cond(!greater, al().negative()); break;
      case Kind::JPAUZ: jump = cond(equal, au().is_zero()); break;
      case Kind::JPAUNZ: jump = cond(!equal, !au().is_zero()); break;
      case Kind::JPAUP: jump = cond(greater, !au().negative()); break;
      case Kind::JPAUNG: jump = cond(!greater, au().negative()); break;
      case Kind::BJP:
        if (!s.b.is_zero()) {
          s.b = word::subtract(s.b, Word::from_bits(1)).value;
          jump = true;
        }
        break;
      case Kind::CALL: {
        // RJP SUB; SUB+1: ADDAL cell 0; SUB+2: IJP SUB
        s.sub_entry = Word::from_bits(address_of(pc) + 1);
        const auto r = word::add(al(), s.cells[0]);
        note(r.overflow, kSub + 1, al().bits(), s.cells[0].bits(), r.value.bits());
        s.a = Accumulator(au(), r.value);
        s.instructions += 2;
        s.micros += 4 + 4;
        break;
      }
      case Kind::HALT:
        s.instructions += 1;
        s.micros += spec(o.kind).micros;
        s.stop_address = address_of(pc) + 1;
        return s;
    }
    s.instructions += 1;
    s.micros += spec(o.kind).micros + extra;
    pc = jump ? static_cast<std::size_t>(o.operand) : next;
  }
}

// ---------------------------------------------------------------- the emulator side

Word encode(const Operation& o) {
  const isa::Instruction* in = isa::find(spec(o.kind).mnemonic);
  REQUIRE(in != nullptr);
  switch (spec(o.kind).form) {
    case Spec::cell:
    case Spec::pair: return isa::encode(*in, kCells + static_cast<unsigned>(o.operand));
    case Spec::index: return isa::encode(*in, static_cast<unsigned>(o.operand));
    case Spec::target: return isa::encode(*in, address_of(static_cast<std::size_t>(o.operand)));
    case Spec::none: return o.kind == Kind::CALL ? isa::encode(*in, kSub)
                                                 : o.kind == Kind::HALT ? isa::encode(*in, 040)
                                                                        : isa::encode(*in, 0);
    default: return isa::encode(*in, static_cast<unsigned>(o.operand));
  }
}

class EmulatorSide {
 public:
  EmulatorSide() : m_(config()) {
    emu::test::ImageBuilder b(kSub);
    b.label("SUB").emit(Word::plus_zero()).emit("ADDAL", kCells).emit("IJP", kSub);
    m_.load(b.image());
  }

  Outcome run(const Program& p) {
    for (std::size_t i = 0; i < p.ops.size(); ++i) m_.write(address_of(i), encode(p.ops[i]));
    for (unsigned c = 0; c < kCellCount; ++c) m_.write(kCells + c, p.cells[c]);
    m_.write(kBWord, Word::plus_zero());
    m_.write(kSub, Word::plus_zero());
    m_.set_accumulator(p.a);
    m_.set_p(kOrigin);
    m_.reset_counters();
    const emu::Stop stop = m_.run({.instructions = 1'000'000});
    Outcome o;
    o.a = m_.accumulator();
    o.b = m_.registers().b;
    for (unsigned c = 0; c < kCellCount; ++c) o.cells[c] = m_.read(kCells + c);
    o.sub_entry = m_.read(kSub);
    o.instructions = m_.instructions();
    o.micros = m_.micros();
    o.stop_address = m_.registers().p;
    if (stop == emu::Stop::fault) o.fault = m_.fault()->kind;
    else REQUIRE(stop == emu::Stop::halted);
    for (const emu::OverflowEvent& e : m_.overflows()) o.overflows.push_back({e.address, e.a, e.b, e.result});
    return o;
  }

  std::string listing(const Program& p) const {
    std::string s;
    for (std::size_t i = 0; i < p.ops.size(); ++i)
      s += fmt::format("  {:06o}  {}\n", address_of(i), m_.disassemble(address_of(i)));
    for (unsigned c = 0; c < kCellCount; ++c) s += fmt::format("  cell {:2}  {:06o}\n", c, p.cells[c].bits());
    return s + fmt::format("  A {:012o}\n", p.a.bits());
  }

 private:
  static isa::MachineConfig config() {
    isa::MachineConfig c;
    c.memory_words = 4096;
    return c;
  }
  emu::Machine m_;
};

std::string differences(const Outcome& want, const Outcome& got) {
  std::ostringstream s;
  if (want.a != got.a) s << fmt::format("A {:012o} != {:012o}\n", got.a.bits(), want.a.bits());
  if (want.b != got.b) s << fmt::format("B {:06o} != {:06o}\n", got.b.bits(), want.b.bits());
  for (unsigned c = 0; c < kCellCount; ++c)
    if (want.cells[c] != got.cells[c])
      s << fmt::format("cell {} {:06o} != {:06o}\n", c, got.cells[c].bits(), want.cells[c].bits());
  if (want.sub_entry != got.sub_entry) s << "SUB entry word differs\n";
  if (want.instructions != got.instructions)
    s << fmt::format("instructions {} != {}\n", got.instructions, want.instructions);
  if (want.micros != got.micros) s << fmt::format("micros {} != {}\n", got.micros, want.micros);
  if (want.fault != got.fault) s << "fault differs\n";
  if (want.stop_address != got.stop_address)
    s << fmt::format("stop at {:06o} != {:06o}\n", got.stop_address, want.stop_address);
  if (want.overflows.size() != got.overflows.size()) {
    s << fmt::format("{} overflows != {}\n", got.overflows.size(), want.overflows.size());
  } else {
    for (std::size_t i = 0; i < want.overflows.size(); ++i) {
      const OverflowRecord& x = want.overflows[i];
      const OverflowRecord& y = got.overflows[i];
      if (x.address != y.address || x.a != y.a || x.b != y.b || x.result != y.result)
        s << fmt::format("overflow {} differs\n", i);
    }
  }
  return s.str();
}

struct Tally {
  int programs = 0;
  int faults = 0;
  int with_overflow = 0;
  int with_minus_zero = 0;
};

Tally run_programs(bool branching, int count, std::uint64_t seed) {
  Generator gen(seed);
  EmulatorSide emulator;
  Tally t;
  for (int i = 0; i < count; ++i) {
    const Program p = gen.make(branching);
    const Outcome want = reference(p);
    const Outcome got = emulator.run(p);
    const std::string diff = differences(want, got);
    if (!diff.empty()) FAIL(fmt::format("program {} (seed {}):\n{}{}", i, seed, emulator.listing(p), diff));
    ++t.programs;
    t.faults += want.fault.has_value();
    t.with_overflow += !want.overflows.empty();
    t.with_minus_zero += want.a.al().is_minus_zero() || want.a.au().is_minus_zero();
  }
  return t;
}

}  // namespace

TEST_CASE("50000 random straight-line programs agree with the reference model") {
  const Tally t = run_programs(false, 50'000, 18191975);
  CHECK(t.programs == 50'000);
  // The corners were reached: faults, overflows and -0 results all occurred.
  CHECK(t.faults > 1000);
  CHECK(t.with_overflow > 5000);
  CHECK(t.with_minus_zero > 1000);
}

TEST_CASE("50000 random branching programs (jumps, compares, loops, calls) agree with the reference") {
  const Tally t = run_programs(true, 50'000, 18191976);
  CHECK(t.programs == 50'000);
  CHECK(t.faults > 1000);
  CHECK(t.with_overflow > 5000);
}
