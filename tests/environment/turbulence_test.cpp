// Dryden turbulence (MIL-F-8785C): parameters against hand values, reproducibility, and the
// statistics of long deterministic runs against the specification's covariance and spectra.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "aircraft/environment/frames.hpp"
#include "aircraft/environment/turbulence.hpp"
#include "aircraft/environment/wind.hpp"
#include "statistics.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::random::Seed;
namespace st = sharp::test;

namespace {

constexpr double kPi = std::numbers::pi;
const Eigen::Matrix3d kLevel = Eigen::Matrix3d::Identity();
const Eigen::Vector2d kAlongRunway = Eigen::Vector2d::UnitX();

// A long record of the turbulence at constant height and speed.
struct Record {
  std::vector<double> u, v, w, p, q, r;
};

Record fly(const TurbulenceConfig& c, Seed seed, double h, double V, double dt, std::size_t n) {
  DrydenTurbulence t(c, seed);
  Record rec;
  for (auto* x : {&rec.u, &rec.v, &rec.w, &rec.p, &rec.q, &rec.r}) x->reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Gust g = t.step(h, V, dt, kLevel, kAlongRunway);
    rec.u.push_back(g.velocity_body_fps.x());
    rec.v.push_back(g.velocity_body_fps.y());
    rec.w.push_back(g.velocity_body_fps.z());
    rec.p.push_back(g.rates_rps.x());
    rec.q.push_back(g.rates_rps.y());
    rec.r.push_back(g.rates_rps.z());
  }
  return rec;
}

// Dryden correlation functions of separation xi: longitudinal and transverse.
double longitudinal(double xi_over_l) { return std::exp(-xi_over_l); }
double transverse(double xi_over_l) { return std::exp(-xi_over_l) * (1 - xi_over_l / 2); }

// One-sided temporal Dryden spectrum of v or w.
double transverse_psd(double sigma, double tau, double omega) {
  const double x = tau * omega;
  return sigma * sigma * tau / kPi * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
}

// Simpson's rule on a logarithmic grid.
double integrate_log(const std::function<double(double)>& f, double a, double b) {
  constexpr int n = 20000;
  const double la = std::log(a), h = (std::log(b) - la) / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = std::exp(la + i * h);
    s += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * f(x) * x;
  }
  return s * h / 3;
}

}  // namespace

TEST_CASE("MIL-F-8785C intensities and scale lengths against hand values") {
  const TurbulenceConfig m = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::moderate);
  CHECK(m.w20_fps == Approx(50.6343).epsilon(1e-5));  // 30 kt
  const double sigma_w = 0.1 * m.w20_fps;

  const DrydenParameters d100 = dryden_parameters(m, 100);
  CHECK(d100.sigma_fps[2] == Approx(sigma_w));
  CHECK(d100.sigma_fps[0] == Approx(1.71584871 * sigma_w));
  CHECK(d100.sigma_fps[1] == d100.sigma_fps[0]);
  CHECK(d100.scale_ft[0] == Approx(505.169335));
  CHECK(d100.scale_ft[2] == Approx(100));
  CHECK(d100.body_axes_weight == 0);

  const DrydenParameters d500 = dryden_parameters(m, 500);
  CHECK(d500.sigma_fps[0] == Approx(1.23623608 * sigma_w));
  CHECK(d500.scale_ft[1] == Approx(944.657210));
  CHECK(d500.scale_ft[2] == Approx(500));

  // 1,500 ft: halfway between the low-altitude values at 1,000 ft (sigma_u = sigma_w, L = 1,000 ft) and
  // the Fig. 7 curve-4 value at 2,000 ft (9.725 ft/s, L = 1,750 ft).
  const DrydenParameters d1500 = dryden_parameters(m, 1500);
  CHECK(d1500.sigma_fps[2] == Approx(7.39421479));
  CHECK(d1500.sigma_fps[0] == Approx(7.39421479));
  CHECK(d1500.scale_ft[0] == Approx(1375));
  CHECK(d1500.body_axes_weight == Approx(0.5));

  const DrydenParameters d5000 = dryden_parameters(m, 5000);
  CHECK(d5000.sigma_fps[0] == Approx(10.4333333));
  CHECK(d5000.scale_ft[2] == 1750);
  CHECK(d5000.body_axes_weight == 1);

  // Below the 10-ft floor the parameters stay at their 10-ft values.
  CHECK(dryden_parameters(m, 2).scale_ft[2] == Approx(10));
  // p_g: sigma_w sqrt(0.8 pi^2 (pi L_w / 4b)^(1/3) / (8 b L_w)).
  CHECK(d100.sigma_p_rps == Approx(0.00980582257 * sigma_w));
}

