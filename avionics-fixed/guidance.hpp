#pragma once
// WPINTZ, the reference trajectory's precomputation (section 4.1 (4): STLINL "initializes the
// trajectory and precomputes some trajectory parameters (WPINTZ)" in the first operate cycle), in
// NEWFI form; docs/guidance.md gives the geometry, the scales, the choices and the frames it takes.
//
// In operate (IMODE > 0) while IWPVAL is clear, for the N = INWP waypoints (fewer than 2: nothing),
// a slice a frame (section 3.3 (3): the 1819A did the guidance "parasitically over more than one
// cycle"): the waypoints IWPNXT + 1 .. IWPNXT + kWaypointsPerFrame (to N), each from the cells the one
// before it left; IWPNXT counts those done, and at N IWPVAL is set and IWPNXT is 0 again. IWPERR is
// cleared where the list starts, and a waypoint where the one before it is is a fault there. Waypoint i:
//   speed     IWPVI(i) limited to IWPVMN(i) below and IWPVMX(i) above (0: no upper limit);
//   course    IWPCI(i) = ATAN2(dy, dx) of the leg i -> i+1 (360 per deg), the last keeps the one before.
//             ATAN2 by octant: the smaller leg component over the larger at 2**16, a 9th-order odd
//             series (Abramowitz and Stegun 4.4.47, |error| < 1E-5 rad) by Horner, x 20626 / 2**16;
//   turn      at 2..N-1, TURN = COURSE(i) - COURSE(i-1) to +-180 deg (+ right). From the legs' unit
//             vectors u (dx/L, dy/L at 2**15), CROSS = u_in x u_out and DOT = u_in . u_out give the
//             tangent distance IWPDI = R |CROSS| / (1 + DOT) = R tan(|TURN|/2) without a tangent
//             routine, the centre IWPXRI/IWPYRI = WP - IWPDI u_in + R n (n the normal toward the
//             turn), the arc R |TURN| (x 1/20626 per count of 360 per deg). |TURN| > 170 deg: no turn,
//             a fault. At the ends IWPDI = 0 and the centre is the waypoint;
//   from i = 2, the segment arriving:
//   distance  IWPLI(1) = 0, IWPLI(i) = IWPLI(i-1) + L(i-1, i) - IWPDI(i-1) - IWPDI(i) + (ARC(i-1) +
//             ARC(i))/2: the along-path distance to each turn's midpoint (ARC(i-1) recomputed from
//             the courses); a straight part below 0 is a fault (the legs too short for the turns);
//   altitude  IWPGI(i) = ATAN(RISE / RUN) of the segment i-1 -> i, RISE = IWPZI(i) - IWPZI(i-1) at 4
//             per ft over RUN = IWPLI(i) - IWPLI(i-1) (x 2**14: 2**16); steeper than 45 deg: 45 deg,
//             a fault; IWPGI(1) = IWPGI(2);
//   time      IWPTI(i) = IWPTI(i-1) + 2 RUN / (V(i-1) + V(i)) (constant acceleration between the
//             waypoints): RUN x 1185 / (VI(i-1) + VI(i)) in counts of 0.1 s (1185 = 2 x 10 x 100 /
//             1.68781 ft/s per kt);
//   IWPERR    the first waypoint of a fault, 0 none: the lowest where a waypoint is where the one
//             before it is, else the lowest of the other faults (each step's are its own waypoint's).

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
// Feet over knots to tenths of a second, x 2: 2 x 10 x 100 / 1.68781 ft/s per kt (IWPVI is 100 per kt).
inline constexpr fixed::Constant<1185> kTwiceTenthsPerFtAtKt{};

// The waypoints a frame: the listing's worst frame of 3 is about 7 ms of the 50 ms (docs/guidance.md,
// "The 1819A listing"), beside the autopilot and navigation's 21 ms; 30 waypoints take 10 frames.
inline constexpr int kWaypointsPerFrame = 3;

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

// The turn at waypoint i of n, + right, to +-180 deg: none at the ends, a reversal beyond 170 deg.
template <fixed::policy P>
struct TurnAngle {
  enum Kind { none, reversal, turn } kind = none;
  Course<P> delta{};
};

