#pragma once
// WPINTZ, the reference trajectory's precomputation (section 4.1 (4): STLINL "initializes the
// trajectory and precomputes some trajectory parameters (WPINTZ)" in the first operate cycle), in
// NEWFI form; docs/guidance.md gives the geometry, the scales and the choices.
//
// Once, in operate (IMODE > 0) while IWPVAL is clear (it sets it), for the N = INWP waypoints:
//   speeds    IWPVI(i) limited to IWPVMN(i) below and IWPVMX(i) above (0: no upper limit);
//   courses   IWPCI(i) = ATAN2(dy, dx) of the leg i -> i+1 (360 per deg), the last keeps the one before.
//             ATAN2 by octant: the smaller leg component over the larger at 2**16, a 9th-order odd
//             series (Abramowitz and Stegun 4.4.47, |error| < 1E-5 rad) by Horner, x 20626 / 2**16;
//   turns     at 2..N-1, TURN = COURSE(i) - COURSE(i-1) to +-180 deg (+ right). From the legs' unit
//             vectors u (dx/L, dy/L at 2**15), CROSS = u_in x u_out and DOT = u_in . u_out give the
//             tangent distance IWPDI = R |CROSS| / (1 + DOT) = R tan(|TURN|/2) without a tangent
//             routine, the centre IWPXRI/IWPYRI = WP - IWPDI u_in + R n (n the normal toward the
//             turn), the arc R |TURN| (x 1/20626 per count of 360 per deg). |TURN| > 170 deg: no turn,
//             a fault. At the ends IWPDI = 0 and the centre is the waypoint;
//   distance  IWPLI(1) = 0, IWPLI(i) = IWPLI(i-1) + L(i-1, i) - IWPDI(i-1) - IWPDI(i) + (ARC(i-1) +
//             ARC(i))/2: the along-path distance to each turn's midpoint; a straight part below 0 is
//             a fault (the legs too short for the turns);
//   altitude  IWPGI(i) = ATAN(RISE / RUN) of the segment i-1 -> i, RISE = IWPZI(i) - IWPZI(i-1) at 4
//             per ft over RUN = IWPLI(i) - IWPLI(i-1) (x 2**14: 2**16); steeper than 45 deg: 45 deg,
//             a fault; IWPGI(1) = IWPGI(2);
//   time      IWPTI(i) = IWPTI(i-1) + 2 RUN / (V(i-1) + V(i)) (constant acceleration between the
//             waypoints): RUN x 1185 / (VI(i-1) + VI(i)) in counts of 0.1 s (1185 = 2 x 10 x 100 /
//             1.68781 ft/s per kt);
//   IWPERR    the first waypoint of a fault, 0 none.

#include <algorithm>
#include <ratio>
#include <type_traits>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"
#include "word/word.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kWpintz{"WPINTZ"};

