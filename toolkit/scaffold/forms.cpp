#include "scaffold/forms.hpp"

#include <fmt/format.h>

namespace sharp::scaffold::forms {
namespace {

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

const PlannedCell& cell(const Plan& p, std::size_t index) { return p.cells[index]; }

std::string scale_text(const PlannedCell& c) {
  return c.den == "1" ? fmt::format("{} per {}", c.num, c.unit) : fmt::format("{}/{} per {}", c.num, c.den, c.unit);
}

// The placeholder law in words, for comments and the docs page.
std::string law_lines(const Plan& p, std::string_view prefix) {
  std::string out;
  for (const auto& [output, source] : p.copies) {
    if (source) out += fmt::format("{}{} = {}\n", prefix, cell(p, output).name, cell(p, *source).name);
    else out += fmt::format("{}{} = +0\n", prefix, cell(p, output).name);
  }
  for (const PlannedCell& c : p.cells)
    if (c.role == Role::state) out += fmt::format("{}{} keeps its value\n", prefix, c.name);
  if (out.empty()) out = fmt::format("{}(no output: the routine changes nothing)\n", prefix);
  return out;
}

std::string interval_args(const PlannedCell& c) {
  if (!c.interval) return {};
  return fmt::format(", {:.9g}, {:.9g}", c.interval->first, c.interval->second);
}

// The RoutineSpec member of a role's cells.
std::string_view spec_member(Role role) {
  switch (role) {
    case Role::input: return "inputs";
    case Role::output: return "outputs";
    case Role::state: return "state";
  }
  return "inputs";
}

// `  r.inputs = {cells(...), ...};`, wrapped under the first cell before 110 columns.
std::string cell_list(const Plan& p, Role role) {
  const std::string head = fmt::format("  r.{} = {{", spec_member(role));
  std::string out, line = head;
  for (const PlannedCell& c : p.cells) {
    if (c.role != role) continue;
    const std::string item = fmt::format("cells(cell::{}{})", c.name, interval_args(c));
    if (line.size() > head.size() && line.size() + item.size() + 3 > 110) {
      out += line + "\n";
      line = std::string(head.size(), ' ');
    } else if (line.size() > head.size()) {
      line += " ";
    }
    line += item + ",";
  }
  if (line.size() == head.size()) return {};
  line.back() = '}';
  return out + line + ";\n";
}

constexpr std::string_view kPlaceholder =
    "PLACEHOLDER of `sharp new-routine` until the law is written: each output the input of its\n"
    "// scale and unit, else +0; state cells keep their value.";

}  // namespace

std::string float_header(const Plan& p) {
  return fmt::format(R"(#pragma once
// {name} in float form (NEWFL): {description} (docs/routines/{stem}.md).

#include "harness/routine.hpp"

namespace sharp::avionics_float {{

void {stem}(harness::FloatBlock c);

}}  // namespace sharp::avionics_float
)",
                     fmt::arg("name", p.name), fmt::arg("description", p.description), fmt::arg("stem", p.stem));
}

std::string float_source(const Plan& p) {
  std::string body;
  for (const auto& [output, source] : p.copies) {
    if (source) body += fmt::format("  at(c, stl::{}) = at(c, stl::{});\n", cell(p, output).name, cell(p, *source).name);
    else body += fmt::format("  at(c, stl::{}) = 0;\n", cell(p, output).name);
  }
  return fmt::format(R"(#include "avionics-float/{stem}.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {{

// {placeholder}
void {stem}([[maybe_unused]] FloatBlock c) {{
{body}}}

}}  // namespace sharp::avionics_float
)",
                     fmt::arg("stem", p.stem), fmt::arg("placeholder", kPlaceholder), fmt::arg("body", body));
}

std::string fixed_header(const Plan& p) {
  std::string binds, body;
  bool zero = false;
  std::vector<std::size_t> bound;
  const auto bind = [&](std::size_t index, bool constant) {
    for (std::size_t b : bound)
      if (b == index) return;
    bound.push_back(index);
    binds += fmt::format("  {}auto {} = fixed::bind<P>(cell::{}, stl);\n", constant ? "const " : "",
                         cell(p, index).name, cell(p, index).name);
  };
  for (const auto& [output, source] : p.copies) {
    if (source) bind(*source, true);
    bind(output, false);
    if (source) body += fmt::format("  {} = {}.read();\n", cell(p, output).name, cell(p, *source).name);
    else body += fmt::format("  {} = 0_c;\n", cell(p, output).name), zero = true;
  }
  const std::string law = law_lines(p, "//   ");
  return fmt::format(R"(#pragma once
// {name} in NEWFI form: {description} (docs/routines/{stem}.md).
// {placeholder}
{law}
#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {{

inline constexpr fixed::Routine {constant}{{"{name}"}};

template <fixed::policy P>
void {stem}([[maybe_unused]] fixed::CellBlock stl) {{
{literals}  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{{{constant}}};
{binds}
{body}}}

SHARP_NEWFI_EXTERN({stem});

}}  // namespace sharp::avionics_fixed
)",
                     fmt::arg("name", p.name), fmt::arg("description", p.description), fmt::arg("stem", p.stem),
                     fmt::arg("placeholder", kPlaceholder), fmt::arg("law", law), fmt::arg("constant", p.constant),
                     fmt::arg("literals", zero ? "  using namespace fixed::literals;\n" : ""),
                     fmt::arg("binds", binds), fmt::arg("body", body));
}

