#include "harness/cells.hpp"

#include <charconv>

#include <fmt/format.h>

#include "common/common_block.hpp"

namespace sharp::harness {

std::optional<int> find_cell(const common::CommonBlock& block, std::string_view name) {
  int index = 1;
  std::string_view base = name;
  if (const auto open = name.find('('); open != std::string_view::npos) {
    if (name.back() != ')') return std::nullopt;
    const std::string_view digits = name.substr(open + 1, name.size() - open - 2);
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
    base = name.substr(0, open);
  }
  const common::CellSpec* spec = block.find(base);
  if (!spec || index < 1 || index > spec->count) return std::nullopt;
  if (spec->count == 1 && base.size() != name.size() && index != 1) return std::nullopt;
  return spec->cell + index - 1;
}

std::string cell_name(const common::CommonBlock& block, int cell) {
  const common::CellSpec* spec = block.covering(cell);
  if (!spec) return fmt::format("IA({})", cell);
  if (spec->count == 1) return std::string(spec->name);
  return fmt::format("{}({})", spec->name, cell - spec->cell + 1);
}

}  // namespace sharp::harness
