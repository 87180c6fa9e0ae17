#include "avionics-fixed/program.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "avionics-1819/sources.hpp"
#include "avionics-fixed/clock.hpp"
#include "avionics-fixed/engage.hpp"
#include "avionics-fixed/input.hpp"
#include "avionics-fixed/integ.hpp"
#include "avionics-fixed/latint.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/pitch.hpp"
#include "avionics-fixed/program_ap4d.hpp"
#include "avionics-fixed/program_approach.hpp"
#include "avionics-fixed/program_g4dbeg.hpp"
#include "avionics-fixed/program_guidance.hpp"
#include "avionics-fixed/program_locapp.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/roll.hpp"
#include "avionics-fixed/stl.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "avionics-fixed/stored_trajectory.hpp"
#include "avionics-float/clock.hpp"
#include "avionics-float/engage.hpp"
#include "avionics-float/input.hpp"
#include "avionics-float/integ.hpp"
#include "avionics-float/latint.hpp"
#include "avionics-float/limit.hpp"
#include "avionics-float/pitch.hpp"
#include "avionics-float/roll.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::CellRange;
using harness::cells;

// The elements of IMDSWT(2,5) in storage order, named as the report does.
constexpr std::array<std::string_view, 10> kModeSwitchNames{
    "IMDSWT(1,1)", "IMDSWT(2,1)", "IMDSWT(1,2)", "IMDSWT(2,2)", "IMDSWT(1,3)",
    "IMDSWT(2,3)", "IMDSWT(1,4)", "IMDSWT(2,4)", "IMDSWT(1,5)", "IMDSWT(2,5)"};
static_assert(kModeSwitchNames.size() == std::remove_cvref_t<decltype(cell::IMDSWT)>::size);

// Float-against-fixed tolerances of recursive states (docs/routines.md, "Tolerances"). Given the same
// inputs, the fixed integral sums increments rounded to the count, the float one exact increments:
// the difference is a random walk of steps within half a count, 3 sigma = 3 sqrt(N / 12) counts
// after N frames, 40 counts for runs of two minutes (2400 frames); the commands that add the integral
// inherit it. A washout's state rounds each step and feeds it back: the rounding settles at half a
// count times its time constant over the frame, 50 counts for ITWSHR up to 5 s.
constexpr std::string_view kIntegralDrift =
    "an integral of rounded increments drifts from the exact one as a random walk: 3 sqrt(N/12) counts after N "
    "frames, 40 for two minutes";
constexpr std::string_view kWashoutDrift =
    "a washout's rounding settles at 0.5 count x its time constant / 50 ms: 50 counts for ITWSHR up to 5 s";
// The yaw damper's rudder command is IKR times the washout: 50 counts of IWASHR (6.9e-4 deg/s each)
// times IKR up to 3 are 0.104 deg, 6 counts of IDLRCS, plus the command's own rounding.
// In the loop the float form reads the yaw rate unrounded where the fixed one reads its count: the
// washout's low pass passes that half count at its unit gain.
constexpr std::string_view kWashoutLoop =
    "one call's 50, plus the yaw rate's rounding at the interface (half a count of IPSDOT) through the low pass";
double washout_loop_lsb() {
  const common::CommonBlock& block = cell::table();
  return 50 + std::ceil(0.5 * block.covering(cell::IPSDOT.number)->lsb() / block.covering(cell::IWASHR.number)->lsb());
}
constexpr std::string_view kWashoutCommandDrift =
    "the rudder command inherits the washout's drift times IKR: 50 counts x 3 = 6 counts of IDLRCS, plus rounding";
// PITATT's rate-limited command IZG(1) steps to ITHCOM count for count once it has caught up with it, so
// it carries whatever the float and fixed ITHCOM differ by: the outer loops declare 40 counts of drift
// for it (program_vertical.cpp, "kDrift").
constexpr std::string_view kCommandFollowerDrift =
    "the rate-limited command steps to ITHCOM count for count: it inherits the vertical laws' 40 counts of ITHCOM";
// Its step is ITHCOM less the rate-limited command, each within 40 counts.
constexpr std::string_view kCommandStepDrift =
    "the step ITHCOM - IZG(1) up to the rate limit: both carry the vertical laws' 40 counts of drift";
constexpr std::string_view kServoRounding = "the servo command's rounding to the 0.01654 deg count";

constexpr double kMode = -1, kOperate = 1;

std::int32_t value(std::span<const word::Word> block, int number) {
  return block[static_cast<std::size_t>(number) - 1].value();
}

