// Each instruction group of the table on the emulator, against values worked out by hand from the
// 1219 semantics (docs/emulator.md) rather than by calling toolkit/word again.
#include <catch2/catch.hpp>

#include "emu/machine.hpp"
#include "tests/emu/programs.hpp"

using namespace sharp;
using namespace sharp::emu;
using namespace sharp::emu::test;
using word::Word;

namespace {

constexpr std::uint32_t kCode = 01000;
constexpr std::uint32_t kData = 02000;

Word bits(std::uint32_t b) { return Word::from_bits(b); }

std::uint64_t a_bits(const Machine& m) { return m.accumulator().bits(); }

}  // namespace

TEST_CASE("loads, stores and 18-bit adds follow the subtractive adder, -0 included") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTAL", kData).emit("ADDAL", kData + 1).emit("STRAL", kData + 2);  // -0 + -0
  b.emit("ENTAL", kData + 3).emit("ADDAL", kData).emit("STRAL", kData + 4);  // +0 + -0
  b.emit("ENTAL", kData).emit("SUBAL", kData + 3).emit("STRAL", kData + 5);  // -0 - +0
  b.emit("ENTAU", kData + 6).emit("STRAU", kData + 7).emit("STRZ", kData + 6);
  b.emit("ENTALK", k(-5)).emit("ADDALK", k(2047)).emit(halt());
  b.at(kData).emit(Word::minus_zero()).emit(Word::minus_zero()).emit(w(99)).emit(Word::plus_zero());
  b.at(kData + 6).emit(w(-42));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData + 2) == Word::minus_zero());
  CHECK(m.read(kData + 4) == Word::plus_zero());
  CHECK(m.read(kData + 5) == Word::minus_zero());
  CHECK(m.read(kData + 7) == w(-42));
  CHECK(m.read(kData + 6) == Word::plus_zero());
  CHECK(m.registers().al == w(2042));
  CHECK(m.registers().au == w(-42));
  CHECK(m.overflow_count() == 0);
}

TEST_CASE("an arithmetic overflow is recorded with its operands and does not stop the machine") {
  Machine m;
  ImageBuilder b(kCode);
  b.label("BUMP").emit("ENTAL", kData).emit("ADDALK", k(1)).emit("STRAL", kData + 1);
  b.emit("ENTALK", k(-2047)).emit("SUBAL", kData).emit("STRAL", kData + 2).emit(halt());
  b.routine("BUMP", kCode, kCode + 6);
  b.at(kData).emit(w(word::kWordMax));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData + 1) == bits(0400000));  // 377777 + 1 wraps to -131071
  CHECK(m.read(kData + 2) == bits(0374001));  // -2047 - 131071 wraps to +129025
  REQUIRE(m.overflow_count() == 2);
  const auto& first = m.overflows()[0];
  CHECK(first.address == kCode + 1);
  CHECK(m.routines()[first.routine].name == "BUMP");
  CHECK(first.instruction->mnemonic == "ADDALK");
  CHECK(first.a == 0377777);
  CHECK(first.b == 1);
  CHECK(first.result == 0400000);
  CHECK(m.describe(first) ==
        "overflow at 001001 in BUMP: ADDALK 377777 (131071) + 000001 (1) -> 400000 (-131071)");
  CHECK(m.overflows()[1].instruction->mnemonic == "SUBAL");
}

TEST_CASE("MULAL gives the integer product in AU:AL and DIVA the quotient in AL, remainder in AU") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTAL", kData).emit("MULAL", kData + 1).emit("STRAU", kData + 2).emit("STRAL", kData + 3);
  b.emit("DIVAL", kData + 4).emit(halt());
  b.at(kData).emit(w(-1234)).emit(w(5678)).at(kData + 4).emit(w(1000));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  // -1234 * 5678 = -7006652: the 36-bit complement of the magnitude.
  CHECK(m.read(kData + 2) == bits(0777745));
  CHECK(m.read(kData + 3) == bits(0213103));
  CHECK(m.registers().al == w(-7006));  // truncated toward zero
  CHECK(m.registers().au == w(-652));   // the dividend's sign
}

