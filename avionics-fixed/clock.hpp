#pragma once
// CLOCK: the executive's "one second and 100 millisecond flags are updated and reset" (report
// section 3.3 (2)), named after its cell ICLOK1. Two frame counters count down: ICLOK2 from 2 and
// ICLOK1 from 20 frames of 50 ms. When one runs out it is reloaded and its flag is set (-1) for that
// frame: IFLAG every 100 ms, IFLAG1 every second; otherwise the flag is reset (0). With the counters
// at 0, as BLOCK DATA leaves them, both flags are set in the first frame (reconstruction,
// docs/routines.md).

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

namespace detail {

// One counter: down by one (ADDALK'-1); at zero or below, reloaded and its flag set.
template <std::int64_t Frames, class Counter, class Flag>
void count_down(Counter counter, Flag flag) {
  using namespace fixed::literals;
  using C = fixed::value_t<Counter>;
  using F = fixed::value_t<Flag>;
  flag = 0_c;
  counter = counter + C::template from_counts<-1>();
  if (counter > 0_c) return;
  counter = C::template from_counts<Frames>();
  flag = set_discrete<F>();
}

}  // namespace detail

inline constexpr fixed::Routine kClock{"CLOCK"};
inline constexpr std::int64_t kFramesPer100ms = 2;
inline constexpr std::int64_t kFramesPerSecond = 20;

template <fixed::policy P>
void clock(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kClock};
  detail::count_down<kFramesPer100ms>(fixed::bind<P>(sharp::stl::ICLOK2, stl),
                                      fixed::bind<P>(sharp::stl::IFLAG, stl));
  detail::count_down<kFramesPerSecond>(fixed::bind<P>(sharp::stl::ICLOK1, stl),
                                       fixed::bind<P>(sharp::stl::IFLAG1, stl));
}

SHARP_NEWFI_EXTERN(clock);

}  // namespace sharp::avionics_fixed