// Fig. 2.2's JPALP jumps on +0: at |PHICOM| = 1800 exactly the listing clears DZG5, the FORTRAN's
// .GT. keeps it (with HORNAV set; without it both clear).
bool phicom_at_five_degrees(std::span<const word::Word> after) {
  return std::abs(value(after, cell::IPHCOM.number)) == 1800 && value(after, cell::IHRNAV.number) != 0;
}
// The FORTRAN holds IABS(IPHCOM)-1800 in IAL, its model of AL; the listing leaves it in the register.
// Near |PHICOM| = 5 deg the float sum and the fixed form's truncated sum can fall on either side of
// the .GT. test: the float form's PHICOM is then within a count of 1800.
bool phicom_near_five_degrees(std::span<const word::Word> after) {
  return std::abs(std::abs(value(after, cell::IPHCOM.number)) - 1800) <= 1;
}
bool ial_holds_the_test(std::span<const word::Word> after) {
  return value(after, cell::IAL.number) == std::abs(value(after, cell::IPHCOM.number)) - 1800;
}

constexpr Files kLatint{"avionics-float/latint.cpp", "avionics-fixed/latint.hpp", "avionics-1819/latint.s"};
constexpr Files kLimit{"avionics-float/limit.cpp", "avionics-fixed/limit.hpp", "avionics-1819/limit.s"};
constexpr Files kInteg{"avionics-float/integ.cpp", "avionics-fixed/integ.hpp", "avionics-1819/integ.s"};
constexpr Files kClock{"avionics-float/clock.cpp", "avionics-fixed/clock.hpp", "avionics-1819/clock.s"};
constexpr Files kInput{"avionics-float/input.cpp", "avionics-fixed/input.hpp", "avionics-1819/input.s"};
constexpr Files kEngage{"avionics-float/engage.cpp", "avionics-fixed/engage.hpp", "avionics-1819/engage.s"};
constexpr Files kPitch{"avionics-float/pitch.cpp", "avionics-fixed/pitch.hpp", "avionics-1819/pitch.s"};
constexpr Files kRoll{"avionics-float/roll.cpp", "avionics-fixed/roll.hpp", "avionics-1819/roll.s"};


harness::RoutineSpec latint() {
  harness::RoutineSpec r =
      spec("LATINT", "Lateral integrator load for the lateral modes that use an integral (Fig. 2.2, 2.3)",
           &fl::latint, SHARP_FIXED_FORM(fx::latint), kLatint);
  r.entry = "LATINC";
  r.inputs = {cells(cell::ILATD2, 0, 2), cells(cell::IZG5, -20, 20), cells(cell::IHRNAV, kDiscrete, 0)};
  r.outputs = {cells(cell::IDZG5)};
  r.state = {cells(cell::IPHCOM, -20, 20), cells(cell::IAL, -20, 20)};
  r.exceptions = {{harness::Form::fixed, harness::Form::emulated, "IDZG5",
                   "the listing's JPALP'CLRLIN also jumps on +0: at |PHICOM| = 1800 exactly it clears "
                   "DZG5 where the FORTRAN's .GT. keeps it (docs/scaled-types.md)",
                   &phicom_at_five_degrees},
                  {harness::Form::fixed, harness::Form::emulated, "IAL",
                   "the FORTRAN models the AL register as the cell IAL and leaves IABS(IPHCOM)-1800 in it; "
                   "the listing (called through LATINC, AL = IAL) leaves it in the register",
                   &ial_holds_the_test},
                  {harness::Form::floating, harness::Form::fixed, "IDZG5",
                   "the .GT. test on |PHICOM| - 5 deg is a step: within a count of 1800 the float and the "
                   "fixed form's truncated PHICOM can fall on either side of it",
                   &phicom_near_five_degrees}};
  return r;
}

harness::RoutineSpec limit() {
  harness::RoutineSpec r = spec("LIMIT", "Symmetric limiter: IAL limited to +-IAU (the listing's AL and AU)",
                                &fl::limit, SHARP_FIXED_FORM(fx::limit), kLimit);
  r.entry = "LIMITC";
  r.inputs = {cells(cell::IAU, 0, 50)};
  r.state = {cells(cell::IAL, -100, 100)};
  return r;
}

harness::RoutineSpec integg() {
  harness::RoutineSpec r = spec("INTEGG", "Unity gain integrators ZG(14) += DZG, limited by YG", &fl::integg,
                                SHARP_FIXED_FORM(fx::integg), kInteg);
  r.inputs = {cells(cell::IDZG, -5, 5), cells(cell::IYG, 0, 40)};
  r.state = {cells(cell::IZG, -30, 30)};
  return r;
}