TEST_CASE("ADDA and SUBA add the even/odd pair as one 36-bit operand, low half at the even address") {
  const auto program = [] {
    ImageBuilder b(kCode);
    b.emit("ENTAU", kData + 2).emit("ENTAL", kData + 3).emit("ADDA", kData + 1);  // odd y: same pair
    b.emit("STRAU", kData + 4).emit("STRAL", kData + 5).emit("SUBA", kData).emit("SUBA", kData);
    b.emit(halt());
    b.at(kData).emit(bits(0777770)).emit(bits(1));  // (1:777770) = 524280
    b.emit(bits(0)).emit(bits(10));                  // A = 10
    return b;
  }();
  Machine m;
  REQUIRE(run_from(m, program, kCode) == Stop::halted);
  CHECK(m.read(kData + 4) == bits(2));  // 10 + 524280 = 524290 = (2:2)
  CHECK(m.read(kData + 5) == bits(2));
  CHECK(a_bits(m) == ((std::uint64_t{0777776} << 18) | 021));  // 10 - 524280 = -524270

  isa::MachineConfig quirk;
  quirk.adda_plus_one = true;  // the InfoAge 1219's ADDA
  Machine q(quirk);
  REQUIRE(run_from(q, program, kCode) == Stop::halted);
  CHECK(q.read(kData + 5) == bits(3));
}

TEST_CASE("right shifts fill with the sign, left shifts rotate, and shifts take 4 + 2*(k/4) us") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTALK", k(-1)).emit("RSHAL", 1).emit("STRAL", kData);  // -1 >> 1 = -0
  b.emit("ENTAL", kData + 1).emit("LSHAL", 1).emit("STRAL", kData + 2);
  b.emit("ENTAL", kData + 5).emit("ENTAU", kData + 3).emit("LSHA", 3).emit("STRAU", kData + 4);
  b.emit("RSHA", 9).emit("RSHAU", 2).emit("LSHAU", 18).emit(halt());
  b.at(kData + 1).emit(bits(0400001)).emit(bits(0)).emit(bits(1)).emit(bits(0)).emit(bits(0400000));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData) == Word::minus_zero());
  CHECK(m.read(kData + 2) == bits(000003));  // the sign bit comes round into bit 0
  CHECK(m.read(kData + 4) == bits(000014));  // (1:400000) rotated 3 places is (14:0)
  CHECK(m.registers().al == bits(014000));   // then 9 places right
  CHECK(m.registers().au == bits(0));
  // ENTALK 2, RSHAL 4, STRAL 4, ENTAL 4, LSHAL 4, STRAL 4, ENTAL 4, ENTAU 4, LSHA 4, STRAU 4,
  // RSHA k=9 8, RSHAU 4, LSHAU k=18 12, STOP 2
  CHECK(m.micros() == 64.0);
}

TEST_CASE("logical operations work on the raw patterns") {
  const auto run = [](std::string_view mnemonic) {
    Machine m;
    ImageBuilder b(kCode);
    b.emit("ENTAU", kData).emit("ENTAL", kData + 1).emit(mnemonic, kData + 2).emit(halt());
    b.at(kData).emit(bits(0770077)).emit(bits(0707070)).emit(bits(0123456));
    REQUIRE(run_from(m, b, kCode) == Stop::halted);
    return m.registers().al.bits();
  };
  CHECK(run("SLSU") == 0127056);  // (AL & ~AU) | (Y & AU)
  CHECK(run("SLSET") == 0727476);
  CHECK(run("SLCL") == 0103050);
  CHECK(run("SLCP") == 0624426);
}

