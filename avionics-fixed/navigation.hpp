#pragma once
// The MLS position solution SBLGSN, the TACAN position and the navaid validity and selection VLDNAV
// (MLSTRY, TACTRY) in NEWFI form (reconstruction after section 5.2 (1)-(3), section 3.3 (6) and
// gnc-notes C2-C4; docs/navigation.md).
//
// SBLGSN, with the azimuth (AZ) and DME valid, on the elevation function TESXAN selected (navcom.hpp):
// EL2 or EL3, its angle ELSEL, flag ELSVL and site XELS YELS HELS, written HMEL etc. below. Counts of
// 1/4 ft relative to the AZ/DME site; the angles' tangents at 2**16 per unit (TANGNT: a 9th-order odd
// series, the angle limited to 45 deg):
//   TE      = tan EL when EL is valid, else 0
//   D       = height above the DME site where the elevation line reaches x = XMAZ
//             (HMEL - HMAZ + TE (XMEL - XMAZ)); with EL not valid the held height HMLS - HMAZ
//   A       = 1 + TA**2 + TE**2,  B = D TE,  C = D**2 - R**2
//   X_R     = (B - SQRT(B**2 - AC)) / A         the approach-side root of A X**2 - 2 B X + C = 0
//   XMLS    = XMAZ + X_R,  YMLS = YMAZ - X_R TA   (planar azimuth: tan AZ = right / forward)
//   HMLS    = HMEL + TE SQRT((XMEL - XMLS)**2 + (YMEL - YMLS)**2)    only with EL valid
//   IDS14   = EL valid
// Two scalings of B**2 - AC (section 5.2 (3)):
//   historical: C scaled 2**-15 into a word, A C and B**2 at that scale, the square root of it
//               scaled 2**-6 (SQRT(8 (B**2 - AC) 2**-15) = SQRT(B**2 - AC) / 64): `sblgsn_historical`;
//   corrected:  B**2 + (R A) R - (D A) D in the 36-bit accumulator, every partial product at full
//               count resolution, its root to the count: `sblgsn`, the one the listing implements.
//
// TACAN, with the bearing and range valid (IDS12, IDS13 clear): the bearing from the runway axis
// BETA = TCBRG - RWHDG (to +-180 deg), SINCOS of it (a 9th- and 10th-order series on 0..90 deg at
// 2**15, by quadrant), the horizontal range TCHOR = SQRT(TCRNG**2 - (HCG - HTAC)**2) with both in
// counts of 16 ft (within SQRT's domain to 86 nmi), XTCN = XTAC + TCHOR COS BETA,
// YTCN = YTAC + TCHOR SIN BETA.
//
// VLDNAV: calls MLSTRY (MLSOK = AZ and DME valid; MLSTM counts the frames since, to MLSDL) and TACTRY
// (TACOK = neither IDS12 nor IDS13), routines of their own, then NAVSL = 2 (MLS) once MLSTM has reached MLSDL, else 1 with
// TACOK, else 4 (VOR/DME) with VORTRY's VOROK (vor.hpp), else 0 with the dead-reckoning flag DRFLG.

#include <cstdint>
#include <ratio>
#include <utility>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"
#include "word/word.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kSblgsn{"SBLGSN"};
inline constexpr fixed::Routine kSblgsnHistorical{"SBLGSN (historical scaling)"};
inline constexpr fixed::Routine kVldnav{"VLDNAV"};
inline constexpr fixed::Routine kTacanRoutine{"TACAN"};
inline constexpr fixed::Routine kMlstry{"MLSTRY"};  // navrest: MLSTRY and TACTRY, routines VLDNAV calls
inline constexpr fixed::Routine kTactry{"TACTRY"};

// The selected navaid, INAVSL.
inline constexpr int kDeadReckoning = 0;
inline constexpr int kTacan = 1;
inline constexpr int kMls = 2;
inline constexpr int kIls = 3;  // nav-ils: while IILSSL selects it and VHFILS finds it usable (ils.hpp)
inline constexpr int kVorDme = 4;  // vor: with VORTRY's IVOROK, when neither MLS nor TACAN (vor.hpp)

