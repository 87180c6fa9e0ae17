#pragma once
// What the NEWFI routines of the attitude holds and the executive share (docs/routines.md): the
// explicit instantiation of a routine for the harness's policies, the discrete's "set" value, and
// the two places where the 50 ms frame and the B-1 rate scale turn one quantity into another
// without a machine operation.

#include <ratio>
#include <type_traits>

#include "fixed/fixed.hpp"

// A NEWFI routine is instantiated, like LATINT, for the policies the harness runs it under.
#define SHARP_NEWFI_EXTERN(fn)                                                   \
  extern template void fn<::sharp::fixed::untraced>(::sharp::fixed::CellBlock);  \
  extern template void fn<::sharp::fixed::recording>(::sharp::fixed::CellBlock); \
  extern template void fn<::sharp::fixed::trapping>(::sharp::fixed::CellBlock)
#define SHARP_NEWFI_INSTANTIATE(fn)                                       \
  template void fn<::sharp::fixed::untraced>(::sharp::fixed::CellBlock);  \
  template void fn<::sharp::fixed::recording>(::sharp::fixed::CellBlock); \
  template void fn<::sharp::fixed::trapping>(::sharp::fixed::CellBlock)

namespace sharp::avionics_fixed {

// A discrete is set at -1, as the report's buttons are (section 4.2): ENTALK'-1, STRAL.
template <class Discrete>
constexpr Discrete set_discrete() {
  return Discrete::template from_counts<-1>();
}

// The 50 ms executive frame (Fig. 3.11 runs once per frame).
inline constexpr double kFrameSeconds = 0.05;

// A rate limit held at 18 counts per deg/s is, over one 50 ms frame, the largest step of an angle
// at 360 counts per deg: the same word (the listings use it as the step, with no operation).
template <class X>
constexpr auto per_frame(const X& rate) {
  using T = fixed::value_t<X>;
  static_assert(std::is_same_v<typename T::unit, fixed::unit::deg_per_s> &&
                    std::ratio_equal_v<typename T::scale, std::ratio<18>>,
                "a per-frame step is a rate at 18 counts per deg/s");
  return fixed::relabel<std::ratio<360>, fixed::unit::deg>(rate);
}

// B-1 scales a rate by 20626.5 per rad/s, "360 x deg/rad": 360 per deg/s. So a rate times a time
// in seconds, narrowed to 20626.5 per rad, is an angle at 360 per deg (to the 1 ppm by which
// 20626.5 rounds 20626.48): the same word.
template <class X>
constexpr auto as_angle(const X& rate_times_seconds) {
  using T = fixed::value_t<X>;
  static_assert(
      std::is_same_v<typename T::unit, fixed::unit::product<fixed::unit::rad_per_s, fixed::unit::s>> &&
          std::ratio_equal_v<typename T::scale, std::ratio<206265, 10>>,
      "an angle from a rate is a rate at 20626.5 per rad/s times seconds");
  return fixed::relabel<std::ratio<360>, fixed::unit::deg>(rate_times_seconds);
}

}  // namespace sharp::avionics_fixed
