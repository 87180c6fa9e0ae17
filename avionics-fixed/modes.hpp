#pragma once
// The mode logic of the autopilot (report section 3.3 (5) MODEIL, (7) APEXEC; reconstruction,
// docs/autopilot-modes.md), in NEWFI form.
//
// MODEIL, the mode select panel. A button press is ID(n) = -1, a request for mode n-1 (B-3). In I.C.
// the panel is off (IONSTB 0) and presses wait. The first operate frame is STANDBY (+1): the
// program presses STANDBY/ON, ID(1). The next frame takes that press and turns the panel ON (-1).
// Once on, each press of a mode this issue engages is taken and cleared (the buttons are momentary):
// it becomes the arm word of its axis, IPARM (6, 7, 8, 10, 14), IRARM (9, 11) or IATARM (3, 4). The
// buttons are read in increasing order, so of two presses on one axis in a frame the higher mode
// wins (section 4.3 (6): with 1307 and 1309 both set the deck flies FPA hold). A press of the
// go-around button IDS214 arms the go-around (IGAARM -1). FULL AUTO (ID(2), mode 1) is read first and
// arms 1 on the three axes (docs/ap4d.md). The presses of the guidance modes (2, 5, 12, 13, 15) stay
// in their ID cells for the issues that engage them; the MLS button (14) arms the
// glide slope (docs/approach.md).
//
// APEXEC, arm and engage. With the panel on and the autopilot engaged (IAPEN), an armed go-around
// engages IPMODE = IRMODE = 16 (and the autothrottle's 16); an armed vertical or lateral mode
// replaces the engaged one (a new vertical request also ends the go-around, and the lateral word
// leaves 16 for heading hold); altitude select reverts to altitude hold when ALTSEL has captured
// (IALCAP); the glide slope (14) becomes the flare (17) when PAMLS has reached the flare height
// (IEXFLR), and is turned off (0) when PAMLS refused it below 600 ft (IGSOFF); the MLS button's pitch
// arm (14) also arms the lateral MLS mode (ILCARM), RMLS's capture (ILCPFG) engages IRMODE 14, the
// go-around or a lateral press clears both (lateral_mls_mode, docs/approach.md). Otherwise the mode
// words are 0 and the arms wait. The autothrottle (statement 440), off in the flare (the throttle held),
// needs the autothrottle switch IDS08 as well: an armed speed mode engages; with none, the
// autothrottle keeps IATENG (so a deck's IATENG = 3 sticks) and flies IAS hold (3) where IATENG is 0
// or the go-around is over.

#include "avionics-fixed/ap4d.hpp"
#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/engage.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kModeil{"MODEIL"};
inline constexpr fixed::Routine kApexec{"APEXEC"};

// The report's mode numbers (B-3: ID(n+1) is mode n); 16, beyond ID(16), is the go-around. The MLS
// button (mode 14) engages the glide slope, IPMODE 14; its flare is IPMODE 17 (docs/approach.md).
namespace mode {
inline constexpr std::int64_t kIasHold = 3, kIasSelect = 4, kAltitudeHold = 6, kAltitudeSelect = 7, kFpaHold = 8,
                              kHeadingHold = 9, kFpaSelect = 10, kHeadingSelect = 11, kGlideslope = 14,
                              kGoAround = 16, kFlare = 17;
// IRMODE 14: the lateral MLS mode (RMLS), armed by the MLS button beside the glide slope and engaged
// on its capture (docs/approach.md, "Lateral approach").
inline constexpr std::int64_t kLateralMls = 14;
}  // namespace mode

// A press of the button of mode Mode, ID(Mode+1), is taken: the mode is armed and the button cleared.
template <std::int64_t Mode, class Buttons, class Arm>
void take_press(const Buttons& ID, Arm& arm) {
  using namespace fixed::literals;
  using Number = fixed::value_t<Arm>;
  if (ID(Mode + 1) == 0_c) return;
  arm = Number::template from_counts<Mode>();
  ID(Mode + 1) = 0_c;
}

