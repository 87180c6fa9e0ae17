// RMLS, LOCT and DECRAB (issue 8 item 3, docs/approach.md "Lateral approach") registered in their
// three forms with their cells, the float-against-fixed tolerances and exceptions with their reasons,
// and the lateral approach's BLOCK DATA.
#include "avionics-fixed/program_locapp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <span>
#include <string_view>

#include <fmt/format.h>

#include "avionics-fixed/locapp.hpp"
#include "avionics-fixed/modes.hpp"
#include "avionics-fixed/program_g4dbeg.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/locapp.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;
using harness::Form;

constexpr Files kLocapp{"avionics-float/locapp.cpp", "avionics-fixed/locapp.hpp", "avionics-1819/locapp.s"};

std::int32_t value(std::span<const word::Word> block, int number) {
  return block[static_cast<std::size_t>(number) - 1].value();
}

// LATINT's .GT. on |PHICOM| - 5 deg is a step: within a few counts of 1800 the float command and the
// fixed form's truncated one fall on either side of it; at 1800 exactly the listing's JPALP clears
// DZG5 where the FORTRAN keeps it (program.cpp's LATINT exceptions, here through LOCT).
bool phicom_near_five_degrees(std::span<const word::Word> after) {
  return std::abs(std::abs(value(after, cell::IPHCOM.number)) - 1800) <= 4;
}
bool phicom_at_five_degrees(std::span<const word::Word> after) {
  return std::abs(value(after, cell::IPHCOM.number)) == 1800 && value(after, cell::IHRNAV.number) != 0;
}
// The capture test is a step: the fixed reach (in counts of 4 ft) truncates three quotients, so near
// |ILCDEV| = reach the forms can decide apart.
bool at_the_capture_edge(std::span<const word::Word> after) {
  const std::int32_t error = value(after, cell::ILCDEV.number), rate = value(after, cell::IYDNAV.number);
  std::int32_t closing = error >= 0 ? -rate : rate;
  if (closing > 6400) closing = 6400;
  std::int32_t reach = 5;
  if (closing > 0) reach += closing * closing / 4096 / 94 + closing / 128;
  return std::abs(std::abs(error) - reach) <= 4;
}
// An error of exactly a half turn goes left in the fixed form's half-open wrap, either way in the
// float remainder: the 15-deg-limited rudder term takes the other sign.
bool heading_at_half_turn(std::span<const word::Word> after) {
  return std::abs(value(after, cell::IRWHDG.number) - value(after, cell::IPSIA.number)) == 64800;
}

constexpr std::string_view kCommand =
    "the two gains' divides by 1000 truncated and LATINT's (IZG5 ILATD2)/1000: a count each, and the bank limit's "
    "rounding at the edge";
constexpr std::string_view kIncrement = "LATINT's increment -(ILCDEV ILATD1)/1000 truncated: a count";
constexpr std::string_view kAzimuth = "IDMMLS ITANAZ / 65536 truncated: a count";
// From the azimuth ILCDEV is a truncated product (the navigation estimate's words are the float
// form's values exactly): its count, 4 ft, times IKLCY up to 0.09 deg/ft is 130 counts of the command,
// times ILATD1 up to 0.005 deg/ft 7 of LATINT's increment.
constexpr std::string_view kAzimuthCommand =
    "from the azimuth ILCDEV's truncated 4-ft count times IKLCY (to 0.09 deg/ft): 130 counts; the law's own 4";
constexpr std::string_view kAzimuthIncrement =
    "from the azimuth ILCDEV's truncated 4-ft count times ILATD1 (to 0.005 deg/ft): 7 counts; the divide's 1, and 1 more";
constexpr std::string_view kRudder = "the divide by 1000 truncated: a count";

std::vector<CellRange> track_inputs() {
  return {cells(cell::ILCVLD, kDiscrete, 0),   cells(cell::IYDNAV, -100, 100),  cells(cell::IKLCY, 0, 0.09),
          cells(cell::IKLCYD, 0, 1),           cells(cell::ILATD1, 0, 0.005),   cells(cell::ILATD2, 0, 1),
          cells(cell::IZG5, -20, 20),          cells(cell::IHRNAV, kDiscrete, 0), cells(cell::IHCG, -10, 200),
          cells(cell::IZ, -10, 0),             cells(cell::IHLCPL, 0, 50),      cells(cell::ILCPHL, 5, 10),
          cells(cell::IPHHDL, 5, 30)};
}

std::vector<CellRange> decrab_inputs() {
  return {cells(cell::IRWHDG, 0, 360), cells(cell::IPSIA, 0, 360), cells(cell::IKRDCB, 0, 5)};
}

