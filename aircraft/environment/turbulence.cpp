#include "aircraft/environment/turbulence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "aircraft/environment/checks.hpp"
#include "aircraft/environment/streams.hpp"
#include "aircraft/environment/wind.hpp"
#include "aircraft/units.hpp"
#include "support/error.hpp"

namespace sharp::aircraft::environment {

namespace {

constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kLowAltitudeTop = 1000;   // ft: the low-altitude forms hold up to here
constexpr double kHighAltitudeBase = 2000;  // ft: the medium/high-altitude forms hold from here
constexpr double kHighAltitudeScale = 1750;  // ft: Dryden L_u = L_v = L_w above 2,000 ft

// MIL-F-8785C Fig. 7 (as tabulated in JSBSim FGWinds): sigma in ft/s against height, per curve.
constexpr std::array<double, 12> kFig7Heights = {500,   1750,  3750,  7500,  15000, 25000,
                                                 35000, 45000, 55000, 65000, 75000, 80000};
constexpr std::array<std::array<double, 12>, 7> kFig7Sigma = {{
    {3.2, 2.2, 1.5, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {4.2, 3.6, 3.3, 1.6, 0, 0, 0, 0, 0, 0, 0, 0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0, 0, 0, 0, 0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0, 0, 0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

// sigma_p of the MIL-F-8785C p_g spectrum (sigma_w^2/L_w) 0.8 (pi L_w/4b)^(1/3) / (1 + (4b Omega/pi)^2),
// integrated over Omega >= 0.
double rotary_sigma(double sigma_w, double scale_w, double span) {
  return sigma_w *
         std::sqrt(0.8 * kPi * kPi * std::cbrt(kPi * scale_w / (4 * span)) / (8 * span * scale_w));
}

DrydenParameters low_altitude(const TurbulenceConfig& c, double h) {
  const double x = 0.177 + 0.000823 * h;
  const double x04 = std::exp(0.4 * std::log(x));  // x^0.4; x^1.2 = (x^0.4)^3
  DrydenParameters d;
  const double sigma_w = 0.1 * c.w20_fps;
  d.sigma_fps = {sigma_w / x04, sigma_w / x04, sigma_w};
  const double scale_uv = h / (x04 * x04 * x04);
  d.scale_ft = {scale_uv, scale_uv, h};
  d.body_axes_weight = 0;
  return d;
}

DrydenParameters high_altitude(const TurbulenceConfig& c, double h) {
  DrydenParameters d;
  d.sigma_fps = Eigen::Vector3d::Constant(mil_f_8785c_high_altitude_sigma(c.exceedance_curve, h));
  d.scale_ft = Eigen::Vector3d::Constant(kHighAltitudeScale);
  d.body_axes_weight = 1;
  return d;
}

DrydenParameters blend(const DrydenParameters& a, const DrydenParameters& b, double t) {
  DrydenParameters d;
  d.sigma_fps = a.sigma_fps + t * (b.sigma_fps - a.sigma_fps);
  d.scale_ft = a.scale_ft + t * (b.scale_ft - a.scale_ft);
  d.body_axes_weight = a.body_axes_weight + t * (b.body_axes_weight - a.body_axes_weight);
  return d;
}

// exp(-theta) and 1 - exp(-2 theta) of one filter over one step; 1 - e is exact (Sterbenz) for
// e >= 1/2, so the drive term keeps its relative accuracy for small theta.
struct Decay {
  double theta = 0, e = 1, one_minus_e2 = 0;
};

Decay decay(double theta) {
  const double e = std::exp(-theta);
  return {theta, e, (1 - e) * (1 + e)};
}

// One step of a unit-variance first-order (u, p) state.
double step_first_order(double z, const Decay& d, random::Stream& s) {
  return d.e * z + std::sqrt(d.one_minus_e2) * s.normal();
}

// One step of the unit-variance states of the (1 + sqrt3 L s)/(1 + L s)^2 filter (v, w): z -> Phi z +
// chol(I - Phi Phi^T) nu, Phi = e^-theta [[1 + theta, theta], [-theta, 1 - theta]].
Eigen::Vector2d step_second_order(const Eigen::Vector2d& z, const Decay& d, random::Stream& s) {
  const double t = d.theta, e2 = d.e * d.e;
  const double q11 = d.one_minus_e2 - e2 * (2 * t + 2 * t * t);
  const double q12 = 2 * t * t * e2;
  const double q22 = d.one_minus_e2 + e2 * (2 * t - 2 * t * t);
  const double l11 = std::sqrt(std::max(q11, 0.0));
  const double l21 = l11 > 0 ? q12 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(q22 - l21 * l21, 0.0));
  const double n1 = s.normal();
  const double n2 = s.normal();
  return {d.e * ((1 + t) * z[0] + t * z[1]) + l11 * n1,
          d.e * (-t * z[0] + (1 - t) * z[1]) + l21 * n1 + l22 * n2};
}

double second_order_output(const Eigen::Vector2d& z) { return 0.5 * (z[0] + kSqrt3 * z[1]); }

// One step of a washout y' = -y/tau + x': y_k = e y_(k-1) + g (x_k - x_(k-1)), exact for x linear over
// the step (g = (1 - e) / theta -> 1 as theta -> 0).
double washout(double y, double dx, const Decay& d) {
  return d.e * y + (d.theta > 1e-12 ? (1 - d.e) / d.theta : 1.0) * dx;
}

}  // namespace

double mil_f_8785c_high_altitude_sigma(int curve, double height_ft) {
  if (curve < 1 || curve > 7)
    throw Error(fmt::format("environment: turbulence exceedance curve must be 1 to 7 (got {})", curve));
  const auto& sigma = kFig7Sigma[static_cast<std::size_t>(curve - 1)];
  if (height_ft <= kFig7Heights.front()) return sigma.front();
  if (height_ft >= kFig7Heights.back()) return sigma.back();
  const auto above = std::upper_bound(kFig7Heights.begin(), kFig7Heights.end(), height_ft);
  const auto i = static_cast<std::size_t>(above - kFig7Heights.begin());
  const double t = (height_ft - kFig7Heights[i - 1]) / (kFig7Heights[i] - kFig7Heights[i - 1]);
  return sigma[i - 1] + t * (sigma[i] - sigma[i - 1]);
}

TurbulenceConfig TurbulenceConfig::mil_f_8785c(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::light: return mil_f_8785c(15 * kFpsPerKt, 3);
    case TurbulenceSeverity::moderate: return mil_f_8785c(30 * kFpsPerKt, 4);
    case TurbulenceSeverity::severe: return mil_f_8785c(45 * kFpsPerKt, 6);
  }
  throw Error("environment: unknown turbulence severity");
}

TurbulenceConfig TurbulenceConfig::mil_f_8785c(double w20_fps, int exceedance_curve) {
  TurbulenceConfig c;
  c.model = TurbulenceModel::mil_f_8785c;
  c.w20_fps = w20_fps;
  c.exceedance_curve = exceedance_curve;
  c.validate();
  return c;
}

TurbulenceConfig TurbulenceConfig::fixed(const Eigen::Vector3d& sigma_fps,
                                         const Eigen::Vector3d& scale_ft) {
  TurbulenceConfig c;
  c.model = TurbulenceModel::fixed;
  c.sigma_fps = sigma_fps;
  c.scale_ft = scale_ft;
  c.validate();
  return c;
}

void TurbulenceConfig::validate() const {
  require_positive("turbulence wingspan", wingspan_ft);
  require_positive("turbulence minimum height", min_height_ft);
  switch (model) {
    case TurbulenceModel::off:
      return;
    case TurbulenceModel::mil_f_8785c:
      require_nonnegative("turbulence W20 (wind speed at 20 ft)", w20_fps);
      mil_f_8785c_high_altitude_sigma(exceedance_curve, kHighAltitudeBase);  // checks the curve
      return;
    case TurbulenceModel::fixed: {
      constexpr const char* kAxis[] = {"u", "v", "w"};
      for (int i = 0; i < 3; ++i) {
        require_nonnegative(fmt::format("turbulence intensity sigma_{}", kAxis[i]), sigma_fps[i]);
        require_positive(fmt::format("turbulence scale length L_{}", kAxis[i]), scale_ft[i]);
      }
      return;
    }
  }
  throw Error("environment: unknown turbulence model");
}

DrydenParameters dryden_parameters(const TurbulenceConfig& c, double height_ft) {
  DrydenParameters d;
  switch (c.model) {
    case TurbulenceModel::off:
      return d;
    case TurbulenceModel::fixed:
      d.sigma_fps = c.sigma_fps;
      d.scale_ft = c.scale_ft;
      break;
    case TurbulenceModel::mil_f_8785c: {
      const double h = std::max(height_ft, c.min_height_ft);
      if (h <= kLowAltitudeTop) {
        d = low_altitude(c, h);
      } else if (h >= kHighAltitudeBase) {
        d = high_altitude(c, h);
      } else {
        d = blend(low_altitude(c, kLowAltitudeTop), high_altitude(c, kHighAltitudeBase),
                  (h - kLowAltitudeTop) / (kHighAltitudeBase - kLowAltitudeTop));
      }
      break;
    }
  }
  d.sigma_p_rps = rotary_sigma(d.sigma_fps[2], d.scale_ft[2], c.wingspan_ft);
  return d;
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceConfig& config, random::Seed seed)
    : config_(config),
      stream_u_(seed, streams::kTurbulenceU),
      stream_v_(seed, streams::kTurbulenceV),
      stream_w_(seed, streams::kTurbulenceW),
      stream_p_(seed, streams::kTurbulenceP) {
  config_.validate();
  // Start in the stationary distribution: no settling transient at the start of a run.
  u_ = stream_u_.normal();
  v_ = {stream_v_.normal(), stream_v_.normal()};
  w_ = {stream_w_.normal(), stream_w_.normal()};
  p_ = stream_p_.normal();
}

Gust DrydenTurbulence::step(double height_ft, double airspeed_fps, double dt_s,
                            const Eigen::Matrix3d& runway_to_body, const Eigen::Vector2d& wind_axis) {
  require_step(dt_s);
  require_finite("turbulence height", height_ft);
  require_nonnegative("turbulence airspeed", airspeed_fps);
  if (config_.model == TurbulenceModel::off) return gust_ = Gust{};

  const DrydenParameters d = dryden_parameters(config_, height_ft);
  const double distance = airspeed_fps * dt_s;  // frozen field: the filters advance with distance
  const Decay du = decay(distance / d.scale_ft[0]);
  const Decay dv = d.scale_ft[1] == d.scale_ft[0] ? du : decay(distance / d.scale_ft[1]);
  u_ = step_first_order(u_, du, stream_u_);
  v_ = step_second_order(v_, dv, stream_v_);
  w_ = step_second_order(w_, decay(distance / d.scale_ft[2]), stream_w_);
  velocity_ = {d.sigma_fps[0] * u_, d.sigma_fps[1] * second_order_output(v_),
               d.sigma_fps[2] * second_order_output(w_)};

  const Eigen::Vector3d in_runway_axes{wind_axis.x() * velocity_.x() - wind_axis.y() * velocity_.y(),
                                       wind_axis.y() * velocity_.x() + wind_axis.x() * velocity_.y(),
                                       velocity_.z()};
  const double f = d.body_axes_weight;
  const Eigen::Vector3d body = (1 - f) * (runway_to_body * in_runway_axes) + f * velocity_;

  Gust g;
  g.velocity_body_fps = body;
  if (config_.rotary) {
    // p_g and q_g share the time constant 4b / (pi V), r_g has 3b / (pi V).
    const double b = config_.wingspan_ft;
    const Decay dpq = decay(kPi * distance / (4 * b));
    const Decay dr = decay(kPi * distance / (3 * b));
    const Eigen::Vector3d& prev = started_ ? gust_.velocity_body_fps : body;
    p_ = step_first_order(p_, dpq, stream_p_);
    g.rates_rps = {d.sigma_p_rps * p_,
                   washout(gust_.rates_rps.y(), -kPi / (4 * b) * (body.z() - prev.z()), dpq),
                   washout(gust_.rates_rps.z(), kPi / (3 * b) * (body.y() - prev.y()), dr)};
  }
  started_ = true;
  return gust_ = g;
}

}  // namespace sharp::aircraft::environment