TEST_CASE("complement leaves +0 alone and turns -0 into +0") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTALK", k(0)).emit("CPAL").emit("STRAL", kData);
  b.emit("ENTAL", kData + 1).emit("CPAL").emit("STRAL", kData + 2);
  b.emit("ENTALK", k(5)).emit("CPAL").emit("STRAL", kData + 3);
  b.emit("ENTAU", kData + 1).emit("CPAU").emit("STRAU", kData + 4);
  b.emit("ENTAU", kData + 5).emit("ENTALK", k(3)).emit("CPA").emit(halt());
  b.at(kData + 1).emit(Word::minus_zero()).at(kData + 5).emit(w(2));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData) == Word::plus_zero());
  CHECK(m.read(kData + 2) == Word::plus_zero());
  CHECK(m.read(kData + 3) == w(-5));
  CHECK(m.read(kData + 4) == Word::plus_zero());
  CHECK(m.accumulator().value() == -((2ll << 18) + 3));
}

namespace {

// Runs `setup`, then `jump` to a target; B tells whether it went there (2) or fell through (1).
bool taken(std::initializer_list<Word> setup, std::string_view jump,
           std::initializer_list<Word> data = {}) {
  Machine m;
  ImageBuilder b(kCode);
  for (const Word s : setup) b.emit(s);
  const std::uint32_t target = b.here() + 3;
  b.emit(jump, target).emit("ENTBK", k(1)).emit(halt());
  b.emit("ENTBK", k(2)).emit(halt());
  b.at(kData);
  for (const Word d : data) b.emit(d);
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  REQUIRE(m.registers().b.value() != 0);
  return m.registers().b.value() == 2;
}

}  // namespace

TEST_CASE("conditional jumps test AU and AL: P includes +0, Z takes either zero") {
  const Word plus0 = op("ENTALK", k(0));
  const Word minus0 = op("ENTAL", kData);
  const std::initializer_list<Word> minus_zero_data = {Word::minus_zero()};
  CHECK(taken({plus0}, "JPALP"));
  CHECK_FALSE(taken({plus0}, "JPALNG"));
  CHECK(taken({plus0}, "JPALZ"));
  CHECK_FALSE(taken({plus0}, "JPALNZ"));
  CHECK_FALSE(taken({minus0}, "JPALP", minus_zero_data));
  CHECK(taken({minus0}, "JPALNG", minus_zero_data));
  CHECK(taken({minus0}, "JPALZ", minus_zero_data));
  CHECK(taken({op("ENTALK", k(5))}, "JPALNZ"));
  CHECK_FALSE(taken({op("ENTALK", k(-5))}, "JPALP"));
  const Word au_negative = op("ENTAU", kData);
  CHECK(taken({au_negative}, "JPAUNG", {w(-9)}));
  CHECK_FALSE(taken({au_negative}, "JPAUP", {w(-9)}));
  CHECK(taken({au_negative}, "JPAUNZ", {w(-9)}));
  CHECK(taken({}, "JPAUZ"));
  CHECK(taken({}, "JP"));
}

TEST_CASE("a compare steers the next jump only, by value (+0 equals -0)") {
  const Word seven = op("ENTALK", k(7));
  const Word compare = op("CMAL", kData);
  CHECK(taken({seven, compare}, "JPALZ", {w(7)}));  // equal, although AL is not zero
  CHECK_FALSE(taken({seven, compare}, "JPALNZ", {w(7)}));
  CHECK(taken({seven, compare}, "JPAUZ", {w(7)}));
  CHECK(taken({seven, compare}, "JPALP", {w(7)}));  // greater or equal
  CHECK_FALSE(taken({seven, compare}, "JPALP", {w(9)}));
  CHECK(taken({seven, compare}, "JPALNG", {w(9)}));
  CHECK(taken({seven, compare}, "JPALNZ", {w(9)}));
  CHECK(taken({seven, compare}, "JPALP", {w(-9)}));
  CHECK(taken({op("ENTALK", k(0)), compare}, "JPALZ", {Word::minus_zero()}));
  // One instruction between: the jump tests AL (7) again.
  CHECK_FALSE(taken({seven, compare, op("ENTBK", k(0))}, "JPALZ", {w(7)}));
  // CMSK compares under the mask in AU: the low six bits 05 match.
  CHECK(taken({op("ENTAU", kData + 1), op("ENTAL", kData + 2), op("CMSK", kData)}, "JPALZ",
              {bits(0777705), bits(077), bits(0123405)}));
}

