// The mode logic's registration (docs/autopilot-modes.md): MODEIL and APEXEC in their three forms,
// their place in STLEXC's frame, and EBLOCK's default mode buttons.
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/modes.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kModes{"avionics-float/modes.cpp", "avionics-fixed/modes.hpp", "avionics-1819/modes.s"};
constexpr double kMode = -1, kOperate = 1;
constexpr double kOn = -1, kStandby = 1;  // IONSTB; 0 is off
constexpr double kHighestMode = 17;  // the flare (docs/approach.md)

harness::RoutineSpec modeil() {
  harness::RoutineSpec r =
      spec("MODEIL",
           "Mode select panel: STANDBY/ON sequence; each button press arms its axis, the go-around button "
           "arms the go-around (section 3.3 (5))",
           &fl::modeil, SHARP_FIXED_FORM(fx::modeil), kModes);
  r.inputs = {cells(cell::IMODE, kMode, kOperate)};
  r.state = {cells(cell::IONSTB, kOn, kStandby),   cells(cell::ID, kDiscrete, 0),
             cells(cell::IPARM, 0, kHighestMode),  cells(cell::IRARM, 0, kHighestMode),
             cells(cell::IATARM, 0, kHighestMode), cells(cell::IDS214, kDiscrete, 0),
             cells(cell::IGAARM, kDiscrete, 0)};
  return r;
}

harness::RoutineSpec apexec() {
  harness::RoutineSpec r =
      spec("APEXEC",
           "Arm and engage: the mode words IPMODE, IRMODE, IATENG from the armed modes, the go-around, the "
           "altitude capture reversion and the interlocks (section 3.3 (7))",
           &fl::apexec, SHARP_FIXED_FORM(fx::apexec), kModes);
  r.inputs = {cells(cell::IONSTB, kOn, kStandby), cells(cell::IAPEN, kDiscrete, 0), cells(cell::IDS08, kDiscrete, 0),
              cells(cell::IEXFLR, kDiscrete, 0), cells(cell::IGSOFF, kDiscrete, 0)};
  // Full auto's gate and the glide slope behind it (docs/ap4d.md): the guidance valid about half the
  // time, the last segment about a third, BETAGS on both sides of the capture band, the height on
  // both sides of the handover's IG4GSH.
  const std::vector<harness::CellRange> fourd = {
      cells(cell::IWPVAL, kDiscrete, 0), cells(cell::IWPERR, 0, 1),  cells(cell::IG4WP, 0, 2),
      cells(cell::INWP, 1, 2),           cells(cell::IDRFLG, kDiscrete, 0), cells(cell::IDS14, kDiscrete, 0),
      cells(cell::IBTAGS, -0.5, 0.5),    cells(cell::IGSCBD, 0, 0.3),
      cells(cell::IHCG, 400, 1000),      cells(cell::IG4GSH, 0, 1000)};
  r.inputs.insert(r.inputs.end(), fourd.begin(), fourd.end());
  r.state = {cells(cell::IPMODE, 0, kHighestMode), cells(cell::IRMODE, 0, kHighestMode),
             cells(cell::IATENG, 0, kHighestMode), cells(cell::IGAARM, kDiscrete, 0),
             cells(cell::IPARM, 0, kHighestMode),  cells(cell::IRARM, 0, kHighestMode),
             cells(cell::IATARM, 0, kHighestMode), cells(cell::IALCAP, kDiscrete, 0),
             cells(cell::IG4GSA, kDiscrete, 0),  cells(cell::IGSCPD, kDiscrete, 0)};
  // The lateral MLS mode's arm and capture (docs/approach.md, "Lateral approach").
  r.state.push_back(cells(cell::ILCARM, kDiscrete, 0));
  r.state.push_back(cells(cell::ILCPFG, kDiscrete, 0));
  return r;
}

// EBLOCK's defaults (section 4.3 (8)): the altitude hold and heading hold buttons are pressed, so a
// run switched to operate with no discrete set flies those modes, and IAS hold with the
// autothrottle switch on. A deck clears them as Table 4.3 clears cell 1307.
std::vector<std::pair<int, double>> default_buttons() {
  constexpr double kPressed = -1;
  return {{cell::ID.first() + static_cast<int>(fx::mode::kAltitudeHold), kPressed},
          {cell::ID.first() + static_cast<int>(fx::mode::kHeadingHold), kPressed}};
}

}  // namespace

Area modes_area() { return {{modeil(), apexec()}, {"MODEIL", "APEXEC"}, default_buttons()}; }

}  // namespace sharp::stoland
