#pragma once
// The MLS approach's vertical modes in NEWFI form (issue 8 item 3; reconstruction after section 4.3
// (9), gnc-notes A4, B 5, C9 and C12, docs/approach.md): glide-slope arm, capture and track PAMLS
// (IPMODE 14, the MLS button ID(15)) and the exponential flare FLARE (IPMODE 17). Both command the
// pitch attitude ITHCOM through one h-dot law,
//   ITHCOM = LIMIT(IKAH1 (HCMD - IHDTCM)/1000 + THETA_REF + I, ITHCML),  I += RND(IKGSI (HCMD - IHDTCM))
// synchronised while not engaged (THETA_REF = IVPCMD - the P of the present command, I = 0).
//   PAMLS   every frame BETAGS = IELMLS - IGSREF and IGSDEV = BETAGS x MAX(IXMEL - IXNAV, IGSRMN)
//           (the angle at the range to the EL2 antenna, 16/20626 per count product: / 1289), limited
//           to 100 ft.
//           Engaged: on the first frame the below-600-ft check, IHCG < IGSMNH turns the mode off
//           (IGSOFF: APEXEC reverts to 0), else IGSARM. Armed, the h-dot at arming is held (IHDGS);
//           captured when IDS14 and |BETAGS| <= IGSCBD. Captured, above the beam cut-off IGSCUT,
//           IHDGS = -IVGND IGSREF/20626 (the path's sink) - IKGSC2 IGSDEV/1000; below, held (the
//           descent rate memorised, gnc-notes A4). At IHCG + IZ <= IHFLAR, IEXFLR: APEXEC engages 17.
//   FLARE   every frame IFLRCM = -IKFLAR LIMIT(IHCG + IZ - IHFLOF, 250 ft)/1000: the exponential to
//           the asymptote h_0 below the wheels; engaged, the h-dot law on it, its reference IFLTHR
//           plus the pitch feed-forward IFLFFC = LIMIT(IFLFFC + IFLFFR, IFLFF) (0 while not engaged).

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-fixed/vertical.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kPamls{"PAMLS"};
inline constexpr fixed::Routine kFlare{"FLARE"};

namespace approach {

using Rate = stl::quantity_t<stl::IHDTCM>;

template <fixed::policy P>
using AngleP = vertical::Angle::with_policy<P>;

// The h-dot law's P: IKAH1 (HCMD - IHDTCM)/1000.
template <fixed::policy P>
AngleP<P> rate_term(fixed::CellBlock stl, const Rate::with_policy<P>& command) {
  using namespace fixed::literals;
  const auto error = command - fixed::bind<P>(stl::IHDTCM, stl).read();
  return vertical::regard_as<fixed::unit::deg, fixed::unit::ft_per_s>((error * fixed::bind<P>(stl::IKAH1, stl)) /
                                                                      1000_c);
}

// Not engaged: the reference continues the present (unprotected) command, the integral is 0.
template <fixed::policy P, class R, class I>
void synchronise(fixed::CellBlock stl, const Rate::with_policy<P>& command, R& reference, I& integral) {
  using namespace fixed::literals;
  reference = vertical::unprotected_command<P>(stl) - rate_term<P>(stl, command);
  integral = 0_c;
}

// Engaged: the pitch command of the h-dot law, the integral limited by ITHCML.
template <fixed::policy P, class R, class I>
void rate_law(fixed::CellBlock stl, const Rate::with_policy<P>& command, const R& reference, I& integral) {
  const auto error = command - fixed::bind<P>(stl::IHDTCM, stl).read();
  const auto limit = fixed::bind<P>(stl::ITHCML, stl).read();
  const auto increment = vertical::regard_as<fixed::unit::deg, fixed::unit::ft_per_s>(
      fixed::round_upper(error * fixed::bind<P>(stl::IKGSI, stl)));
  integral = limited(increment + integral, limit);
  fixed::bind<P>(stl::ITHCOM, stl) = limited((rate_term<P>(stl, command) + reference) + integral, limit);
}

// BETAGS and the deviation it gives at the range to the EL2 antenna.
template <fixed::policy P>
void glideslope_error(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IBTAGS = fixed::bind<P>(cell::IBTAGS, stl);
  IBTAGS = fixed::bind<P>(cell::IELMLS, stl) - fixed::bind<P>(cell::IGSREF, stl);
  using Range = fixed::value_t<decltype(fixed::bind<P>(cell::IXMEL, stl))>;
  const Range range = fixed::bind<P>(cell::IXMEL, stl) - fixed::bind<P>(cell::IXNAV, stl);
  const Range nearest = fixed::bind<P>(cell::IGSRMN, stl).read();
  constexpr auto kErrorLimit = AngleP<P>::template from_counts<1080>();  // 3 deg: the product stays in 36 bits
  const auto beta = limited(IBTAGS.read(), kErrorLimit);
  auto IGSDEV = fixed::bind<P>(cell::IGSDEV, stl);
  using Deviation = fixed::value_t<decltype(IGSDEV)>;
  constexpr Deviation kDeviationLimit = Deviation::template from_counts<400>();  // 100 ft: the h-dot law stays in the word
  // R (4 ft) x BETAGS (1/20626 rad) in ft at 4 per ft: x 16/20626 = 1/1289.
  IGSDEV = limited(fixed::relabel<typename Deviation::scale, typename Deviation::unit>(
                       ((range < nearest ? nearest : range) * beta) / 1289_c),
                   kDeviationLimit);
}

// The path's sink -IVGND IGSREF/20626 (the small angle's tangent) less IKGSC2 IGSDEV/1000.
template <fixed::policy P>
Rate::with_policy<P> glideslope_rate(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto path = fixed::relabel<typename Rate::scale, typename Rate::unit>(
      (fixed::bind<P>(cell::IVGND, stl) * fixed::bind<P>(cell::IGSREF, stl)) / 20626_c);
  const auto deviation = vertical::regard_as<fixed::unit::ft_per_s, fixed::unit::ft>(
      (fixed::bind<P>(cell::IGSDEV, stl) * fixed::bind<P>(cell::IKGSC2, stl)) / 1000_c);
  return -path - deviation;
}

// The wheels' height IHCG + IZ (IZ, the touchdown cut-off, is minus the CG's height on the wheels).
template <fixed::policy P>
auto wheel_height(fixed::CellBlock stl) {
  return fixed::bind<P>(stl::IHCG, stl) + fixed::bind<P>(stl::IZ, stl);
}

}  // namespace approach