TEST_CASE("B is the memory word ICR selects: word 10 for ICR 0, words 1-7 otherwise") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTBK", k(5)).emit("ENTICR", 3).emit("ENTBK", k(-2)).emit("STRB", kData);
  b.emit("ENTICR", 0).emit("ENTALB", kData + 010).emit("ENTBKB", k(3)).emit("STRALB", kData + 010);
  b.emit("ENTBB", kData + 2).emit(halt());
  b.at(kData + 015).emit(w(4321)).at(kData + 012).emit(w(-77));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(3) == w(-2));
  CHECK(m.read(kData) == w(-2));
  CHECK(m.read(kData + 020) == w(4321));  // STRALB with B = 8
  CHECK(m.read(010) == w(-77));           // ENTBB: B <- Y(B) = word kData+2+8
  CHECK(m.registers().b == w(-77));
  CHECK(m.registers().icr == 0);
}

TEST_CASE("BJP counts B down, BSK counts B up to Y, ISK counts Y down to zero") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTBK", k(3)).emit("ADDALK", k(1)).emit("BJP", kCode + 1);  // AL = 4
  b.emit("ENTBK", k(2)).emit("BSK", kData).emit("JP", kCode + 4);      // B = 4
  b.emit("ISK", kData + 1).emit("JP", kCode + 6).emit(halt());          // Y = 0
  b.at(kData).emit(w(4)).emit(w(2));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.registers().al == w(4));
  CHECK(m.registers().b == w(4));
  CHECK(m.read(kData + 1) == Word::plus_zero());
  // 1 + 4*2 - ... : ENTBK, 4 x (ADDALK, BJP), ENTBK, 3 x BSK + 2 x JP, 3 x ISK + 2 x JP, STOP
  CHECK(m.instructions() == 1 + 8 + 1 + 5 + 5 + 1);
}

TEST_CASE("SR selects the data bank, jumps stay in the bank of P, and STRSR clears the enable bit") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTSR", 013).emit("ENTAL", 0100).emit("STRAL", 0101).emit("JP", kCode + 4);
  b.emit("STRSR", kData).emit("ENTAU", 0100).emit(halt());
  b.at(0100).emit(w(11)).at(030100).emit(w(77));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.registers().al == w(77));
  CHECK(m.read(030101) == w(77));
  CHECK(m.read(kData) == bits(013));  // STRSR addresses the bank of P
  CHECK(m.registers().sr == 03);
  CHECK(m.registers().au == w(11));
}

TEST_CASE("RJP stores the return address in the entry word and IJP returns through it") {
  Machine m;
  m.set_profiling(true);
  ImageBuilder b(kCode);
  b.emit("ENTALK", k(5)).emit("RJP", kCode + 020).emit("STRAL", kData);
  b.emit("IRJP", kData + 1).emit(halt());
  b.at(kCode + 020).label("ADDONE").emit(Word::plus_zero()).emit("ADDALK", k(1)).emit("IJP", kCode + 020);
  b.at(kData + 1).emit(bits(kCode + 020));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData) == w(6));
  CHECK(m.registers().al == w(7));
  CHECK(m.read(kCode + 020) == bits(kCode + 4));  // the IRJP's return address
  REQUIRE(m.routines().size() == 2);               // ADDONE, found as an RJP target
  CHECK(m.routines()[1].name == "ADDONE");
  CHECK(m.routines()[1].discovered);
  CHECK(m.routines()[1].calls == 2);
  CHECK(m.routines()[1].instructions == 4);
  CHECK(m.routine_name(kCode + 021) == "ADDONE");
}

