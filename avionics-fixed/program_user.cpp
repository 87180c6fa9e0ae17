// The routines `sharp new-routine` adds (docs/new-routine.md): each one's registration in its three
// forms and its place in STLEXC's frame, right after the routine it names. The command inserts at
// the marker comments below; edit a routine's cell intervals, tolerances and exceptions here once its
// law is written.
#include <vector>

#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/stl.hpp"
#include "scaffold/plan.hpp"
// sharp new-routine: includes above this line

namespace sharp::stoland {

// The scaffold, in the toolkit, cannot include the block it adds cells to: its last cell is checked here.
static_assert(scaffold::kLastCell == static_cast<int>(stl::kCells), "sharp new-routine's last cell is the block's");
namespace {

namespace cell = sharp::stl;
using harness::cells;

// sharp new-routine: registrations above this line

}  // namespace

std::vector<Placed> user_routines() {
  std::vector<Placed> placed;
  // sharp new-routine: places above this line
  return placed;
}

}  // namespace sharp::stoland
