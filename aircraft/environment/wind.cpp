#include "aircraft/environment/wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "aircraft/environment/checks.hpp"
#include "support/error.hpp"

namespace sharp::aircraft::environment {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

void validate_level(std::size_t i, const WindLevel& l) {
  require_finite(fmt::format("wind level {} height", i), l.height_ft);
  require_nonnegative(fmt::format("wind level {} speed", i), l.speed_fps);
  require_finite(fmt::format("wind level {} direction", i), l.from_rad);
  require_finite(fmt::format("wind level {} updraft", i), l.updraft_fps);
}

WindLevel interpolate(const WindLevel& a, const WindLevel& b, double height_ft) {
  const double t = (height_ft - a.height_ft) / (b.height_ft - a.height_ft);
  return {height_ft, a.speed_fps + t * (b.speed_fps - a.speed_fps),
          wrap_two_pi(a.from_rad + t * wrap_pi(b.from_rad - a.from_rad)),
          a.updraft_fps + t * (b.updraft_fps - a.updraft_fps)};
}

}  // namespace

double wrap_two_pi(double a) {
  if (a >= 0 && a < kTwoPi) return a;
  if (a < 0 && a >= -kTwoPi) return a + kTwoPi < kTwoPi ? a + kTwoPi : 0.0;  // one turn: no fmod
  const double r = std::fmod(a, kTwoPi);
  const double w = r < 0 ? r + kTwoPi : r;
  return w < kTwoPi ? w : 0.0;  // -tiny + 2 pi rounds to 2 pi
}

double wrap_pi(double a) {
  const double r = wrap_two_pi(a);
  return r > std::numbers::pi ? r - kTwoPi : r;
}

WindProfile WindProfile::log_law(double w20_fps, double from_rad, double z0_ft, double top_ft) {
  require_nonnegative("wind W20", w20_fps);
  require_finite("wind direction", from_rad);
  require_positive("wind roughness length z0", z0_ft);
  if (!(z0_ft < 20.0))
    throw Error(fmt::format("environment: wind roughness length z0 must be below 20 ft (got {})",
                            z0_ft));
  require_positive("wind profile top", top_ft);
  WindProfile p;
  p.kind_ = Kind::log_law;
  p.reference_ = {20.0, w20_fps, from_rad, 0.0};
  p.z0_ft_ = z0_ft;
  p.top_ft_ = std::max(top_ft, z0_ft);
  return p;
}

WindProfile WindProfile::table(std::vector<WindLevel> levels) {
  if (levels.empty()) throw Error("environment: a wind table needs at least one level");
  for (std::size_t i = 0; i < levels.size(); ++i) {
    validate_level(i, levels[i]);
    if (i > 0 && levels[i].height_ft < levels[i - 1].height_ft)
      throw Error(fmt::format("environment: wind level {} height {} ft is below level {} ({} ft): "
                              "heights must not decrease",
                              i, levels[i].height_ft, i - 1, levels[i - 1].height_ft));
  }
  WindProfile p;
  p.kind_ = Kind::table;
  p.levels_ = std::move(levels);
  return p;
}

WindLevel WindProfile::at(double height_ft) const {
  if (kind_ == Kind::log_law) {
    const double h = std::min(height_ft, top_ft_);
    const double speed = h <= z0_ft_ ? 0.0
                                     : reference_.speed_fps * std::log(h / z0_ft_) /
                                           std::log(reference_.height_ft / z0_ft_);
    return {height_ft, speed, reference_.from_rad, 0.0};
  }
  const auto above = std::upper_bound(levels_.begin(), levels_.end(), height_ft,
                                      [](double h, const WindLevel& l) { return h < l.height_ft; });
  if (above == levels_.begin()) return levels_.front();
  if (above == levels_.end()) return levels_.back();
  return interpolate(*(above - 1), *above, height_ft);
}

WindProfile stoland_wind(double w20_fps, double surface_from_rad, double veer_rad) {
  require_finite("STOLAND wind veer", veer_rad);
  constexpr double kTop = 1000;
  const WindProfile boundary_layer = WindProfile::log_law(w20_fps, surface_from_rad, 0.15, kTop);
  std::vector<WindLevel> levels;
  for (const double h : {0.0, 5.0, 10.0, 20.0, 35.0, 50.0, 75.0, 100.0, 150.0, 200.0, 300.0, 500.0,
                         700.0, kTop}) {
    WindLevel l = boundary_layer.at(h);
    l.from_rad = wrap_two_pi(surface_from_rad + veer_rad * h / kTop);
    levels.push_back(l);
  }
  return WindProfile::table(std::move(levels));
}

WindConfig WindConfig::fixed(double speed_fps, double from_rad) {
  WindConfig c;
  c.kind = WindKind::fixed;
  c.speed_fps = speed_fps;
  c.from_rad = from_rad;
  return c;
}

WindConfig WindConfig::altitude_variable(WindProfile profile) {
  WindConfig c;
  c.kind = WindKind::altitude_variable;
  c.profile = std::move(profile);
  return c;
}

WindModel::WindModel(WindConfig config, double runway_heading_mag_rad)
    : config_(std::move(config)), runway_heading_rad_(runway_heading_mag_rad) {
  require_finite("runway heading", runway_heading_mag_rad);
  switch (config_.kind) {
    case WindKind::zero:
    case WindKind::altitude_variable:
      break;
    case WindKind::fixed:
      require_nonnegative("fixed wind speed", config_.speed_fps);
      require_finite("fixed wind direction", config_.from_rad);
      break;
    default:
      throw Error(fmt::format("environment: IWIND = {} is not a wind kind (1 zero, 2 altitude "
                              "variable, 4 fixed)",
                              static_cast<int>(config_.kind)));
  }
}

MeanWind WindModel::at(double height_ft) const {
  WindLevel level;
  if (config_.kind == WindKind::fixed) level = {height_ft, config_.speed_fps, config_.from_rad, 0.0};
  if (config_.kind == WindKind::altitude_variable) level = config_.profile.at(height_ft);
  MeanWind w;
  w.speed_fps = level.speed_fps;
  w.to_mag_rad = wrap_two_pi(level.from_rad + std::numbers::pi);
  w.from_runway_rad = wrap_pi(level.from_rad - runway_heading_rad_);
  if (level.from_rad != memo_from_rad_) {
    memo_from_rad_ = level.from_rad;
    const double to_runway = w.to_mag_rad - runway_heading_rad_;
    memo_direction_ = {std::cos(to_runway), std::sin(to_runway)};
  }
  w.direction_runway = memo_direction_;
  w.wind_fps = {level.speed_fps * w.direction_runway.x(), level.speed_fps * w.direction_runway.y(),
                -level.updraft_fps};
  return w;
}

}  // namespace sharp::aircraft::environment
