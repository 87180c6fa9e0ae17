#include "aircraft/environment/mls.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/streams.hpp"

namespace sharp::aircraft::environment {

namespace {

ErrorSpec angle_errors(double bias_sigma_deg, GaussMarkov bend_deg, double white_deg) {
  ErrorSpec e;
  e.bias.sigma = bias_sigma_deg * kRadPerDeg;
  e.correlated = {bend_deg.sigma * kRadPerDeg, bend_deg.bandwidth_rps};
  e.white_sigma = white_deg * kRadPerDeg;
  return e;
}

}  // namespace

AntennaModel::AntennaModel(const Antenna& antenna)
    : antenna_(antenna),
      cos_b_(std::cos(antenna.boresight_rad)),
      sin_b_(std::sin(antenna.boresight_rad)) {
  const Coverage& c = antenna.coverage;
  constexpr double kRightAngle = std::numbers::pi / 2;
  narrow_ = c.azimuth_min_rad > -kRightAngle && c.azimuth_max_rad < kRightAngle;
  tan_az_min_ = std::tan(c.azimuth_min_rad);
  tan_az_max_ = std::tan(c.azimuth_max_rad);
  tan_el_min_ = std::tan(c.elevation_min_rad);
  tan_el_max_ = std::tan(c.elevation_max_rad);
}

AntennaModel::Geometry AntennaModel::geometry(const Eigen::Vector3d& receiver_ft) const {
  const Eigen::Vector3d d = receiver_ft - antenna_.position_ft;
  Geometry g;
  g.forward = cos_b_ * d.x() + sin_b_ * d.y();
  g.right = sin_b_ * d.x() - cos_b_ * d.y();  // to the right of an aircraft flying toward the antenna
  g.up = -d.z();
  g.horizontal = std::sqrt(g.forward * g.forward + g.right * g.right);
  g.range = std::sqrt(g.horizontal * g.horizontal + g.up * g.up);
  return g;
}

bool AntennaModel::covers(const Geometry& g) const {
  const Coverage& c = antenna_.coverage;
  if (g.range > c.range_max_ft) return false;
  if (g.horizontal == 0 || !narrow_) {  // overhead, or a sector reaching behind: decide on the angles
    const double planar = std::atan2(g.right, g.forward);
    const double el = elevation(g);
    return planar >= c.azimuth_min_rad && planar <= c.azimuth_max_rad &&
           el >= c.elevation_min_rad && el <= c.elevation_max_rad;
  }
  // The sector is tested on the planar angle, which tells in front from behind in both conventions.
  return g.forward > 0 && g.right >= g.forward * tan_az_min_ && g.right <= g.forward * tan_az_max_ &&
         g.up >= g.horizontal * tan_el_min_ && g.up <= g.horizontal * tan_el_max_;
}

double AntennaModel::azimuth(const Geometry& g) const {
  if (antenna_.convention == AzimuthConvention::conical && g.range > 0)
    return std::asin(g.right / g.range);
  return std::atan2(g.right, g.forward);
}

double AntennaModel::elevation(const Geometry& g) { return std::atan2(g.up, g.horizontal); }

AntennaView view_from(const Antenna& antenna, const Eigen::Vector3d& receiver_ft) {
  const AntennaModel m(antenna);
  const AntennaModel::Geometry g = m.geometry(receiver_ft);
  return {m.azimuth(g), AntennaModel::elevation(g), g.range, m.covers(g)};
}

MlsErrors MlsErrors::reconstructed() {
  MlsErrors e;
  e.azimuth = angle_errors(0.05, {0.05, 0.5}, 0.03);
  const ErrorSpec elevation = angle_errors(0.03, {0.03, 1 / 0.7}, 0.02);
  e.elevation = {elevation, elevation};
  e.dme.bias.sigma = 20;
  e.dme.white_sigma = 20;
  return e;
}

void MlsErrors::validate() const {
  azimuth.validate("MLS azimuth");
  dme.validate("MLS DME");
  elevation[kEl2].validate("MLS EL2");
  elevation[kEl3].validate("MLS EL3");
}

Navmls::Navmls(const MlsSites& sites, const MlsErrors& errors, random::Seed seed)
    : sites_(sites),
      azimuth_antenna_(sites.azimuth),
      dme_antenna_(sites.dme),
      elevation_antennas_{AntennaModel(sites.elevation[kEl2]), AntennaModel(sites.elevation[kEl3])} {
  errors.validate();
  azimuth_ = ErrorModel(errors.azimuth, seed, streams::kMlsAzimuth, errors.nois2);
  dme_ = ErrorModel(errors.dme, seed, streams::kMlsDme, errors.nois1);
  elevation_[kEl2] = ErrorModel(errors.elevation[kEl2], seed, streams::kMlsEl2, errors.nois3);
  elevation_[kEl3] = ErrorModel(errors.elevation[kEl3], seed, streams::kMlsEl3, errors.nois4);
}

MlsSignals Navmls::generate(const Eigen::Vector3d& receiver_ft, double dt_s) {
  require_step(dt_s);
  MlsSignals s;
  const AntennaModel::Geometry az = azimuth_antenna_.geometry(receiver_ft);
  s.azimuth_rad = azimuth_.measure(azimuth_antenna_.azimuth(az), dt_s);
  s.azimuth_valid = azimuth_antenna_.covers(az);
  const AntennaModel::Geometry dme = dme_antenna_.geometry(receiver_ft);
  s.dme_ft = std::max(0.0, dme_.measure(dme.range, dt_s));
  s.dme_valid = dme_antenna_.covers(dme);
  for (std::size_t i = 0; i < elevation_.size(); ++i) {
    const AntennaModel::Geometry el = elevation_antennas_[i].geometry(receiver_ft);
    s.elevation_rad[i] = elevation_[i].measure(AntennaModel::elevation(el), dt_s);
    s.elevation_valid[i] = elevation_antennas_[i].covers(el);
  }
  return s;
}

}  // namespace sharp::aircraft::environment