std::string fixed_source(const Plan& p) {
  return fmt::format(R"(#include "avionics-fixed/{stem}.hpp"

namespace sharp::avionics_fixed {{

SHARP_NEWFI_INSTANTIATE({stem});

}}  // namespace sharp::avionics_fixed
)",
                     fmt::arg("stem", p.stem));
}

std::string listing(const Plan& p) {
  std::string code;
  for (const auto& [output, source] : p.copies) {
    if (source) code += fmt::format("         ENTAL'{}\n         STRAL'{}\n", cell(p, *source).label, cell(p, output).label);
    else code += fmt::format("         STRZ'{}\n", cell(p, output).label);
  }
  std::string law;
  for (const auto& [output, source] : p.copies)
    law += fmt::format("3   {} = {}\n", cell(p, output).label, source ? cell(p, *source).label : std::string("+0"));
  return fmt::format(R"(3*****
3
3 {name}: {upper_description}
3 PLACEHOLDER OF SHARP NEW-ROUTINE UNTIL THE LAW IS WRITTEN (DOCS/ROUTINES/{upper_stem}.MD):
{law}3 THE ROUTINE HAS THE {slot} WORDS FROM {origin:05o} UP TO THE NEXT SLOT'S ORG.
3
         BANK'{bank}
         ORG'{origin:05o}
         ROUTINE
{name:<9}0'0
{code}         IJP'{name}
3*****
)",
                     fmt::arg("name", p.name), fmt::arg("upper_description", upper(p.description)),
                     fmt::arg("upper_stem", upper(p.stem)), fmt::arg("law", law), fmt::arg("slot", kSlotWords),
                     fmt::arg("origin", p.origin), fmt::arg("bank", p.bank), fmt::arg("code", code));
}

std::string cell_lines(const Plan& p) {
  std::string out;
  for (const PlannedCell& c : p.cells) {
    if (!c.added) continue;
    out += fmt::format(
        "STL_CELL({}, {}, {}, {}, {}, {}, 0, \"{} of {}\", \"sharp new-routine for {} (docs/routines/{}.md): "
        "the scale and unit given\")\n",
        c.name, c.label, c.number, c.num, c.den, c.unit, role_name(c.role), p.name, p.name, p.stem);
  }
  return out;
}

std::string includes(const Plan& p) {
  return fmt::format("#include \"avionics-fixed/{0}.hpp\"\n#include \"avionics-float/{0}.hpp\"\n", p.stem);
}

std::string registration(const Plan& p) {
  std::string lists;
  for (const Role role : {Role::input, Role::output, Role::state}) {
    lists += cell_list(p, role);
  }
  return fmt::format(R"(// {name}, added by sharp new-routine (docs/routines/{stem}.md).
harness::RoutineSpec {stem}_routine() {{
  harness::RoutineSpec r = spec("{name}",
                                "{description}",
                                &avionics_float::{stem}, SHARP_FIXED_FORM(avionics_fixed::{stem}),
                                {{"avionics-float/{stem}.cpp", "avionics-fixed/{stem}.hpp", "avionics-1819/{stem}.s"}});
{lists}  return r;
}}

)",
                     fmt::arg("name", p.name), fmt::arg("stem", p.stem), fmt::arg("description", p.description),
                     fmt::arg("lists", lists));
}

std::string place(const Plan& p) {
  return fmt::format("  placed.push_back({{\"{}\", {}_routine()}});\n", p.after, p.stem);
}

std::string call(const Plan& p) {
  return fmt::format("         RJP'{:<17}{} (SHARP NEW-ROUTINE, DOCS/ROUTINES/{}.MD)\n", p.name, p.name, upper(p.stem));
}

