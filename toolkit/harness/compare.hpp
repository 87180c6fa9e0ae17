#pragma once
// The comparison document of a run (docs/reports.md has its schema): divergence per STL cell and
// per trajectory variable for every pair of configurations, overflows, core size, cycles,
// trajectories and the verdict. toolkit/report renders it.
#include <nlohmann/json.hpp>

#include "harness/run.hpp"

namespace sharp::harness {

nlohmann::json comparison_document(const RunResult& run);

}  // namespace sharp::harness
