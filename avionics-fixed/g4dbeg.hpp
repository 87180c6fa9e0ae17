#pragma once
// G4DBEG, the 4D guidance (section 3.3 (3)), in NEWFI form: the path following against WPINTZ's
// trajectory every frame, the phantom every 10 s and the speed command five times a second;
// docs/guidance.md "G4DBEG" gives the laws, the scales and the choices.
//
// In operate, once IWPVAL is set with IWPERR clear and INWP >= 2, every frame:
//   first     IG4WP = W = ICP where 2 <= ICP <= N, else 2 (the line arriving at waypoint W), IG4TIM =
//             2 IWPTI(1), IG4CNT = 0;
//   segment   the line arriving at i runs from WP(i-1) + IWPDI(i-1) u to WP(i) - IWPDI(i) u, u the
//             leg's unit vector at 2**15 (WPINTZ's leg()); A = (P - WP(i-1)) . u - IWPDI(i-1) along it,
//             the arc at i about (IWPXRI, IWPYRI) sweeps THETA = the angle from the entry radius to
//             P's, in the turn's sense (ATAN2 as WPINTZ's courses). Sequencing: the line passes to the
//             arc where A reaches its straight part, the arc to the next line where THETA reaches
//             |TURN| (a turn of 0 at once); the last line is never left;
//   errors    IG4EY = (P - WP(i-1)) x u on a line, +-(R - |P - C|) on an arc (+ right);
//             IG4SAC = the line's start station + A, or IWPLI(i) - ARC/2 + R THETA / 20626;
//             IG4EH = IHNAV - h_ref(IG4SAC), h_ref linear between the stations (IWPZI at IWPLI);
//             IG4PSR = IWPCI(i-1) on a line, + THETA in the turn's sense on an arc;
//             IG4PHR = 0 on a line, +-ATAN(V**2/(g R)) on an arc, V = IVGNAV (V**2 / 8 / R at 1250 per
//             ft/s**2 over g = 40218 counts: ATAN2 as the courses);
//   phantom   where IG4CNT = 0 (every 200 frames, 10 s): k with IWPTI(k-1) <= t < IWPTI(k), t =
//             IG4TIM/2; F = (t - IWPTI(k-1)) / (IWPTI(k) - IWPTI(k-1)) at 2**15; IG4SPH = IWPLI(k-1) +
//             (DL F) (2 V1 + DV F) / (V1 + V2) and IG4VR = V1 + DV F (constant acceleration, as the
//             schedule); before IWPTI(1) waypoint 1, after IWPTI(N) the last;
//   speed     where IG4CNT is a multiple of 4 (every 4th frame, five times a second): IG4SRF =
//             IG4SPH + (IG4VR IG4CNT / 2**5) x 3540 / 2**17 (1.68781 ft/s per kt / 100 / 20 frames per s),
//             IG4DS = IG4SAC - IG4SRF, IG4VC = IG4VR - IG4DS x 64715 / 2**16 (K_s = 1/60 1/s: 0.98748
//             counts of 100 per kt per ft), limited to IWPVMN(i) below and IWPVMX(i) above (0: none);
//   arrival   where IG4CNT = 0, after the speed law: IG4DT = IG4DS x 1185 / (2 IG4VR) (WPINTZ's
//             1185), IG4ETA = IWPTI(IG4WP) - IG4DT, IG4ETL = IWPTI(INWP) - IG4DT;
//   capture   in the first frame, after the segment, where 2 <= ICP <= N: IG4TIM = 2 IWPTI(W-1) -
//             (IWPLI(W-1) - IG4SAC) x 1185 / IWPVI(W-1) where IWPVI(W-1) > 0 (the phantom at the aircraft's
//             station at W-1's speed); IG4CPF set where ICP is not 0 and the aircraft is not on the line
//             arriving at W (ICP not 2..N, or sequenced on) with A + IWPDI(W-1) <= -1000 (section 4.2's
//             rule: 1000 ft plus the line's length behind W), else clear;
//   clock     IG4TIM + 1, IG4CNT + 1 modulo 200.

#include <algorithm>
#include <ratio>
#include <type_traits>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/guidance.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"
#include "word/word.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kG4dbeg{"G4DBEG"};

