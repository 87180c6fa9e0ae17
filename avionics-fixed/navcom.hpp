#pragma once
// The rest of NAVCOM (Table 3.2) in NEWFI form: AUTONV, FRMTO, MODOFF and NAVOFF. The report gives only
// their names; each is a reconstruction from its name, gnc-notes C4 and C12 and the cells it acts on
// (docs/navigation.md, "The rest of NAVCOM: AUTONV, FRMTO, MODOFF, NAVOFF, TESXAN, MLSTRY, TACTRY").
// MLSTRY and TACTRY, which VLDNAV calls, are in navigation.hpp. STLEXC calls these after VLDNAV.
//
// AUTONV, automatic navaid selection against the pilot's navaid. A press of the Mode Select Panel's
// TACAN (ID(16), mode 15) or VOR/ILS (ID(14), mode 13) button is taken: NAVPS = its mode number, AUTNV
// cleared, the button cleared. With AUTNV set (BLOCK DATA) VLDNAV's choice stands. Without it, the
// pilot's navaid while it is usable, else VLDNAV's choice:
//   NAVPS 15:  NAVSL 1 (TACAN) with TACOK
//   NAVPS 13:  NAVSL 3 (ILS) with ILSOK, else NAVSL 4 (VOR/DME) with VOROK
// and DRFLG cleared when the pilot's navaid is taken.
//
// FRMTO, the HSI's TO/FROM flag and course deviation on the selected course CRSEL: the bearing from
// the station B = TCBRG with TACOK, else VRBRG with VOROK; D = B - CRSEL to +-180 deg:
//   |D| <= 90 deg:  TOFR = -1 (FROM), DEVCR = D
//   otherwise:      TOFR = +1 (TO),   DEVCR = 180 deg - D (D > 0) or -180 deg - D
// DEVCR is + when the aircraft is right of the course line. Without a station TOFR = 0, DEVCR held.
//
// MODOFF, gnc-notes C12's navigation validity loss: DRTM counts the frames of dead reckoning (DRFLG)
// to DRLIM and restarts at 0 without it; MODOF is set once DRTM has reached DRLIM (1200 frames, 60 s).
//
// NAVOFF: at I.C. (MODE not > 0) or with the navigation switched off (NAVOF), the navigation state is
// held reset: NAVIN cleared, so that COMFIL initialises on its next frame, and MODOFF's DRTM and MODOF
// cleared.
//
// TESXAN, "test x against the antenna": the MLS elevation function SBLGSN takes, from the last fix's
// XMLS against the EL2 antenna's XMEL. With the switch ELSW set and EL3 valid, once the fix is less than
// ELMRG before the EL2 antenna (XMEL - XMLS < ELMRG), EL3: ELFN 3 and ELSEL, ELSVL, XELS, YELS, HELS =
// E3MLS, E3VAL, XME3, YME3, HME3. Otherwise EL2: ELFN 2 and those five = ELMLS, ELVAL, XMEL, YMEL, HMEL
// (SBLGSN holds the height when that EL2 is not valid either). ELSW clear is EL2 only.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kAutonv{"AUTONV"};
inline constexpr fixed::Routine kFrmto{"FRMTO"};
inline constexpr fixed::Routine kModoff{"MODOFF"};
inline constexpr fixed::Routine kNavoff{"NAVOFF"};
inline constexpr fixed::Routine kTesxan{"TESXAN"};

// The Mode Select Panel's navaid buttons (B-3: ID(n+1) is mode n).
inline constexpr int kVorIlsMode = 13;
inline constexpr int kTacanMode = 15;

// TESXAN's ELFN: the elevation functions as B-2's noise switches number them (NOIS3 EL2, NOIS4 EL3).
inline constexpr int kEl2Function = 2;
inline constexpr int kEl3Function = 3;

namespace detail {

// A press of mode Mode's button, taken: the pilot's navaid, the automatic selection off.
template <int Mode, fixed::policy P>
void take_navaid_press(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto ID = fixed::bind_array<P>(cell::ID, stl);
  if (ID(Mode + 1) == 0_c) return;
  ID(Mode + 1) = 0_c;
  auto INAVPS = fixed::bind<P>(cell::INAVPS, stl);
  INAVPS = fixed::value_t<decltype(INAVPS)>::template from_counts<Mode>();
  fixed::bind<P>(cell::IAUTNV, stl) = 0_c;
}

// The navaid the pilot's button names, if it is usable: its INAVSL value, else -1.
template <fixed::policy P>
int pilot_navaid(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const auto INAVPS = fixed::bind<P>(cell::INAVPS, stl);
  using Mode = fixed::value_t<decltype(INAVPS)>;
  const Mode NAVPS = INAVPS.read();
  const auto usable = [&](const auto& flag) { return !(fixed::bind<P>(flag, stl) == 0_c); };
  if (NAVPS == Mode::template from_counts<kTacanMode>()) return usable(cell::ITACOK) ? kTacan : -1;
  if (!(NAVPS == Mode::template from_counts<kVorIlsMode>())) return -1;
  if (usable(cell::IILSOK)) return kIls;
  return usable(cell::IVOROK) ? kVorDme : -1;
}

// One elevation function's cells, as TESXAN hands them to SBLGSN.
struct ElevationCells {
  const decltype(stl::IELMLS)& angle;
  const decltype(stl::IELVAL)& valid;
  const decltype(stl::IXMEL)& x;
  const decltype(stl::IYMEL)& y;
  const decltype(stl::IHMEL)& h;
};

inline constexpr ElevationCells kEl2Cells{stl::IELMLS, stl::IELVAL, stl::IXMEL, stl::IYMEL, stl::IHMEL};
inline constexpr ElevationCells kEl3Cells{stl::IE3MLS, stl::IE3VAL, stl::IXME3, stl::IYME3, stl::IHME3};
inline constexpr ElevationCells kSelectedCells{stl::IELSEL, stl::IELSVL, stl::IXELS, stl::IYELS, stl::IHELS};

template <fixed::policy P>
void copy_elevation(fixed::CellBlock stl, const ElevationCells& from) {
  fixed::bind<P>(kSelectedCells.angle, stl) = fixed::bind<P>(from.angle, stl).read();
  fixed::bind<P>(kSelectedCells.valid, stl) = fixed::bind<P>(from.valid, stl).read();
  fixed::bind<P>(kSelectedCells.x, stl) = fixed::bind<P>(from.x, stl).read();
  fixed::bind<P>(kSelectedCells.y, stl) = fixed::bind<P>(from.y, stl).read();
  fixed::bind<P>(kSelectedCells.h, stl) = fixed::bind<P>(from.h, stl).read();
}

// Whether TESXAN takes EL3: switched on, EL3 valid, and the last fix less than the margin before EL2.
template <fixed::policy P>
bool flare_elevation(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  if (fixed::bind<P>(cell::IELSW, stl) == 0_c || fixed::bind<P>(cell::IE3VAL, stl) == 0_c) return false;
  const auto before = fixed::bind<P>(cell::IXMEL, stl) - fixed::bind<P>(cell::IXMLS, stl);
  return before < fixed::bind<P>(cell::IELMRG, stl).read();
}

}  // namespace detail

