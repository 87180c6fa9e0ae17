// The lateral area of the autopilot (docs/autopilot-lateral.md): heading hold HDGHLD, which also
// flies the go-around's wings level and heading hold, and heading select HDGSEL, registered in their
// three forms, their place in STLEXC's frame and their gains as BLOCK DATA.
#include <cstdlib>
#include <span>

#include "avionics-fixed/lateral.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/lateral.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kLateral{"avionics-float/lateral.cpp", "avionics-fixed/lateral.hpp", "avionics-1819/lateral.s"};

// The heading law's float form forms the gain terms exactly, the fixed form truncates each of its two
// quotients to the count: IPHCOM may differ by up to two counts.
constexpr std::string_view kRudderQuotient =
    "the fixed form truncates (IKPSR x LIMIT(E, IPSRLM))/1000 to the count, the float form does not";
constexpr std::string_view kTwoQuotients =
    "the fixed form truncates (IKPSI x E)/1000 and (IKPSDT x IPSDOT)/1000 to the count each, the float form "
    "does not";

// At an error of exactly half a turn the short way round is a tie: the float difference of the two
// headings can fall a rounding either side of 180 deg where the words are exactly 64800 apart, and the
// error (so the bank command) takes the other sign.
bool half_a_turn(std::span<const word::Word> after) {
  return std::abs(after[static_cast<std::size_t>(cell::IEPSY.number) - 1].value()) == 64800;
}
constexpr std::string_view kHalfTurn =
    "at an error of exactly 180 deg the short way round is a tie: the float difference of the headings "
    "falls a rounding either side of it, and the error and the bank command take the other sign";

std::vector<harness::Exception> tie_exceptions() {
  return {{harness::Form::floating, harness::Form::fixed, "IEPSY", kHalfTurn, &half_a_turn},
          {harness::Form::floating, harness::Form::fixed, "IPHCOM", kHalfTurn, &half_a_turn},
          {harness::Form::floating, harness::Form::fixed, "IDLRAP", kHalfTurn, &half_a_turn}};
}

// The heading law's inputs, common to both routines. The yaw rate's range passes the law's 30 deg/s
// limit (0.524 rad/s) so that the limit is exercised: with it and these gains no product or quotient
// can leave a word for any IPSDOT.
std::vector<harness::CellRange> heading_law_inputs() {
  return {cells(cell::IPSIA, 0, 360), cells(cell::IPSDOT, -0.7, 0.7), cells(cell::IKPSI, 0, 2.5),
          cells(cell::IKPSDT, 0, 3),  cells(cell::IPHHDL, 0, 30),     cells(cell::IKPSR, 0, 10),
          cells(cell::IPSRLM, 0, 10)};
}

std::vector<harness::Tolerance> heading_law_tolerances() {
  return {{"IPHCOM", 2, kTwoQuotients}, {"IDLRAP", 1, kRudderQuotient}};
}

harness::RoutineSpec hdghld() {
  harness::RoutineSpec r = spec(
      "HDGHLD",
      "Heading hold (IRMODE 9) of IDHOLD, synced to IPSIA when not engaged; go-around (16): wings level, then "
      "heading hold",
      &fl::hdghld, SHARP_FIXED_FORM(fx::hdghld), kLateral);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IRMODE, 9, 16), cells(cell::IPHI, -10, 10)};
  const std::vector<harness::CellRange> law = heading_law_inputs();
  r.inputs.insert(r.inputs.end(), law.begin(), law.end());
  r.outputs = {cells(cell::IEPSY), cells(cell::IPHCOM), cells(cell::IDLRAP)};
  r.state = {cells(cell::IDHOLD, 0, 360), cells(cell::IGALVL, kDiscrete, 0)};
  r.exceptions = tie_exceptions();
  r.tolerances = heading_law_tolerances();
  return r;
}

harness::RoutineSpec hdgsel() {
  harness::RoutineSpec r =
      spec("HDGSEL", "Heading select (IRMODE 11): the heading law on IHDGSR, the short way round", &fl::hdgsel,
           SHARP_FIXED_FORM(fx::hdgsel), kLateral);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IRMODE, 10, 12), cells(cell::IHDGSR, 0, 360)};
  const std::vector<harness::CellRange> law = heading_law_inputs();
  r.inputs.insert(r.inputs.end(), law.begin(), law.end());
  r.outputs = {cells(cell::IEPSY), cells(cell::IPHCOM), cells(cell::IDLRAP)};
  r.exceptions = tie_exceptions();
  r.tolerances = heading_law_tolerances();
  return r;
}

}  // namespace

Area lateral_area() {
  return {{hdghld(), hdgsel()},
          {"HDGHLD", "HDGSEL"},
          {
              // HEADING HOLD AND SELECT (gnc-notes C8)
              // gnc-notes C8's K_psi of 1.5..2.5 makes a limit cycle on this aircraft, whose yaw rate
              // lags the bank by 2..3 s at 72 kt: the gains are the largest that roll out of a 10 deg
              // selection without overshoot there (docs/autopilot-lateral.md, "Tuning").
              {cell::IKPSI.number, 0.8},   // deg bank per deg heading error
              {cell::IKPSDT.number, 1.5},  // deg bank per deg/s yaw rate: the roll-out leads by 1.9 s
              {cell::IPHHDL.number, 25.0}, // deg, inside ROLATT's IPHCML of 30
              // The rudder term holds the heading against the gusts' weathervaning, which the bank
              // loop is too slow for (docs/autopilot-lateral.md, "The rudder term").
              {cell::IKPSR.number, 8.0},   // deg rudder per deg heading error, within the window
              {cell::IPSRLM.number, 2.0},  // deg: the window; the term fades to 0 at 4 deg of error
          }};
}

}  // namespace sharp::stoland