harness::RoutineSpec integn() {
  harness::RoutineSpec r = spec("INTEGN", "Unity gain integrators ZN(12) += DZN, limited by YN", &fl::integn,
                                SHARP_FIXED_FORM(fx::integn), kInteg);
  r.inputs = {cells(cell::IDZN, -60000, 60000), cells(cell::IYN, 0, 100000)};
  r.state = {cells(cell::IZN, -60000, 60000)};
  return r;
}

harness::RoutineSpec integc() {
  harness::RoutineSpec r = spec("INTEGC", "1/10 gain integrators ZC(18) += DZC/10 (truncated), limited by YC",
                                &fl::integc, SHARP_FIXED_FORM(fx::integc), kInteg);
  r.inputs = {cells(cell::IDZC, -131071, 131071), cells(cell::IYC, 0, 100000)};
  r.state = {cells(cell::IZC, -100000, 100000)};
  return r;
}

harness::RoutineSpec clock() {
  harness::RoutineSpec r =
      spec("CLOCK", "The 100 ms flag IFLAG and the one second flag IFLAG1 (section 3.3 (2))", &fl::clock,
           SHARP_FIXED_FORM(fx::clock), kClock);
  r.outputs = {cells(cell::IFLAG), cells(cell::IFLAG1)};
  r.state = {cells(cell::ICLOK2, 0, 3), cells(cell::ICLOK1, 0, 21)};
  return r;
}

harness::RoutineSpec input() {
  harness::RoutineSpec r =
      spec("INPUT",
           "Iteration number, touchdown cut-off IZ and Monte Carlo mode switches IMDSWT (section 3.3 (1))",
           &fl::input, SHARP_FIXED_FORM(fx::input), kInput);
  r.inputs = {cells(cell::IMODE, kMode, kOperate), cells(cell::IHCG, -20, 100), cells(cell::IZ, -40, 0)};
  for (int k = 0; k < static_cast<int>(kModeSwitchNames.size()); ++k) {
    const bool mode = k % 2 == 0;  // IMDSWT(1,j) is element 2j-1, a mode number; IMDSWT(2,j) an iteration
    r.inputs.push_back({kModeSwitchNames[static_cast<std::size_t>(k)], cell::IMDSWT.first() + k, 1,
                        mode ? -2.0 : 0.0, mode ? 18.0 : 6.0});
  }
  r.state = {cells(cell::ICOUNT, 0, 5), cells(cell::IDS44, kDiscrete, 0), cells(cell::ID, kDiscrete, 0)};
  return r;
}

harness::RoutineSpec engage() {
  harness::RoutineSpec r =
      spec("ENGAGE",
           "SAS engaged in operate with the SAS switch IDS07; attitude hold with the auto switch IDS06 too",
           &fl::engage, SHARP_FIXED_FORM(fx::engage), kEngage);
  r.inputs = {cells(cell::IMODE, kMode, kOperate), cells(cell::IDS07, kDiscrete, 0),
              cells(cell::IDS06, kDiscrete, 0)};
  r.outputs = {cells(cell::ISASEN), cells(cell::IAPEN)};
  return r;
}

harness::RoutineSpec pitatt() {
  harness::RoutineSpec r =
      spec("PITATT", "Pitch attitude hold: rate-limited command, proportional and integral elevator command",
           &fl::pitatt, SHARP_FIXED_FORM(fx::pitatt), kPitch);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::ITHETA, -30, 30), cells(cell::ITHRTL, 0, 10),
              cells(cell::IKTHTI, 0, 0.1), cells(cell::IKTHT, 0, 5)};
  r.outputs = {cells(cell::IDTHCM), cells(cell::IDZTHI), cells(cell::IDELAP)};
  r.state = {cells(cell::ITHCOM, -30, 30), cells(cell::ITHCMR, -15, 15), cells(cell::IZTHI, -10, 10)};
  r.tolerances = {{"ITHCMR", 40, kCommandFollowerDrift, 0, {}, kOpenInLockstep},
                  {"IDTHCM", 0, {}, 80, kCommandStepDrift},
                  {"IDZTHI", 0, {}, 0, {}, kOpenInLockstep},  // the integral's increment, on ITHCOM's open drift
                  {"IZTHI", 40, kIntegralDrift, 0, {}, kOpenInLockstep},
                  {"IDELAP", 40, kIntegralDrift, 0, {}, kOpenInLockstep}};
  return r;
}