// SQRT's domain: the argument below 2**31, so that the first Newton step from 65535 stays in a word.
inline constexpr std::int64_t kSqrtLimit = std::int64_t{1} << 31;
inline constexpr std::int32_t kSqrtMax = (1 << 17) - 1;

// The integer square root the listing's SQRT computes: Newton's y = (y + N/y)/2 from 65535 until it
// no longer decreases (floor(sqrt(N))), then rounded (y + 1 when N - y**2 > y, sqrt(N) >= y + 1/2),
// so that the solution's roots carry no bias; 0 for N <= 0. Every quotient and sum fits the 1819A's
// 17 bits for N < 2**31; beyond, the result is the word's largest value (the listing's SQRTOV).
constexpr std::int32_t integer_sqrt(std::int64_t n) {
  if (n <= 0) return 0;
  if (n >= kSqrtLimit) return kSqrtMax;
  std::int64_t y = 65535;
  for (;;) {
    const std::int64_t next = (y + n / y) / 2;
    if (next >= y) break;
    y = next;
  }
  if (n - y * y > y) ++y;
  return static_cast<std::int32_t>(y);
}

namespace detail {

template <fixed::policy P>
using Ratio16 = fixed::Scaled<std::ratio<65536>, fixed::unit::one, P>;  // 2**16 per unit
template <fixed::policy P>
using Distance = stl::quantity_t<stl::IXMLS>::with_policy<P>;  // 1/4 per ft
template <fixed::policy P>
using Height = stl::quantity_t<stl::IHMLS>::with_policy<P>;  // 4 per ft

// SQRT of a 36-bit value of squared counts: counts of the same scale.
template <class R, class W>
R square_root(const W& squared) {
  return R::from_word(*word::Word::from_int(integer_sqrt(squared.counts())));
}

// TANGNT: tan of an angle at 360 per deg, limited to 45 deg, at 2**16 per unit.
template <fixed::policy P, class Angle>
Ratio16<P> tangent(const Angle& angle) {
  using namespace fixed::literals;
  using R = Ratio16<P>;
  const Angle x_deg = limited(angle, Angle::template from_counts<45 * 360>());
  // 360 x 57.2958 = 20626 counts per rad: x in rad at 2**16.
  const R x = fixed::relabel<std::ratio<65536>, fixed::unit::one>((x_deg * 65536_c) / 20626_c);
  const R s = fixed::narrow(fixed::shift_right<16>(x * x));
  // 1 + s/3 + 2s**2/15 + 17s**3/315 + 62s**4/2835, by Horner at 2**16.
  R p = fixed::narrow(fixed::shift_right<16>(s * R::template from_counts<1433>())) + R::template from_counts<3537>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<8738>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<21845>();
  p = fixed::narrow(fixed::shift_right<16>(s * p)) + R::template from_counts<65536>();
  return fixed::narrow(fixed::shift_right<16>(x * p));
}

// A height at 4 per ft as a distance at 1/4 per ft (RSHAL 4, toward zero).
template <fixed::policy P, class H>
Distance<P> as_distance(const H& height) {
  return fixed::rescale<std::ratio<1, 4>>(height);
}

// A distance times a ratio at 2**16: a distance.
template <fixed::policy P, class X>
Distance<P> times_ratio(const X& distance, const Ratio16<P>& ratio) {
  return fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<16>(distance * ratio)));
}