TEST_CASE("STRADR, STRICR and STRSR replace only their field of Y") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTAL", kData + 2).emit("STRADR", kData).emit("ENTICR", 5).emit("STRICR", kData + 1);
  b.emit(halt());
  b.at(kData).emit(bits(0777777)).emit(bits(0777777)).emit(bits(0012345));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.read(kData) == bits(0772345));
  CHECK(m.read(kData + 1) == bits(0777705));
}

TEST_CASE("RND rounds A into AL") {
  const auto rounded = [](std::uint32_t au, std::uint32_t al) {
    Machine m;
    ImageBuilder b(kCode);
    b.emit("ENTAU", kData).emit("ENTAL", kData + 1).emit("RND").emit(halt());
    b.at(kData).emit(bits(au)).emit(bits(al));
    REQUIRE(run_from(m, b, kCode) == Stop::halted);
    return m.registers().al;
  };
  CHECK(rounded(5, 0400000) == w(6));
  CHECK(rounded(5, 0377777) == w(5));
  CHECK(rounded(0777772, 0) == w(-6));        // -5.99...: AL17 = 0 in the complement
  CHECK(rounded(0777772, 0400000) == w(-5));
}

TEST_CASE("SF normalises A at most k places and leaves the count in B") {
  const auto scaled = [](std::uint32_t al, unsigned kmax) {
    Machine m;
    ImageBuilder b(kCode);
    b.emit("ENTAL", kData).emit("SF", kmax).emit(halt());
    b.at(kData).emit(bits(al));
    REQUIRE(run_from(m, b, kCode) == Stop::halted);
    return std::pair{m.accumulator().bits(), m.registers().b.value()};
  };
  CHECK(scaled(1, 077) == std::pair{std::uint64_t{1} << 34, 34});
  CHECK(scaled(1, 10) == std::pair{std::uint64_t{1} << 10, 10});
  CHECK(scaled(0, 077) == std::pair{std::uint64_t{0}, 0});
}

TEST_CASE("skips test the indicators, parity, console keys and the resume flag") {
  const auto skipped = [](std::initializer_list<Word> setup, Word skip, const auto& prepare) {
    Machine m;
    ImageBuilder b(kCode);
    for (const Word s : setup) b.emit(s);
    b.emit(skip).emit("ENTBK", k(1)).emit("ENTBKB", k(2)).emit(halt());
    b.at(kData).emit(w(1)).emit(w(0)).emit(w(5)).emit(w(0));
    m.load(b.image());
    prepare(m);
    m.set_p(kCode);
    REQUIRE(m.run({.instructions = 100}) == Stop::halted);
    return m.registers().b.value() == 2;  // ENTBK 1 skipped: B = 0 + 2
  };
  const auto none = [](Machine&) {};
  const Word overflow = op("ENTALK", k(2047));
  const Word grow = op("ADDAL", kData + 4);
  CHECK_FALSE(skipped({}, op("SKPOV"), none));
  CHECK(skipped({}, op("SKPNOV"), none));
  const auto big = [](Machine& m) { m.write(kData + 4, w(word::kWordMax)); };
  CHECK(skipped({overflow, grow}, op("SKPOV"), big));
  CHECK_FALSE(skipped({overflow, grow, op("SKPOV")}, op("SKPOV"), big));  // the test clears it
  CHECK(skipped({op("ENTALK", k(7)), op("ENTAU", kData)}, op("SKPODD"), none));  // 7 & 1: odd
  CHECK_FALSE(skipped({op("ENTALK", k(7)), op("ENTAU", kData)}, op("SKPEVN"), none));
  CHECK(skipped({op("ENTALK", k(7)), op("ENTAU", kData + 2)}, op("SKPEVN"), none));  // 7 & 5
  CHECK_FALSE(skipped({op("ENTALK", k(7)), op("ENTAU", kData + 2)}, op("SKPODD"), none));
  CHECK(skipped({}, op("SKP", 5), [](Machine& m) { m.set_key(5, true); }));
  CHECK_FALSE(skipped({}, op("SKP", 5), none));
  CHECK(skipped({}, op("SKPNR"), none));
  CHECK_FALSE(skipped({op("SRSM")}, op("SKPNR"), none));
  // SUBA 0 - (0:1) needs an end-around borrow; (0:5) - (0:1) does not.
  CHECK_FALSE(skipped({op("SUBA", kData)}, op("SKPNBO"), none));
  CHECK(skipped({op("ENTAL", kData + 2), op("SUBA", kData)}, op("SKPNBO"), none));
}