std::string test(const Plan& p) {
  std::string checks;
  for (const auto& [output, source] : p.copies) {
    if (source)
      checks += fmt::format("  CHECK(counts(r.fixed, cell::{}.number) == counts(in, cell::{}.number));\n",
                            cell(p, output).name, cell(p, *source).name);
    else checks += fmt::format("  CHECK(word_of(r.fixed, cell::{}.number) == word::Word{{}});\n", cell(p, output).name);
  }
  for (const PlannedCell& c : p.cells)
    if (c.role == Role::state)
      checks += fmt::format("  CHECK(word_of(r.fixed, cell::{0}.number) == word_of(in, cell::{0}.number));\n", c.name);
  return fmt::format(R"(// {name}, added by `sharp new-routine` (docs/routines/{stem}.md): its three forms on random vectors
// of its cells and at the ends of their intervals (the fixed form and the listing to the bit on the
// whole STL block, the float form exactly on what it writes), its law, and its place in STLEXC.
// When the law is written, the float form's tolerance goes into the registration
// (avionics-fixed/program_user.cpp) and the case of the placeholder law becomes the law's behaviour.
#include <algorithm>
#include <random>

#include <catch2/catch.hpp>

#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {{

const harness::RoutineSpec& {stem}() {{ return program().routine("{name}"); }}

// Run in the three forms (run() requires the listing to match the fixed form in every cell) and the
// float form equal to the fixed one on every cell it writes.
void check_forms(Emulated& emulated, const Block& in) {{
  const Ran r = run(emulated, "{name}", in);
  for (int c : written_cells({stem}())) CHECK(r.float_at(c) == r.at(c));
}}

// Every input and state cell at the low (or high) end of its interval.
Block at_ends(bool high) {{
  Block b = block_data();
  for (const auto* list : {{&{stem}().inputs, &{stem}().state}})
    for (const harness::CellRange& range : *list)
      for (int i = 0; i < range.count; ++i) set(b, range.first + i, high ? range.high : range.low);
  return b;
}}

}}  // namespace

TEST_CASE("{name}: the three forms agree on random vectors and at the ends of the intervals") {{
  Emulated emulated;
  std::mt19937_64 rng(1975);
  for (int k = 0; k < 200; ++k) check_forms(emulated, random_vector({stem}(), rng));
  check_forms(emulated, at_ends(false));
  check_forms(emulated, at_ends(true));
}}

TEST_CASE("{name}: the placeholder law of sharp new-routine") {{
  Emulated emulated;
  std::mt19937_64 rng(1976);
  const Block in = random_vector({stem}(), rng);
  const Ran r = run(emulated, "{name}", in);
{checks}}}

TEST_CASE("{name}: STLEXC calls it after {after}") {{
  const auto& frame = program().frame;
  const auto self = std::find(frame.begin(), frame.end(), "{name}");
  const auto after = std::find(frame.begin(), frame.end(), "{after}");
  REQUIRE(self != frame.end());
  REQUIRE(after != frame.end());
  CHECK(after < self);
}}
)",
                     fmt::arg("name", p.name), fmt::arg("stem", p.stem), fmt::arg("after", p.after),
                     fmt::arg("checks", checks));
}

std::string docs_page(const Plan& p) {
  std::string rows;
  for (const PlannedCell& c : p.cells) {
    const std::string interval =
        c.interval ? fmt::format("{:.9g} … {:.9g}", c.interval->first, c.interval->second) : std::string("—");
    rows += fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.name, c.label, role_name(c.role), c.number,
                        scale_text(c), c.added ? fmt::format("new ({})", interval) : fmt::format("existing ({})", interval));
  }
  return fmt::format(R"(# {name}

{description}.

Added with `sharp new-routine` ([new-routine.md](../new-routine.md)); STLEXC calls it after {after}
([routines.md](../routines.md), "The frame").

## Cells

| cell | 1819A label | role | no. | scale (counts per) | new or existing (test interval) |
|---|---|---|---|---|---|
{rows}
New cells are in `avionics-fixed/stl_user_cells.def`; their evidence says where the scale comes from.

## The law

The scaffold's placeholder, the same in the three forms, until the law is written:

```
{law}```

## The three forms

| form | file |
|---|---|
| float (NEWFL) | `avionics-float/{stem}.cpp` |
| scaled integer (NEWFI) | `avionics-fixed/{stem}.hpp` |
| 1819A listing | `avionics-1819/{stem}.s` (bank {bank}, ORG {origin:05o}, {slot} words to the next slot) |
| registration | `avionics-fixed/program_user.cpp` |
| test | `tests/routines/{stem}.cpp` |

`sharp equiv {name}` tests the three forms in isolation; `sharp audit {name} --scenario FILE` audits
the fixed form's ranges over a closed-loop run.
)",
                     fmt::arg("name", p.name), fmt::arg("description", p.description), fmt::arg("after", p.after),
                     fmt::arg("rows", rows), fmt::arg("law", law_lines(p, "")), fmt::arg("stem", p.stem),
                     fmt::arg("bank", p.bank), fmt::arg("origin", p.origin), fmt::arg("slot", kSlotWords));
}

}  // namespace sharp::scaffold::forms
