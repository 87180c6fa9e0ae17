#pragma once
// LATINT, the report's Fig. 2.3 ("SUBROUTINE TO INITIALIZE LATERAL INTEGRATOR FOR ANY LATERAL MODE
// THAT USES INTEGRAL"), in NEWFI form. The EQUIVALENCE is the STL table's, the statements are the
// FORTRAN's. Scales and the deductions behind them: docs/scaled-types.md.
//
// One documented difference from the 1819A listing (Fig. 2.2): its JPALP also jumps on +0, so at
// |PHICOM| = 1800 exactly the listing clears DZG5 while the FORTRAN's .GT. does not. The NEWFI
// follows the FORTRAN; the closed-loop harness reports this as a fixed-vs-1819A exception.

#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

// EQUIVALENCE (IAL,IA(6)),(IDZG5,IA(534)),(ILATD2,IA(193)),(IHRNAV,IA(152)),(IPHCOM,IA(220)),
// (IZG5,IA(651)): the cells are the STL table's (stl_cells.def, stl_routine_cells.def), where
// Appendix B-3 puts IAL at 6, ILATD2 at 193, IHRNAV at 152, and the arrays IDZG (first cell 530)
// and IZG (first cell 647) give IDZG5 = IDZG(5) and IZG5 = IZG(5).
// Angles are degrees x 360 (so 1800 is the "5 DEGREES" of the comment).
using RollAngle = stl::quantity_t<stl::IPHCOM>;

inline constexpr fixed::Routine kLatint{"LATINT"};

template <fixed::policy P>
void latint(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kLatint};
  auto IAL = fixed::bind<P>(cell::IAL, stl);
  auto IDZG5 = fixed::bind<P>(cell::IDZG5, stl);
  auto ILATD2 = fixed::bind<P>(cell::ILATD2, stl);
  auto IHRNAV = fixed::bind<P>(cell::IHRNAV, stl);
  auto IPHCOM = fixed::bind<P>(cell::IPHCOM, stl);
  auto IZG5 = fixed::bind<P>(cell::IZG5, stl);
  constexpr auto kFiveDegrees = RollAngle::with_policy<P>::template from_counts<1800>();

  IDZG5 = IAL;
  // ROLL COMMAND
  IPHCOM = IPHCOM + (IZG5 * ILATD2) / 1000_c;
  // CHECK IF ROLL COMMAND .GT. 5 DEGREES.
  IAL = abs(IPHCOM) - kFiveDegrees;
  if (IAL > 0_c || IHRNAV == 0_c) IDZG5 = 0_c;
}

extern template void latint<fixed::untraced>(fixed::CellBlock);
extern template void latint<fixed::recording>(fixed::CellBlock);
extern template void latint<fixed::trapping>(fixed::CellBlock);

}  // namespace sharp::avionics_fixed
