#pragma once
// `sharp equiv`: each routine in isolation, on random, edge and recorded input vectors, in all three
// forms (docs/harness.md, "Equivalence"). Fixed and 1819A must agree to the bit unless a documented
// exception explains the difference; float must agree with fixed within a tolerance in LSBs; no
// form may write a cell the routine does not declare. The worst vectors are kept word for word, so
// a report reproduces them exactly.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::harness {

struct EquivOptions {
  std::size_t random_vectors = 500;
  std::uint64_t seed = 1975;
  std::vector<Scenario> recorded;  // closed-loop runs (all-fixed) whose frames give input vectors
  std::size_t recorded_per_scenario = 200;
  double float_tolerance_lsb = 4.0;  // per written cell, unless the routine declares a larger one
  std::size_t worst_kept = 3;
};

// One routine's input: a word for every cell it names.
struct InputVector {
  std::string origin;  // "random 12", "edge IPHCOM high", "recorded attitude-hold 3.25 s"
  std::vector<std::pair<int, word::Word>> cells;
};

// The equivalence document of `routines` (empty: every routine of the program).
nlohmann::json equivalence(const Program& program, const std::vector<std::string>& routines, const EquivOptions& options);
// The document's test report as Markdown.
std::string equivalence_markdown(const nlohmann::json& doc);
// Runs the vectors a document keeps again and returns a fresh document for them alone.
nlohmann::json replay(const Program& program, const nlohmann::json& doc, const EquivOptions& options);

}  // namespace sharp::harness
