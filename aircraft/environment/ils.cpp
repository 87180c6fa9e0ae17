#include "aircraft/environment/ils.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/streams.hpp"
#include "support/error.hpp"

namespace sharp::aircraft::environment {

namespace {

// ICAO Annex 10 Vol I's limits per category (3.1.3.4, 3.1.3.6.1, 3.1.3.7.1, 3.1.5.1.2, 3.1.5.4.1,
// 3.1.5.6.1; docs/navigation.md): each a 95 % bound, modelled as 2 sigma.
struct CategoryLimits {
  double localizer_alignment_ft;   // course line at the ILS reference datum
  double localizer_sensitivity;    // displacement sensitivity, fraction of nominal
  double localizer_bend_ddm;       // course structure, point B to the threshold
  double glide_path_alignment;     // fraction of the path angle
  double glideslope_sensitivity;   // fraction of nominal
  double glideslope_bend_ddm;      // path structure on the final segment
};

CategoryLimits limits(IlsCategory c) {
  switch (c) {
    case IlsCategory::one: return {35, 0.17, 0.015, 0.075, 0.25, 0.035};
    case IlsCategory::two: return {25, 0.17, 0.005, 0.075, 0.20, 0.023};
    case IlsCategory::three: return {10, 0.10, 0.005, 0.04, 0.15, 0.023};
  }
  throw Error("environment: unknown ILS category");
}

// Receiver noise, the same in every category (the categories bound the ground station): 0.01 deg.
constexpr double kWhiteRad = 0.01 * kRadPerDeg;
// The bends' correlation time, 2 s (about 250 ft of track at approach speed): the MODILS azimuth's
// (gnc-notes C5), for want of an ILS figure.
constexpr double kBendBandwidthRps = 0.5;
constexpr double kTwoSigma = 2;

ErrorSpec channel(double bias_rad, double sensitivity, double bend_ddm, double ddm_per_rad) {
  ErrorSpec e;
  e.bias.sigma = bias_rad / kTwoSigma;
  e.scale_factor.sigma = sensitivity / kTwoSigma;
  e.correlated = {bend_ddm / kTwoSigma / ddm_per_rad, kBendBandwidthRps};
  e.white_sigma = kWhiteRad;
  return e;
}

double localizer_ddm_per_rad(const IlsSites& s) { return kLocalizerDdmAtHalfSector / s.localizer_half_sector_rad; }
double glideslope_ddm_per_rad(const IlsSites& s) {
  return kGlideslopeDdmAtHalfSector / s.glideslope_half_sector_rad();
}

}  // namespace

IlsCategory parse_ils_category(std::string_view text) {
  if (text == "I") return IlsCategory::one;
  if (text == "II") return IlsCategory::two;
  if (text == "III") return IlsCategory::three;
  throw Error(fmt::format("environment: ILS category must be \"I\", \"II\" or \"III\" (got \"{}\")", text));
}

std::string_view to_string(IlsCategory c) {
  switch (c) {
    case IlsCategory::one: return "I";
    case IlsCategory::two: return "II";
    case IlsCategory::three: return "III";
  }
  return "?";
}

IlsErrors IlsErrors::of_category(IlsCategory c, const IlsSites& sites) {
  const CategoryLimits l = limits(c);
  // The alignment limit is a distance at the threshold (the runway origin): an angle at the localizer.
  const double to_threshold_ft = std::hypot(sites.localizer.position_ft.x(), sites.localizer.position_ft.y());
  IlsErrors e;
  e.category = c;
  e.localizer = channel(l.localizer_alignment_ft / to_threshold_ft, l.localizer_sensitivity, l.localizer_bend_ddm,
                        localizer_ddm_per_rad(sites));
  e.glideslope = channel(l.glide_path_alignment * sites.glide_path_rad, l.glideslope_sensitivity,
                         l.glideslope_bend_ddm, glideslope_ddm_per_rad(sites));
  return e;
}

void IlsErrors::validate() const {
  localizer.validate("ILS localizer");
  glideslope.validate("ILS glide slope");
}

Vhfils::Vhfils(const IlsSites& sites, const IlsErrors& errors, random::Seed seed)
    : sites_(sites),
      localizer_antenna_(sites.localizer),
      glideslope_antenna_(sites.glideslope),
      localizer_ddm_per_rad_(localizer_ddm_per_rad(sites)),
      glideslope_ddm_per_rad_(glideslope_ddm_per_rad(sites)) {
  errors.validate();
  localizer_ = ErrorModel(errors.localizer, seed, streams::kIlsLocalizer, errors.noise);
  glideslope_ = ErrorModel(errors.glideslope, seed, streams::kIlsGlideslope, errors.noise);
}

IlsSignals Vhfils::generate(const Eigen::Vector3d& receiver_ft, double dt_s) {
  require_step(dt_s);
  IlsSignals s;
  const AntennaModel::Geometry loc = localizer_antenna_.geometry(receiver_ft);
  const double azimuth = localizer_.measure(localizer_antenna_.azimuth(loc), dt_s);
  s.localizer_ddm = std::clamp(localizer_ddm_per_rad_ * azimuth, -kDdmLimit, kDdmLimit);
  s.localizer_valid = localizer_antenna_.covers(loc);
  const AntennaModel::Geometry gs = glideslope_antenna_.geometry(receiver_ft);
  // The scale factor is the displacement sensitivity's: it multiplies the deviation from the path.
  const double deviation = glideslope_.measure(AntennaModel::elevation(gs) - sites_.glide_path_rad, dt_s);
  s.glideslope_ddm = std::clamp(glideslope_ddm_per_rad_ * deviation, -kDdmLimit, kDdmLimit);
  s.glideslope_valid = glideslope_antenna_.covers(gs);
  return s;
}

}  // namespace sharp::aircraft::environment
