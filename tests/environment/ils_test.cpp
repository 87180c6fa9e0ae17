// The aircraft side's ILS (Vhfils): the DDMs' signs and sensitivities against hand-computed
// geometry, the coverage flags, the DDM limit, the ICAO categories' ordering and their statistics,
// and the ILS's own random streams (turning it to another category leaves the MLS numbers alone).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "aircraft/environment/environment.hpp"
#include "aircraft/environment/ils.hpp"
#include "support/error.hpp"

using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::random::Seed;

namespace {

constexpr double kCycle = 0.05;
// The report's final-approach initial condition (XIC -6036 ft, YIC -12 ft, HIC 632 ft).
const Eigen::Vector3d kOnApproach{-6036, -12, -632};

IlsSignals exact_at(const Eigen::Vector3d& p) {
  Vhfils ils(stoland_airfield().ils, IlsErrors{}, Seed{1});
  return ils.generate(p, kCycle);
}

}  // namespace

TEST_CASE("ILS DDMs against hand-computed geometry, without errors") {
  const IlsSites sites = stoland_airfield().ils;
  const IlsSignals s = exact_at(kOnApproach);
  // Localizer at (3000, 0): the aircraft 12 ft left over 9036 ft; 0.155 DDM per 3 deg.
  const double az = std::atan2(-12.0, 9036.0);
  CHECK(s.localizer_ddm == Approx(0.155 * az / (3 * kRadPerDeg)).epsilon(1e-12));
  // Glide slope at (0, -400, 5 ft up): elevation atan(627 / hypot(6036, 388)), 0.0875 DDM per 0.72 deg.
  const double el = std::atan2(627.0, std::hypot(6036.0, 388.0));
  CHECK(s.glideslope_ddm == Approx(0.0875 * (el - 6 * kRadPerDeg) / (0.12 * 6 * kRadPerDeg)).epsilon(1e-12));
  CHECK(s.localizer_valid);
  CHECK(s.glideslope_valid);
  CHECK(sites.glideslope_half_sector_rad() == Approx(0.72 * kRadPerDeg));
  // Right of the course and above the path: both positive. 150 microamps at full scale.
  const IlsSignals high_right = exact_at({-6036, 100, -800});
  CHECK(high_right.localizer_ddm > 0);
  CHECK(high_right.glideslope_ddm > 0);
  IlsSignals full{0.155, 0.175, true, true};
  CHECK(full.localizer_microamps() == Approx(150));
  CHECK(full.glideslope_microamps() == Approx(150));
}

TEST_CASE("ILS flags follow each antenna's coverage, and the DDM stops at the modulation limit") {
  CHECK_FALSE(exact_at({4000, 0, -50}).localizer_valid);  // behind the localizer
  CHECK_FALSE(exact_at({-6036, 0, -100}).glideslope_valid);  // below 0.45 of the path angle
  CHECK_FALSE(exact_at({-70000, 0, -7000}).glideslope_valid);  // beyond 10 nmi
  CHECK(exact_at({-70000, 0, -7000}).localizer_valid);  // the localizer reaches 17 nmi
  const IlsSignals wide = exact_at({-3000, 3000, -400});  // 27 deg off the course: covered, saturated
  CHECK(wide.localizer_valid);
  CHECK(wide.localizer_ddm == kDdmLimit);
}

TEST_CASE("ILS categories: every limit of CAT III within CAT II's, within CAT I's") {
  const IlsSites sites = stoland_airfield().ils;
  const IlsErrors one = IlsErrors::of_category(IlsCategory::one, sites);
  const IlsErrors two = IlsErrors::of_category(IlsCategory::two, sites);
  const IlsErrors three = IlsErrors::of_category(IlsCategory::three, sites);
  for (auto pick : {+[](const IlsErrors& e) { return e.localizer; }, +[](const IlsErrors& e) { return e.glideslope; }}) {
    CHECK(pick(three).bias.sigma < pick(one).bias.sigma);
    CHECK(pick(three).bias.sigma <= pick(two).bias.sigma);
    CHECK(pick(two).bias.sigma <= pick(one).bias.sigma);
    CHECK(pick(three).scale_factor.sigma < pick(one).scale_factor.sigma);
    CHECK(pick(three).correlated.sigma < pick(one).correlated.sigma);
    CHECK(pick(two).correlated.sigma <= pick(one).correlated.sigma);
  }
  // CAT I's localizer: 35 ft at the threshold, 3000 ft from the localizer, as 2 sigma.
  CHECK(one.localizer.bias.sigma == Approx(17.5 / 3000));
  CHECK(one.glideslope.bias.sigma == Approx(0.0375 * 6 * kRadPerDeg));
  CHECK(parse_ils_category("II") == IlsCategory::two);
  CHECK(to_string(IlsCategory::three) == "III");
  CHECK_THROWS_AS(parse_ils_category("IV"), sharp::Error);
}

TEST_CASE("ILS errors over seeds: CAT I's alignment spread as Annex 10's 95 % bound, CAT III's smaller") {
  const IlsSites sites = stoland_airfield().ils;
  const auto spread = [&](IlsCategory c) {
    double sum2 = 0;
    constexpr int kRuns = 400;
    for (int seed = 1; seed <= kRuns; ++seed) {
      IlsErrors e = IlsErrors::of_category(c, sites);
      e.noise = false;  // the per-run bias and scale factor only
      Vhfils ils(sites, e, Seed{static_cast<std::uint64_t>(seed)});
      // Over the threshold on the centreline: the localizer DDM is the alignment error.
      const double ddm = ils.generate({0, 0, -20}, kCycle).localizer_ddm;
      const double lateral_ft = ddm / 0.155 * 3 * kRadPerDeg * 3000;
      sum2 += lateral_ft * lateral_ft;
    }
    return std::sqrt(sum2 / kRuns);
  };
  const double one = spread(IlsCategory::one), three = spread(IlsCategory::three);
  INFO("alignment at the threshold, RMS: CAT I " << one << " ft, CAT III " << three << " ft");
  CHECK(one == Approx(17.5).epsilon(0.12));
  CHECK(three == Approx(5).epsilon(0.12));
}

TEST_CASE("the ILS draws from its own streams: its category leaves the MLS signals unchanged") {
  EnvironmentConfig a;
  a.seed = Seed{7};
  EnvironmentConfig b = a;
  b.ils = IlsErrors::of_category(IlsCategory::three, b.airfield.ils);
  Environment ea(a), eb(b);
  sharp::aircraft::Kinematics k;
  k.position_ft = kOnApproach;
  for (int i = 0; i < 20; ++i) {
    const AvionicsInputs ia = ea.avionics_inputs(k, kCycle), ib = eb.avionics_inputs(k, kCycle);
    CHECK(ia.mls.azimuth_rad == ib.mls.azimuth_rad);
    CHECK(ia.mls.dme_ft == ib.mls.dme_ft);
    CHECK(ia.tacan.range_ft == ib.tacan.range_ft);
    CHECK(ia.ils.localizer_ddm != ib.ils.localizer_ddm);
  }
}
