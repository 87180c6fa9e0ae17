#include "aircraft/environment/tacan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/streams.hpp"
#include "aircraft/environment/wind.hpp"

namespace sharp::aircraft::environment {

namespace {

// Radio line of sight over a 4/3-Earth: d [nmi] = 1.23 (sqrt(h1 [ft]) + sqrt(h2 [ft])).
double radio_horizon_ft(double h1_ft, double h2_ft) {
  return 1.23 * kFtPerNmi * (std::sqrt(std::max(h1_ft, 0.0)) + std::sqrt(std::max(h2_ft, 0.0)));
}

ErrorSpec bearing_spec(const TacanErrors& e) {
  ErrorSpec s;
  s.bias = {e.gbias_deg * kRadPerDeg, e.vakgrd_deg * kRadPerDeg};
  s.correlated = {e.sigc_deg * kRadPerDeg, e.omegal_rps};
  return s;
}

ErrorSpec range_spec(const TacanErrors& e) {
  ErrorSpec s;
  s.bias.value = e.dmbias_ft;
  s.correlated = {e.dmeb_ft, e.omegas_rps};
  return s;
}

TacanView evaluate(const TacanSite& site, double runway_heading_mag_rad, double tan_cone,
                   const Eigen::Vector3d& receiver_ft) {
  const Eigen::Vector3d d = receiver_ft - site.position_ft;
  const double horizontal = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const double up = -d.z();
  TacanView v;
  v.range_ft = std::sqrt(horizontal * horizontal + up * up);
  v.bearing_rad = wrap_two_pi(runway_heading_mag_rad + std::atan2(d.y(), d.x()));
  v.range_valid = v.range_ft <= site.range_max_ft &&
                  (!site.radio_horizon ||
                   horizontal <= radio_horizon_ft(-receiver_ft.z(), -site.position_ft.z()));
  v.bearing_valid = v.range_valid && up <= horizontal * tan_cone;  // below the cone of confusion
  return v;
}

}  // namespace

void TacanErrors::validate(std::string_view station) const {
  bearing_spec(*this).validate(fmt::format("{} bearing (GBIAS, VAKGRD, SIGC, OMEGAL)", station));
  range_spec(*this).validate(fmt::format("{} range (DMBIAS, DMEB, OMEGAS)", station));
  require_positive(fmt::format("{} noise update interval DT12", station), dt12_s);
}

TacanView view_from(const TacanSite& site, double runway_heading_mag_rad,
                    const Eigen::Vector3d& receiver_ft) {
  return evaluate(site, runway_heading_mag_rad, std::tan(site.cone_of_confusion_rad), receiver_ft);
}

TacanErrors vor_dme_errors() {
  TacanErrors e;
  e.vakgrd_deg = 0.5;
  e.sigc_deg = 0.5;
  e.omegal_rps = 0.05;  // tau 20 s
  e.dmeb_ft = 600;
  e.omegas_rps = 0.5;
  return e;
}

Vortc::Vortc(const TacanSite& site, double runway_heading_mag_rad, const TacanErrors& errors,
             random::Seed seed)
    : Vortc(site, runway_heading_mag_rad, errors, seed, {"TACAN", streams::kTacanBearing, streams::kTacanRange}) {}

Vortc::Vortc(const TacanSite& site, double runway_heading_mag_rad, const TacanErrors& errors,
             random::Seed seed, const StationStreams& streams)
    : site_(site),
      runway_heading_rad_(runway_heading_mag_rad),
      tan_cone_(std::tan(site.cone_of_confusion_rad)),
      dt12_s_(errors.dt12_s) {
  errors.validate(streams.name);
  bearing_ = ErrorModel(bearing_spec(errors), seed, streams.bearing, errors.inois4);
  range_ = ErrorModel(range_spec(errors), seed, streams.range, errors.inois5);
}

TacanSignals Vortc::generate(const Eigen::Vector3d& receiver_ft, double dt_s) {
  require_step(dt_s);
  // The receiver updates its noise every DT12 seconds and holds it between updates; the updates due
  // are taken as one exact Gauss-Markov step. The tolerance keeps a DT12 equal to the cycle from
  // slipping a cycle on rounding.
  since_update_s_ += dt_s;
  const double updates = std::floor(since_update_s_ / dt12_s_ + 1e-9);
  if (updates >= 1) {
    bearing_.advance(updates * dt12_s_);
    range_.advance(updates * dt12_s_);
    since_update_s_ = std::max(0.0, since_update_s_ - updates * dt12_s_);
  }
  const TacanView v = evaluate(site_, runway_heading_rad_, tan_cone_, receiver_ft);
  TacanSignals s;
  s.bearing_rad = wrap_two_pi(bearing_.apply(v.bearing_rad));
  s.range_ft = std::max(0.0, range_.apply(v.range_ft));
  s.bearing_valid = v.bearing_valid;
  s.range_valid = v.range_valid;
  return s;
}

}  // namespace sharp::aircraft::environment