std::vector<harness::Exception> latint_exceptions() {
  return {{Form::fixed, Form::emulated, "IDZG5",
           "LATINT's JPALP'CLRLIN also jumps on +0: at |PHICOM| = 1800 exactly the listing clears DZG5 where "
           "the FORTRAN's .GT. keeps it",
           &phicom_at_five_degrees},
          {Form::floating, Form::fixed, "IDZG5",
           "LATINT's .GT. on |PHICOM| - 5 deg is a step the float and the truncated fixed command can fall on "
           "either side of",
           &phicom_near_five_degrees}};
}

harness::RoutineSpec loct() {
  harness::RoutineSpec r = spec("LOCT",
                                "Localizer/azimuth track: bank from the cross-track deviation and rate, the "
                                "integral through LATINT, the bank limit (5 deg below 20 ft)",
                                &fl::loct, SHARP_FIXED_FORM(fx::loct), kLocapp);
  r.inputs = track_inputs();
  r.inputs.push_back(cells(cell::ILCDEV, -2000, 2000));
  r.state = {cells(cell::IPHCOM, -30, 30), cells(cell::IDZG5, -5, 5), cells(cell::IAL, -20, 20)};
  r.tolerances = {{"IPHCOM", 4, kCommand}, {"IDZG5", 1, kIncrement}};
  r.exceptions = latint_exceptions();
  return r;
}

harness::RoutineSpec decrab() {
  harness::RoutineSpec r = spec("DECRAB", "Decrab: the rudder term that yaws the heading to the runway's",
                                &fl::decrab, SHARP_FIXED_FORM(fx::decrab), kLocapp);
  r.inputs = decrab_inputs();
  r.outputs = {cells(cell::IDLRAP)};
  r.tolerances = {{"IDLRAP", 1, kRudder}};
  r.exceptions = {{Form::floating, Form::fixed, "IDLRAP",
                   "an error of exactly 180 deg turns left in the fixed wrap, either way in the float one",
                   &heading_at_half_turn}};
  return r;
}

harness::RoutineSpec rmls() {
  harness::RoutineSpec r =
      spec("RMLS",
           "Lateral MLS mode (IRMODE 14): the cross-track deviation, C9's intercept capture while armed, LOCT "
           "engaged, the decrab phase below IHDCRB",
           &fl::rmls, SHARP_FIXED_FORM(fx::rmls), kLocapp);
  r.inputs = track_inputs();
  const std::vector<CellRange> more = {
      cells(cell::IAPEN, kDiscrete, 0), cells(cell::IRMODE, 13, 15),       cells(cell::INAVIN, kDiscrete, 0),
      cells(cell::IYNAV, -2000, 2000),  cells(cell::IMLSOK, kDiscrete, 0), cells(cell::IYMAZ, -500, 500),
      cells(cell::IDMMLS, 0, 30000),    cells(cell::ITANAZ, -0.8, 0.8),    cells(cell::IHDCRB, 0, 60)};
  r.inputs.insert(r.inputs.end(), more.begin(), more.end());
  // IHRNAV and ILCVLD are RMLS's outputs, not inputs.
  std::erase_if(r.inputs, [](const CellRange& c) { return c.name == "IHRNAV" || c.name == "ILCVLD"; });
  for (const CellRange& c : decrab_inputs()) r.inputs.push_back(c);
  r.outputs = {cells(cell::ILCVLD), cells(cell::IHRNAV)};
  r.state = {cells(cell::ILCDEV, -2000, 2000),      cells(cell::ILCARM, kDiscrete, 0), cells(cell::ILCPFG, kDiscrete, 0),
             cells(cell::IDCRAB, kDiscrete, 0),     cells(cell::IPHCOM, -30, 30),      cells(cell::IDZG5, -5, 5),
             cells(cell::IDLRAP, -10, 10),          cells(cell::IAL, -20, 20)};
  r.tolerances = {{"IPHCOM", 134, kAzimuthCommand}, {"IDZG5", 9, kAzimuthIncrement}, {"ILCDEV", 1, kAzimuth},
                  {"IDLRAP", 1, kRudder},           {"IZG5", 0, {}, 0, {}, kOpenInLockstep}};
  r.exceptions = latint_exceptions();
  const std::vector<harness::Exception> capture = {
      {Form::floating, Form::fixed, "ILCPFG", "the capture test is a step the truncated fixed reach moves by a few counts",
       &at_the_capture_edge},
      {Form::floating, Form::fixed, "ILCARM", "the capture test is a step the truncated fixed reach moves by a few counts",
       &at_the_capture_edge},
      {Form::floating, Form::fixed, "IDLRAP",
       "an error of exactly 180 deg turns left in the fixed wrap, either way in the float one", &heading_at_half_turn}};
  r.exceptions.insert(r.exceptions.end(), capture.begin(), capture.end());
  return r;
}

