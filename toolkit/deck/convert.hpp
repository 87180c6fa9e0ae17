#pragma once
// A deck becomes a harness::Scenario: one execution path for decks and scenario files (docs/decks.md).
#include <string>
#include <vector>

#include "deck/deck.hpp"
#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::deck {

struct Conversion {
  harness::Scenario scenario;
  std::vector<std::string> notes;  // "file:line: ..." for the cards skipped or taken differently
};

// sharp::SourceError for every card the program cannot honour (all of them in one message, each
// with its file:line:column): an unknown cell, a cell the model computes or that needs a part not
// written yet, a QUALIFY for a routine the program does not have, a card out of place.
Conversion to_scenario(const Deck& deck, const harness::Program& program);

}  // namespace sharp::deck
