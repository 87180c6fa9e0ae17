// DIRCOS, INERAC, COMFIL and INERGM (issue 7 item 3, docs/navigation.md "The navigation filters")
// registered in their three forms with their cells, the float-against-fixed tolerances and their
// reasons, and COMFIL's BLOCK DATA. navigation_area() (program_navigation.cpp) places them in the frame.
#include "avionics-fixed/program_navfilter.hpp"

#include <cmath>
#include <string_view>

#include "avionics-fixed/navfilter.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/navfilter.hpp"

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
    "K3 times the residual's truncated count (R/256 at 4 per ft): 204.8 k3 a count, 26 for the radar's k3 "
    "(17 seen)";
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
  r.inputs = {cells(cell::INAVSL, 0, 3),       cells(cell::IXMLS, -30000, 3000), cells(cell::IYMLS, -3000, 3000),
              cells(cell::IHMLS, 0, 3000),     cells(cell::IDS14, kDiscrete, 0), cells(cell::IXTCN, -30000, 3000),
              cells(cell::IYTCN, -3000, 3000), cells(cell::IXILS, -30000, 3000), cells(cell::IYILS, -3000, 3000),
              cells(cell::IHILS, 0, 3000),     cells(cell::IZCG, 0, 3000),       cells(cell::IRNALT, 0, 100),
              cells(cell::IRDALT, 0, 200),     cells(cell::IRDVAL, kDiscrete, 0), cells(cell::IRADLM),
              cells(cell::IAXNAV, -10, 10),    cells(cell::IAYNAV, -10, 10),     cells(cell::IAZNAV, -10, 10),
              cells(cell::IVXAIR, -250, 250),  cells(cell::IVYAIR, -100, 100),   cells(cell::IWNDX, -50, 50),
              cells(cell::IWNDY, -50, 50),     cells(cell::IKNAV),               cells(cell::INAVGH),
              cells(cell::INAVGV),             cells(cell::INAVFD),              cells(cell::IXCG, -30000, 3000),
              cells(cell::IYCG, -3000, 3000),  cells(cell::IHCG, 0, 3000),       cells(cell::IVGND, 0, 250),
              cells(cell::IHDTCM, -30, 30),    cells(cell::IDCBR, -0.99, 0.99)};
  r.outputs = {cells(cell::INERR)};
  r.state = {cells(cell::INAVIN, kDiscrete, 0), cells(cell::IXNAV, -30000, 3000), cells(cell::IYNAV, -3000, 3000),
             cells(cell::IHNAV, 0, 3000),       cells(cell::IXDNAV, -250, 250),   cells(cell::IYDNAV, -100, 100),
             cells(cell::IHDNAV, -30, 30),      cells(cell::INAVR, -3.9, 3.9),    cells(cell::IDNVR, -0.015, 0.015),
             cells(cell::IBNAV, -2, 2),         cells(cell::INAVLS, 0, 3),        cells(cell::IHSRC, 0, 3),
             cells(cell::INAVSW, 0, 200),       cells(cell::INAVFH, kDiscrete, 0), cells(cell::INAVFV, kDiscrete, 0)};
  r.tolerances = {{"IXNAV", 2, kPositionStep},  {"IYNAV", 2, kPositionStep},   {"IHNAV", 2, kPositionStep},
                  {"IXDNAV", 2, kVelocityStep}, {"IYDNAV", 2, kVelocityStep},  {"IHDNAV", 2, kVelocityStep},
                  {"INAVR(1)", 4096, kResidue}, {"INAVR(2)", 4096, kResidue},  {"INAVR(3)", 256, kResidue},
                  {"IDNVR(1)", 64, kResidue},   {"IDNVR(2)", 64, kResidue},    {"IDNVR(3)", 64, kResidue},
                  {"INERR(1)", 3, kResidual},   {"INERR(2)", 3, kResidual},    {"INERR(3)", 3, kResidual},
                  {"IBNAV(1)", 5, kBias},       {"IBNAV(2)", 5, kBias},        {"IBNAV(3)", 30, kHeightBias}};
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