TEST_CASE("the light, moderate and severe presets follow MIL-F-8785C") {
  const auto light = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::light);
  const auto severe = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::severe);
  CHECK(light.w20_fps == Approx(15 * kFpsPerKt));
  CHECK(light.exceedance_curve == 3);
  CHECK(severe.w20_fps == Approx(45 * kFpsPerKt));
  CHECK(severe.exceedance_curve == 6);
  CHECK(mil_f_8785c_high_altitude_sigma(6, 7500) == Approx(23.6));
  CHECK(mil_f_8785c_high_altitude_sigma(3, 20000) == Approx((4.6 + 2.7) / 2));
  CHECK(mil_f_8785c_high_altitude_sigma(1, 90000) == 0);
}

TEST_CASE("turbulence is bit-identical for one seed and different for another") {
  const auto c = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::moderate);
  const Record a = fly(c, Seed{11}, 300, 122, 0.025, 4000);
  const Record b = fly(c, Seed{11}, 300, 122, 0.025, 4000);
  const Record other = fly(c, Seed{12}, 300, 122, 0.025, 4000);
  CHECK(a.u == b.u);
  CHECK(a.v == b.v);
  CHECK(a.w == b.w);
  CHECK(a.q == b.q);
  CHECK(a.r == b.r);
  CHECK(a.p == b.p);
  CHECK(a.u != other.u);
  CHECK(a.w != other.w);
}

TEST_CASE("Dryden statistics of a long run match MIL-F-8785C") {
  // Fixed intensities and scale lengths; 800,000 steps of 25 ms at 100 ft/s (20,000 s, about
  // 10,000 correlation times of u). Standard errors: variance ~1.6 % for u, autocorrelation ~0.01.
  const Eigen::Vector3d sigma{4, 3, 2}, scale{200, 150, 100};
  const TurbulenceConfig c = TurbulenceConfig::fixed(sigma, scale);
  const double V = 100, dt = 0.025;
  const Record rec = fly(c, Seed{1975}, 500, V, dt, 800000);

  SECTION("variances") {
    CHECK(st::variance(rec.u) == Approx(16).epsilon(0.06));
    CHECK(st::variance(rec.v) == Approx(9).epsilon(0.05));
    CHECK(st::variance(rec.w) == Approx(4).epsilon(0.05));
    CHECK(std::abs(st::mean(rec.u)) < 0.15);
  }
  SECTION("autocorrelation: exp(-xi/L) longitudinal, exp(-xi/L)(1 - xi/2L) transverse") {
    for (const double x : {0.25, 0.5, 1.0, 2.0, 3.0}) {
      const auto lag = [&](double l) { return static_cast<std::size_t>(std::lround(x * l / (V * dt))); };
      CHECK(st::autocorrelation(rec.u, lag(scale[0])) == Approx(longitudinal(x)).margin(0.03));
      CHECK(st::autocorrelation(rec.v, lag(scale[1])) == Approx(transverse(x)).margin(0.03));
      CHECK(st::autocorrelation(rec.w, lag(scale[2])) == Approx(transverse(x)).margin(0.03));
    }
  }
  SECTION("spectrum of w: (sigma^2 L / pi V) (1 + 3 (L w / V)^2) / (1 + (L w / V)^2)^2") {
    const double tau = scale[2] / V;
    // Welch estimate from ~1,560 half-overlapping 25.6-s segments, averaged over five neighbouring
    // frequencies: standard error ~3 %.
    for (const double omega : {0.5, 1.0, 3.0, 8.0}) {
      double estimate = 0, expected = 0;
      for (int k = -2; k <= 2; ++k) {
        const double om = omega * (1 + 0.02 * k);
        estimate += st::psd(rec.w, dt, 1024, om);
        expected += transverse_psd(sigma[2], tau, om);
      }
      CHECK(estimate == Approx(expected).epsilon(0.1));
    }
  }
  SECTION("rotary components") {
    const double b = c.wingspan_ft;
    const double sigma_p = dryden_parameters(c, 500).sigma_p_rps;
    CHECK(std::sqrt(st::variance(rec.p)) == Approx(sigma_p).epsilon(0.04));
    const double tau_p = 4 * b / (kPi * V);
    const auto lag_p = static_cast<std::size_t>(std::lround(tau_p / dt));
    CHECK(st::autocorrelation(rec.p, lag_p) == Approx(std::exp(-1.0)).margin(0.03));

    // q_g and r_g: the variances of their MIL-F-8785C spectra, integrated numerically.
    const double var_q = integrate_log(
        [&](double om) {
          return (om / V) * (om / V) / (1 + std::pow(4 * b * om / (kPi * V), 2)) *
                 transverse_psd(sigma[2], scale[2] / V, om);
        },
        1e-6, 1e6);
    const double var_r = integrate_log(
        [&](double om) {
          return (om / V) * (om / V) / (1 + std::pow(3 * b * om / (kPi * V), 2)) *
                 transverse_psd(sigma[1], scale[1] / V, om);
        },
        1e-6, 1e6);
    CHECK(st::variance(rec.q) == Approx(var_q).epsilon(0.06));
    CHECK(st::variance(rec.r) == Approx(var_r).epsilon(0.06));
    // q_g = -dw_g/dx: it leads w_g, so q_g now anticorrelates with w_g a little later.
    double cross = 0;
    const std::size_t lag = 20;
    for (std::size_t i = 0; i + lag < rec.q.size(); ++i) cross += rec.q[i] * rec.w[i + lag];
    CHECK(cross < 0);
  }
}

