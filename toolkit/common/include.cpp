// The 1819A include of a common block: the assembler's syntax (docs/assembler.md), a `3` comment
// banner and one `LABEL EQU'ADDRESS` line per cell, array and alias, commented with what the
// listings' readers need: the FORTRAN index and name, the scale and the description.
#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "asm/listing.hpp"
#include "common/common_block.hpp"
#include "fixed/units.hpp"

namespace sharp::common {

namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

std::string scale_text(const CellSpec& c) {
  if (!c.scale_known) return "SCALE NOT GIVEN";
  if (c.unit == fixed::unit::discrete::symbol) return "DISCRETE";
  if (c.unit == fixed::unit::one::symbol) return fmt::format("X{}", scale_ratio(c));
  return fmt::format("{} PER {}", scale_ratio(c), upper(c.unit));
}

std::string index_text(const CellSpec& c, std::string_view array) {
  return c.is_array() ? fmt::format("{}({}-{})", array, c.cell, c.cell + c.count - 1)
                      : fmt::format("{}({})", array, c.cell);
}

// In the assembler's own columns (label, statement, comment).
std::string equ_line(const CellSpec& c, std::string_view array) {
  std::string comment = fmt::format("{:<13} {:<15} {:<18} {}", index_text(c, array), display_name(c), scale_text(c),
                                    upper(c.description));
  comment.erase(comment.find_last_not_of(' ') + 1);
  return assembler::source_text(c.label, fmt::format("EQU'0{:05o}", c.address), comment) + '\n';
}

}  // namespace

std::string display_name(const CellSpec& c) {
  if (c.is_array()) return fmt::format("{}({})", c.name, c.count);
  if (!c.is_alias()) return std::string(c.name);
  if (c.alias_index == 0) return fmt::format("{}={}", c.name, c.alias_of);
  return fmt::format("{}={}({})", c.name, c.alias_of, c.alias_index);
}

std::string scale_ratio(const CellSpec& c) {
  return c.scale_den == 1 ? fmt::format("{}", c.scale_num) : fmt::format("{}/{}", c.scale_num, c.scale_den);
}

std::string CommonBlock::assembler_include() const {
  std::string out = "3*****\n";
  out += fmt::format("3  COMMON /{}/ {}({}): THE NAMED CELLS, EACH AN EQU OF ITS ABSOLUTE 1819A ADDRESS\n", name_,
                     declaration_.array, size_);
  out += "3  (BANK DIGIT, THEN THE 4-DIGIT OFFSET). AN ARRAY'S EQU IS ITS FIRST ELEMENT: INDEX IT WITH\n";
  out += "3  B OR LABEL+K. COMMENTS: FORTRAN INDEX, FORTRAN NAME, SCALE IN COUNTS PER UNIT, DESCRIPTION.\n";
  for (std::size_t at = 0; at < declaration_.origin.size();) {
    const std::size_t end = std::min(declaration_.origin.find('\n', at), declaration_.origin.size());
    out += fmt::format("3  {}\n", std::string_view(declaration_.origin).substr(at, end - at));
    at = end + 1;
  }
  out += "3*****\n";
  for (const CellSpec* c : listing_order()) out += equ_line(*c, declaration_.array);
  return out;
}

}  // namespace sharp::common
