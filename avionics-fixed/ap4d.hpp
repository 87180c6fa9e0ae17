#pragma once
// The 4D autopilot (Table 3.1's "4/D Autopilot"; reconstruction after gnc-notes C7, C10 and C12,
// docs/ap4d.md) in NEWFI form: three routines, one per axis, that fly G4DBEG's errors when APEXEC
// has engaged mode 1 (FULL AUTO, ID(2)) on their axis, and the engagement steps MODEIL and APEXEC
// take from here (modes.hpp).
//   AP4DLT  (IRMODE 1) S, C = SINCOS(IG4PSR to +-180 deg) at 2**15;
//           IG4EYD = (IYDNAV C - IXDNAV S) / 2**15, V_g sin(track - course) at 64 per ft/s;
//           IPHCOM = LIMIT(IG4PHR - IKG4Y LIMIT(IG4EY, 2000 ft)/1000 - IKG4YD LIMIT(IG4EYD, 200 ft/s)/1000,
//           IPHHDL). Not engaged it writes nothing.
//   AP4DVT  (IPMODE 1) V = MAX(IVGND, 40 ft/s), GAMMA the FPA laws' (vertical::flight_path_angle);
//           D = LIMIT(IKG4H LIMIT(IG4EH, 200 ft) / V, IG4GLM) (K_h e_h / V_g, rad at 20626: deg x 360);
//           IG4GC steps by at most IFPARL a frame toward IWPGI(IG4WP) - D; FPASEL's law
//           (vertical::fpa_law) on IG4GC about IG4THR + IG4INT commands ITHCOM and
//           IG4INT = LIMIT(IG4INT + its increment, ITHCML). Not engaged: IG4GC = GAMMA,
//           IG4THR = IVPCMD, IG4INT = 0 (FPASEL's synchronisation: engaging does not jump).
//           Engaged it writes the path errors IBKHE = LIMIT(-IG4EH, 250 ft), IBKHDE = IHDTCM - V IWPGI;
//           ON THE BACKSIDE (vertical::path_backside, IG4BKS) it flies ALTHLD's backside arrangement
//           on them: ITHCOM = LIMIT(the speed term + IKBPH x the path term/1000 + IG4THR + IG4BKI/16),
//           IG4BKI the backside integral, IBKSID set for TASS's throttle on the path errors.
//   AP4DSP  (IATENG 4 with IPMODE or IRMODE 1: the 4D speed) IASDSP = IG4VC: TASS's IAS select flies
//           it at IASRTL (1 kt/s, gnc-notes C10's rate limit of V_c). Otherwise it writes nothing.
// The error limits keep each product's quotient in the word.

#include <algorithm>
#include <cstdint>
#include <ratio>
#include <type_traits>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/speed.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-fixed/vertical.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kAp4dlt{"AP4DLT"};
inline constexpr fixed::Routine kAp4dvt{"AP4DVT"};
inline constexpr fixed::Routine kAp4dsp{"AP4DSP"};