// The terms of the quadratic: A, D and B into their cells; returns whether EL2 is used.
template <fixed::policy P>
bool quadratic_terms(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using R = Ratio16<P>;
  const bool elevation = !(fixed::bind<P>(cell::IELSVL, stl) == 0_c);
  auto ITANAZ = fixed::bind<P>(cell::ITANAZ, stl);
  auto ITANEL = fixed::bind<P>(cell::ITANEL, stl);
  ITANAZ = tangent<P>(fixed::bind<P>(cell::IAZMLS, stl).read());
  if (elevation)
    ITANEL = tangent<P>(fixed::bind<P>(cell::IELSEL, stl).read());
  else
    ITANEL = 0_c;
  const R ta = ITANAZ.read(), te = ITANEL.read();
  fixed::bind<P>(cell::ISBA, stl) = fixed::narrow(fixed::shift_right<16>(ta * ta)) +
                                    fixed::narrow(fixed::shift_right<16>(te * te)) + R::template from_counts<65536>();
  const auto IHMAZ = fixed::bind<P>(cell::IHMAZ, stl);
  auto ISBD = fixed::bind<P>(cell::ISBD, stl);
  if (elevation) {
    const auto run = fixed::bind<P>(cell::IXELS, stl) - fixed::bind<P>(cell::IXMAZ, stl);
    ISBD = as_distance<P>(fixed::bind<P>(cell::IHELS, stl) - IHMAZ) + times_ratio<P>(run, te);
  } else {
    ISBD = as_distance<P>(fixed::bind<P>(cell::IHMLS, stl) - IHMAZ);
  }
  fixed::bind<P>(cell::ISBB, stl) = times_ratio<P>(ISBD.read(), te);
  return elevation;
}

// X_R = (B - S)/A, then the position; the height from EL2 when it is used.
template <fixed::policy P>
void position(fixed::CellBlock stl, const Distance<P>& root, bool elevation) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto B = fixed::bind<P>(cell::ISBB, stl).read();
  const auto A = fixed::bind<P>(cell::ISBA, stl).read();
  const Distance<P> xr = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(((B - root) * 65536_c) / A);
  auto IXMLS = fixed::bind<P>(cell::IXMLS, stl);
  auto IYMLS = fixed::bind<P>(cell::IYMLS, stl);
  IXMLS = fixed::bind<P>(cell::IXMAZ, stl) + xr;
  IYMLS = fixed::bind<P>(cell::IYMAZ, stl) - times_ratio<P>(xr, fixed::bind<P>(cell::ITANAZ, stl).read());
  auto IDS14 = fixed::bind<P>(cell::IDS14, stl);
  if (!elevation) {
    IDS14 = 0_c;
    return;
  }
  IDS14 = set_discrete<fixed::value_t<decltype(IDS14)>>();
  const auto dx = fixed::bind<P>(cell::IXELS, stl) - IXMLS;
  const auto dy = fixed::bind<P>(cell::IYELS, stl) - IYMLS;
  const auto horizontal = square_root<Distance<P>>(dx * dx + dy * dy);
  // (1/4 per ft) x 2**16, by 2**12: 4 per ft.
  const auto rise = fixed::relabel<std::ratio<4>, fixed::unit::ft>(
      fixed::narrow(fixed::shift_right<12>(horizontal * fixed::bind<P>(cell::ITANEL, stl).read())));
  fixed::bind<P>(cell::IHMLS, stl) = fixed::bind<P>(cell::IHELS, stl) + rise;
}

template <fixed::policy P>
using Ratio15 = fixed::Scaled<std::ratio<32768>, fixed::unit::one, P>;  // 2**15 per unit

// 1 - S T / K at 2**15: one factor of a nested series.
template <fixed::policy P, int K>
Ratio15<P> series_factor(const Ratio15<P>& s, const Ratio15<P>& t) {
  return Ratio15<P>::template from_counts<32768>() -
         fixed::relabel<std::ratio<32768>, fixed::unit::one>(fixed::shift_right<15>(s * t) / fixed::Constant<K>{});
}