// The lateral approach's gains and limits (docs/approach.md), in physical units; per frame over 50 ms.
std::vector<std::pair<int, double>> locapp_block_data() {
  return {
      // LOCT: GNC-NOTES C9'S K_Y AT 70 KT; K_YDOT TUNED ON THE C-8A (C9'S 0.35 OVERSHOOTS 110 FT FROM A
      // 200-FT OFFSET: DOCS/APPROACH.MD); C7'S SMALL INTEGRAL, 0.0005 DEG/(FT S), UP TO 3 DEG OF BANK
      {cell::IKLCY.number, 0.03},      // deg bank per ft
      {cell::IKLCYD.number, 0.8},      // deg bank per ft/s
      {cell::ILATD1.number, 0.00025},  // deg of IZG5 per ft per frame
      {cell::ILATD2.number, 0.1},    // deg bank per deg of IZG5
      {cell::IYG.first() + 4, 30.0}, // deg: IZG5's limit, 3 deg of bank through ILATD2
      {cell::ILCPHL.number, 5.0},    // deg: gnc-notes C9, below 20 ft
      {cell::IHLCPL.number, 20.0},   // ft of wheel height
      // DECRAB: FROM 40 FT OF WHEEL HEIGHT, 2 DEG RUDDER PER DEG
      {cell::IHDCRB.number, 40.0},   // ft of wheel height: gnc-notes C9's 30-50 ft
      {cell::IKRDCB.number, 2.0},    // deg rudder per deg
  };
}

constexpr std::string_view kNavigatedIncrement =
    "one call's, plus ILCDEV = IYNAV (INAVIN) carrying COMFIL's closed-loop bound on it, times ILATD1 up to "
    "0.005 deg/ft";
constexpr double kLargestLatd1DegPerFt = 0.005;  // the registration's ILATD1 interval

// RMLS's IPHCOM in its own mode: LOCT's bank command from the deviation, the navigation's cross rate and
// LATINT's integral, each an input the two forms compute their own way in the closed loop.
constexpr std::string_view kTrackCarried =
    "LOCT: -K_y ILCDEV - K_ydot IYDNAV + ILATD2 IZG5, then limited: the deviation's, the cross rate's and the "
    "integral's differences times the BLOCK DATA's K_y, K_ydot and ILATD2";
constexpr std::string_view kLateralCapture =
    "RMLS's intercept test on the float form's deviation, a hair from the fixed one's, passes a frame apart: the "
    "roll mode word IRMODE reaches the lateral MLS mode (14) a frame later or earlier, the command steps with it";
constexpr int kCaptureFrames = 1;

double gain(std::string_view cell) {
  const std::optional<int> number = harness::find_cell(stl::table(), cell);
  for (const auto& [n, value] : locapp_block_data())
    if (number && n == *number) return value;
  throw Error(fmt::format("the lateral approach's BLOCK DATA has no {}", cell));
}

}  // namespace

void derive_rmls_loop_tolerances(harness::Program& p) {
  const common::CommonBlock& block = stl::table();
  const harness::Tolerance& position = tolerance(p.routine("COMFIL"), "IYNAV");
  const double deviation_ft = std::max(position.lsb, position.loop_lsb) * block.covering(cell::IYNAV.number)->lsb();
  harness::Tolerance& increment = declared(registered(p, "RMLS"), "IDZG5");
  increment.loop_lsb =
      increment.lsb + std::ceil(deviation_ft * kLargestLatd1DegPerFt / block.covering(cell::IDZG5.number)->lsb());
  increment.loop_why = kNavigatedIncrement;
  // IPHCOM's first declaration is AP4DLT's 4D bound; RMLS's judges the frames of its mode.
  harness::Tolerance& command = declared(registered(p, "RMLS"), "IPHCOM");
  command.writer_mode = "IRMODE", command.writer_modes = {static_cast<double>(avionics_fixed::mode::kLateralMls)};
  command.carried = {{"ILCDEV", gain("IKLCY")}, {"IYDNAV", gain("IKLCYD")}, {"IZG5", gain("ILATD2")}};
  command.carried_why = kTrackCarried;
  command.transitions = {"IRMODE"}, command.transition_frames = kCaptureFrames, command.transition_why = kLateralCapture;
}

Area locapp_area() { return {{rmls(), loct(), decrab()}, {"RMLS"}, locapp_block_data()}; }

}  // namespace sharp::stoland
