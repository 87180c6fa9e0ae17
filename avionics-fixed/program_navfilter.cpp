// DIRCOS, INERAC, COMFIL and INERGM (issue 7 item 3, docs/navigation.md "The navigation filters")
// registered in their three forms with their cells, the float-against-fixed tolerances and their
// reasons, and COMFIL's BLOCK DATA. navigation_area() (program_navigation.cpp) places them in the frame.
#include "avionics-fixed/program_navfilter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <string_view>

#include <fmt/format.h>

#include "avionics-fixed/navfilter.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-fixed/stl.hpp"
#include "avionics-float/navfilter.hpp"
#include "harness/cells.hpp"
#include "harness/equiv.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kNavfilter{"avionics-float/navfilter.cpp", "avionics-fixed/navfilter.hpp",
                           "avionics-1819/navfilter.s"};
// COMFIL's listing is in bank 4, its own file (docs/navigation.md, "COMFIL"): bank 1 has no room for it.
constexpr Files kComfil{"avionics-float/navfilter.cpp", "avionics-fixed/navfilter.hpp", "avionics-1819/comfil.s"};

// gnc-notes C4's pole frequencies by source (rad/s), within its table's ranges.
constexpr double kOmegaMls = 0.25;        // MLS horizontal 0.2-0.3
constexpr double kOmegaTacan = 0.075;     // TACAN 0.05-0.1
constexpr double kOmegaIls = 0.2;         // ILS horizontal: the localizer and DME, below the MLS
constexpr double kOmegaElevation = 0.4;   // MLS (or ILS glideslope) vertical 0.3-0.5
constexpr double kOmegaBaro = 0.05;       // baro altitude 0.05
constexpr double kOmegaRadar = 0.5;       // radar altimeter 0.5-1.0 (the low end: K1 fits a word)

constexpr std::string_view kTrigTruncation =
    "SINCOS's 3 counts of 2**-15 on each of the three angles, through up to three products, and their "
    "truncations (a count each): up to 10 counts";
constexpr std::string_view kAccelTruncation =
    "the resolved sum truncated to 1000 per g (the accelerometers' own 1 mg, 33 counts) and x 33737 / 2**10 "
    "for 32.174 x 1.024; in the closed loop the float form has the exact signal, the words its rounding "
    "(IACCZB's 4 mg: up to 2 mg, 66 counts): 110 counts";
constexpr std::string_view kResidue =
    "the fixed form's residue below a count; the float form folds it into its exact state (0)";
constexpr std::string_view kPositionStep =
    "the float position is exact, the fixed one a count plus its residue: the carry lands either side, 1-2 counts";
constexpr std::string_view kVelocityStep =
    "V x 0.8, A x 0.2, B x 0.0125 and the gain products truncated in the residue: the carry, 1-2 counts";
constexpr std::string_view kResidual =
    "e = 16 (Z - X) - R/256 truncates the residue (a count) and the fade's quotient (a count)";
constexpr std::string_view kBias =
    "K3 times the residual's truncated count (R/256 at 4 per ft): 204.8 k3 a count, 3.2 for the MLS's k3, and "
    "K3 e truncated by the shift 12, a count: 4.2 (3.66 seen on equivalence.cpp's vectors)";
constexpr std::string_view kHeightBias =
    "K3 times the residual's truncated counts (R/256 at 4 per ft, and the fade's quotient e NAVSW / NAVFD while "
    "it ramps): 204.8 k3 a count, 26 for the radar's k3, two counts 52, plus the shift's (17 seen, 34 on the "
    "vectors that draw INAVSL up to 4)";
constexpr std::string_view kGroundSpeed =
    "the root rounded at 64 per ft/s, then x 25 / 2**4 (truncated): 2 counts of 100 per ft/s";
constexpr std::string_view kPathAngle =
    "t truncated at 2**15 and the series t(1 - t**2/3 + t**4/5) against atan: 0.05 deg (19 counts) at the "
    "limit t = 0.5, under a count below 10 deg";

