#pragma once
// A routine `sharp new-routine` is about to write, resolved against the source tree: every name,
// label, cell number and listing address checked, nothing written yet.
#include <optional>
#include <string>
#include <vector>

#include "scaffold/request.hpp"

namespace sharp::scaffold {

struct PlannedCell {
  std::string name, label;  // IX and its 1819A label X
  Role role = Role::input;
  bool added = false;  // a new cell of stl_user_cells.def
  int number = 0;
  std::string num, den, unit;  // scale in counts per unit; unit a fixed::unit name
  std::optional<std::pair<double, double>> interval;  // the equivalence test's physical interval
};

struct Plan {
  std::string name;      // NAME
  std::string stem;      // name: the files' stem
  std::string constant;  // kName: the NEWFI routine tag
  std::string after;
  std::string description;
  int bank = 1;
  int origin = 0;  // the listing's ORG offset in the bank
  std::vector<PlannedCell> cells;
  // The placeholder law: for each output (by index in `cells`), the input it copies, if one has its
  // scale and unit; the others are +0. State cells keep their value.
  std::vector<std::pair<std::size_t, std::optional<std::size_t>>> copies;
};

// An added routine's listing takes a free 64-word slot of its bank, the highest one above the STL
// common's cells: the areas' listings grow upward from their ORGs, added routines gather at the top.
inline constexpr int kSlotWords = 0100;
// New cells take the highest run of free cells up to the end of the block (stl::kCells); the
// areas take ranges from below (docs/stl.md).
inline constexpr int kLastCell = 1600;

}  // namespace sharp::scaffold
