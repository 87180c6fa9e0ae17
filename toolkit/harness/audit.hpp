#pragma once
// `sharp audit`: the overflow and scaling audit (docs/harness.md, "Audit"). Runs the recorded
// scenarios all-fixed under NEWFI recording and gives, per cell, the range observed over every run,
// its headroom in bits, its overflows, and a suggested scale where the headroom is negative (the
// cell overflowed) or wasteful (the values use few of the word's bits); and, for each routine with
// a listing, the NEWFI estimate of its core and time against the listing's on the recorded calls.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/routine.hpp"
#include "harness/scenario.hpp"

namespace sharp::harness {

struct AuditOptions {
  std::vector<Scenario> scenarios;
  int wasteful_bits = 6;  // headroom from which a scale is suggested to use more of the word
  int margin_bits = 2;    // headroom a suggested scale keeps
};

// The audit of the cells the named routines use (empty: every routine).
nlohmann::json audit(const Program& program, const std::vector<std::string>& routines, const AuditOptions& options);
std::string audit_markdown(const nlohmann::json& doc);

}  // namespace sharp::harness