namespace detail {

inline constexpr int kMaxWaypoints = static_cast<int>(std::remove_cvref_t<decltype(stl::IWPXI)>::size);

template <fixed::policy P>
using PathFt = stl::quantity_t<stl::IWPXI>::with_policy<P>;  // 1 per ft
template <fixed::policy P>
using Course = stl::quantity_t<stl::IWPCI>::with_policy<P>;  // 360 per deg

// ATAN of x on 0..1 at 2**16, in counts of 360 per deg.
template <fixed::policy P>
Course<P> octant_angle(const Ratio16<P>& x) {
  using namespace fixed::literals;
  using R = Ratio16<P>;
  const R s = fixed::narrow(fixed::shift_right<16>(x * x));
  R p = R::template from_counts<1365>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<-5579>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<11806>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<-21647>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<65527>();
  const R rad = fixed::narrow(fixed::shift_right<16>(x * p));
  return fixed::relabel<std::ratio<360>, fixed::unit::deg>(fixed::narrow(fixed::shift_right<16>(rad * 20626_c)));
}

// ATAN2(dy, dx) at 360 per deg, -180..180 deg; 0 for a leg of no length.
template <fixed::policy P, class D>
Course<P> course(const D& dx, const D& dy) {
  using namespace fixed::literals;
  using A = Course<P>;
  const D a = abs(dx), b = abs(dy);
  if (a == 0_c && b == 0_c) return A{};
  A angle = a < b ? A::template from_counts<90 * 360>() -
                        octant_angle<P>(fixed::relabel<std::ratio<65536>, fixed::unit::one>((a * 65536_c) / b))
                  : octant_angle<P>(fixed::relabel<std::ratio<65536>, fixed::unit::one>((b * 65536_c) / a));
  if (dx < 0_c) angle = A::template from_counts<180 * 360>() - angle;
  if (dy < 0_c) angle = -angle;
  return angle;
}

// A leg's length and unit vector at 2**15 (along x for a leg of no length).
template <fixed::policy P>
struct Leg {
  Ratio15<P> ux = Ratio15<P>::template from_counts<32768>(), uy{};
  PathFt<P> length{};
};

template <fixed::policy P>
Leg<P> leg(fixed::CellBlock stl, int from) {
  using namespace fixed::literals;
  const auto X = fixed::bind_array<P>(stl::IWPXI, stl);
  const auto Y = fixed::bind_array<P>(stl::IWPYI, stl);
  const PathFt<P> dx = X(from + 1) - X(from), dy = Y(from + 1) - Y(from);
  Leg<P> l;
  l.length = square_root<PathFt<P>>(dx * dx + dy * dy);
  if (l.length == 0_c) return l;
  l.ux = fixed::relabel<std::ratio<32768>, fixed::unit::one>((dx * 32768_c) / l.length);
  l.uy = fixed::relabel<std::ratio<32768>, fixed::unit::one>((dy * 32768_c) / l.length);
  return l;
}

// A distance times a unit-vector component at 2**15: a distance.
template <fixed::policy P>
PathFt<P> along(const PathFt<P>& distance, const Ratio15<P>& component) {
  return fixed::narrow(fixed::shift_right<15>(distance * component));
}

template <fixed::policy P>
void first_fault(fixed::CellBlock stl, int waypoint) {
  using namespace fixed::literals;
  auto IWPERR = fixed::bind<P>(stl::IWPERR, stl);
  using E = fixed::value_t<decltype(IWPERR)>;
  if (IWPERR == 0_c) IWPERR = E::from_word(*word::Word::from_int(waypoint));
}

// The turn at waypoint i of n: IWPDI and the centre; returns the arc length.
template <fixed::policy P>
PathFt<P> turn(fixed::CellBlock stl, int i, int n) {
  using namespace fixed::literals;
  using R = Ratio15<P>;
  const auto X = fixed::bind_array<P>(stl::IWPXI, stl);
  const auto Y = fixed::bind_array<P>(stl::IWPYI, stl);
  const auto D = fixed::bind_array<P>(stl::IWPDI, stl);
  const auto XR = fixed::bind_array<P>(stl::IWPXRI, stl);
  const auto YR = fixed::bind_array<P>(stl::IWPYRI, stl);
  const auto C = fixed::bind_array<P>(stl::IWPCI, stl);
  D(i) = 0_c;
  XR(i) = X(i).read();
  YR(i) = Y(i).read();
  if (i == 1 || i == n) return PathFt<P>{};
  const Course<P> delta = within_half_turn(C(i) - C(i - 1));
  if (Course<P>::template from_counts<170 * 360>() < abs(delta)) {
    first_fault<P>(stl, i);
    return PathFt<P>{};
  }
  const Leg<P> in = leg<P>(stl, i - 1), out = leg<P>(stl, i);
  const R cross = fixed::narrow(fixed::shift_right<15>(in.ux * out.uy - in.uy * out.ux));
  const R dot = fixed::narrow(fixed::shift_right<15>(in.ux * out.ux + in.uy * out.uy));
  const PathFt<P> radius = fixed::bind_array<P>(stl::IWPRI, stl)(i).read();
  const PathFt<P> d = fixed::relabel<std::ratio<1>, fixed::unit::ft>((radius * abs(cross)) / (R::template from_counts<32768>() + dot));
  D(i) = d;
  const PathFt<P> x = X(i) - along<P>(d, in.ux), y = Y(i) - along<P>(d, in.uy);
  if (delta < 0_c) {  // left: the centre left of the inbound leg
    XR(i) = x + along<P>(radius, in.uy);
    YR(i) = y - along<P>(radius, in.ux);
  } else {
    XR(i) = x - along<P>(radius, in.uy);
    YR(i) = y + along<P>(radius, in.ux);
  }
  // 20626 counts of 360 per deg in a rad.
  return fixed::relabel<std::ratio<1>, fixed::unit::ft>((radius * abs(delta)) / 20626_c);
}

// IWPVI limited by IWPVMN and, where it is not 0, IWPVMX.
template <fixed::policy P>
void limit_speeds(fixed::CellBlock stl, int n) {
  using namespace fixed::literals;
  const auto V = fixed::bind_array<P>(stl::IWPVI, stl);
  const auto VMN = fixed::bind_array<P>(stl::IWPVMN, stl);
  const auto VMX = fixed::bind_array<P>(stl::IWPVMX, stl);
  for (int i = 1; i <= n; ++i) {
    if (V(i).read() < VMN(i).read()) V(i) = VMN(i).read();
    if (!(VMX(i) == 0_c) && VMX(i).read() < V(i).read()) V(i) = VMX(i).read();
  }
}

// The flight-path angle of a segment: ATAN(RISE/RUN), 45 deg and a fault when steeper.
template <fixed::policy P, class H>
Course<P> path_angle(fixed::CellBlock stl, int i, const H& rise, const PathFt<P>& run) {
  using namespace fixed::literals;
  using A = Course<P>;
  const H magnitude = abs(rise);
  if (!(0_c < run) || !(fixed::shift_right<2>(magnitude) < run)) {
    first_fault<P>(stl, i);
    if (!(0_c < run)) return A{};
    const A steepest = A::template from_counts<45 * 360>();
    return rise < 0_c ? -steepest : steepest;
  }
  // 4 per ft x 2**14 over 1 per ft: 2**16.
  const A angle = octant_angle<P>(fixed::relabel<std::ratio<65536>, fixed::unit::one>((magnitude * 16384_c) / run));
  return rise < 0_c ? -angle : angle;
}

}  // namespace detail

