// The routines `sharp new-routine` adds (docs/new-routine.md): each one's registration in its three
// forms and its place in STLEXC's frame, right after the routine it names. The command inserts at
// the marker comments below; edit a routine's cell intervals, tolerances and exceptions here once its
// law is written.
#include <string_view>
#include <vector>

#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-fixed/hdtcf.hpp"
#include "avionics-float/hdtcf.hpp"
// sharp new-routine: includes above this line

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
using harness::cells;

// HDTCF's states carry the fixed form's roundings from frame to frame, where the float form's carry none.
constexpr std::string_view kFilterRounding =
    "a filter state: each frame's RND (0.5 count) of IHDTFS and IHFP, corrected over the filter's 1/(zeta omega) "
    "= 4.8 s (95 frames): 20 counts of IHDTFS and 11 of IHFP seen in a minute of light turbulence "
    "(examples/tutorial/hdtcf.toml, fixed against stage1)";

// HDTCF, added by sharp new-routine (docs/routines/hdtcf.md).
harness::RoutineSpec hdtcf_routine() {
  harness::RoutineSpec r = spec("HDTCF", "Complementary altitude-rate filter: barometric altitude and body accelerations", &avionics_float::hdtcf,
                                SHARP_FIXED_FORM(avionics_fixed::hdtcf),
                                {"avionics-float/hdtcf.cpp", "avionics-fixed/hdtcf.hpp", "avionics-1819/hdtcf.s"});
  r.inputs = {cells(cell::IACCXB, -0.3, 0.3), cells(cell::IACCZB, -1.6, -0.4), cells(cell::ITHETA, -15, 15), cells(cell::IPHI, -30, 30), cells(cell::IZCG, 600, 700), cells(cell::IHDTCM, -25, 25), cells(cell::IMODE, -1, 1)};
  r.outputs = {cells(cell::IHDTF)};
  r.state = {cells(cell::IHDTFS, -25, 25), cells(cell::IHFP, -4, 4), cells(cell::IZCGP, 600, 700)};
  // The float form against the fixed one in the closed loop (docs/tutorial.md, stage 2).
  r.tolerances = {{"IHDTFS", 40, kFilterRounding}, {"IHFP", 24, kFilterRounding}};
  return r;
}

// sharp new-routine: registrations above this line

}  // namespace

std::vector<Placed> user_routines() {
  std::vector<Placed> placed;
  placed.push_back({"INPUT", hdtcf_routine()});
  // sharp new-routine: places above this line
  return placed;
}

}  // namespace sharp::stoland