namespace g4 {

using detail::Course;
using detail::PathFt;
using detail::Ratio15;
using detail::square_root;
using detail::within_half_turn;

inline constexpr int kPhantomFrames = 200;  // 10 s
inline constexpr int kSpeedFrames = 4;      // 5 times a second
inline constexpr int kCaptureLeadFt = 1000;  // section 4.2: 1000 ft behind the segment's start
// K_s = 1/60 1/s: 0.98748 counts of 100 per kt per ft, 64715 / 2**16.
inline constexpr fixed::Constant<64715> kSpeedGain{};

template <fixed::policy P>
struct Position {
  PathFt<P> x{}, y{};
};

// IXNAV, IYNAV (1/4 per ft) at the waypoints' 1 per ft.
template <fixed::policy P>
Position<P> aircraft(fixed::CellBlock stl) {
  return {fixed::rescale<std::ratio<1>>(fixed::bind<P>(stl::IXNAV, stl).read()),
          fixed::rescale<std::ratio<1>>(fixed::bind<P>(stl::IYNAV, stl).read())};
}

// The turn at waypoint i of n, + right (0 at the ends).
template <fixed::policy P>
Course<P> turn_angle(fixed::CellBlock stl, int i, int n) {
  if (i <= 1 || i >= n) return Course<P>{};
  const auto C = fixed::bind_array<P>(stl::IWPCI, stl);
  return within_half_turn(C(i) - C(i - 1));
}

// R x an angle at 360 per deg: the arc's length.
template <fixed::policy P>
PathFt<P> arc_of(const PathFt<P>& radius, const Course<P>& angle) {
  using namespace fixed::literals;
  return fixed::relabel<std::ratio<1>, fixed::unit::ft>((radius * angle) / 20626_c);
}

// Where the aircraft is on one segment.
template <fixed::policy P>
struct OnSegment {
  PathFt<P> cross{}, station{}, along{};  // along: a line's A
  Course<P> course{}, swept{};            // swept: the arc's THETA
  bool past_end = false;
};

template <fixed::policy P>
OnSegment<P> on_line(fixed::CellBlock stl, int i, int n, const Position<P>& p) {
  using namespace fixed::literals;
  const auto X = fixed::bind_array<P>(stl::IWPXI, stl);
  const auto Y = fixed::bind_array<P>(stl::IWPYI, stl);
  const auto D = fixed::bind_array<P>(stl::IWPDI, stl);
  const auto L = fixed::bind_array<P>(stl::IWPLI, stl);
  const auto R = fixed::bind_array<P>(stl::IWPRI, stl);
  const detail::Leg<P> leg = detail::leg<P>(stl, i - 1);
  const PathFt<P> dx = p.x - X(i - 1), dy = p.y - Y(i - 1);
  const PathFt<P> along = fixed::narrow(fixed::shift_right<15>(dx * leg.ux + dy * leg.uy)) - D(i - 1);
  const PathFt<P> straight = leg.length - D(i - 1) - D(i);
  OnSegment<P> o;
  o.cross = fixed::narrow(fixed::shift_right<15>(dy * leg.ux - dx * leg.uy));
  o.along = along;
  const PathFt<P> half_arc = fixed::relabel<std::ratio<1>, fixed::unit::ft>(
      fixed::shift_right<1>(arc_of<P>(R(i - 1).read(), abs(turn_angle<P>(stl, i - 1, n)))));
  o.station = L(i - 1) + half_arc + along;
  o.course = fixed::bind_array<P>(stl::IWPCI, stl)(i - 1).read();
  o.past_end = i < n && !(along < straight);
  return o;
}

template <fixed::policy P>
OnSegment<P> on_arc(fixed::CellBlock stl, int i, int n, const Position<P>& p) {
  using namespace fixed::literals;
  using A = Course<P>;
  const A delta = turn_angle<P>(stl, i, n);
  const bool right = !(delta < 0_c);
  const PathFt<P> radius = fixed::bind_array<P>(stl::IWPRI, stl)(i).read();
  const PathFt<P> rx = p.x - fixed::bind_array<P>(stl::IWPXRI, stl)(i), ry = p.y - fixed::bind_array<P>(stl::IWPYRI, stl)(i);
  const A in = fixed::bind_array<P>(stl::IWPCI, stl)(i - 1).read();
  const A quarter = A::template from_counts<90 * 360>();
  // The entry radius points from the centre away from the turn: 90 deg left of the course arriving
  // for a right turn.
  const A entry = within_half_turn(right ? in - quarter : in + quarter);
  const A angle = within_half_turn(detail::course<P>(rx, ry) - entry);
  OnSegment<P> o;
  o.swept = right ? angle : -angle;
  const PathFt<P> distance = square_root<PathFt<P>>(rx * rx + ry * ry);
  o.cross = right ? radius - distance : distance - radius;
  const PathFt<P> half_arc =
      fixed::relabel<std::ratio<1>, fixed::unit::ft>(fixed::shift_right<1>(arc_of<P>(radius, abs(delta))));
  o.station = fixed::bind_array<P>(stl::IWPLI, stl)(i) - half_arc + arc_of<P>(radius, o.swept);
  o.course = within_half_turn(right ? in + o.swept : in - o.swept);
  o.past_end = delta == 0_c || !(o.swept < abs(delta));
  return o;
}

// The active segment after sequencing, and the aircraft on it.
template <fixed::policy P>
OnSegment<P> follow(fixed::CellBlock stl, int n, const Position<P>& p) {
  using namespace fixed::literals;
  auto IG4WP = fixed::bind<P>(stl::IG4WP, stl);
  auto IG4ARC = fixed::bind<P>(stl::IG4ARC, stl);
  using Count = fixed::value_t<decltype(IG4WP)>;
  using Discrete = fixed::value_t<decltype(IG4ARC)>;
  int i = std::clamp(IG4WP.read().counts(), 2, n);
  bool arc = !(IG4ARC == 0_c) && i < n;
  OnSegment<P> o = arc ? on_arc<P>(stl, i, n, p) : on_line<P>(stl, i, n, p);
  while (o.past_end) {  // each step moves on by one segment; the last line is never past its end
    if (arc) {
      ++i;
      arc = false;
    } else {
      arc = true;
    }
    o = arc ? on_arc<P>(stl, i, n, p) : on_line<P>(stl, i, n, p);
  }
  IG4WP = Count::from_word(*word::Word::from_int(i));
  IG4ARC = arc ? set_discrete<Discrete>() : Discrete{};
  return o;
}

// h_ref at a station: linear between the stations IWPLI with the heights IWPZI.
template <fixed::policy P, class H>
H reference_height(fixed::CellBlock stl, int n, const PathFt<P>& s) {
  using namespace fixed::literals;
  const auto L = fixed::bind_array<P>(stl::IWPLI, stl);
  const auto Z = fixed::bind_array<P>(stl::IWPZI, stl);
  if (!(L(1).read() < s)) return Z(1).read();
  int k = 2;
  while (k < n && !(s < L(k).read())) ++k;
  if (!(s < L(k).read())) return Z(n).read();
  const PathFt<P> run = L(k) - L(k - 1), into = s - L(k - 1);
  return Z(k - 1) + fixed::relabel<typename H::scale, typename H::unit>(((Z(k) - Z(k - 1)) * into) / run);
}

// IG4PHR on an arc: ATAN(V**2 / (g R)) in the turn's sense.
template <fixed::policy P>
Course<P> reference_bank(fixed::CellBlock stl, int i, int n) {
  using namespace fixed::literals;
  const Course<P> delta = turn_angle<P>(stl, i, n);
  const PathFt<P> radius = fixed::bind_array<P>(stl::IWPRI, stl)(i).read();
  if (!(0_c < radius)) return Course<P>{};
  const auto v = fixed::bind<P>(stl::IVGNAV, stl).read();
  // V**2 / 8 over R fits a word to 250 ft/s on the 795 ft of the smallest radius the reader accepts.
  const auto centripetal = fixed::shift_right<3>(v * v) / radius;  // 1250 per ft/s**2
  using Acceleration = std::remove_cvref_t<decltype(centripetal)>;
  const Course<P> bank = detail::course<P>(Acceleration::template from_counts<40218>(), centripetal);
  return delta < 0_c ? -bank : bank;
}

template <fixed::policy P>
OnSegment<P> path_following(fixed::CellBlock stl, int n) {
  using namespace fixed::literals;
  const OnSegment<P> o = follow<P>(stl, n, aircraft<P>(stl));
  fixed::bind<P>(stl::IG4EY, stl) = o.cross;
  fixed::bind<P>(stl::IG4SAC, stl) = o.station;
  fixed::bind<P>(stl::IG4PSR, stl) = o.course;
  auto IHNAV = fixed::bind<P>(stl::IHNAV, stl);
  using H = fixed::value_t<decltype(IHNAV)>;
  fixed::bind<P>(stl::IG4EH, stl) = IHNAV - reference_height<P, H>(stl, n, o.station);
  const bool arc = !(fixed::bind<P>(stl::IG4ARC, stl) == 0_c);
  fixed::bind<P>(stl::IG4PHR, stl) =
      arc ? reference_bank<P>(stl, fixed::bind<P>(stl::IG4WP, stl).read().counts(), n) : Course<P>{};
  return o;
}

// The first frame of a capture of waypoint w: the clock with the phantom at the aircraft's station, and
// whether the aircraft meets the report's rule (on the line arriving at w, 1000 ft behind its start).
template <fixed::policy P>
bool capture(fixed::CellBlock stl, int w, const OnSegment<P>& o) {
  using namespace fixed::literals;
  const auto T = fixed::bind_array<P>(stl::IWPTI, stl);
  const auto speed = fixed::bind_array<P>(stl::IWPVI, stl)(w - 1).read();
  if (0_c < speed) {
    auto IG4TIM = fixed::bind<P>(stl::IG4TIM, stl);
    using Clock = fixed::value_t<decltype(IG4TIM)>;
    const PathFt<P> behind = fixed::bind_array<P>(stl::IWPLI, stl)(w - 1) - o.station;
    IG4TIM = fixed::relabel<typename Clock::scale, typename Clock::unit>(fixed::shift_left<1>(T(w - 1).read())) -
             fixed::relabel<typename Clock::scale, typename Clock::unit>((behind * kTwiceTenthsPerFtAtKt) / speed);
  }
  const bool on_it = fixed::bind<P>(stl::IG4WP, stl).read().counts() == w && fixed::bind<P>(stl::IG4ARC, stl) == 0_c;
  const PathFt<P> lead = PathFt<P>::template from_counts<kCaptureLeadFt>();
  return on_it && !(-lead < o.along + fixed::bind_array<P>(stl::IWPDI, stl)(w - 1));
}

// The phantom from the schedule at the time IG4TIM: IG4SPH and IG4VR.
template <fixed::policy P>
void phantom(fixed::CellBlock stl, int n) {
  using namespace fixed::literals;
  const auto T = fixed::bind_array<P>(stl::IWPTI, stl);
  const auto L = fixed::bind_array<P>(stl::IWPLI, stl);
  const auto V = fixed::bind_array<P>(stl::IWPVI, stl);
  using Time = fixed::value_t<decltype(T(1))>;
  auto IG4SPH = fixed::bind<P>(stl::IG4SPH, stl);
  auto IG4VR = fixed::bind<P>(stl::IG4VR, stl);
  const Time t = fixed::relabel<typename Time::scale, typename Time::unit>(
      fixed::shift_right<1>(fixed::bind<P>(stl::IG4TIM, stl).read()));
  if (t < T(1).read()) {
    IG4SPH = L(1).read();
    IG4VR = V(1).read();
    return;
  }
  int k = 2;
  while (k < n && !(t < T(k).read())) ++k;
  if (!(t < T(k).read())) {
    IG4SPH = L(n).read();
    IG4VR = V(n).read();
    return;
  }
  using R = Ratio15<P>;
  const R f = fixed::relabel<std::ratio<32768>, fixed::unit::one>(((t - T(k - 1)) * 32768_c) / (T(k) - T(k - 1)));
  const auto dv = fixed::narrow(fixed::shift_right<15>((V(k) - V(k - 1)) * f));
  const PathFt<P> run = fixed::narrow(fixed::shift_right<15>((L(k) - L(k - 1)) * f));
  const auto weight = V(k - 1) + V(k - 1) + dv;
  IG4SPH = L(k - 1) + fixed::relabel<std::ratio<1>, fixed::unit::ft>((run * weight) / (V(k - 1) + V(k)));
  IG4VR = V(k - 1) + dv;
}

// IG4SRF, IG4DS and the speed command IG4VC, limited by the active waypoint's window.
template <fixed::policy P>
void speed_command(fixed::CellBlock stl) {
  using namespace fixed::literals;
  auto IG4VR = fixed::bind<P>(stl::IG4VR, stl);
  auto IG4SRF = fixed::bind<P>(stl::IG4SRF, stl);
  auto IG4DS = fixed::bind<P>(stl::IG4DS, stl);
  auto IG4VC = fixed::bind<P>(stl::IG4VC, stl);
  using Speed = fixed::value_t<decltype(IG4VC)>;
  const auto elapsed = fixed::bind<P>(stl::IG4CNT, stl).read();
  // 1.68781 ft/s per kt / 100 / 20 frames per s = 3540 / 2**22 ft per count and frame.
  // V x frames / 2**5 fits a word to 200 kt over the 199 frames.
  const auto product = fixed::narrow(fixed::shift_right<5>(IG4VR.read() * elapsed));
  IG4SRF = fixed::bind<P>(stl::IG4SPH, stl) +
           fixed::relabel<std::ratio<1>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<17>(product * 3540_c)));
  IG4DS = fixed::bind<P>(stl::IG4SAC, stl) - IG4SRF;
  Speed command = IG4VR - fixed::relabel<typename Speed::scale, typename Speed::unit>(
                              fixed::narrow(fixed::shift_right<16>(IG4DS.read() * kSpeedGain)));
  const int i = fixed::bind<P>(stl::IG4WP, stl).read().counts();
  const Speed low = fixed::bind_array<P>(stl::IWPVMN, stl)(i).read(), high = fixed::bind_array<P>(stl::IWPVMX, stl)(i).read();
  if (command < low) command = low;
  if (!(high == 0_c) && high < command) command = high;
  IG4VC = command;
}