template <fixed::policy P>
void wpintz(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Ft = detail::PathFt<P>;
  const fixed::RoutineScope<P> routine{kWpintz};
  if (!(0_c < fixed::bind<P>(cell::IMODE, stl).read())) return;  // I.C.: set up, not yet flown
  auto IWPVAL = fixed::bind<P>(cell::IWPVAL, stl);
  if (!(IWPVAL == 0_c)) return;  // once, at the start of operate
  IWPVAL = set_discrete<fixed::value_t<decltype(IWPVAL)>>();
  fixed::bind<P>(cell::IWPERR, stl) = 0_c;
  const int n = std::min(fixed::bind<P>(cell::INWP, stl).read().counts(), detail::kMaxWaypoints);
  if (n < 2) return;
  detail::limit_speeds<P>(stl, n);
  const auto C = fixed::bind_array<P>(cell::IWPCI, stl);
  for (int i = 1; i < n; ++i) {
    const auto X = fixed::bind_array<P>(cell::IWPXI, stl);
    const auto Y = fixed::bind_array<P>(cell::IWPYI, stl);
    const Ft dx = X(i + 1) - X(i), dy = Y(i + 1) - Y(i);
    if (dx == 0_c && dy == 0_c) detail::first_fault<P>(stl, i + 1);
    C(i) = detail::course<P>(dx, dy);
  }
  C(n) = C(n - 1).read();
  const auto L = fixed::bind_array<P>(cell::IWPLI, stl);
  const auto D = fixed::bind_array<P>(cell::IWPDI, stl);
  const auto Z = fixed::bind_array<P>(cell::IWPZI, stl);
  const auto G = fixed::bind_array<P>(cell::IWPGI, stl);
  const auto V = fixed::bind_array<P>(cell::IWPVI, stl);
  const auto T = fixed::bind_array<P>(cell::IWPTI, stl);
  using Time = fixed::value_t<decltype(T(1))>;
  Ft arc = detail::turn<P>(stl, 1, n);
  L(1) = 0_c;
  for (int i = 2; i <= n; ++i) {
    const Ft prior_arc = arc, prior_d = D(i - 1).read();
    arc = detail::turn<P>(stl, i, n);
    const Ft straight = detail::leg<P>(stl, i - 1).length - prior_d - D(i).read();
    if (straight < 0_c) detail::first_fault<P>(stl, i);
    const Ft run = straight + fixed::relabel<std::ratio<1>, fixed::unit::ft>(fixed::shift_right<1>(prior_arc + arc));
    L(i) = L(i - 1) + run;
    G(i) = detail::path_angle<P>(stl, i, Z(i) - Z(i - 1), run);
    const auto speeds = V(i - 1) + V(i);
    if (!(0_c < speeds)) {
      detail::first_fault<P>(stl, i);
      T(i) = T(i - 1).read();
      continue;
    }
    T(i) = T(i - 1) + fixed::relabel<typename Time::scale, typename Time::unit>((run * 1185_c) / speeds);
  }
  G(1) = G(2).read();
}

SHARP_NEWFI_EXTERN(wpintz);

}  // namespace sharp::avionics_fixed
