#include "aircraft/environment/airfield.hpp"

#include <fmt/format.h>

#include <numbers>

#include "aircraft/environment/checks.hpp"
#include "support/error.hpp"

namespace sharp::aircraft::environment {

namespace {

void require_position(std::string_view what, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) require_finite(fmt::format("{} position[{}]", what, i), p[i]);
}

void require_ordered(std::string_view what, double lo, double hi) {
  require_finite(fmt::format("{} lower limit", what), lo);
  require_finite(fmt::format("{} upper limit", what), hi);
  if (!(lo < hi))
    throw Error(fmt::format("environment: {} limits must satisfy lower < upper (got {} .. {})", what,
                            lo, hi));
}

void validate_antenna(std::string_view what, const Antenna& a) {
  require_position(what, a.position_ft);
  require_finite(fmt::format("{} boresight", what), a.boresight_rad);
  const Coverage& c = a.coverage;
  require_ordered(fmt::format("{} azimuth coverage", what), c.azimuth_min_rad, c.azimuth_max_rad);
  require_ordered(fmt::format("{} elevation coverage", what), c.elevation_min_rad,
                  c.elevation_max_rad);
  constexpr double kHalfPi = std::numbers::pi / 2;
  if (c.azimuth_min_rad < -std::numbers::pi || c.azimuth_max_rad > std::numbers::pi ||
      c.elevation_min_rad < -kHalfPi || c.elevation_max_rad > kHalfPi)
    throw Error(fmt::format("environment: {} coverage must lie within azimuth -180..180 deg and "
                            "elevation -90..90 deg",
                            what));
  require_positive(fmt::format("{} coverage range", what), c.range_max_ft);
}

Antenna antenna(Eigen::Vector3d position_ft, double az_half_deg, double el_min_deg,
                double el_max_deg, double range_nmi) {
  Antenna a;
  a.position_ft = position_ft;
  a.coverage = {-az_half_deg * kRadPerDeg, az_half_deg * kRadPerDeg, el_min_deg * kRadPerDeg,
                el_max_deg * kRadPerDeg, range_nmi * kFtPerNmi};
  return a;
}

}  // namespace

void Airfield::validate() const {
  require_finite("runway heading", runway_heading_mag_rad);
  validate_antenna("MLS azimuth antenna", mls.azimuth);
  validate_antenna("MLS DME antenna", mls.dme);
  validate_antenna("MLS EL2 antenna", mls.elevation[kEl2]);
  validate_antenna("MLS EL3 antenna", mls.elevation[kEl3]);
  require_position("TACAN station", tacan.position_ft);
  require_positive("TACAN range limit", tacan.range_max_ft);
  require_positive("TACAN cone of confusion", tacan.cone_of_confusion_rad);
  require_at_most("TACAN cone of confusion", tacan.cone_of_confusion_rad, std::numbers::pi / 2);
  require_position("VOR/DME station", vor.position_ft);
  require_positive("VOR/DME range limit", vor.range_max_ft);
  require_positive("VOR/DME cone of confusion", vor.cone_of_confusion_rad);
  require_at_most("VOR/DME cone of confusion", vor.cone_of_confusion_rad, std::numbers::pi / 2);
  validate_antenna("ILS localizer antenna", ils.localizer);
  validate_antenna("ILS glide-slope antenna", ils.glideslope);
  require_positive("ILS glide path angle", ils.glide_path_rad);
  require_at_most("ILS glide path angle", ils.glide_path_rad, 15 * kRadPerDeg);
  require_positive("ILS localizer half course sector", ils.localizer_half_sector_rad);
  require_at_most("ILS localizer half course sector", ils.localizer_half_sector_rad, 10 * kRadPerDeg);
  require_positive("ILS glide-slope half sector fraction", ils.glideslope_half_sector_fraction);
  require_at_most("ILS glide-slope half sector fraction", ils.glideslope_half_sector_fraction, 0.5);
}

Airfield stoland_airfield() {
  Airfield f;
  // Azimuth and DME together 1,000 ft beyond the stop end of a 2,000-ft STOL runway; the approach
  // elevation (EL2) 400 ft right of the threshold, where the report's -6 deg initial condition
  // (XIC -6036 ft, HIC 632 ft) meets the ground; the flare elevation (EL3) beyond the touchdown zone.
  // Azimuth coverage reaches 2 deg below the horizon so that rollout stays covered.
  f.mls.azimuth = antenna({3000, 0, -10}, 40, -2, 15, 20);
  f.mls.dme = antenna({3000, 0, -10}, 40, -2, 20, 20);
  f.mls.elevation[kEl2] = antenna({0, 400, -5}, 40, 0.9, 15, 20);
  f.mls.elevation[kEl3] = antenna({1200, 400, -3}, 20, 0, 10, 3);
  f.tacan.position_ft = {1000, -2000, -15};
  // vor: a VORTAC, the VOR/DME on the TACAN's site (the report's "TACAN (VOR/DME)" station, section
  // 3.1). A VOR's cone of confusion is wider than a TACAN's: 50 deg; the DME's range 130 nmi (an
  // en-route VOR's service volume is 130 nmi at 18000 ft: no limit in the terminal area).
  f.vor.position_ft = f.tacan.position_ft;
  f.vor.cone_of_confusion_rad = 50 * kRadPerDeg;
  f.vor.range_max_ft = 130 * kFtPerNmi;
  // The localizer at the MLS azimuth/DME site (SBILS ranges on that DME); ICAO coverage: +-35 deg to
  // 17 nmi, up to 7 deg. The glide slope abeam the GPIP, 400 ft left (EL2 is right), on the runway's
  // -6 deg path; 0.45 to 1.75 of the path angle, 10 nmi. ICAO's +-8 deg are about the path's centre
  // line; seen from the antenna 400 ft beside it, +-30 deg keep the final segment to 700 ft from the
  // GPIP covered.
  f.ils.localizer = antenna({3000, 0, -10}, 35, -2, 7, 17);
  f.ils.glideslope = antenna({0, -400, -5}, 30, 0.45 * 6, 1.75 * 6, 10);
  return f;
}

}  // namespace sharp::aircraft::environment