// sin and cos of an angle of 0..90 deg at 360 per deg, at 2**15:
// sin x = x (1 - s/6 (1 - s/20 (1 - s/42 (1 - s/72)))), cos x = 1 - s/2 (1 - s/12 (1 - s/30 (1 - s/56
// (1 - s/90)))), s = x**2.
template <fixed::policy P, class Angle>
std::pair<Ratio15<P>, Ratio15<P>> quadrant_sincos(const Angle& angle) {
  using namespace fixed::literals;
  using R = Ratio15<P>;
  const R x = fixed::relabel<std::ratio<32768>, fixed::unit::one>((angle * 32768_c) / 20626_c);
  const R s = fixed::narrow(fixed::shift_right<15>(x * x));
  R t = R::template from_counts<32768>();
  t = series_factor<P, 72>(s, t);
  t = series_factor<P, 42>(s, t);
  t = series_factor<P, 20>(s, t);
  t = series_factor<P, 6>(s, t);
  const R sine = fixed::narrow(fixed::shift_right<15>(x * t));
  R c = R::template from_counts<32768>();
  c = series_factor<P, 90>(s, c);
  c = series_factor<P, 56>(s, c);
  c = series_factor<P, 30>(s, c);
  c = series_factor<P, 12>(s, c);
  c = series_factor<P, 2>(s, c);
  return {sine, c};
}

// SINCOS of an angle of -180..180 deg: the quadrant's, signed.
template <fixed::policy P, class Angle>
std::pair<Ratio15<P>, Ratio15<P>> sincos(const Angle& angle) {
  using namespace fixed::literals;
  const Angle a = abs(angle);
  const Angle right = Angle::template from_counts<90 * 360>();
  const bool obtuse = right < a;
  auto [sine, cosine] = quadrant_sincos<P>(obtuse ? Angle::template from_counts<180 * 360>() - a : a);
  if (obtuse) cosine = -cosine;
  if (angle < 0_c) sine = -sine;
  return {sine, cosine};
}

// An angle at 360 per deg brought to -180..180 deg by one turn.
template <class Angle>
Angle within_half_turn(const Angle& angle) {
  const Angle half = Angle::template from_counts<180 * 360>();
  const Angle turn = Angle::template from_counts<360 * 360>();
  if (half < angle) return angle - turn;
  if (angle < -half) return angle + turn;
  return angle;
}

template <fixed::policy P>
bool mls_usable(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  return !(fixed::bind<P>(cell::IAZVAL, stl) == 0_c) && !(fixed::bind<P>(cell::IDMVAL, stl) == 0_c);
}

}  // namespace detail

// The corrected scaling: B**2 - AC = B**2 + (R A) R - (D A) D in the accumulator.
template <fixed::policy P>
void sblgsn(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  using detail::Distance;
  const fixed::RoutineScope<P> routine{kSblgsn};
  if (!detail::mls_usable<P>(stl)) return;
  const bool elevation = detail::quadratic_terms<P>(stl);
  const auto A = fixed::bind<P>(cell::ISBA, stl).read();
  const auto B = fixed::bind<P>(cell::ISBB, stl).read();
  const auto D = fixed::bind<P>(cell::ISBD, stl).read();
  const auto R = fixed::bind<P>(cell::IDMMLS, stl).read();
  const auto ar = detail::times_ratio<P>(R, A);
  const auto ad = detail::times_ratio<P>(D, A);
  auto ISBS = fixed::bind<P>(cell::ISBS, stl);
  ISBS = detail::square_root<Distance<P>>(B * B + ar * R - ad * D);
  detail::position<P>(stl, ISBS.read(), elevation);
}