template <fixed::policy P>
void pamls(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kPamls};
  approach::glideslope_error<P>(stl);
  auto IGSARM = fixed::bind<P>(cell::IGSARM, stl);
  auto IGSCPD = fixed::bind<P>(cell::IGSCPD, stl);
  auto IGSOFF = fixed::bind<P>(cell::IGSOFF, stl);
  auto IEXFLR = fixed::bind<P>(cell::IEXFLR, stl);
  auto IHDGS = fixed::bind<P>(cell::IHDGS, stl);
  auto IGSTHR = fixed::bind<P>(cell::IGSTHR, stl);
  auto IGSITT = fixed::bind<P>(cell::IGSITT, stl);
  if (!vertical::engaged<P, mode::kGlideslope>(stl)) {
    // NOT ENGAGED: NOTHING ARMED, THE COMMAND IS THE PRESENT H-DOT
    IGSARM = 0_c;
    IGSCPD = 0_c;
    IGSOFF = 0_c;
    IEXFLR = 0_c;
    IHDGS = fixed::bind<P>(cell::IHDTCM, stl).read();
    approach::synchronise<P>(stl, IHDGS.read(), IGSTHR, IGSITT);
    return;
  }
  const auto IHCG = fixed::bind<P>(cell::IHCG, stl);
  if (IGSARM == 0_c && IGSCPD == 0_c) {
    // ARMING: BELOW IGSMNH THE GLIDE SLOPE MODE IS TURNED OFF (SECTION 4.3 (9))
    if (IHCG.read() < fixed::bind<P>(cell::IGSMNH, stl).read()) {
      IGSOFF = vertical::set<P>(IGSOFF);
      return;
    }
    IGSARM = vertical::set<P>(IGSARM);
  }
  const bool valid = fixed::bind<P>(cell::IDS14, stl) != 0_c;
  if (IGSCPD == 0_c) {
    // ARMED: CAPTURE WITHIN THE BAND OF A VALID ELEVATION, ELSE HOLD THE H-DOT OF ARMING
    if (!valid || abs(fixed::bind<P>(cell::IBTAGS, stl).read()) > fixed::bind<P>(cell::IGSCBD, stl).read()) {
      approach::rate_law<P>(stl, IHDGS.read(), IGSTHR.read(), IGSITT);
      return;
    }
    IGSCPD = vertical::set<P>(IGSCPD);
    IGSARM = 0_c;
  }
  // TRACK ABOVE THE BEAM CUT-OFF; BELOW IT THE DESCENT RATE IS HELD
  if (valid && IHCG.read() > fixed::bind<P>(cell::IGSCUT, stl).read()) IHDGS = approach::glideslope_rate<P>(stl);
  if (approach::wheel_height<P>(stl) <= fixed::bind<P>(cell::IHFLAR, stl).read()) IEXFLR = vertical::set<P>(IEXFLR);
  approach::rate_law<P>(stl, IHDGS.read(), IGSTHR.read(), IGSITT);
}

template <fixed::policy P>
void flare(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kFlare};
  using Height = fixed::value_t<decltype(fixed::bind<P>(cell::IHCG, stl))>;
  constexpr Height kHeightLimit = Height::template from_counts<1000>();  // 250 ft: the quotient stays in the word
  const auto above = limited(approach::wheel_height<P>(stl) - fixed::bind<P>(cell::IHFLOF, stl), kHeightLimit);
  auto IFLRCM = fixed::bind<P>(cell::IFLRCM, stl);
  IFLRCM = -vertical::regard_as<fixed::unit::ft_per_s, fixed::unit::ft>((above * fixed::bind<P>(cell::IKFLAR, stl)) /
                                                                        1000_c);
  auto IFLTHR = fixed::bind<P>(cell::IFLTHR, stl);
  auto IFLINT = fixed::bind<P>(cell::IFLINT, stl);
  auto IFLFFC = fixed::bind<P>(cell::IFLFFC, stl);
  if (!vertical::engaged<P, mode::kFlare>(stl)) {
    approach::synchronise<P>(stl, IFLRCM.read(), IFLTHR, IFLINT);
    IFLFFC = 0_c;
    return;
  }
  IFLFFC = limited(IFLFFC + fixed::bind<P>(cell::IFLFFR, stl), fixed::bind<P>(cell::IFLFF, stl).read());
  approach::rate_law<P>(stl, IFLRCM.read(), IFLTHR + IFLFFC, IFLINT);
}

SHARP_NEWFI_EXTERN(pamls);
SHARP_NEWFI_EXTERN(flare);

}  // namespace sharp::avionics_fixed
