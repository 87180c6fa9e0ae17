// The navigation area (docs/navigation.md): the MLS position solution SBLGSN (section 5.2 (3)), the
// TACAN position (section 5.2 (2)) and the navaid validity and selection VLDNAV (MLSTRY, TACTRY;
// section 3.3 (6)), registered in their three forms, their place in STLEXC's frame (after ENGAGE,
// before the autopilot areas) and the navaid sites as BLOCK DATA, taken from the one Airfield the
// aircraft side's NAVMLS and VORTC are built from.
#include <numbers>
#include <string_view>
#include <vector>

#include "aircraft/environment/airfield.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/program_ils.hpp"
#include "avionics-fixed/program_navcom.hpp"
#include "avionics-fixed/program_navfilter.hpp"
#include "avionics-fixed/program_vor.hpp"
#include "avionics-fixed/program_wind.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/navigation.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
using harness::cells;

constexpr Files kNavigation{"avionics-float/navigation.cpp", "avionics-fixed/navigation.hpp",
                            "avionics-1819/navigation.s"};

// Float against fixed, single calls over the vectors' intervals (docs/navigation.md, "Validation").
constexpr std::string_view kTangentTruncation =
    "TANGNT truncates x, s and each Horner step toward zero (a count each), and 20626 counts per rad rounds "
    "20626.48: up to 4 counts of 2**-16";
// Found in the closed loop at the azimuth's coverage edge (examples/navigation/tacan-to-mls.toml).
constexpr std::string_view kTangentSeries =
    "TANGNT's 9th-order series leaves out 1382 x**11 / 155925 and beyond: half a count at 30 deg, 17 counts at "
    "the azimuth's +-40 deg coverage edge; with the truncations' 4: 22 counts of 2**-16";
constexpr std::string_view kTangentSeriesSquared =
    "A = 1 + tan**2 AZ + tan**2 EL carries the tangent's: 2 tan 40 deg x 22 + 4 = 40 counts";
constexpr std::string_view kQuadraticTruncation =
    "A and the partial products R A and D A are truncated to the count; TE's counts reach D and B through the "
    "elevation run: a few counts of 1/4 ft";
constexpr std::string_view kHeightTruncation =
    "HMLS = HMEL + TE x the horizontal range: TE's 4 counts of 2**-16 over 60000 ft are 3.7 ft, the range's "
    "counts times TE another 1 ft; 4 per ft: 25 counts";

harness::RoutineSpec sblgsn() {
  harness::RoutineSpec r =
      spec("SBLGSN",
           "MLS azimuth, EL2 and DME to runway x, y, h: X_R = (B - SQRT(B**2 - AC))/A (section 5.2 (3)), in "
           "the corrected scaling",
           &fl::sblgsn, SHARP_FIXED_FORM(fx::sblgsn), kNavigation);
  // tesxan: the elevation function TESXAN selected, EL2's site in BLOCK DATA.
  r.inputs = {cells(cell::IAZVAL, kDiscrete, 0), cells(cell::IELSVL, kDiscrete, 0),
              cells(cell::IDMVAL, kDiscrete, 0), cells(cell::IAZMLS, -40, 40),
              cells(cell::IELSEL, 1, 12),        cells(cell::IDMMLS, 1500, 60000),
              cells(cell::IXMAZ),                cells(cell::IYMAZ),
              cells(cell::IHMAZ),                cells(cell::IXELS),
              cells(cell::IYELS),                cells(cell::IHELS)};
  r.outputs = {cells(cell::ITANAZ), cells(cell::ITANEL), cells(cell::ISBA), cells(cell::ISBD),
               cells(cell::ISBB),   cells(cell::ISBS),   cells(cell::IXMLS), cells(cell::IYMLS),
               cells(cell::IDS14)};
  r.state = {cells(cell::IHMLS, 0, 2000)};
  r.tolerances = {{"ITANAZ", 22, kTangentSeries},      {"ITANEL", 4, kTangentTruncation},
                  {"ISBA", 40, kTangentSeriesSquared},     {"ISBD", 2, kQuadraticTruncation},
                  {"ISBB", 2, kQuadraticTruncation},   {"ISBS", 3, kQuadraticTruncation},
                  {"IXMLS", 3, kQuadraticTruncation},  {"IYMLS", 4, kQuadraticTruncation},
                  {"IHMLS", 25, kHeightTruncation}};
  // tesxan: a frame on the other elevation function in the float form at the switch point.
  r.exceptions = tesxan_switch_exceptions({"ITANEL", "ISBA", "ISBD", "ISBB", "ISBS"});
  return r;
}