namespace fourd {

inline constexpr std::int64_t kFullAuto = 1;  // mode 1, the button ID(2) (B-3)
inline constexpr int kWaypoints = 30;

template <fixed::policy P, std::int64_t Mode, class Word>
bool is_mode(const Word& word) {
  return word == fixed::value_t<Word>::template from_counts<Mode>();
}

template <fixed::policy P>
bool autopilot(fixed::CellBlock stl) {
  using namespace fixed::literals;
  return fixed::bind<P>(stl::IAPEN, stl) != 0_c;
}

// The guidance is valid: a trajectory without a fault (WPINTZ), G4DBEG on a segment, and a navaid's
// fix rather than dead reckoning (VLDNAV; gnc-notes C7 "ENGAGE requires navigation valid").
template <fixed::policy P>
bool ready(fixed::CellBlock stl) {
  using namespace fixed::literals;
  return fixed::bind<P>(stl::IWPVAL, stl) != 0_c && fixed::bind<P>(stl::IWPERR, stl) == 0_c &&
         fixed::bind<P>(stl::IG4WP, stl) != 0_c && fixed::bind<P>(stl::IDRFLG, stl) == 0_c;
}

// The glide slope takes over from 4D on the last segment (IG4WP = INWP) with a valid elevation
// within PAMLS's capture band (last frame's BETAGS): PAMLS captures in its first engaged frame. Below
// IG4GSH it takes over outside the band too, captured (the track law's limited deviation is the
// capture), before PAMLS's below-600-ft check would refuse it: armed, it would hold a sink that may
// never meet the beam.
template <fixed::policy P>
bool below_handover(fixed::CellBlock stl) {
  return fixed::bind<P>(stl::IHCG, stl).read() < fixed::bind<P>(stl::IG4GSH, stl).read();
}

template <fixed::policy P>
bool glideslope_ready(fixed::CellBlock stl) {
  using namespace fixed::literals;
  const bool in_band = !(abs(fixed::bind<P>(stl::IBTAGS, stl).read()) > fixed::bind<P>(stl::IGSCBD, stl).read());
  return fixed::bind<P>(stl::IG4WP, stl) == fixed::bind<P>(stl::INWP, stl).read() &&
         fixed::bind<P>(stl::IDS14, stl) != 0_c && (in_band || below_handover<P>(stl));
}

// MODEIL: a press of FULL AUTO, ID(2), arms mode 1 on the three axes and is taken. Read first, so a
// press of another mode of an axis in the same frame wins on that axis.
template <fixed::policy P>
void take_press(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto ID = fixed::bind_array<P>(cell::ID, stl);
  if (ID(kFullAuto + 1) == 0_c) return;
  auto IPARM = fixed::bind<P>(cell::IPARM, stl);
  using Number = fixed::value_t<decltype(IPARM)>;
  constexpr Number full = Number::template from_counts<kFullAuto>();
  IPARM = full;
  fixed::bind<P>(cell::IRARM, stl) = full;
  fixed::bind<P>(cell::IATARM, stl) = full;
  ID(kFullAuto + 1) = 0_c;
}

// APEXEC's pitch engage (row 3 and rows 3a-3c, 4c of docs/autopilot-modes.md). A full-auto arm waits
// for the guidance; the glide slope pressed in 4D is armed behind it (IG4GSA), as is an uncaptured
// glide slope that 4D replaces; IG4GSA lives with the 4D mode and engages the glide slope from it.
template <fixed::policy P, std::int64_t Glideslope>
void pitch_engage(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IPARM = fixed::bind<P>(cell::IPARM, stl);
  auto IPMODE = fixed::bind<P>(cell::IPMODE, stl);
  auto IG4GSA = fixed::bind<P>(cell::IG4GSA, stl);
  using Number = fixed::value_t<decltype(IPMODE)>;
  using Discrete = fixed::value_t<decltype(IG4GSA)>;
  if (IPARM != 0_c && (!is_mode<P, kFullAuto>(IPARM.read()) || ready<P>(stl))) {
    if (is_mode<P, Glideslope>(IPARM.read()) && is_mode<P, kFullAuto>(IPMODE.read())) {
      IG4GSA = set_discrete<Discrete>();  // THE GLIDE SLOPE ARMED BEHIND 4D
    } else {
      if (is_mode<P, kFullAuto>(IPARM.read()) && is_mode<P, Glideslope>(IPMODE.read()))
        IG4GSA = set_discrete<Discrete>();
      IPMODE = IPARM.read();
      fixed::bind<P>(cell::IALCAP, stl) = 0_c;  // A NEW VERTICAL MODE STARTS UNCAPTURED
    }
    IPARM = 0_c;
  }
  if (!is_mode<P, kFullAuto>(IPMODE.read())) {
    IG4GSA = 0_c;
  } else if (IG4GSA != 0_c && glideslope_ready<P>(stl)) {
    IPMODE = Number::template from_counts<Glideslope>();  // 4D TO THE GLIDE SLOPE
    IG4GSA = 0_c;
    if (below_handover<P>(stl)) {
      auto IGSCPD = fixed::bind<P>(cell::IGSCPD, stl);  // BELOW G4GSH IT STARTS CAPTURED
      IGSCPD = set_discrete<fixed::value_t<decltype(IGSCPD)>>();
    }
  }
}

// APEXEC's roll engage (row 5): a full-auto arm waits for the guidance.
template <fixed::policy P>
void roll_engage(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IRARM = fixed::bind<P>(cell::IRARM, stl);
  if (IRARM == 0_c || (is_mode<P, kFullAuto>(IRARM.read()) && !ready<P>(stl))) return;
  fixed::bind<P>(cell::IRMODE, stl) = IRARM.read();
  IRARM = 0_c;
}

// An axis flies 4D.
template <fixed::policy P>
bool any_axis(fixed::CellBlock stl) {
  return is_mode<P, kFullAuto>(fixed::bind<P>(stl::IPMODE, stl).read()) ||
         is_mode<P, kFullAuto>(fixed::bind<P>(stl::IRMODE, stl).read());
}

// APEXEC's armed speed mode (row 9): true when it engaged one (APEXEC stops there). The full-auto
// arm waits for an axis in 4D (gnc-notes C12 "4D SPEED requires 4D NAV engaged and the ATS engaged")
// and engages IAS select, whose knob AP4DSP sets.
template <fixed::policy P>
bool speed_engage(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IATARM = fixed::bind<P>(cell::IATARM, stl);
  if (IATARM == 0_c) return false;
  auto IATENG = fixed::bind<P>(cell::IATENG, stl);
  using Number = fixed::value_t<decltype(IATENG)>;
  if (is_mode<P, kFullAuto>(IATARM.read())) {
    if (!any_axis<P>(stl)) return false;
    IATENG = Number::template from_counts<kIasSelect>();
  } else {
    IATENG = IATARM.read();
  }
  IATARM = 0_c;
  return true;
}

}  // namespace fourd