template <fixed::policy P>
void modeil(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kModeil};
  const auto IMODE = fixed::bind<P>(cell::IMODE, stl);
  auto IONSTB = fixed::bind<P>(cell::IONSTB, stl);
  const auto ID = fixed::bind_array<P>(cell::ID, stl);
  using State = fixed::value_t<decltype(IONSTB)>;
  using Button = fixed::value_t<decltype(ID(1))>;

  if (!operating(IMODE.read())) {
    IONSTB = 0_c;  // I.C.: THE PANEL IS OFF, PRESSES WAIT
    return;
  }
  if (IONSTB == 0_c) {
    // THE FIRST OPERATE FRAME: STANDBY, AND THE PROGRAM PRESSES STANDBY/ON
    IONSTB = State::template from_counts<1>();
    ID(1) = set_discrete<Button>();
    return;
  }
  if (IONSTB > 0_c) {
    if (ID(1) == 0_c) return;  // STANDBY UNTIL STANDBY/ON IS PRESSED
    IONSTB = set_discrete<State>();
    ID(1) = 0_c;
  }
  // ON: THE PRESSES IN INCREASING ORDER, THE HIGHER MODE OF AN AXIS WINS
  auto IPARM = fixed::bind<P>(cell::IPARM, stl);
  auto IRARM = fixed::bind<P>(cell::IRARM, stl);
  auto IATARM = fixed::bind<P>(cell::IATARM, stl);
  fourd::take_press<P>(stl);  // FULL AUTO, ID(2): MODE 1 ON THE THREE AXES (DOCS/AP4D.MD)
  take_press<mode::kIasHold>(ID, IATARM);
  take_press<mode::kIasSelect>(ID, IATARM);
  take_press<mode::kAltitudeHold>(ID, IPARM);
  take_press<mode::kAltitudeSelect>(ID, IPARM);
  take_press<mode::kFpaHold>(ID, IPARM);
  take_press<mode::kHeadingHold>(ID, IRARM);
  take_press<mode::kFpaSelect>(ID, IPARM);
  take_press<mode::kHeadingSelect>(ID, IRARM);
  take_press<mode::kGlideslope>(ID, IPARM);
  // THE GO-AROUND BUTTON
  auto IDS214 = fixed::bind<P>(cell::IDS214, stl);
  if (IDS214 == 0_c) return;
  auto IGAARM = fixed::bind<P>(cell::IGAARM, stl);
  IGAARM = set_discrete<fixed::value_t<decltype(IGAARM)>>();
  IDS214 = 0_c;
}

// The autothrottle part of APEXEC (its statement 440), with the autopilot engaged.
template <fixed::policy P>
void autothrottle_mode(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto IATENG = fixed::bind<P>(cell::IATENG, stl);
  using Number = fixed::value_t<decltype(IATENG)>;
  const auto IDS08 = fixed::bind<P>(cell::IDS08, stl);
  if (IDS08 == 0_c) {
    IATENG = 0_c;  // AUTOTHROTTLE SWITCH OFF
    return;
  }
  const auto IPMODE = fixed::bind<P>(cell::IPMODE, stl);
  const auto go_around = Number::template from_counts<mode::kGoAround>();
  if (IPMODE == go_around) {
    IATENG = go_around;  // GO-AROUND POWER
    return;
  }
  if (IPMODE == Number::template from_counts<mode::kFlare>()) {
    IATENG = 0_c;  // THE FLARE: THE THROTTLE HELD, THE SPEED BLEEDS (GNC-NOTES C10)
    return;
  }
  if (fourd::speed_engage<P>(stl)) return;  // THE ARMED SPEED MODE; FULL AUTO'S WAITS FOR 4D (DOCS/AP4D.MD)
  if (IATENG == 0_c || IATENG == go_around) IATENG = Number::template from_counts<mode::kIasHold>();
}

