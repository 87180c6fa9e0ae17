#pragma once
// What a scenario says about the avionics and their interface, apart from running them: which form
// each routine runs in, the NEWFI instrumentation, and UTIL2's delays and flap command. Kept out of
// harness/avionics.hpp and harness/util2.hpp so that the scenario reader builds without the NEWFI
// types (fixed/scaled.hpp needs std::source_location, which clang 14 with libstdc++ 12 lacks): the
// scenario fuzzer (tests/fuzz) compiles the reader alone.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include <vector>

#include "harness/form.hpp"
#include "support/error.hpp"

namespace sharp::harness {

struct CellValue {
  std::string cell;  // an STL cell name, or ARRAY(i)
  double value = 0;  // physical units
  SourcePos pos;     // where the scenario says it
};

// Which forms each routine runs in: a default and per-routine choices; and the STL cells this
// configuration alone sets, after the scenario's [stl] (a concept variant: MLS against ILS, two gain
// sets, flown on identical conditions).
struct Configuration {
  std::string name;
  Form default_form = Form::fixed;
  std::map<std::string, Form, std::less<>> forms;
  std::vector<CellValue> cells;

  Form form_of(std::string_view routine) const;
  static Configuration uniform(Form form);  // named after the form: "float", "fixed", "1819"
};

// NEWFI instrumentation: `record` runs the fixed forms under fixed::recording (overflow records,
// ranges, 1819A operation counts); `off` under fixed::untraced (the speed of plain integer code).
enum class Tracing : std::uint8_t { off, record };

// Who commands the flaps: the scenario's trim setting, held (the report's runs), or the avionics'
// flap routine through IDLFCS.
enum class FlapCommand : std::uint8_t { held, avionics };

// UTIL2's transfer between the 8400 and the 1819A (harness/util2.hpp).
struct InterfaceConfig {
  int delay_in_frames = 0;   // 8400 -> 1819A
  int delay_out_frames = 0;  // 1819A -> 8400
  FlapCommand flaps = FlapCommand::held;
};

}  // namespace sharp::harness