TEST_CASE("MIL-F-8785C low-altitude intensities are reproduced in a run at 300 ft") {
  // Exact discretisation: the statistics do not depend on the step, so a 0.1-s step is as good.
  const auto c = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::moderate);
  const DrydenParameters d = dryden_parameters(c, 300);
  const Record rec = fly(c, Seed{3}, 300, 120, 0.1, 400000);
  CHECK(std::sqrt(st::variance(rec.u)) == Approx(d.sigma_fps[0]).epsilon(0.05));
  CHECK(std::sqrt(st::variance(rec.v)) == Approx(d.sigma_fps[1]).epsilon(0.05));
  CHECK(std::sqrt(st::variance(rec.w)) == Approx(d.sigma_fps[2]).epsilon(0.03));
  const auto lag = static_cast<std::size_t>(std::lround(d.scale_ft[2] / (120 * 0.1)));
  CHECK(st::autocorrelation(rec.w, lag) == Approx(transverse(1.0)).margin(0.03));
}

TEST_CASE("turbulence axes: along the mean wind low down, body axes high up") {
  const auto c = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::light);
  const Eigen::Matrix3d yawed = runway_to_body({0, 0, kPi / 2});
  DrydenTurbulence low(c, Seed{5});
  const Gust g = low.step(200, 120, 0.05, yawed, kAlongRunway);
  const Eigen::Vector3d t = low.velocity_turbulence_axes();
  CHECK(g.velocity_body_fps.x() == Approx(t.y()));  // body x points along runway y
  CHECK(g.velocity_body_fps.y() == Approx(-t.x()));
  CHECK(g.velocity_body_fps.z() == Approx(t.z()));

  DrydenTurbulence downwind(c, Seed{5});  // mean wind blowing toward runway +y, aircraft yawed to +y
  const Gust gd = downwind.step(200, 120, 0.05, yawed, Eigen::Vector2d::UnitY());
  CHECK(gd.velocity_body_fps.x() == Approx(downwind.velocity_turbulence_axes().x()));

  DrydenTurbulence high(c, Seed{5});
  const Gust gh = high.step(5000, 300, 0.05, yawed, kAlongRunway);
  CHECK(gh.velocity_body_fps == high.velocity_turbulence_axes());
}

TEST_CASE("the turbulence field is frozen when the aircraft does not move through it") {
  DrydenTurbulence t(TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::severe), Seed{9});
  const Gust first = t.step(50, 0, 0.025, kLevel, kAlongRunway);
  for (int i = 0; i < 10; ++i) {
    const Gust g = t.step(50, 0, 0.025, kLevel, kAlongRunway);
    CHECK(g.velocity_body_fps == first.velocity_body_fps);
    CHECK(g.rates_rps.y() == 0);
  }
}

TEST_CASE("turbulence off gives calm air") {
  DrydenTurbulence t(TurbulenceConfig::off(), Seed{1});
  const Gust g = t.step(300, 120, 0.025, kLevel, kAlongRunway);
  CHECK(g.velocity_body_fps.isZero());
  CHECK(g.rates_rps.isZero());
}

TEST_CASE("bad turbulence inputs are clear errors") {
  using sharp::Error;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(TurbulenceConfig::fixed({-1, 1, 1}, {100, 100, 100}),
                    Catch::Contains("sigma_u") && Catch::Contains(">= 0"));
  CHECK_THROWS_AS(TurbulenceConfig::fixed({1, nan, 1}, {100, 100, 100}), Error);
  CHECK_THROWS_WITH(TurbulenceConfig::fixed({1, 1, 1}, {100, 100, 0}), Catch::Contains("L_w"));
  CHECK_THROWS_AS(TurbulenceConfig::mil_f_8785c(-3, 3), Error);
  CHECK_THROWS_AS(TurbulenceConfig::mil_f_8785c(nan, 3), Error);
  CHECK_THROWS_WITH(TurbulenceConfig::mil_f_8785c(20, 8), Catch::Contains("curve"));
  TurbulenceConfig span = TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::light);
  span.wingspan_ft = 0;
  CHECK_THROWS_AS(DrydenTurbulence(span, Seed{}), Error);

  DrydenTurbulence t(TurbulenceConfig::mil_f_8785c(TurbulenceSeverity::light), Seed{});
  CHECK_THROWS_AS(t.step(nan, 120, 0.025, kLevel, kAlongRunway), Error);
  CHECK_THROWS_AS(t.step(100, -1, 0.025, kLevel, kAlongRunway), Error);
  CHECK_THROWS_AS(t.step(100, 120, 0, kLevel, kAlongRunway), Error);
  CHECK_THROWS_AS(t.step(100, 120, nan, kLevel, kAlongRunway), Error);
}
