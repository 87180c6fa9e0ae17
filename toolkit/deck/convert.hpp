#pragma once
// A deck becomes a harness::Scenario: one execution path for decks and scenario files (docs/decks.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "deck/deck.hpp"
#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::deck {

// A DISP card in the terms of a scenario's [[montecarlo.dispersion]] (docs/montecarlo.md): the
// target it varies, its distribution, and its numbers in the target's units.
struct Varied {
  std::string target;  // trim.height_ft, environment.wind_kt, environment.turbulence, stl.CELL, ...
  Spread spread = Spread::normal;
  double sigma = 0;
  std::optional<double> min, max;
  std::vector<std::string> values;  // CHOICE
  SourcePos pos;                    // the DISP card
};

// The Monte Carlo option of a deck with a LOOP card: what its [montecarlo] table says.
struct MonteCarlo {
  SourcePos pos;  // the LOOP card
  std::uint64_t runs = 1;
  std::optional<StatPoints> points;  // none: the campaign's default points
  std::vector<Varied> dispersions;
};

struct Conversion {
  harness::Scenario scenario;
  std::vector<std::string> notes;  // "file:line: ..." for the cards skipped or taken differently
  std::optional<MonteCarlo> montecarlo;
};

// sharp::SourceError for every card the program cannot honour (all of them in one message, each
// with its file:line:column): an unknown cell, a cell the model computes or that needs a part not
// written yet, a QUALIFY for a routine the program does not have, a card out of place, an IMDSWT
// entry beyond the report's limits, a DISP card on a cell that cannot vary.
Conversion to_scenario(const Deck& deck, const harness::Program& program);

}  // namespace sharp::deck