template <fixed::policy P>
void ap4dlt(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAp4dlt};
  if (!fourd::autopilot<P>(stl) || !fourd::is_mode<P, fourd::kFullAuto>(fixed::bind<P>(cell::IRMODE, stl).read()))
    return;
  const auto [sine, cosine] = detail::sincos<P>(detail::within_half_turn(fixed::bind<P>(cell::IG4PSR, stl).read()));
  // V_G SIN(TRACK - COURSE): THE VELOCITY ACROSS THE REFERENCE COURSE
  auto IG4EYD = fixed::bind<P>(cell::IG4EYD, stl);
  IG4EYD = fixed::narrow(
      fixed::shift_right<15>(fixed::bind<P>(cell::IYDNAV, stl) * cosine - fixed::bind<P>(cell::IXDNAV, stl) * sine));
  using Offset = fixed::value_t<decltype(fixed::bind<P>(cell::IG4EY, stl))>;
  using Rate = fixed::value_t<decltype(IG4EYD)>;
  constexpr Offset kOffsetLimit = Offset::template from_counts<2000>();  // 2000 ft
  constexpr Rate kRateLimit = Rate::template from_counts<12800>();       // 200 ft/s
  const auto offset = vertical::regard_as<fixed::unit::deg, fixed::unit::ft>(
      (limited(fixed::bind<P>(cell::IG4EY, stl).read(), kOffsetLimit) * fixed::bind<P>(cell::IKG4Y, stl)) / 1000_c);
  const auto rate = vertical::regard_as<fixed::unit::deg, fixed::unit::ft_per_s>(
      (limited(IG4EYD.read(), kRateLimit) * fixed::bind<P>(cell::IKG4YD, stl)) / 1000_c);
  fixed::bind<P>(cell::IPHCOM, stl) =
      limited((fixed::bind<P>(cell::IG4PHR, stl) - offset) - rate, fixed::bind<P>(cell::IPHHDL, stl).read());
}

namespace fourd {

// G4DBEG's path errors where the altitude laws' P and TASS's backside throttle read them:
// IBKHE = LIMIT(-IG4EH, 250 ft), IBKHDE = IHDTCM - V_g IWPGI (the reference's rate, V_g tan gamma_ref
// to the small angle; IWPGI at 360 per deg is rad at 20626).
template <fixed::policy P, class Speed>
void path_errors(fixed::CellBlock stl, const Speed& speed, const stl::quantity_t<stl::IWPGI>::with_policy<P>& slope) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using Altitude = stl::quantity_t<cell::IZCG>::with_policy<P>;
  using AltitudeRate = stl::quantity_t<cell::IHDTCM>::with_policy<P>;
  constexpr auto kErrorLimit = Altitude::template from_counts<1000>();  // 250 ft, ALTHLD's
  fixed::bind<P>(cell::IBKHE, stl) = limited(-fixed::bind<P>(cell::IG4EH, stl).read(), kErrorLimit);
  const auto rate = (speed * slope) / 20626_c;
  const auto reference = fixed::relabel<typename AltitudeRate::scale, typename AltitudeRate::unit>(rate);
  fixed::bind<P>(cell::IBKHDE, stl) = fixed::bind<P>(cell::IHDTCM, stl) - reference;
}

}  // namespace fourd