// The time error and the times of arrival, at the phantom's update.
template <fixed::policy P>
void arrival(fixed::CellBlock stl, int n) {
  using namespace fixed::literals;
  const auto T = fixed::bind_array<P>(stl::IWPTI, stl);
  using Time = fixed::value_t<decltype(T(1))>;
  const auto speed = fixed::bind<P>(stl::IG4VR, stl).read();
  if (!(0_c < speed)) return;
  auto IG4DT = fixed::bind<P>(stl::IG4DT, stl);
  IG4DT = fixed::relabel<typename Time::scale, typename Time::unit>((fixed::bind<P>(stl::IG4DS, stl).read() * kTwiceTenthsPerFtAtKt) /
                                                                    (speed + speed));
  fixed::bind<P>(stl::IG4ETA, stl) = T(fixed::bind<P>(stl::IG4WP, stl).read().counts()) - IG4DT;
  fixed::bind<P>(stl::IG4ETL, stl) = T(n) - IG4DT;
}

}  // namespace g4

template <fixed::policy P>
void g4dbeg(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kG4dbeg};
  if (!(0_c < fixed::bind<P>(cell::IMODE, stl).read())) return;
  if (fixed::bind<P>(cell::IWPVAL, stl) == 0_c || !(fixed::bind<P>(cell::IWPERR, stl) == 0_c)) return;
  const int n = std::min(fixed::bind<P>(cell::INWP, stl).read().counts(), detail::kMaxWaypoints);
  if (n < 2) return;
  auto IG4WP = fixed::bind<P>(cell::IG4WP, stl);
  auto IG4TIM = fixed::bind<P>(cell::IG4TIM, stl);
  auto IG4CNT = fixed::bind<P>(cell::IG4CNT, stl);
  using Count = fixed::value_t<decltype(IG4CNT)>;
  using Clock = fixed::value_t<decltype(IG4TIM)>;
  const bool first = IG4WP == 0_c;  // the first frame of the 4D guidance
  const int asked = fixed::bind<P>(cell::ICP, stl).read().counts();
  const bool captured = asked >= 2 && asked <= n;
  if (first) {
    IG4WP = fixed::value_t<decltype(IG4WP)>::from_word(*word::Word::from_int(captured ? asked : 2));
    fixed::bind<P>(cell::IG4ARC, stl) = 0_c;
    IG4TIM = fixed::relabel<typename Clock::scale, typename Clock::unit>(
        fixed::shift_left<1>(fixed::bind_array<P>(cell::IWPTI, stl)(1).read()));
    IG4CNT = 0_c;
  }
  const g4::OnSegment<P> o = g4::path_following<P>(stl, n);
  if (first) {
    auto IG4CPF = fixed::bind<P>(cell::IG4CPF, stl);
    using Discrete = fixed::value_t<decltype(IG4CPF)>;
    const bool met = captured && g4::capture<P>(stl, asked, o);
    IG4CPF = asked != 0 && !met ? set_discrete<Discrete>() : Discrete{};
  }
  const int frames = IG4CNT.read().counts();
  if (frames == 0) g4::phantom<P>(stl, n);
  if (frames % g4::kSpeedFrames == 0) g4::speed_command<P>(stl);
  if (frames == 0) g4::arrival<P>(stl, n);
  IG4TIM = IG4TIM + Clock::template from_counts<1>();
  IG4CNT = frames + 1 < g4::kPhantomFrames ? IG4CNT + Count::template from_counts<1>() : Count{};
}

SHARP_NEWFI_EXTERN(g4dbeg);

}  // namespace sharp::avionics_fixed
