#pragma once
// INPUT (report section 3.3 (1)): the avionics side of the aircraft interface, in NEWFI form. UTIL2
// writes the Appendix B-1 words already scaled, so what is left to INPUT is the operate mode's
// bookkeeping (reconstruction, docs/routines.md):
//   - in the I.C. mode (IMODE not > 0) the iteration number ICOUNT is 0 and nothing else happens;
//   - touchdown cut-off: "when A/C descends to IZ operate is terminated (IZ in -4*feet)" (B-3). IZ
//     holds minus the cut-off height at IHCG's 4 per ft, so the height is reached when IHCG + IZ is
//     not above 0; INPUT then sets the touchdown flag IDS44 (-1), which ends the run;
//   - the iteration number counts the operate frames (1 in the first), up to the word's largest;
//   - Monte Carlo mode switching (B-3, section 4.2): at the iteration IMDSWT(2,j), j = 5..1, the mode
//     button of mode IMDSWT(1,j) is pressed: ID(mode+1) = -1 (mode 6, altitude hold, is ID(7), cell
//     1307). A mode outside 0..15 presses nothing.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/engage.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kInput{"INPUT"};
inline constexpr int kModeSwitches = 5;     // IMDSWT(2,5)
inline constexpr std::int64_t kModes = 16;  // ID(1..16): modes 0..15

template <fixed::policy P>
void input(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kInput};
  const auto IMODE = fixed::bind<P>(cell::IMODE, stl);
  auto ICOUNT = fixed::bind<P>(cell::ICOUNT, stl);
  using Number = fixed::value_t<decltype(ICOUNT)>;

  if (!operating(IMODE.read())) {
    ICOUNT = 0_c;
    return;
  }
  // TOUCHDOWN CUT-OFF
  const auto IHCG = fixed::bind<P>(cell::IHCG, stl);
  const auto IZ = fixed::bind<P>(cell::IZ, stl);
  auto IDS44 = fixed::bind<P>(cell::IDS44, stl);
  if (IHCG + IZ <= 0_c) IDS44 = set_discrete<fixed::value_t<decltype(IDS44)>>();
  // THE ITERATION NUMBER
  if (ICOUNT < Number::template from_counts<word::kWordMax>())
    ICOUNT = ICOUNT + Number::template from_counts<1>();
  // MODE SWITCHING: IMDSWT(1,J) IS ELEMENT 2J-1, IMDSWT(2,J) ELEMENT 2J
  const auto IMDSWT = fixed::bind_array<P>(cell::IMDSWT, stl);
  const auto ID = fixed::bind_array<P>(cell::ID, stl);
  for (int j = kModeSwitches; j >= 1; --j) {
    if (!(IMDSWT(2 * j) == ICOUNT.read())) continue;
    const Number mode = IMDSWT(2 * j - 1);
    if (mode >= Number::template from_counts<kModes>()) continue;
    if (mode < 0_c) continue;
    ID(mode.counts() + 1) = set_discrete<fixed::value_t<decltype(ID(1))>>();
  }
}

SHARP_NEWFI_EXTERN(input);

}  // namespace sharp::avionics_fixed