template <fixed::policy P>
TurnAngle<P> turn_angle(fixed::CellBlock stl, int i, int n) {
  if (i == 1 || i == n) return {};
  const auto C = fixed::bind_array<P>(stl::IWPCI, stl);
  const Course<P> delta = within_half_turn(C(i) - C(i - 1));
  if (Course<P>::template from_counts<170 * 360>() < abs(delta)) return {TurnAngle<P>::reversal, delta};
  return {TurnAngle<P>::turn, delta};
}

// The arc R |TURN| of a turn: 20626 counts of 360 per deg in a rad.
template <fixed::policy P>
PathFt<P> arc_length(const PathFt<P>& radius, const Course<P>& delta) {
  using namespace fixed::literals;
  return fixed::relabel<std::ratio<1>, fixed::unit::ft>((radius * abs(delta)) / 20626_c);
}

// The arc of the turn at waypoint i of n, 0 without one: what turn() returned when it was computed.
template <fixed::policy P>
PathFt<P> arc(fixed::CellBlock stl, int i, int n) {
  const TurnAngle<P> t = turn_angle<P>(stl, i, n);
  if (t.kind != TurnAngle<P>::turn) return PathFt<P>{};
  return arc_length<P>(fixed::bind_array<P>(stl::IWPRI, stl)(i).read(), t.delta);
}

// The turn at waypoint i of n between the legs `in` (i-1 -> i) and `out` (i -> i+1): IWPDI and the
// centre; returns the arc length.
template <fixed::policy P>
PathFt<P> turn(fixed::CellBlock stl, int i, int n, const Leg<P>& in, const Leg<P>& out) {
  using namespace fixed::literals;
  using R = Ratio15<P>;
  const auto X = fixed::bind_array<P>(stl::IWPXI, stl);
  const auto Y = fixed::bind_array<P>(stl::IWPYI, stl);
  const auto D = fixed::bind_array<P>(stl::IWPDI, stl);
  const auto XR = fixed::bind_array<P>(stl::IWPXRI, stl);
  const auto YR = fixed::bind_array<P>(stl::IWPYRI, stl);
  D(i) = 0_c;
  XR(i) = X(i).read();
  YR(i) = Y(i).read();
  const TurnAngle<P> t = turn_angle<P>(stl, i, n);
  if (t.kind == TurnAngle<P>::reversal) first_fault<P>(stl, i);
  if (t.kind != TurnAngle<P>::turn) return PathFt<P>{};
  const R cross = fixed::narrow(fixed::shift_right<15>(in.ux * out.uy - in.uy * out.ux));
  const R dot = fixed::narrow(fixed::shift_right<15>(in.ux * out.ux + in.uy * out.uy));
  const PathFt<P> radius = fixed::bind_array<P>(stl::IWPRI, stl)(i).read();
  const PathFt<P> d = fixed::relabel<std::ratio<1>, fixed::unit::ft>((radius * abs(cross)) / (R::template from_counts<32768>() + dot));
  D(i) = d;
  const PathFt<P> x = X(i) - along<P>(d, in.ux), y = Y(i) - along<P>(d, in.uy);
  if (t.delta < 0_c) {  // left: the centre left of the inbound leg
    XR(i) = x + along<P>(radius, in.uy);
    YR(i) = y - along<P>(radius, in.ux);
  } else {
    XR(i) = x - along<P>(radius, in.uy);
    YR(i) = y + along<P>(radius, in.ux);
  }
  return arc_length<P>(radius, t.delta);
}