harness::RoutineSpec pitsas() {
  harness::RoutineSpec r =
      spec("PITSAS", "Pitch SAS: pitch rate damping plus the attitude hold's command, to the elevator servo",
           &fl::pitsas, SHARP_FIXED_FORM(fx::pitsas), kPitch);
  r.inputs = {cells(cell::ISASEN, kDiscrete, 0), cells(cell::ITHDOT, -0.5, 0.5), cells(cell::IKQ, 0, 3),
              cells(cell::IDELAP, -30, 30)};
  r.outputs = {cells(cell::IDELCS)};
  r.tolerances = {{"IDELCS", 4, kServoRounding, 0, {}, kOpenInLockstep}};
  return r;
}

harness::RoutineSpec rolatt() {
  harness::RoutineSpec r =
      spec("ROLATT", "Roll attitude hold: rate-limited command, proportional and integral aileron command",
           &fl::rolatt, SHARP_FIXED_FORM(fx::rolatt), kRoll);
  r.inputs = {cells(cell::IAPEN, kDiscrete, 0), cells(cell::IPHI, -30, 30), cells(cell::IPHRTL, 0, 10),
              cells(cell::IKPHII, 0, 0.1), cells(cell::IKPHI, 0, 5.5)};
  r.outputs = {cells(cell::IDPHCM), cells(cell::IDZPHI), cells(cell::IDLAAP)};
  r.state = {cells(cell::IPHCOM, -30, 30), cells(cell::IPHCMR, -30, 30), cells(cell::IZPHI, -5, 5)};
  r.tolerances = {{"IZPHI", 40, kIntegralDrift, 0, {}, kOpenInLockstep},
                  {"IDLAAP", 40, kIntegralDrift, 0, {}, kOpenInLockstep}};
  return r;
}

harness::RoutineSpec rysas() {
  harness::RoutineSpec r = spec(
      "RYSAS", "Roll and yaw SAS: roll rate damping, washed-out yaw damper and aileron-rudder interconnect",
      &fl::rysas, SHARP_FIXED_FORM(fx::rysas), kRoll);
  r.inputs = {cells(cell::ISASEN, kDiscrete, 0),
              cells(cell::IPHDOT, -0.5, 0.5),
              cells(cell::IKPHDB, 0, 3),
              cells(cell::IDLAAP, -30, 30),
              cells(cell::IPSDOT, -0.5, 0.5),
              cells(cell::ITWSHR, 0.5, 5),
              cells(cell::IKR, 0, 3),
              cells(cell::IKARI, 0, 1),
              cells(cell::IDLRAP, -10, 10)};
  r.outputs = {cells(cell::IDLACS), cells(cell::IDLRCS)};
  r.state = {cells(cell::IWASHR, -0.5, 0.5)};
  r.tolerances = {{"IWASHR", 50, kWashoutDrift, washout_loop_lsb(), kWashoutLoop}, {"IDLRCS", 8, kWashoutCommandDrift}};
  return r;
}

void append(std::vector<std::string_view>& frame, std::vector<harness::RoutineSpec>& routines, Area area) {
  frame.insert(frame.end(), area.frame.begin(), area.frame.end());
  for (harness::RoutineSpec& r : area.routines) routines.push_back(std::move(r));
}

// Each added routine right after the one it names, in the order they were added.
void place(std::vector<std::string_view>& frame, std::vector<harness::RoutineSpec>& routines,
           std::vector<Placed> placed) {
  for (Placed& p : placed) {
    const auto after = std::find(frame.begin(), frame.end(), p.after);
    if (after == frame.end())
      throw Error(std::string(p.routine.name) + " is registered after " + std::string(p.after) +
                  ", which STLEXC does not call");
    frame.insert(after + 1, p.routine.name);
    routines.push_back(std::move(p.routine));
  }
}

