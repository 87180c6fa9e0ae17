#include "deck/cells.hpp"

#include <algorithm>
#include <array>

namespace sharp::deck {

namespace {

constexpr std::array kCells{
#define DECK_CELL(COMMON, INDEX, NAME, USE, MEANING, EVIDENCE) \
  CellInfo{Common::COMMON, INDEX, #NAME, Use::USE, MEANING, EVIDENCE},
#define DECK_TERM(COMMON, INDEX, NAME, TERM, MEANING, EVIDENCE) \
  CellInfo{Common::COMMON, INDEX, #NAME, Use::error_term, MEANING, EVIDENCE, TERM},
#include "deck/cells.def"
#undef DECK_TERM
#undef DECK_CELL
};

}  // namespace

std::span<const CellInfo> cell_table() { return kCells; }

const CellInfo* find_cell(Common common, int index) {
  const auto* it = std::find_if(kCells.begin(), kCells.end(),
                                [&](const CellInfo& c) { return c.common == common && c.index == index; });
  return it == kCells.end() ? nullptr : &*it;
}

const CellInfo* cell_for(Use use) {
  const auto* it = std::find_if(kCells.begin(), kCells.end(), [&](const CellInfo& c) { return c.use == use; });
  return it == kCells.end() ? nullptr : &*it;
}

}  // namespace sharp::deck