harness::RoutineSpec dircos() {
  harness::RoutineSpec r = spec("DIRCOS",
                                "Body to runway direction cosines from the Euler angles IPHI ITHETA IPSI (3-2-1), "
                                "through SINCOS",
                                &fl::dircos, SHARP_FIXED_FORM(fx::dircos), kNavfilter);
  r.inputs = {cells(cell::IPHI, -60, 60), cells(cell::ITHETA, -30, 30), cells(cell::IPSI, -180, 180)};
  r.outputs = {cells(cell::IDCBR)};
  for (std::string_view element : {"IDCBR(1)", "IDCBR(2)", "IDCBR(3)", "IDCBR(4)", "IDCBR(5)", "IDCBR(6)",
                                    "IDCBR(7)", "IDCBR(8)", "IDCBR(9)"})
    r.tolerances.push_back({element, 10, kTrigTruncation});
  return r;
}

harness::RoutineSpec inerac() {
  harness::RoutineSpec r = spec("INERAC",
                                "The body specific force resolved into runway axes through DIRCOS, gravity removed",
                                &fl::inerac, SHARP_FIXED_FORM(fx::inerac), kNavfilter);
  r.inputs = {cells(cell::IDCBR, -0.99, 0.99), cells(cell::IACCXB, -0.5, 0.5), cells(cell::IACCYB, -0.5, 0.5),
              cells(cell::IACCZB, -2, 0)};
  r.outputs = {cells(cell::IAXNAV), cells(cell::IAYNAV), cells(cell::IAZNAV)};
  r.tolerances = {{"IAXNAV", 110, kAccelTruncation}, {"IAYNAV", 110, kAccelTruncation},
                  {"IAZNAV", 110, kAccelTruncation}};
  return r;
}

harness::RoutineSpec comfil() {
  harness::RoutineSpec r =
      spec("COMFIL",
           "Third-order complementary filter per axis x, y, h on the selected navaid's fix and INERAC's "
           "accelerations; dead reckoning on air data and wind; the transient reduction at a switch",
           &fl::comfil, SHARP_FIXED_FORM(fx::comfil), kComfil);
  r.inputs = {cells(cell::INAVSL, 0, 4),       cells(cell::IXMLS, -30000, 3000), cells(cell::IYMLS, -3000, 3000),
              cells(cell::IHMLS, 0, 3000),     cells(cell::IDS14, kDiscrete, 0), cells(cell::IXTCN, -30000, 3000),
              cells(cell::IYTCN, -3000, 3000), cells(cell::IXILS, -30000, 3000), cells(cell::IYILS, -3000, 3000),
              cells(cell::IHILS, 0, 3000),     cells(cell::IZCG, 0, 3000),       cells(cell::IRNALT, 0, 100),
              cells(cell::IRDALT, 0, 200),     cells(cell::IRDVAL, kDiscrete, 0), cells(cell::IRADLM),
              cells(cell::IAXNAV, -10, 10),    cells(cell::IAYNAV, -10, 10),     cells(cell::IAZNAV, -10, 10),
              cells(cell::IVXAIR, -250, 250),  cells(cell::IVYAIR, -100, 100),   cells(cell::IWNDX, -50, 50),
              cells(cell::IWNDY, -50, 50),     cells(cell::IKNAV),               cells(cell::INAVGH),
              cells(cell::INAVGV),             cells(cell::INAVFD),              cells(cell::IXCG, -30000, 3000),
              cells(cell::IYCG, -3000, 3000),  cells(cell::IHCG, 0, 3000),       cells(cell::IVGND, 0, 250),
              cells(cell::IHDTCM, -30, 30),    cells(cell::IDCBR, -0.99, 0.99),
              cells(cell::IXVDM, -30000, 3000), cells(cell::IYVDM, -3000, 3000)};  // vor: INAVSL 4
  r.outputs = {cells(cell::INERR)};
  r.state = {cells(cell::INAVIN, kDiscrete, 0), cells(cell::IXNAV, -30000, 3000), cells(cell::IYNAV, -3000, 3000),
             cells(cell::IHNAV, 0, 3000),       cells(cell::IXDNAV, -250, 250),   cells(cell::IYDNAV, -100, 100),
             cells(cell::IHDNAV, -30, 30),      cells(cell::INAVR, -3.9, 3.9),    cells(cell::IDNVR, -0.015, 0.015),
             cells(cell::IBNAV, -2, 2),         cells(cell::INAVLS, 0, 4),        cells(cell::IHSRC, 0, 3),
             cells(cell::INAVSW, 0, 200),       cells(cell::INAVFH, kDiscrete, 0), cells(cell::INAVFV, kDiscrete, 0)};
  r.tolerances = {{"IXNAV", 2, kPositionStep},  {"IYNAV", 2, kPositionStep},   {"IHNAV", 2, kPositionStep},
                  {"IXDNAV", 2, kVelocityStep}, {"IYDNAV", 2, kVelocityStep},  {"IHDNAV", 2, kVelocityStep},
                  {"INAVR(1)", 4096, kResidue}, {"INAVR(2)", 4096, kResidue},  {"INAVR(3)", 256, kResidue},
                  {"IDNVR(1)", 64, kResidue},   {"IDNVR(2)", 64, kResidue},    {"IDNVR(3)", 64, kResidue},
                  {"INERR(1)", 3, kResidual},   {"INERR(2)", 3, kResidual},    {"INERR(3)", 3, kResidual},
                  {"IBNAV(1)", 5, kBias},       {"IBNAV(2)", 5, kBias},        {"IBNAV(3)", 55, kHeightBias}};
  return r;
}