// The lateral MLS mode's arm and engage (docs/approach.md, "Lateral approach"; the listing's APLOC in
// locapp.s, bank 5): the go-around and a lateral press clear it, the MLS button's pitch arm (14) arms
// it beside the glide slope, and RMLS's capture (ILCPFG) engages IRMODE 14.
template <fixed::policy P>
void lateral_mls_mode(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  auto ILCARM = fixed::bind<P>(cell::ILCARM, stl);
  auto ILCPFG = fixed::bind<P>(cell::ILCPFG, stl);
  auto IRMODE = fixed::bind<P>(cell::IRMODE, stl);
  using Number = fixed::value_t<decltype(IRMODE)>;
  const bool go_around = IRMODE == Number::template from_counts<mode::kGoAround>();
  // Full auto's roll arm keeps it: the 4D lateral mode flies until RMLS captures.
  const auto IRARM = fixed::bind<P>(cell::IRARM, stl);
  const bool lateral_press = IRARM != 0_c && !fourd::is_mode<P, fourd::kFullAuto>(IRARM.read());
  if (go_around || lateral_press) {
    ILCARM = 0_c;
    ILCPFG = 0_c;
  }
  if (fixed::bind<P>(cell::IPARM, stl).read() == Number::template from_counts<mode::kGlideslope>()) {
    ILCARM = set_discrete<fixed::value_t<decltype(ILCARM)>>();
    ILCPFG = 0_c;
  }
  if (ILCPFG != 0_c) IRMODE = Number::template from_counts<mode::kLateralMls>();
}

template <fixed::policy P>
void apexec(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  const fixed::RoutineScope<P> routine{kApexec};
  const auto IONSTB = fixed::bind<P>(cell::IONSTB, stl);
  const auto IAPEN = fixed::bind<P>(cell::IAPEN, stl);
  auto IPMODE = fixed::bind<P>(cell::IPMODE, stl);
  auto IRMODE = fixed::bind<P>(cell::IRMODE, stl);
  auto IATENG = fixed::bind<P>(cell::IATENG, stl);
  auto IGAARM = fixed::bind<P>(cell::IGAARM, stl);
  using Number = fixed::value_t<decltype(IPMODE)>;

  if (!(IONSTB < 0_c) || IAPEN == 0_c) {
    // NOT ENGAGED: NO MODE; THE ARMED MODES WAIT, A GO-AROUND PRESS IS DROPPED
    IPMODE = 0_c;
    IRMODE = 0_c;
    IATENG = 0_c;
    IGAARM = 0_c;
    return;
  }
  auto IPARM = fixed::bind<P>(cell::IPARM, stl);
  const auto go_around = Number::template from_counts<mode::kGoAround>();
  // GO-AROUND: OVERRIDES THE VERTICAL AND LATERAL MODES
  if (IGAARM != 0_c) {
    IPMODE = go_around;
    IRMODE = go_around;
    IPARM = 0_c;
    IGAARM = 0_c;
  }
  lateral_mls_mode<P>(stl);  // THE LATERAL MLS MODE: ARMED BY THE MLS BUTTON, ENGAGED ON CAPTURE (APLOC)
  // PITCH ENGAGE: A NEW VERTICAL MODE STARTS UNCAPTURED
  auto IALCAP = fixed::bind<P>(cell::IALCAP, stl);
  fourd::pitch_engage<P, mode::kGlideslope>(stl);  // FULL AUTO WAITS FOR THE GUIDANCE (DOCS/AP4D.MD)
  // REVERSION: ALTITUDE SELECT CAPTURED IS ALTITUDE HOLD
  if (IPMODE == Number::template from_counts<mode::kAltitudeSelect>() && IALCAP != 0_c)
    IPMODE = Number::template from_counts<mode::kAltitudeHold>();
  // THE APPROACH: THE FLARE HEIGHT REACHED IS THE FLARE; ARMED BELOW 600 FT THE GLIDE SLOPE IS OFF
  if (IPMODE == Number::template from_counts<mode::kGlideslope>()) {
    if (fixed::bind<P>(cell::IEXFLR, stl) != 0_c)
      IPMODE = Number::template from_counts<mode::kFlare>();
    else if (fixed::bind<P>(cell::IGSOFF, stl) != 0_c)
      IPMODE = 0_c;
  }
  // ROLL ENGAGE
  fourd::roll_engage<P>(stl);  // FULL AUTO WAITS FOR THE GUIDANCE (DOCS/AP4D.MD)
  // THE GO-AROUND OVER: HEADING HOLD
  if (IRMODE == go_around && IPMODE != go_around) IRMODE = Number::template from_counts<mode::kHeadingHold>();
  autothrottle_mode<P>(stl);
}

SHARP_NEWFI_EXTERN(modeil);
SHARP_NEWFI_EXTERN(apexec);

}  // namespace sharp::avionics_fixed
