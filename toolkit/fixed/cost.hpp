#pragma once
// The 1819A instructions NEWFI operations stand for: the model behind the operation counts.
//
// NEWFI code says what is computed, not where the operands are, so the model supposes the
// programmer of Fig. 2.2: a computed value is in AL; a named variable or constant is in memory; a
// constant of 12 bits or less is a K-form operand (ADDALK, ENTALK). A binary operation on two memory
// operands therefore costs a load first, one on two computed values a spill to a temporary; storing
// a memory value is a load and a store; storing zero is STRZ. A comparison is a conditional jump,
// preceded by CMAL when neither side is zero. Loads a programmer saves by reusing what AL still holds
// (Fig. 2.2 keeps PHICOM in AL after STRAL PHICOM) are not seen, so estimates err high by those.

#include <cstdint>
#include <string_view>

#include "fixed/trace.hpp"
#include "isa/isa.hpp"
#include "word/word.hpp"

namespace sharp::fixed::detail {

enum class Origin : std::uint8_t { constant, memory, computed };

// What an instrumented value knows besides its word.
struct Meta {
  Origin origin = Origin::constant;
  std::uint32_t pending = 0;  // provenance node of overflow records not yet stored to a variable
};

template <class P>
using meta_t = std::conditional_t<P::uses_context, Meta, Empty>;

// A mnemonic missing from the ISA table is a compile-time error (a null dereference in a constant
// expression). Not a comparison with nullptr: GCC's UBSan instrumentation makes that non-constant.
consteval const isa::Instruction& instruction(std::string_view mnemonic) { return *isa::find(mnemonic); }

namespace op {
inline constexpr const isa::Instruction& ENTAL = instruction("ENTAL");
inline constexpr const isa::Instruction& ENTALK = instruction("ENTALK");
inline constexpr const isa::Instruction& ENTAU = instruction("ENTAU");
inline constexpr const isa::Instruction& STRAL = instruction("STRAL");
inline constexpr const isa::Instruction& STRAU = instruction("STRAU");
inline constexpr const isa::Instruction& STRZ = instruction("STRZ");
inline constexpr const isa::Instruction& ADDAL = instruction("ADDAL");
inline constexpr const isa::Instruction& ADDALK = instruction("ADDALK");
inline constexpr const isa::Instruction& SUBAL = instruction("SUBAL");
inline constexpr const isa::Instruction& ADDA = instruction("ADDA");
inline constexpr const isa::Instruction& SUBA = instruction("SUBA");
inline constexpr const isa::Instruction& MULAL = instruction("MULAL");
inline constexpr const isa::Instruction& DIVA = instruction("DIVA");
inline constexpr const isa::Instruction& RSHAL = instruction("RSHAL");
inline constexpr const isa::Instruction& LSHAL = instruction("LSHAL");
inline constexpr const isa::Instruction& RSHA = instruction("RSHA");
inline constexpr const isa::Instruction& LSHA = instruction("LSHA");
inline constexpr const isa::Instruction& CPAL = instruction("CPAL");
inline constexpr const isa::Instruction& CPA = instruction("CPA");
inline constexpr const isa::Instruction& CMAL = instruction("CMAL");
inline constexpr const isa::Instruction& JPALZ = instruction("JPALZ");
inline constexpr const isa::Instruction& JPALP = instruction("JPALP");
inline constexpr const isa::Instruction& RND = instruction("RND");
inline constexpr const isa::Instruction& RJP = instruction("RJP");
inline constexpr const isa::Instruction& IJP = instruction("IJP");
}  // namespace op

inline bool k_form(Origin o, word::Word w) {
  return o == Origin::constant && word::constant_field(w.value()).has_value();
}

inline void charge(const isa::Instruction& in, unsigned k = 0) { Access::charge(in, k); }

// Brings a value that is not computed into AL.
inline void load(Origin o, word::Word w) { charge(k_form(o, w) ? op::ENTALK : op::ENTAL); }

// Puts one operand of a binary operation in AL and leaves the other addressable.
inline void gather(Origin a, word::Word aw, Origin b) {
  if (a == Origin::computed && b == Origin::computed) charge(op::STRAL);  // spill to a temporary
  else if (a != Origin::computed && b != Origin::computed) load(a, aw);
}

inline void charge_add(Origin a, word::Word aw, Origin b, word::Word bw) {
  gather(a, aw, b);
  const bool a_is_operand = b == Origin::computed && a != Origin::computed;
  charge((a_is_operand ? k_form(a, aw) : k_form(b, bw)) ? op::ADDALK : op::ADDAL);
}

inline void charge_subtract(Origin a, word::Word aw, Origin b, word::Word bw) {
  if (b == Origin::computed && a != Origin::computed) {  // -b + a
    charge(op::CPAL);
    charge(k_form(a, aw) ? op::ADDALK : op::ADDAL);
    return;
  }
  gather(a, aw, b);
  charge(k_form(b, bw) ? op::ADDALK : op::SUBAL);  // a K constant is subtracted as ADDALK'-k
}

inline void charge_multiply(Origin a, word::Word aw, Origin b) {
  gather(a, aw, b);
  charge(op::MULAL);
}

// The dividend is the accumulator; a computed divisor must be spilled.
inline void charge_divide(Origin divisor) {
  if (divisor == Origin::computed) charge(op::STRAL);
  charge(op::DIVA);
}

// 36-bit add or subtract: both operands are computed, so one is spilled as a double word.
inline void charge_wide(const isa::Instruction& in) {
  charge(op::STRAL);
  charge(op::STRAU);
  charge(in);
}

inline void charge_unary(Origin o, word::Word w, const isa::Instruction& in, unsigned k = 0) {
  if (o != Origin::computed) load(o, w);
  charge(in, k);
}

// ENTAU x; RSHA 18: the word sign-extended through A.
inline void charge_widen(Origin o) {
  if (o == Origin::computed) charge(op::STRAL);
  charge(op::ENTAU);
  charge(op::RSHA, word::kWordBits);
}

inline void charge_compare(Origin a, word::Word aw, Origin b, const isa::Instruction& jump) {
  gather(a, aw, b);
  charge(op::CMAL);
  charge(jump);
}

inline void charge_store(Origin o, word::Word w) {
  if (o == Origin::constant && w.bits() == 0) return charge(op::STRZ);
  if (o != Origin::computed) load(o, w);
  charge(op::STRAL);
}

}  // namespace sharp::fixed::detail