harness::RoutineSpec inergm() {
  harness::RoutineSpec r = spec("INERGM",
                                "Ground speed and inertial flight-path angle from the navigation velocity",
                                &fl::inergm, SHARP_FIXED_FORM(fx::inergm), kNavfilter);
  r.inputs = {cells(cell::IXDNAV, -300, 300), cells(cell::IYDNAV, -300, 300), cells(cell::IHDNAV, -60, 60)};
  r.outputs = {cells(cell::IVGNAV), cells(cell::IGAMNV)};
  r.tolerances = {{"IVGNAV", 2, kGroundSpeed}, {"IGAMNV", 25, kPathAngle}};
  return r;
}

}  // namespace

FilterGains filter_gains(double omega) {
  // avionics-fixed/navfilter.hpp: K1 = 52428.8 k1, K2 = 52428.8 k2, K3 = 838860.8 k3; k = 3w, 3w**2, w**3.
  return {std::round(52428.8 * 3 * omega), std::round(52428.8 * 3 * omega * omega),
          std::round(838860.8 * omega * omega * omega)};
}

PeakGains peak_gains(double omega, double wind_lag_frames) {
  // The response to a step in the fix, whose frame-to-frame changes are the impulse response: summed
  // until it has died out (e**-18 of the slower of the filter's pole and the wind's lag).
  const double k1 = 3 * omega, k2 = 3 * omega * omega, k3 = omega * omega * omega, dt = 0.05;
  const long frames = std::lround(18.0 * std::max(1.0 / (omega * dt), wind_lag_frames));
  double x = 0, v = 0, b = 0, w = 0;
  double before[5] = {}, sum[5] = {};
  for (long k = 0; k < frames; ++k) {
    const double e = 1.0 - x;
    const double now[5] = {x, v, b, e, w};
    for (int i = 0; i < 5; ++i) sum[i] += std::fabs(now[i] - before[i]), before[i] = now[i];
    w += (v - w) / wind_lag_frames;  // WIND's lag toward the navigation velocity (the air's is the same in both)
    x += (v + k1 * e) * dt;
    v += (b + k2 * e) * dt;
    b += k3 * e * dt;
  }
  return {sum[0], sum[1], sum[2], sum[3], sum[4]};
}