// The historical scaling of section 5.2 (3): C and B**2 at 2**-15 in words, the root at 2**-6.
template <fixed::policy P>
void sblgsn_historical(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  using detail::Distance;
  const fixed::RoutineScope<P> routine{kSblgsnHistorical};
  if (!detail::mls_usable<P>(stl)) return;
  const bool elevation = detail::quadratic_terms<P>(stl);
  using Squared = stl::quantity_t<cell::ISBC>::with_policy<P>;
  using Root = stl::quantity_t<cell::ISBS6>::with_policy<P>;
  const auto A = fixed::bind<P>(cell::ISBA, stl).read();
  const auto B = fixed::bind<P>(cell::ISBB, stl).read();
  const auto D = fixed::bind<P>(cell::ISBD, stl).read();
  const auto R = fixed::bind<P>(cell::IDMMLS, stl).read();
  auto ISBC = fixed::bind<P>(cell::ISBC, stl);
  ISBC = fixed::relabel<typename Squared::scale, fixed::unit::one>(fixed::narrow(fixed::shift_right<15>(D * D - R * R)));
  const Squared b2 = fixed::relabel<typename Squared::scale, fixed::unit::one>(fixed::narrow(fixed::shift_right<15>(B * B)));
  const Squared ac = fixed::relabel<typename Squared::scale, fixed::unit::one>(
      fixed::narrow(fixed::shift_right<16>(A * ISBC.read())));
  auto ISBS6 = fixed::bind<P>(cell::ISBS6, stl);
  ISBS6 = detail::square_root<Root>(fixed::shift_left<3>(fixed::widen(b2 - ac)));
  const Distance<P> root = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::shift_left<6>(ISBS6.read()));
  detail::position<P>(stl, root, elevation);
}

namespace detail {

// The cells of one bearing-and-range station's position solution (gnc-notes C3): TACAN's, and
// VORDME's (vor.hpp), which has the same scales.
struct StationCells {
  const decltype(stl::ITCBRG)& bearing;  // from the station, from magnetic north
  const decltype(stl::ITCRNG)& range;    // slant
  const decltype(stl::IXTAC)& x_station;
  const decltype(stl::IYTAC)& y_station;
  const decltype(stl::IHTAC)& h_station;
  const decltype(stl::ITCSIN)& sine;
  const decltype(stl::ITCCOS)& cosine;
  const decltype(stl::ITCHOR)& horizontal;
  const decltype(stl::IXTCN)& x_fix;
  const decltype(stl::IYTCN)& y_fix;
};

// BETA = bearing - RWHDG to +-180 deg, SINCOS of it, the horizontal range from the height above the
// station (the squares in 16 ft counts), resolved on BETA from the station.
template <fixed::policy P>
void station_fix(fixed::CellBlock stl, const StationCells& s) {
  namespace cell = sharp::stl;
  using Coarse = fixed::Scaled<std::ratio<1, 16>, fixed::unit::ft, P>;  // 16 ft counts for the squares
  const auto beta = within_half_turn(fixed::bind<P>(s.bearing, stl) - fixed::bind<P>(cell::IRWHDG, stl));
  const auto [sine, cosine] = sincos<P>(beta);
  auto SIN = fixed::bind<P>(s.sine, stl);
  auto COS = fixed::bind<P>(s.cosine, stl);
  SIN = sine;
  COS = cosine;
  const Coarse range = fixed::rescale<std::ratio<1, 16>>(fixed::bind<P>(s.range, stl).read());
  const Coarse rise = fixed::rescale<std::ratio<1, 16>>(fixed::bind<P>(cell::IHCG, stl) - fixed::bind<P>(s.h_station, stl));
  auto HOR = fixed::bind<P>(s.horizontal, stl);
  HOR = fixed::rescale<std::ratio<1, 4>>(square_root<Coarse>(range * range - rise * rise));
  const auto horizontal = HOR.read();
  const auto along = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<15>(horizontal * COS.read())));
  const auto across = fixed::relabel<std::ratio<1, 4>, fixed::unit::ft>(fixed::narrow(fixed::shift_right<15>(horizontal * SIN.read())));
  fixed::bind<P>(s.x_fix, stl) = fixed::bind<P>(s.x_station, stl) + Distance<P>(along);
  fixed::bind<P>(s.y_fix, stl) = fixed::bind<P>(s.y_station, stl) + Distance<P>(across);
}

}  // namespace detail

