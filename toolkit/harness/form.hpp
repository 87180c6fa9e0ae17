#pragma once
// The three forms of an avionics routine (report section 2.2): NEWFL floating point, NEWFI scaled
// integer, and the 1819A listing run on the emulator.
#include <array>
#include <cstdint>
#include <string_view>

namespace sharp::harness {

enum class Form : std::uint8_t { floating, fixed, emulated };

inline constexpr std::array<Form, 3> kForms{Form::floating, Form::fixed, Form::emulated};

// "float", "fixed", "1819": the spellings of scenarios and the command line.
std::string_view form_name(Form form);
// sharp::Error naming the accepted spellings for anything else.
Form parse_form(std::string_view text);

}  // namespace sharp::harness