// IWPVI(i) limited by IWPVMN(i) and, where it is not 0, IWPVMX(i).
template <fixed::policy P>
void limit_speed(fixed::CellBlock stl, int i) {
  using namespace fixed::literals;
  const auto V = fixed::bind_array<P>(stl::IWPVI, stl);
  const auto VMN = fixed::bind_array<P>(stl::IWPVMN, stl);
  const auto VMX = fixed::bind_array<P>(stl::IWPVMX, stl);
  if (V(i).read() < VMN(i).read()) V(i) = VMN(i).read();
  if (!(VMX(i) == 0_c) && VMX(i).read() < V(i).read()) V(i) = VMX(i).read();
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

// Where the list starts, the waypoints where the one before them is, before any other fault: the
// first fault is then the lowest of them, or else the lowest waypoint of another fault.
template <fixed::policy P>
void same_places(fixed::CellBlock stl, int n) {
  using namespace fixed::literals;
  const auto X = fixed::bind_array<P>(stl::IWPXI, stl);
  const auto Y = fixed::bind_array<P>(stl::IWPYI, stl);
  for (int i = 1; i < n; ++i)
    if (X(i + 1) - X(i) == 0_c && Y(i + 1) - Y(i) == 0_c) first_fault<P>(stl, i + 1);
}

// The segment arriving at waypoint i >= 2 along the leg `in`: IWPLI, IWPGI and IWPTI from the
// waypoint before it.
template <fixed::policy P>
void segment(fixed::CellBlock stl, int i, int n, const Leg<P>& in, const PathFt<P>& arc_here) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto L = fixed::bind_array<P>(cell::IWPLI, stl);
  const auto D = fixed::bind_array<P>(cell::IWPDI, stl);
  const auto Z = fixed::bind_array<P>(cell::IWPZI, stl);
  const auto G = fixed::bind_array<P>(cell::IWPGI, stl);
  const auto V = fixed::bind_array<P>(cell::IWPVI, stl);
  const auto T = fixed::bind_array<P>(cell::IWPTI, stl);
  using Time = fixed::value_t<decltype(T(1))>;
  const PathFt<P> prior_arc = arc<P>(stl, i - 1, n);
  const PathFt<P> straight = in.length - D(i - 1).read() - D(i).read();
  if (straight < 0_c) first_fault<P>(stl, i);
  const PathFt<P> run = straight + fixed::relabel<std::ratio<1>, fixed::unit::ft>(fixed::shift_right<1>(prior_arc + arc_here));
  L(i) = L(i - 1) + run;
  G(i) = path_angle<P>(stl, i, Z(i) - Z(i - 1), run);
  if (i == 2) G(1) = G(2).read();
  const auto speeds = V(i - 1) + V(i);
  if (!(0_c < speeds)) {
    first_fault<P>(stl, i);
    T(i) = T(i - 1).read();
    return;
  }
  T(i) = T(i - 1) + fixed::relabel<typename Time::scale, typename Time::unit>((run * kTwiceTenthsPerFtAtKt) / speeds);
}

}  // namespace detail

template <fixed::policy P>
void wpintz(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kWpintz};
  if (!(0_c < fixed::bind<P>(cell::IMODE, stl).read())) return;  // I.C.: set up, not yet flown
  auto IWPVAL = fixed::bind<P>(cell::IWPVAL, stl);
  if (!(IWPVAL == 0_c)) return;  // computed
  const int n = std::min(fixed::bind<P>(cell::INWP, stl).read().counts(), detail::kMaxWaypoints);
  if (n < 2) return;  // no list: nothing to compute, nothing set
  auto IWPNXT = fixed::bind<P>(cell::IWPNXT, stl);
  using Count = fixed::value_t<decltype(IWPNXT)>;
  int done = IWPNXT.read().counts();
  if (done < 0 || done >= n) done = 0;  // a list shortened under way starts again
  if (done == 0) {
    fixed::bind<P>(cell::IWPERR, stl) = 0_c;
    detail::same_places<P>(stl, n);
  }
  const int last = std::min(done + kWaypointsPerFrame, n);
  const auto C = fixed::bind_array<P>(cell::IWPCI, stl);
  detail::Leg<P> in = done > 0 ? detail::leg<P>(stl, done) : detail::Leg<P>{};
  for (int i = done + 1; i <= last; ++i) {
    detail::limit_speed<P>(stl, i);
    const detail::Leg<P> out = i < n ? detail::leg<P>(stl, i) : detail::Leg<P>{};
    if (i < n) {
      const auto X = fixed::bind_array<P>(cell::IWPXI, stl);
      const auto Y = fixed::bind_array<P>(cell::IWPYI, stl);
      C(i) = detail::course<P>(X(i + 1) - X(i), Y(i + 1) - Y(i));
    } else {
      C(n) = C(n - 1).read();
    }
    const detail::PathFt<P> arc = detail::turn<P>(stl, i, n, in, out);
    if (i == 1) fixed::bind_array<P>(cell::IWPLI, stl)(1) = 0_c;
    else detail::segment<P>(stl, i, n, in, arc);
    in = out;
  }
  if (last < n) {
    IWPNXT = Count::from_word(*word::Word::from_int(last));
    return;
  }
  IWPNXT = 0_c;
  IWPVAL = set_discrete<fixed::value_t<decltype(IWPVAL)>>();
}

SHARP_NEWFI_EXTERN(wpintz);

}  // namespace sharp::avionics_fixed
