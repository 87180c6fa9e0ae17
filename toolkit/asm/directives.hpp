#pragma once
// The assembler's directives (docs/assembler.md, "Directives"), written like instructions:
// OPERATION'OPERAND. None of these names is a mnemonic of the instruction table (a test checks it).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace sharp::assembler {

enum class Directive : std::uint8_t { ORG, BANK, SRBANK, EQU, DATA, CON, RES, INCLUDE, ROUTINE };

struct DirectiveInfo {
  Directive directive;
  std::string_view name;
  std::string_view form;  // how it is written, for messages and the documentation
};

inline constexpr std::array<DirectiveInfo, 9> kDirectives{{
    {Directive::ORG, "ORG", "ORG'OFFSET"},
    {Directive::BANK, "BANK", "BANK'N"},
    {Directive::SRBANK, "SRBANK", "SRBANK'N (or SRBANK'P: SR off)"},
    {Directive::EQU, "EQU", "NAME EQU'VALUE"},
    {Directive::DATA, "DATA", "[NAME] DATA'V1,V2,..."},
    {Directive::CON, "CON", "[NAME] CON'V1,V2,..."},
    {Directive::RES, "RES", "[NAME] RES'COUNT"},
    {Directive::INCLUDE, "INCLUDE", "INCLUDE'PATH"},
    {Directive::ROUTINE, "ROUTINE", "ROUTINE"},
}};

// The operand of SRBANK'P: SR off, data instructions address the bank of P.
inline constexpr std::string_view kSrOff = "P";

constexpr const DirectiveInfo* find_directive(std::string_view name) {
  for (const DirectiveInfo& d : kDirectives)
    if (d.name == name) return &d;
  return nullptr;
}

}  // namespace sharp::assembler
