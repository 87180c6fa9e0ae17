#pragma once
// A job deck's Monte Carlo option (LOOP, STAT, DISP: docs/decks.md) as a campaign of the one
// campaign runner (docs/montecarlo.md): `sharp montecarlo DECK` flies it, `sharp convert DECK`
// writes it as a scenario with its [montecarlo] table, and both give the same statistics.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "deck/convert.hpp"
#include "montecarlo/campaign.hpp"

namespace sharp::deck {

// What `sharp convert` writes: a comment naming the deck, the scenario, and for a deck with LOOP its
// [montecarlo] table. `origins` maps each line of that table (1-based in `text`) to the deck card
// it comes from, so that a fault the campaign finds in the table is reported at the card.
struct ConvertedText {
  std::string text;
  std::vector<std::pair<int, SourcePos>> origins;
};
ConvertedText converted_text(const Conversion& conversion);

// The campaign of a converted deck with a LOOP card: its scenario as the converter made it, the
// spec read from its [montecarlo] table, and the converted text as the campaign's text (what a
// database keeps, and what `sharp merge` reads back). A deck without LOOP is an error.
montecarlo::Campaign to_campaign(const Conversion& conversion, const harness::Program& program);

}  // namespace sharp::deck
