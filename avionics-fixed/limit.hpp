#pragma once
// LIMIT, the symmetric limiter the laws and the integrators call (docs/routines.md). The listing
// (avionics-1819/limit.s) takes the value in AL and the limit in AU and returns the limited value
// in AL; the FORTRAN models the registers as the cells IAL and IAU, and so does the NEWFI routine
// `limit`. The laws call `limited` directly, as the listings call LIMIT with the registers loaded.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

// The value, or the limit it reached: at or beyond +limit, +limit; below -limit, -limit. The
// comparisons are the listing's CMALs (by value), in its order.
template <class T>
  requires fixed::is_scaled<T>::value
constexpr T limited(const T& value, const T& limit) {
  if (value >= limit) return limit;  // STRAU'LIMU, CMAL'LIMU, JPALP
  const T low = -limit;              // CPAU
  if (value >= low) return value;    // CMAL'LIMU, JPALP
  return low;
}

inline constexpr fixed::Routine kLimit{"LIMIT"};

// IAL = the limited IAL, IAU the limit.
template <fixed::policy P>
void limit(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kLimit};
  auto IAL = fixed::bind<P>(sharp::stl::IAL, stl);
  auto IAU = fixed::bind<P>(sharp::stl::IAU, stl);
  IAL = limited(IAL.read(), IAU.read());
}

SHARP_NEWFI_EXTERN(limit);

}  // namespace sharp::avionics_fixed