harness::Program build() {
  harness::Program p;
  p.name = "STOLAND";
  p.block = &cell::table();
  p.routines = {input(),  clock(),  integg(), integn(), integc(), engage(),
                pitatt(), rolatt(), pitsas(), rysas(),  limit(),  latint()};
  p.frame = {"INPUT", "CLOCK", "INTEGG", "INTEGN", "INTEGC", "ENGAGE"};
  append(p.frame, p.routines, navigation_area());
  append(p.frame, p.routines, guidance_area());
  append(p.frame, p.routines, modes_area());
  append(p.frame, p.routines, vertical_area());
  append(p.frame, p.routines, approach_area());
  append(p.frame, p.routines, ap4d_area());
  append(p.frame, p.routines, lateral_area());
  append(p.frame, p.routines, locapp_area());
  for (std::string_view name : {"PITATT", "ROLATT", "PITSAS", "RYSAS"}) p.frame.push_back(name);
  append(p.frame, p.routines, speed_area());
  place(p.frame, p.routines, user_routines());
  p.executive = "STLEXC";
  const auto sources = avionics_1819::sources();
  p.listing_sources.assign(sources.begin(), sources.end());
  p.includes = {{"stl.inc", cell::assembler_include()}};
  p.block_data = block_data();
  p.terminate_cell = cell::IDS44.name;
  p.stored_trajectory = stored_trajectory();
  derive_loop_tolerances(registered(p, "G4DBEG"), p.routine("COMFIL"));
  derive_loop_tolerances(p);  // the 4D laws', from G4DBEG's
  derive_rmls_loop_tolerances(p);
  return p;
}

}  // namespace

const harness::Program& program() {
  static const harness::Program p = build();
  return p;
}

namespace {

// The gains, limits and time constants of the attitude holds and the SAS, and the touchdown cut-off.
std::vector<std::pair<int, double>> attitude_block_data() {
  return {
      // PITCH ATTITUDE HOLD AND SAS
      {cell::IKTHT.number, 3.0},    // deg elevator per deg
      {cell::IKTHTI.number, 0.04},  // 0.8 per s over the 50 ms frame
      {cell::ITHRTL.number, 3.0},   // deg/s
      {cell::ITHCML.number, 15.0},  // deg
      {cell::IYTHI.number, 10.0},   // deg elevator
      {cell::IKQ.number, 1.5},      // deg elevator per deg/s
      // ROLL ATTITUDE HOLD AND SAS
      {cell::IKPHI.number, 5.0},    // deg aileron per deg
      {cell::IKPHII.number, 0.0},   // none: gnc-notes C8 has no roll integral (docs/routines.md)
      {cell::IPHRTL.number, 5.0},   // deg/s
      {cell::IPHCML.number, 30.0},  // deg
      {cell::IYPHI.number, 5.0},    // deg aileron
      {cell::IKPHDB.number, 2.0},   // deg aileron per deg/s
      // YAW DAMPER
      {cell::IKR.number, 3.0},     // deg rudder per deg/s, washed out (lateral tuning: gust yaw)
      {cell::ITWSHR.number, 5.0},  // s
      {cell::IKARI.number, 0.5},   // deg rudder per deg aileron
      // TOUCHDOWN CUT-OFF: THE CG 8 FT ABOVE THE RUNWAY, THE MAIN WHEELS ON IT
      {cell::IZ.number, -8.0},
  };
}

}  // namespace

harness::RoutineSpec spec(std::string_view name, std::string_view description,
                          void (*floating)(harness::FloatBlock), harness::FixedForm fixed, const Files& files) {
  harness::RoutineSpec r;
  r.name = name;
  r.description = description;
  r.floating = floating;
  r.fixed = fixed;
  r.float_source = files.float_source;
  r.fixed_source = files.fixed_source;
  r.listing = files.listing;
  return r;
}

harness::RoutineSpec& registered(harness::Program& p, std::string_view name) {
  const auto it = std::find_if(p.routines.begin(), p.routines.end(), [&](const auto& r) { return r.name == name; });
  if (it == p.routines.end()) throw Error(std::string(name) + " is not registered");
  return *it;
}

harness::Tolerance& declared(harness::RoutineSpec& r, std::string_view cell) {
  for (harness::Tolerance& t : r.tolerances)
    if (t.cell == cell) return t;
  return r.tolerances.emplace_back(harness::Tolerance{cell, 0, {}});
}

void set_loop(harness::RoutineSpec& r, std::string_view cell, double lsb, std::string_view why) {
  harness::Tolerance& t = declared(r, cell);
  t.loop_lsb = lsb, t.loop_why = why;
}

double cell_lsb(std::string_view cell) {
  const common::CommonBlock& block = stl::table();
  return block.covering(*harness::find_cell(block, cell))->lsb();
}

std::vector<std::pair<int, double>> block_data() {
  std::vector<std::pair<int, double>> all = attitude_block_data();
  for (Area (*area)() : {&navigation_area, &guidance_area, &modes_area, &vertical_area, &approach_area, &ap4d_area, &lateral_area, &locapp_area, &speed_area}) {
    const std::vector<std::pair<int, double>> gains = area().block_data;
    all.insert(all.end(), gains.begin(), gains.end());
  }
  return all;
}

}  // namespace sharp::stoland
