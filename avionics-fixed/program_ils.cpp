// The ILS routines (docs/navigation.md, "ILS"): VHFILS and SBILS registered in their three forms,
// and the ILS sites as BLOCK DATA from the one Airfield the aircraft side's ILS (Vhfils) is built from.
#include "avionics-fixed/program_ils.hpp"

#include <numbers>
#include <string_view>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/ils.hpp"
#include "avionics-fixed/ils.hpp"
#include "avionics-fixed/registration.hpp"
#include "avionics-float/ils.hpp"
#include "support/error.hpp"

namespace sharp::stoland {
namespace {

namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;
namespace fl = sharp::avionics_float;
namespace env = sharp::aircraft::environment;
using harness::cells;

constexpr Files kIls{"avionics-float/ils.cpp", "avionics-fixed/ils.hpp", "avionics-1819/ils.s"};

constexpr double kDegPerRad = 180 / std::numbers::pi;

// Float against fixed (docs/navigation.md, "ILS: validation").
constexpr std::string_view kDdmAngleTruncation =
    "the DDM x deg-per-DDM product shifted 16 truncates a count, and the gain's cell rounds it by half a count "
    "of 360 per deg (7e-5 of the angle): up to 2 counts";
constexpr std::string_view kRangeTruncation =
    "the last height's RSHAL 4 truncates up to 4 ft of the rise, the root is rounded: up to 2 counts of 4 ft";
constexpr std::string_view kTrigTruncation =
    "SINCOS truncates x, s and each factor's product and quotient (a count of 2**-15 each): up to 3 counts";
constexpr std::string_view kFixTruncation =
    "the horizontal range's 2 counts and SINCOS's 3 counts of 2**-15 over 60000 ft (1.4 counts): up to 5 counts";
constexpr std::string_view kTangentTruncation =
    "TANGNT truncates x, s and each Horner step toward zero (a count each, the last multiplied by x): 4.8 counts "
    "of 2**-16 seen at 6 deg in the closed loop (examples/navigation/mls-vs-ils.toml)";
constexpr std::string_view kHeightTruncation =
    "HILS = HILG + the tangent x the range to the antenna: the tangent's 4 counts of 2**-16 over 60000 ft are "
    "3.7 ft, the fix's 5 counts (20 ft) times the tangent another 4 ft; 4 per ft: 40 counts";

}  // namespace

harness::RoutineSpec vhfils() {
  harness::RoutineSpec r = spec("VHFILS",
                                "ILS localizer and glide-slope DDMs to the localizer azimuth and the glide-slope "
                                "elevation; the ILS validity",
                                &fl::vhfils, SHARP_FIXED_FORM(fx::vhfils), kIls);
  r.inputs = {cells(cell::ILOCDM, -0.4, 0.4), cells(cell::IGSDM, -0.4, 0.4), cells(cell::ILOCVL, kDiscrete, 0),
              cells(cell::IGSVL, kDiscrete, 0), cells(cell::ILOCK),         cells(cell::IGSK),
              cells(cell::IGPANG),              cells(cell::ILOCLM),        cells(cell::IGSLM)};
  r.outputs = {cells(cell::ILOCAN), cells(cell::IGSANG), cells(cell::IILSOK)};
  r.tolerances = {{"ILOCAN", 2, kDdmAngleTruncation}, {"IGSANG", 2, kDdmAngleTruncation}};
  return r;
}

harness::RoutineSpec sbils() {
  harness::RoutineSpec r = spec("SBILS",
                                "ILS localizer, glide slope and DME to runway x, y, h: the horizontal fix on the "
                                "last height, then the height from the glide slope",
                                &fl::sbils, SHARP_FIXED_FORM(fx::sbils), kIls);
  r.inputs = {cells(cell::IILSOK, kDiscrete, 0), cells(cell::IDMMLS, 1500, 60000), cells(cell::ILOCAN, -8, 8),
              cells(cell::IGSANG, 2, 12),         cells(cell::IXMAZ),               cells(cell::IYMAZ),
              cells(cell::IHMAZ),                 cells(cell::IXILG),               cells(cell::IYILG),
              cells(cell::IHILG)};
  r.outputs = {cells(cell::IILHOR), cells(cell::IILSIN), cells(cell::IILCOS), cells(cell::IXILS),
               cells(cell::IYILS),  cells(cell::IILTGS), cells(cell::IILGHR)};
  r.state = {cells(cell::IHILS, 0, 2000)};
  r.tolerances = {{"IILHOR", 2, kRangeTruncation}, {"IILSIN", 3, kTrigTruncation},
                  {"IILCOS", 3, kTrigTruncation},  {"IXILS", 5, kFixTruncation},
                  {"IYILS", 5, kFixTruncation},    {"IILTGS", 6, kTangentTruncation},
                  {"IILGHR", 7, kFixTruncation},   {"IHILS", 40, kHeightTruncation}};
  return r;
}

std::vector<std::pair<int, double>> ils_block_data() {
  const env::Airfield field = env::stoland_airfield();
  const env::IlsSites& ils = field.ils;
  const env::Antenna& dme = field.mls.dme;
  if (ils.localizer.position_ft.x() != dme.position_ft.x() || ils.localizer.position_ft.y() != dme.position_ft.y())
    throw Error("SBILS: the ILS localizer is not at the MLS DME's site, whose range its solution uses");
  if (ils.localizer.convention != env::AzimuthConvention::planar || ils.localizer.boresight_rad != std::numbers::pi)
    throw Error("SBILS: the ILS localizer must face the approach with a planar azimuth, as its solution assumes");
  const auto& gs = ils.glideslope.position_ft;
  return {
      {cell::IXILG.number, gs.x()},
      {cell::IYILG.number, gs.y()},
      {cell::IHILG.number, -gs.z()},
      {cell::ILOCK.number, ils.localizer_half_sector_rad * kDegPerRad / env::kLocalizerDdmAtHalfSector},
      {cell::IGSK.number, ils.glideslope_half_sector_rad() * kDegPerRad / env::kGlideslopeDdmAtHalfSector},
      {cell::IGPANG.number, ils.glide_path_rad * kDegPerRad},
      {cell::ILOCLM.number, env::kLocalizerDdmFullScale},
      {cell::IGSLM.number, env::kGlideslopeDdmFullScale},
  };
}

}  // namespace sharp::stoland