namespace {

constexpr std::string_view kFixCarried =
    "in the closed loop the two forms' fixes differ by their routines' tolerance each frame: the filter's peak "
    "gain from the fix (its impulse response's L1 norm) times that, the largest over the sources";
constexpr std::string_view kSwitchFrame =
    "a switch decided on a measured value (the radar's IRADLM, MLSTRY's timer) may fall in another frame in "
    "each form; the clock then differs by the frames since the switch before: up to its hold";
constexpr std::string_view kWindCarried =
    "the navigation velocity's difference through WIND's lag: the peak gain from the fix through COMFIL and the "
    "lag, times the fix's tolerance";
constexpr std::string_view kWindTurned =
    "the wind's loop tolerance turned into the runway's axes: |(dWx, dWy)|";
constexpr std::string_view kCrabCarried =
    "the cross wind's loop tolerance over 100 ft/s of true airspeed or more, in degrees";
constexpr std::string_view kGroundSpeedCarried =
    "the ground speed carries the horizontal velocities' loop tolerance: |dV| <= |(dVx, dVy)|";
constexpr std::string_view kPathAngleCarried =
    "the path angle carries the velocities': dGamma <= (dHdot + 0.2 dV) / 100 ft/s, for |tan gamma| <= 0.2 "
    "at 100 ft/s or faster";

// A fix's float-against-fixed difference in feet: the tolerance its routine declares, or the
// single-computation default.
double fix_difference_ft(const std::vector<harness::RoutineSpec>& area, std::string_view cell) {
  double lsb = harness::EquivOptions{}.float_tolerance_lsb;
  for (const harness::RoutineSpec& r : area)
    for (const harness::Tolerance& t : r.tolerances)
      if (t.cell == cell) lsb = std::max(lsb, t.lsb);
  return lsb * cell_lsb(cell);
}

struct Source {
  double omega;
  std::string_view fix;
};

// Each state's loop difference in feet (or ft/s, ft/s**2): the largest over the sources of an axis of
// the peak gain times the source's fix difference.
PeakGains carried(const std::vector<harness::RoutineSpec>& area, std::span<const Source> sources, double lag_frames) {
  PeakGains worst{0, 0, 0, 0, 0};
  for (const Source& s : sources) {
    const PeakGains g = peak_gains(s.omega, lag_frames);
    const double d = fix_difference_ft(area, s.fix);
    for (double PeakGains::*state :
         {&PeakGains::position, &PeakGains::velocity, &PeakGains::bias, &PeakGains::residual, &PeakGains::wind})
      worst.*state = std::max(worst.*state, g.*state * d);
  }
  return worst;
}

double counts(std::string_view cell, double physical) { return std::ceil(physical / cell_lsb(cell)); }

harness::RoutineSpec& find(std::vector<harness::RoutineSpec>& area, std::string_view name) {
  for (harness::RoutineSpec& r : area)
    if (r.name == name) return r;
  throw Error(fmt::format("the navigation area has no {}", name));
}

}  // namespace