constexpr std::string_view kTrigTruncation =
    "SINCOS truncates x, s and each factor's product and quotient (a count of 2**-15 each): up to 3 counts";
constexpr std::string_view kTacanTruncation =
    "the squares in 16 ft counts (the range and the rise truncated by up to 16 ft, the root rounded): up to 5 "
    "counts of 4 ft in the horizontal range; with UTIL2's real TACAN signals in the closed loop the float form "
    "has the exact range, the word its rounding: a count more";
constexpr std::string_view kTacanPositionTruncation =
    "the horizontal range's 5 counts and SINCOS's 3 counts of 2**-15 over 180000 ft (4 ft): 5.5 counts seen; "
    "a count more for the range word's rounding in the closed loop";

harness::RoutineSpec tacan() {
  harness::RoutineSpec r =
      spec("TACAN",
           "TACAN bearing and slant range to runway x, y: the horizontal range from the height above the "
           "station, resolved on the bearing from the runway axis",
           &fl::tacan, SHARP_FIXED_FORM(fx::tacan), kNavigation);
  r.inputs = {cells(cell::IDS12, kDiscrete, 0), cells(cell::IDS13, kDiscrete, 0), cells(cell::ITCBRG, 0, 359.9),
              cells(cell::ITCRNG, 3000, 180000), cells(cell::IHCG, 0, 3000), cells(cell::IXTAC),
              cells(cell::IYTAC), cells(cell::IHTAC), cells(cell::IRWHDG)};
  r.outputs = {cells(cell::ITCSIN), cells(cell::ITCCOS), cells(cell::ITCHOR), cells(cell::IXTCN),
               cells(cell::IYTCN)};
  r.tolerances = {{"ITCSIN", 3, kTrigTruncation}, {"ITCCOS", 3, kTrigTruncation},
                  {"ITCHOR", 6, kTacanTruncation}, {"IXTCN", 8, kTacanPositionTruncation},
                  {"IYTCN", 8, kTacanPositionTruncation}};
  return r;
}

harness::RoutineSpec vldnav() {
  harness::RoutineSpec r =
      spec("VLDNAV",
           "Navaid validity (MLSTRY, TACTRY) and selection: MLS usable for IMLSDL frames, else TACAN, else "
           "dead reckoning",
           &fl::vldnav, SHARP_FIXED_FORM(fx::vldnav), kNavigation);
  r.inputs = {cells(cell::IAZVAL, kDiscrete, 0), cells(cell::IDMVAL, kDiscrete, 0),
              cells(cell::IDS12, kDiscrete, 0),  cells(cell::IDS13, kDiscrete, 0),
              cells(cell::IMLSDL, 0, 60),
              cells(cell::IILSSL, kDiscrete, 0),  cells(cell::IILSOK, kDiscrete, 0),  // nav-ils
              cells(cell::IVOROK, kDiscrete, 0)};  // vor
  r.outputs = {cells(cell::IMLSOK), cells(cell::ITACOK), cells(cell::INAVSL), cells(cell::IDRFLG)};
  r.state = {cells(cell::IMLSTM, 0, 60)};
  return r;
}

// navrest: MLSTRY and TACTRY, the validity VLDNAV calls (docs/navigation.md "The rest of NAVCOM").
harness::RoutineSpec mlstry() {
  harness::RoutineSpec r = spec("MLSTRY",
                                "MLS validity: IMLSOK with the azimuth and DME valid, IMLSTM counting its frames to "
                                "IMLSDL",
                                &fl::mlstry, SHARP_FIXED_FORM(fx::mlstry), kNavigation);
  r.inputs = {cells(cell::IAZVAL, kDiscrete, 0), cells(cell::IDMVAL, kDiscrete, 0), cells(cell::IMLSDL, 0, 60)};
  r.outputs = {cells(cell::IMLSOK)};
  r.state = {cells(cell::IMLSTM, 0, 60)};
  return r;
}