template <fixed::policy P>
void tacan(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kTacanRoutine};
  if (!(fixed::bind<P>(cell::IDS12, stl) == 0_c) || !(fixed::bind<P>(cell::IDS13, stl) == 0_c)) return;
  detail::station_fix<P>(stl, {cell::ITCBRG, cell::ITCRNG, cell::IXTAC, cell::IYTAC, cell::IHTAC, cell::ITCSIN,
                               cell::ITCCOS, cell::ITCHOR, cell::IXTCN, cell::IYTCN});
}

// MLSTRY: MLSOK = AZ and DME valid; MLSTM counts the frames since, to MLSDL, and restarts without them.
template <fixed::policy P>
void mlstry(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kMlstry};
  auto IMLSOK = fixed::bind<P>(cell::IMLSOK, stl);
  auto IMLSTM = fixed::bind<P>(cell::IMLSTM, stl);
  using Frames = fixed::value_t<decltype(IMLSTM)>;
  if (detail::mls_usable<P>(stl)) {
    IMLSOK = set_discrete<fixed::value_t<decltype(IMLSOK)>>();
    if (IMLSTM.read() < fixed::bind<P>(cell::IMLSDL, stl).read()) IMLSTM = IMLSTM.read() + Frames::template from_counts<1>();
  } else {
    IMLSOK = 0_c;
    IMLSTM = 0_c;
  }
}

// TACTRY: TACOK = neither IDS12 nor IDS13.
template <fixed::policy P>
void tactry(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kTactry};
  auto ITACOK = fixed::bind<P>(cell::ITACOK, stl);
  if (fixed::bind<P>(cell::IDS12, stl) == 0_c && fixed::bind<P>(cell::IDS13, stl) == 0_c)
    ITACOK = set_discrete<fixed::value_t<decltype(ITACOK)>>();
  else
    ITACOK = 0_c;
}

template <fixed::policy P>
void vldnav(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kVldnav};
  mlstry<P>(stl);
  tactry<P>(stl);
  const bool mls = !(fixed::bind<P>(cell::IMLSOK, stl) == 0_c);
  const bool tacan = !(fixed::bind<P>(cell::ITACOK, stl) == 0_c);
  const auto delay = fixed::bind<P>(cell::IMLSDL, stl).read();
  const auto IMLSTM = fixed::bind<P>(cell::IMLSTM, stl);
  // THE BEST NAVAID
  auto INAVSL = fixed::bind<P>(cell::INAVSL, stl);
  auto IDRFLG = fixed::bind<P>(cell::IDRFLG, stl);
  using Selection = fixed::value_t<decltype(INAVSL)>;
  IDRFLG = 0_c;
  // nav-ils: the ILS when IILSSL selects it and VHFILS found it usable (avionics-fixed/ils.hpp).
  const bool ils = !(fixed::bind<P>(cell::IILSSL, stl) == 0_c) && !(fixed::bind<P>(cell::IILSOK, stl) == 0_c);
  if (ils) {
    INAVSL = Selection::template from_counts<kIls>();
  } else if (mls && !(IMLSTM.read() < delay)) {
    INAVSL = Selection::template from_counts<kMls>();
  } else if (tacan) {
    INAVSL = Selection::template from_counts<kTacan>();
  } else if (!(fixed::bind<P>(cell::IVOROK, stl) == 0_c)) {  // vor: VORTRY's VOR/DME (vor.hpp)
    INAVSL = Selection::template from_counts<kVorDme>();
  } else {
    INAVSL = Selection::template from_counts<kDeadReckoning>();
    IDRFLG = set_discrete<fixed::value_t<decltype(IDRFLG)>>();
  }
}

SHARP_NEWFI_EXTERN(sblgsn);
SHARP_NEWFI_EXTERN(sblgsn_historical);
SHARP_NEWFI_EXTERN(vldnav);
SHARP_NEWFI_EXTERN(tacan);
SHARP_NEWFI_EXTERN(mlstry);
SHARP_NEWFI_EXTERN(tactry);

}  // namespace sharp::avionics_fixed