TEST_CASE("STOP k stops only when stop switch k is set, STOP 40 always") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("STOP", 3).emit("ENTALK", k(1)).emit(halt());
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.registers().al == w(1));
  m.load(b.image());
  m.set_stop_switch(3, true);
  m.set_p(kCode);
  REQUIRE(m.run({.instructions = 100}) == Stop::halted);
  CHECK(m.registers().p == kCode + 1);  // stopped after the STOP, AL untouched
  CHECK(m.registers().al == w(0));
}

TEST_CASE("every instruction costs its table time, scaled by the memory cycle") {
  ImageBuilder b(kCode);
  const Word program[] = {op("ENTAL", kData), op("MULAL", kData), op("DIVAL", kData + 1),
                          op("ADDA", kData), op("RSHA", 13), op("ENTBK", k(1)),
                          op("CPAL"), op("STRAL", kData + 2), op("IN", 2), bits(kData + 4),
                          bits(kData + 4), halt()};
  for (const Word x : program) b.emit(x);
  b.at(kData).emit(w(300)).emit(w(7));
  isa::MachineConfig fast;
  fast.cycle_micros = 1.0;
  for (const isa::MachineConfig& config : {isa::MachineConfig{}, fast}) {
    Machine m(config);
    REQUIRE(run_from(m, b, kCode) == Stop::halted);
    double expected = 0;
    for (const Word x : program)
      if (const isa::Instruction* in = isa::decode(x); in && x != bits(kData + 4))
        expected += config.micros(*in, isa::k_field(x));
    CHECK(m.micros() == Approx(expected));
    CHECK(m.instructions() == 10);
  }
}

TEST_CASE("a word stored over an instruction is executed as stored") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("ENTAL", kData).emit("STRAL", kCode + 3).emit("ENTALK", k(1)).emit(halt()).emit(halt());
  b.at(kData).emit(op("ENTALK", k(9)));
  REQUIRE(run_from(m, b, kCode) == Stop::halted);
  CHECK(m.registers().al == w(9));
  CHECK(m.registers().p == kCode + 5);
}

