#pragma once
// `sharp new-routine` (docs/new-routine.md): plans a routine against the source tree, refusing what
// would collide, then writes its three forms, registration, cells, STLEXC call, build lines, test
// and docs page. Existing files change only at their `sharp new-routine:` marker comments (and
// STLEXC after the RJP of the routine named by --after).
#include <string>
#include <vector>

#include "scaffold/plan.hpp"
#include "scaffold/request.hpp"
#include "scaffold/tree.hpp"

namespace sharp::scaffold {

// A sharp::Error for a taken name, a bad cell, an unknown --after, a cell number collision, a bank
// whose listing could not address the STL common, or a full user region.
Plan plan(const Request& request, const SourceTree& tree);

struct Written {
  std::vector<std::string> created, changed;  // paths relative to the root
};
// Computes every text first, then writes: an error (a marker missing) leaves the tree untouched.
Written write(const Plan& plan, const SourceTree& tree);

}  // namespace sharp::scaffold