harness::RoutineSpec tactry() {
  harness::RoutineSpec r = spec("TACTRY", "TACAN validity: ITACOK with neither IDS12 nor IDS13 set", &fl::tactry,
                                SHARP_FIXED_FORM(fx::tactry), kNavigation);
  r.inputs = {cells(cell::IDS12, kDiscrete, 0), cells(cell::IDS13, kDiscrete, 0)};
  r.outputs = {cells(cell::ITACOK)};
  return r;
}

constexpr double kDegPerRad = 180 / std::numbers::pi;

// The MLS sites as SBLGSN takes them (the azimuth and DME collocated, heights up), and the TACAN
// station and runway heading as TACAN takes them: the aircraft side's, so that they cannot differ.
std::vector<std::pair<int, double>> navigation_block_data() {
  const aircraft::environment::Airfield field = aircraft::environment::stoland_airfield();
  const aircraft::environment::MlsSites& mls = field.mls;
  if (mls.azimuth.position_ft != mls.dme.position_ft)
    throw Error("SBLGSN: the MLS azimuth and DME antennas are not collocated, as its solution assumes");
  const auto& el2 = mls.elevation[aircraft::environment::kEl2].position_ft;
  return {
      {cell::IXMAZ.number, mls.azimuth.position_ft.x()},
      {cell::IYMAZ.number, mls.azimuth.position_ft.y()},
      {cell::IHMAZ.number, -mls.azimuth.position_ft.z()},
      {cell::IXMEL.number, el2.x()},
      {cell::IYMEL.number, el2.y()},
      {cell::IHMEL.number, -el2.z()},
      {cell::IMLSDL.number, 40.0},  // 2 s (gnc-notes C4)
      {cell::IXTAC.number, field.tacan.position_ft.x()},
      {cell::IYTAC.number, field.tacan.position_ft.y()},
      {cell::IHTAC.number, -field.tacan.position_ft.z()},
      {cell::IRWHDG.number, field.runway_heading_mag_rad * kDegPerRad},
  };
}

}  // namespace

Area navigation_area() {
  // nav-wind: AIRACC, WIND and ILSWND (program_wind.cpp); WIND after the filters, once they run.
  std::vector<std::pair<int, double>> block_data = navigation_block_data();
  for (const auto& value : wind_block_data()) block_data.push_back(value);
  // nav-ils: VHFILS and SBILS (program_ils.cpp) between TACAN and VLDNAV, which selects the ILS.
  for (const auto& value : ils_block_data()) block_data.push_back(value);
  // nav-filter: DIRCOS INERAC COMFIL INERGM (program_navfilter.cpp) after AIRACC, before WIND.
  for (const auto& value : navfilter_block_data()) block_data.push_back(value);
  // vor: VORTAC VORTRY VORDME (program_vor.cpp) after TACAN, before VLDNAV, which selects the VOR/DME.
  for (const auto& value : vor_block_data()) block_data.push_back(value);
  // navrest: AUTONV FRMTO MODOFF NAVOFF (program_navcom.cpp) after VLDNAV, whose choice AUTONV may override.
  for (const auto& value : navcom_block_data()) block_data.push_back(value);
  std::vector<harness::RoutineSpec> routines = {
      sblgsn(),         tacan(),          vortac_routine(), vortry_routine(), vordme_routine(),
      vhfils(),         sbils(),          vldnav(),         airacc_routine(), dircos_routine(),
      inerac_routine(), comfil_routine(), inergm_routine(), wind_routine(),   ilswnd_routine(),
      mlstry(),         tactry(),  // navrest: called by VLDNAV
      autonv_routine(), frmto_routine(),  modoff_routine(), navoff_routine(),
      tesxan_routine()};  // tesxan: before SBLGSN, which takes its elevation function
  // COMFIL's and INERGM's closed-loop tolerances follow from the fix routines' (program_navfilter.cpp).
  derive_loop_tolerances(routines, block_data);
  return {std::move(routines),
          {"TESXAN", "SBLGSN", "TACAN", "VORTAC", "VORTRY", "VORDME", "VHFILS", "SBILS", "VLDNAV", "AUTONV", "FRMTO", "MODOFF",
           "NAVOFF", "AIRACC", "DIRCOS", "INERAC", "COMFIL", "INERGM", "WIND", "ILSWND"},
          block_data};
}

}  // namespace sharp::stoland