TEST_CASE("channels are host-visible buffers: OUT and EXF send, IN fills as words arrive") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("OUT", 5).emit(bits(kData + 3)).emit(bits(kData));       // words kData..kData+2
  b.emit("IN", 6).emit(bits(kData + 014)).emit(bits(kData + 010)); // four words
  b.emit("SKPIIN", 6).emit(halt());
  b.emit("ENTALK", k(7)).emit("OUTOV", 5).emit("EXFOV", 5);
  b.emit("EXF", 5).emit(bits(kData + 1)).emit(bits(kData)).emit(halt());
  b.at(kData).emit(w(1)).emit(w(2)).emit(w(3));
  m.load(b.image());
  const Word early[] = {w(10), w(11)};
  m.push_input(6, early);
  m.set_p(kCode);
  REQUIRE(m.run({.instructions = 100}) == Stop::halted);
  CHECK(m.registers().p == kCode + 8);  // SKPIIN did not skip: the input is still active
  CHECK(m.channel(5).output == std::vector<Word>{w(1), w(2), w(3)});
  CHECK(m.read(kData + 010) == w(10));
  CHECK(m.read(kData + 011) == w(11));
  CHECK(m.channel(6).input_active);
  const Word late[] = {w(12), w(13), w(14)};
  m.push_input(6, late);
  CHECK(m.read(kData + 013) == w(13));
  CHECK_FALSE(m.channel(6).input_active);
  CHECK(m.channel(6).input.size() == 1);  // the word that did not fit waits for the next IN
  m.set_p(kCode + 8);
  REQUIRE(m.run({.instructions = 100}) == Stop::halted);
  CHECK(m.registers().p == kCode + 017);
  CHECK(m.channel(5).output.back() == w(7));
  CHECK(m.channel(5).functions == std::vector<Word>{w(7), w(1)});
}

TEST_CASE("an interrupt executes the return jump in its vector, and IJPEI returns and re-enables") {
  Machine m;
  m.set_profiling(true);
  ImageBuilder b(kCode);
  b.emit("SIL").emit("ADDALK", k(1)).emit("RIL").emit("ADDALK", k(1)).emit("JP", kCode + 3);
  b.at(0100).emit("RJP", 0200);
  b.at(0200).label("HANDLER").emit(Word::plus_zero()).emit("ENTBK", k(7)).emit("IJPEI", 0200);
  m.load(b.image());
  m.set_p(kCode);
  REQUIRE(m.step(1) == Stop::limit);  // SIL
  m.raise_interrupt(0100);
  REQUIRE(m.step(1) == Stop::limit);  // locked out: ADDALK
  CHECK(m.registers().p == kCode + 2);
  REQUIRE(m.step(1) == Stop::limit);  // RIL: the interrupt is taken after it
  CHECK(m.registers().p == 0201);
  CHECK(m.read(0200) == bits(kCode + 3));  // the interrupted instruction
  CHECK(m.interrupt_lockout());
  REQUIRE(m.step(2) == Stop::limit);  // ENTBK, IJPEI
  CHECK(m.registers().p == kCode + 3);
  CHECK_FALSE(m.interrupt_lockout());
  CHECK(m.registers().b == w(7));
  CHECK(m.routines().back().name == "HANDLER");
  CHECK(m.routines().back().calls == 1);
}

TEST_CASE("WTFI waits until an interrupt wakes it, from the host or the real-time clock's goal") {
  Machine m;
  ImageBuilder b(kCode);
  b.emit("WTFI").emit(halt());
  b.at(emu::kRtcMonitorVector).emit("RJP", 0300);
  b.at(emu::kRtcGoal).emit(w(3));
  b.at(0300).emit(Word::plus_zero()).emit("ENTBK", k(1)).emit("IJPEI", 0300);
  b.at(0100).emit("RJP", 0310);
  b.at(0310).emit(Word::plus_zero()).emit("IJPEI", 0310);
  b.at(kCode + 010).emit("RTC").emit("JP", kCode);
  m.load(b.image());
  m.set_p(kCode);
  CHECK(m.run() == Stop::waiting);  // no clock, so no interrupt can come
  CHECK(m.waiting());
  m.raise_interrupt(0100);
  CHECK(m.run() == Stop::halted);  // the host's interrupt returns after the WTFI
  CHECK(m.registers().b == w(0));

  m.load(b.image());
  m.set_p(kCode + 010);
  CHECK(m.run() == Stop::halted);
  CHECK(m.registers().b == w(1));
  CHECK(m.read(emu::kRtcCounter) == w(3));
  const double three_ticks = 3 * 1e6 / emu::kRtcHertz;
  CHECK(m.micros() > three_ticks);
  CHECK(m.micros() < three_ticks + 20);
}