void derive_loop_tolerances(std::vector<harness::RoutineSpec>& area,
                            const std::vector<std::pair<int, double>>& block_data) {
  // The VOR/DME's fix runs on the TACAN's gains.
  static constexpr Source kX[] = {
      {kOmegaMls, "IXMLS"}, {kOmegaTacan, "IXTCN"}, {kOmegaIls, "IXILS"}, {kOmegaTacan, "IXVDM"}};
  static constexpr Source kY[] = {
      {kOmegaMls, "IYMLS"}, {kOmegaTacan, "IYTCN"}, {kOmegaIls, "IYILS"}, {kOmegaTacan, "IYVDM"}};
  static constexpr Source kH[] = {{kOmegaElevation, "IHMLS"}, {kOmegaElevation, "IHILS"}, {kOmegaBaro, "IZCG"},
                                  {kOmegaRadar, "IRDALT"}};
  struct Axis {
    std::span<const Source> sources;
    std::string_view position, velocity, residual, bias, wind;
  };
  static constexpr Axis kAxes[] = {{kX, "IXNAV", "IXDNAV", "INERR(1)", "IBNAV(1)", "IWNDX"},
                                   {kY, "IYNAV", "IYDNAV", "INERR(2)", "IBNAV(2)", "IWNDY"},
                                   {kH, "IHNAV", "IHDNAV", "INERR(3)", "IBNAV(3)", {}}};
  const auto lag = std::find_if(block_data.begin(), block_data.end(),
                                [](const auto& value) { return value.first == stl::IWNDTC.number; });
  if (lag == block_data.end()) throw Error("the navigation area's BLOCK DATA has no IWNDTC for WIND's lag");
  harness::RoutineSpec& comfil = find(area, "COMFIL");
  harness::RoutineSpec& wind = find(area, "WIND");
  double velocity[3] = {}, wind_ft_s[2] = {};
  for (std::size_t a = 0; a < 3; ++a) {
    const Axis& axis = kAxes[a];
    const PeakGains worst = carried(area, axis.sources, lag->second);
    velocity[a] = worst.velocity;
    set_loop(comfil, axis.position, counts(axis.position, worst.position), kFixCarried);
    set_loop(comfil, axis.velocity, counts(axis.velocity, worst.velocity), kFixCarried);
    set_loop(comfil, axis.residual, counts(axis.residual, worst.residual), kFixCarried);
    set_loop(comfil, axis.bias, counts(axis.bias, worst.bias), kFixCarried);
    if (axis.wind.empty()) continue;
    wind_ft_s[a] = worst.wind;
    set_loop(wind, axis.wind, counts(axis.wind, worst.wind), kWindCarried);
  }
  set_loop(comfil, "INAVSW", fx::kSwitchClockMax, kSwitchFrame);
  harness::RoutineSpec& inergm = find(area, "INERGM");
  const double ground_speed = std::hypot(velocity[0], velocity[1]);
  set_loop(inergm, "IVGNAV", counts("IVGNAV", ground_speed), kGroundSpeedCarried);
  const double path_angle_deg = (velocity[2] + 0.2 * ground_speed) / 100.0 * 180.0 / std::numbers::pi;
  set_loop(inergm, "IGAMNV", counts("IGAMNV", path_angle_deg), kPathAngleCarried);
  harness::RoutineSpec& ilswnd = find(area, "ILSWND");
  const double wind_speed = std::hypot(wind_ft_s[0], wind_ft_s[1]);
  for (std::string_view cell : {"IHDWND", "ICRWND"}) set_loop(ilswnd, cell, counts(cell, wind_speed), kWindTurned);
  set_loop(ilswnd, "IWCRAB", counts("IWCRAB", wind_speed / 100.0 * 180.0 / std::numbers::pi), kCrabCarried);
}

harness::RoutineSpec dircos_routine() { return dircos(); }
harness::RoutineSpec inerac_routine() { return inerac(); }
harness::RoutineSpec comfil_routine() { return comfil(); }
harness::RoutineSpec inergm_routine() { return inergm(); }

std::vector<std::pair<int, double>> navfilter_block_data() {
  std::vector<std::pair<int, double>> data;
  const std::pair<int, double> sources[] = {{fx::kGainsMls, kOmegaMls},       {fx::kGainsTacan, kOmegaTacan},
                                            {fx::kGainsIls, kOmegaIls},       {fx::kGainsElevation, kOmegaElevation},
                                            {fx::kGainsBaro, kOmegaBaro},     {fx::kGainsRadar, kOmegaRadar}};
  for (const auto& [first, omega] : sources) {
    const FilterGains k = filter_gains(omega);
    const int cell0 = cell::IKNAV.first() + first - 1;
    data.push_back({cell0, k.k1});
    data.push_back({cell0 + 1, k.k2});
    data.push_back({cell0 + 2, k.k3});
  }
  data.push_back({cell::INAVGH.number, 500.0});  // gnc-notes C4: about 500 ft horizontal
  data.push_back({cell::INAVGV.number, 100.0});  // and 100 ft vertical
  data.push_back({cell::INAVFD.number, 100.0});  // faded in over 5 s
  data.push_back({cell::IRADLM.number, 100.0});  // the radar altimeter below about 100 ft
  return data;
}

}  // namespace sharp::stoland
