#pragma once
// How an evaluated operand fills a field of a word (docs/assembler.md, "Operands"). Each function
// throws SourceError at the expression's column when the value does not fit.

#include <cstdint>
#include <string_view>

#include "asm/syntax.hpp"
#include "isa/machine.hpp"

namespace sharp::assembler {

// An 18-bit word (DATA, CON, EQU): an address, an octal pattern, or a signed value (-0 allowed).
std::uint32_t word_field(const Value& v, const Expression& e, const SourcePos& where);

// The 12-bit constant of a K form, sign-extended by the machine: -2047..2047, -0, or an octal
// pattern up to 07777.
std::uint32_t constant_field(const Value& v, const Expression& e, const SourcePos& where);

// A 6-bit count (shift count, channel, key, register value) of a format III instruction.
std::uint32_t count_field(const Value& v, const Expression& e, const SourcePos& where);

// The 12-bit y of a memory operand: an address (or a number of at least one bank) must lie in the
// window of `bank`; a plain number below the bank size is an offset in the window. `bank_reason`,
// when given, says in the message why the word addresses that bank (an SRBANK declaration).
std::uint32_t memory_field(const Value& v, std::uint32_t bank, const isa::MachineConfig& machine,
                           const Expression& e, const SourcePos& where, std::string_view bank_reason = {});

// The raw 12-bit field of a numeric F'Y word: an address in `bank`'s window, a number 0..07777, or a
// negative number as a 12-bit ones' complement.
std::uint32_t raw_field(const Value& v, std::uint32_t bank, const isa::MachineConfig& machine,
                        const Expression& e, const SourcePos& where);

// The 6-bit function code of a numeric F'Y word.
std::uint32_t function_field(const Value& v, const Expression& e, const SourcePos& where);

}  // namespace sharp::assembler