template <fixed::policy P>
void ap4dvt(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAp4dvt};
  auto IG4GC = fixed::bind<P>(cell::IG4GC, stl);
  auto IG4THR = fixed::bind<P>(cell::IG4THR, stl);
  auto IG4INT = fixed::bind<P>(cell::IG4INT, stl);
  auto IG4BKS = fixed::bind<P>(cell::IG4BKS, stl);
  auto IG4BKI = fixed::bind<P>(cell::IG4BKI, stl);
  const auto gamma = vertical::flight_path_angle<P>(stl);
  const auto resynchronise = [&] {
    // FPASEL'S SYNCHRONISATION: THE COMMAND CONTINUES, FROM THE PRESENT FPA
    IG4GC = gamma;
    IG4THR = vertical::unprotected_command<P>(stl);
    IG4INT = 0_c;
  };
  if (!vertical::engaged<P, fourd::kFullAuto>(stl)) {
    resynchronise();
    IG4BKS = 0_c;
    IG4BKI = 0_c;
    return;
  }
  using Speed = fixed::value_t<decltype(fixed::bind<P>(cell::IVGND, stl))>;
  constexpr Speed kLowest = Speed::template from_counts<4000>();  // 40 FT/S, THE FPA LAWS' V
  const auto IVGND = fixed::bind<P>(cell::IVGND, stl);
  const Speed speed = IVGND < kLowest ? kLowest : IVGND.read();
  const int segment =
      std::clamp(static_cast<int>(fixed::bind<P>(cell::IG4WP, stl).read().counts()), 1, fourd::kWaypoints);
  const auto slope = fixed::bind_array<P>(cell::IWPGI, stl)(segment).read();
  fourd::path_errors<P>(stl, speed, slope);
  const bool back = vertical::path_backside<P>(stl);
  if (back != (IG4BKS != 0_c)) {
    // THE ARRANGEMENT CHANGES: THE NEW ONE CONTINUES THE PRESENT COMMAND
    if (back)
      IG4BKS = vertical::set<P>(IG4BKS);
    else
      IG4BKS = 0_c;
    IG4BKI = 0_c;
    resynchronise();
    if (back) IG4THR = vertical::unprotected_command<P>(stl) - vertical::path_backside_term<P>(stl, vertical::path_term<P>(stl));
  }
  if (back) {
    // THE BACKSIDE: THE ELEVATOR ON THE 4D SPEED, TASS'S THROTTLE ON THE PATH
    fixed::bind<P>(cell::IBKSID, stl) = vertical::set<P>(IG4BKS);
    IG4GC = gamma;
    IG4BKI = vertical::backside_integral<P>(stl, IG4BKI.read());
    const auto term = vertical::path_backside_term<P>(stl, vertical::path_term<P>(stl));
    fixed::bind<P>(cell::ITHCOM, stl) =
        limited((term + IG4THR) + fixed::shift_right<4>(IG4BKI), fixed::bind<P>(cell::ITHCML, stl).read());
    return;
  }
  using Height = fixed::value_t<decltype(fixed::bind<P>(cell::IG4EH, stl))>;
  constexpr Height kHeightLimit = Height::template from_counts<800>();  // 200 FT
  const auto ratio =
      (limited(fixed::bind<P>(cell::IG4EH, stl).read(), kHeightLimit) * fixed::bind<P>(cell::IKG4H, stl)) / speed;
  static_assert(std::ratio_equal_v<typename std::remove_cvref_t<decltype(ratio)>::scale, std::ratio<20626>>,
                "K_h e_h / V_g is a ratio at 20626 per rad");
  const auto correction =
      limited(fixed::relabel<std::ratio<360>, fixed::unit::deg>(ratio), fixed::bind<P>(cell::IG4GLM, stl).read());
  const auto target = slope - correction;
  IG4GC = limited(target - IG4GC, per_frame(fixed::bind<P>(cell::IFPARL, stl))) + IG4GC;
  const auto law = vertical::fpa_law<P>(stl, IG4GC.read(), gamma, IG4THR.read(), IG4INT.read());
  fixed::bind<P>(cell::ITHCOM, stl) = law.command;
  IG4INT = limited(law.increment + IG4INT, fixed::bind<P>(cell::ITHCML, stl).read());
}

template <fixed::policy P>
void ap4dsp(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAp4dsp};
  if (!fourd::autopilot<P>(stl) || !fourd::is_mode<P, kIasSelect>(fixed::bind<P>(cell::IATENG, stl).read()) ||
      !fourd::any_axis<P>(stl))
    return;
  fixed::bind<P>(cell::IASDSP, stl) = fixed::bind<P>(cell::IG4VC, stl).read();
}

SHARP_NEWFI_EXTERN(ap4dlt);
SHARP_NEWFI_EXTERN(ap4dvt);
SHARP_NEWFI_EXTERN(ap4dsp);

}  // namespace sharp::avionics_fixed