template <fixed::policy P>
void autonv(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kAutonv};
  detail::take_navaid_press<kTacanMode, P>(stl);
  detail::take_navaid_press<kVorIlsMode, P>(stl);
  if (!(fixed::bind<P>(cell::IAUTNV, stl) == 0_c)) return;
  const int navaid = detail::pilot_navaid<P>(stl);
  if (navaid < 0) return;
  auto INAVSL = fixed::bind<P>(cell::INAVSL, stl);
  using Selection = fixed::value_t<decltype(INAVSL)>;
  INAVSL = navaid == kTacan ? Selection::template from_counts<kTacan>()
           : navaid == kIls ? Selection::template from_counts<kIls>()
                            : Selection::template from_counts<kVorDme>();
  fixed::bind<P>(cell::IDRFLG, stl) = 0_c;
}

template <fixed::policy P>
void frmto(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kFrmto};
  auto ITOFR = fixed::bind<P>(cell::ITOFR, stl);
  using Flag = fixed::value_t<decltype(ITOFR)>;
  using Angle = stl::quantity_t<cell::IDEVCR>::with_policy<P>;
  Angle bearing;
  if (!(fixed::bind<P>(cell::ITACOK, stl) == 0_c)) {
    bearing = fixed::bind<P>(cell::ITCBRG, stl).read();
  } else if (!(fixed::bind<P>(cell::IVOROK, stl) == 0_c)) {
    bearing = fixed::bind<P>(cell::IVRBRG, stl).read();
  } else {
    ITOFR = 0_c;
    return;
  }
  const Angle d = detail::within_half_turn(bearing - fixed::bind<P>(cell::ICRSEL, stl));
  const Angle right = Angle::template from_counts<90 * 360>();
  const Angle half = Angle::template from_counts<180 * 360>();
  auto IDEVCR = fixed::bind<P>(cell::IDEVCR, stl);
  if (!(right < abs(d))) {
    ITOFR = Flag::template from_counts<-1>();
    IDEVCR = d;
  } else {
    ITOFR = Flag::template from_counts<1>();
    IDEVCR = d < 0_c ? -half - d : half - d;  // seen along the course, toward the station
  }
}

template <fixed::policy P>
void modoff(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kModoff};
  auto IDRTM = fixed::bind<P>(cell::IDRTM, stl);
  using Frames = fixed::value_t<decltype(IDRTM)>;
  const auto limit = fixed::bind<P>(cell::IDRLIM, stl).read();
  if (fixed::bind<P>(cell::IDRFLG, stl) == 0_c)
    IDRTM = 0_c;
  else if (IDRTM.read() < limit)
    IDRTM = IDRTM.read() + Frames::template from_counts<1>();
  auto IMODOF = fixed::bind<P>(cell::IMODOF, stl);
  if (IDRTM.read() < limit)
    IMODOF = 0_c;
  else
    IMODOF = set_discrete<fixed::value_t<decltype(IMODOF)>>();
}

template <fixed::policy P>
void navoff(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kNavoff};
  if (0_c < fixed::bind<P>(cell::IMODE, stl).read() && fixed::bind<P>(cell::INAVOF, stl) == 0_c) return;
  fixed::bind<P>(cell::INAVIN, stl) = 0_c;
  fixed::bind<P>(cell::IDRTM, stl) = 0_c;
  fixed::bind<P>(cell::IMODOF, stl) = 0_c;
}

template <fixed::policy P>
void tesxan(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kTesxan};
  const bool flare = detail::flare_elevation<P>(stl);
  auto IELFN = fixed::bind<P>(cell::IELFN, stl);
  using Function = fixed::value_t<decltype(IELFN)>;
  IELFN = flare ? Function::template from_counts<kEl3Function>() : Function::template from_counts<kEl2Function>();
  detail::copy_elevation<P>(stl, flare ? detail::kEl3Cells : detail::kEl2Cells);
}

SHARP_NEWFI_EXTERN(autonv);
SHARP_NEWFI_EXTERN(frmto);
SHARP_NEWFI_EXTERN(modoff);
SHARP_NEWFI_EXTERN(navoff);
SHARP_NEWFI_EXTERN(tesxan);

}  // namespace sharp::avionics_fixed
