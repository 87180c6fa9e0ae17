#pragma once
// Cells by name, as scenarios and reports write them: NAME for a cell or an EQUIVALENCE alias,
// ARRAY(i) for an array's element (1-based, as FORTRAN indexes).
#include <optional>
#include <string>
#include <string_view>

namespace sharp::common {
class CommonBlock;
}

namespace sharp::harness {

// The cell number, or nothing when the block has no such cell (or the index is outside the array).
std::optional<int> find_cell(const common::CommonBlock& block, std::string_view name);
// NAME, or ARRAY(i) for an element; the number itself for a cell the block does not describe.
std::string cell_name(const common::CommonBlock& block, int cell);

}  // namespace sharp::harness
