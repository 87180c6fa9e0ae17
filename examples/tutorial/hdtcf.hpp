#pragma once
// HDTCF in NEWFI form: the complementary altitude-rate filter of the tutorial (docs/tutorial.md).
// Every frame in the operate mode (IMODE > 0), in counts:
//   E       = (IZCG - IZCGP) x 64 - IHFP                          altitude error, 256 per ft
//   A       = (IACCXB x ITHETA)/2063 - (IACCZB x (10000 - Q))/250 - 10000
//                                                                  vertical acceleration, g x 10000
//   Q       = (ITHETA x ITHETA)/85090 + (IPHI x IPHI)/85090        (theta^2 + phi^2)/2, x 10000
//   IHDTFS  = RND(A x 42171) + RND(E x 4608) + IHDTFS              h-dot += 50 ms (g a + k2 E), 1000 per ft/s
//   IHFP    = RND(IHDTFS x 3355) + RND(E x 5505) - E               50 ms (h-dot + k1 E) - E, 256 per ft
// and in the I.C. mode IHDTFS = IHDTCM x 10 and E = 0, in the same IHFP. Then IZCGP = IZCG and
// IHDTF = IHDTFS / 10 (IHDTCM's 100 per ft/s). The RND constants are x 2^18: 42171 = 50 ms x 32.174
// ft/s^2 x 1000/10000, 4608 = 50 ms x k2 x 1000/256, 3355 = 50 ms x 256/1000, 5505 = 50 ms x k1.

#include <ratio>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/engage.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kHdtcf{"HDTCF"};

namespace detail {

// The vertical acceleration less gravity, in g x 10000 (IASDOT's scale): the small-angle form
// without the side force's term (docs/tutorial.md, "The law").
template <fixed::policy P>
auto vertical_acceleration(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Up = fixed::Scaled<std::ratio<10000>, fixed::unit::g, P>;
  using Cosines = fixed::Scaled<std::ratio<10000>, fixed::unit::one, P>;
  const auto theta = fixed::bind<P>(cell::ITHETA, stl).read();
  const auto phi = fixed::bind<P>(cell::IPHI, stl).read();
  // (theta^2 + phi^2)/2 x 10000 in counts^2: 20626.5^2 x 2 / 10000 = 85090.
  const auto half_tilt = fixed::relabel<std::ratio<10000>, fixed::unit::one>((theta * theta) / 85090_c) +
                         fixed::relabel<std::ratio<10000>, fixed::unit::one>((phi * phi) / 85090_c);
  const auto cosines = Cosines::template from_counts<10000>() - half_tilt;
  const auto normal = (fixed::bind<P>(cell::IACCZB, stl).read() * cosines) / 250_c;
  // 1000 per g times 20626.5 per rad, to 10000 per g: / 2063 (0.02 % small).
  const auto pitch =
      fixed::relabel<std::ratio<10000>, fixed::unit::g>((fixed::bind<P>(cell::IACCXB, stl).read() * theta) / 2063_c);
  return fixed::relabel<std::ratio<10000>, fixed::unit::g>(pitch - normal - Up::template from_counts<10000>());
}

}  // namespace detail

template <fixed::policy P>
void hdtcf(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kHdtcf};
  const auto IZCG = fixed::bind<P>(cell::IZCG, stl);
  auto IZCGP = fixed::bind<P>(cell::IZCGP, stl);
  auto IHFP = fixed::bind<P>(cell::IHFP, stl);
  auto IHDTFS = fixed::bind<P>(cell::IHDTFS, stl);
  using Rate = fixed::value_t<decltype(IHDTFS)>;
  using Move = fixed::value_t<decltype(IHFP)>;

  // I.C.: THE FILTER STARTS FROM THE TRIM'S ALTITUDE RATE, WITH NO ERROR
  auto error = Move::template from_counts<0>();
  if (operating(fixed::bind<P>(cell::IMODE, stl).read())) {
    const auto acceleration = detail::vertical_acceleration<P>(stl);
    // THE ERROR AGAINST THE BAROMETRIC ALTITUDE'S MOVE SINCE THE LAST FRAME
    error = fixed::rescale<typename Move::scale>(IZCG - IZCGP) - IHFP;
    IHDTFS = fixed::relabel<typename Rate::scale, typename Rate::unit>(fixed::round_upper(acceleration * 42171_c)) +
             fixed::relabel<typename Rate::scale, typename Rate::unit>(fixed::round_upper(error * 4608_c)) + IHDTFS;
  } else {
    IHDTFS = fixed::rescale<typename Rate::scale>(fixed::bind<P>(cell::IHDTCM, stl).read());
  }
  IHFP = fixed::relabel<typename Move::scale, typename Move::unit>(fixed::round_upper(IHDTFS * 3355_c)) +
         fixed::relabel<typename Move::scale, typename Move::unit>(fixed::round_upper(error * 5505_c)) - error;
  IZCGP = IZCG.read();
  fixed::bind<P>(cell::IHDTF, stl) = fixed::rescale<std::ratio<100>>(IHDTFS.read());
}

SHARP_NEWFI_EXTERN(hdtcf);

}  // namespace sharp::avionics_fixed
