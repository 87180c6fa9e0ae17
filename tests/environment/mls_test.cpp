// NAVMLS: azimuth, elevation and DME geometry, coverage and validity, biases, noise switches, and the
// section 5.2 regression (azimuth valid while passing over the first elevation antenna).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "aircraft/environment/mls.hpp"
#include "statistics.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;
using sharp::random::Seed;

namespace {

// No bias and no noise: the signals are the geometry.
MlsErrors exact() { return MlsErrors{}; }

// The report's final-approach initial condition (XIC -6036 ft, YIC -12 ft, HIC 632 ft).
const Eigen::Vector3d kOnApproach{-6036, -12, -632};

}  // namespace

TEST_CASE("MLS azimuth, elevation and DME against hand-computed geometry") {
  const Airfield f = stoland_airfield();
  Navmls mls(f.mls, exact(), Seed{1});
  const MlsSignals s = mls.generate(kOnApproach, 0.05);
  // Azimuth and DME antenna at (3000, 0, 10 ft up), facing the approach: the aircraft is 12 ft left.
  CHECK(s.azimuth_rad == Approx(-0.0013280204676234752).epsilon(1e-12));
  CHECK(s.dme_ft == Approx(9057.390573448845).epsilon(1e-12));
  CHECK(s.azimuth_valid);
  CHECK(s.dme_valid);
  // EL2 at (0, 400, 5 ft up): the initial condition lies on a 5.92-deg elevation cone.
  CHECK(s.elevation_rad[kEl2] == Approx(0.10326694484830501).epsilon(1e-12));
  CHECK(s.elevation_valid[kEl2]);
  // EL3 (flare elevation, 3-nmi range) sees the aircraft too, at 5.0 deg, below its 10-deg limit.
  CHECK(s.elevation_valid[kEl3]);

  const AntennaView v = view_from(f.mls.elevation[kEl2], kOnApproach);
  CHECK(v.azimuth_rad == Approx(-0.06815141515764171).epsilon(1e-12));
  CHECK(v.range_ft == Approx(6082.4476158862235).epsilon(1e-12));
}

TEST_CASE("conical azimuth is the angle from the boresight plane") {
  Antenna a = stoland_airfield().mls.azimuth;
  a.convention = AzimuthConvention::conical;
  const AntennaView v = view_from(a, kOnApproach);
  CHECK(v.azimuth_rad == Approx(-0.001324885287139985).epsilon(1e-12));
  // Far off the centreline and high, the two conventions differ visibly.
  const Eigen::Vector3d wide{0, 2000, -1500};
  Antenna planar = a;
  planar.convention = AzimuthConvention::planar;
  CHECK(view_from(a, wide).azimuth_rad == Approx(std::asin(2000 / std::sqrt(3000.0 * 3000 + 2000 * 2000 + 1490 * 1490))));
  CHECK(view_from(planar, wide).azimuth_rad == Approx(std::atan2(2000, 3000)));
}

TEST_CASE("each function is valid inside its own coverage volume only") {
  const Airfield f = stoland_airfield();
  const Antenna& az = f.mls.azimuth;
  SECTION("azimuth sector") {
    const double x = -7000, ahead = 3000 - x;
    CHECK(view_from(az, {x, ahead * std::tan(39.9 * kRadPerDeg), -300}).in_coverage);
    CHECK_FALSE(view_from(az, {x, ahead * std::tan(40.1 * kRadPerDeg), -300}).in_coverage);
    CHECK_FALSE(view_from(az, {x, -ahead * std::tan(40.1 * kRadPerDeg), -300}).in_coverage);
  }
  SECTION("vertical coverage, seen from the antenna itself") {
    CHECK_FALSE(view_from(az, {2000, 0, -600}).in_coverage);  // 30 deg above the azimuth antenna
    CHECK(view_from(f.mls.elevation[kEl2], {-6000, 400, -300}).in_coverage);
    CHECK_FALSE(view_from(f.mls.elevation[kEl2], {-6000, 400, -50}).in_coverage);  // 0.43 deg
  }
  SECTION("range") {
    CHECK(view_from(az, {3000 - 19.9 * kFtPerNmi, 0, -3000}).in_coverage);
    CHECK_FALSE(view_from(az, {3000 - 20.1 * kFtPerNmi, 0, -3000}).in_coverage);
  }
  SECTION("behind the antenna") {
    CHECK_FALSE(view_from(az, {3500, 0, -20}).in_coverage);
    CHECK_FALSE(view_from(f.mls.elevation[kEl2], {100, 400, -3}).in_coverage);
  }
}

TEST_CASE("section 5.2 regression: azimuth stays valid while passing over the first elevation antenna") {
  const Airfield f = stoland_airfield();
  Navmls mls(f.mls, MlsErrors::reconstructed(), Seed{52});
  const Eigen::Vector3d el2 = f.mls.elevation[kEl2].position_ft;
  bool el2_was_valid = false, el2_lost = false;
  // Level at 100 ft straight over the EL2 antenna, from 3,000 ft before it to 1,500 ft past it.
  for (double x = el2.x() - 3000; x <= el2.x() + 1500; x += 5) {
    const MlsSignals s = mls.generate({x, el2.y(), -100}, 0.05);
    CHECK(s.azimuth_valid);
    CHECK(s.dme_valid);
    CHECK(std::isfinite(s.azimuth_rad));
    CHECK(std::isfinite(s.elevation_rad[kEl2]));
    el2_was_valid |= s.elevation_valid[kEl2];
    el2_lost |= el2_was_valid && !s.elevation_valid[kEl2];
  }
  CHECK(el2_was_valid);
  CHECK(el2_lost);
  // Exactly over the antenna the elevation is 90 deg and invalid, and nothing is NaN.
  const AntennaView over = view_from(f.mls.elevation[kEl2], el2 - Eigen::Vector3d{0, 0, 100});
  CHECK(over.elevation_rad == Approx(std::numbers::pi / 2));
  CHECK_FALSE(over.in_coverage);
}

TEST_CASE("biases apply always, noise only with its switch") {
  const Airfield f = stoland_airfield();
  MlsErrors e = MlsErrors::reconstructed();
  e.azimuth.bias = {0.1 * kRadPerDeg, 0};  // ABIAS 0.1 deg
  e.dme.bias = {50, 0};                   // RBIAS 50 ft
  e.elevation[kEl2].bias = {-0.05 * kRadPerDeg, 0};
  e.nois1 = e.nois2 = e.nois3 = false;
  Navmls quiet(f.mls, e, Seed{8});
  const AntennaView az = view_from(f.mls.azimuth, kOnApproach);
  const AntennaView el2 = view_from(f.mls.elevation[kEl2], kOnApproach);
  for (int i = 0; i < 5; ++i) {
    const MlsSignals s = quiet.generate(kOnApproach, 0.05);
    CHECK(s.azimuth_rad == Approx(az.azimuth_rad + 0.1 * kRadPerDeg).epsilon(1e-14));
    CHECK(s.dme_ft == Approx(az.range_ft + 50).epsilon(1e-14));
    CHECK(s.elevation_rad[kEl2] == Approx(el2.elevation_rad - 0.05 * kRadPerDeg).epsilon(1e-14));
  }
  // NOIS4 stayed on: EL3 is noisy.
  CHECK(quiet.generate(kOnApproach, 0.05).elevation_rad[kEl3] !=
        quiet.generate(kOnApproach, 0.05).elevation_rad[kEl3]);
}

TEST_CASE("MLS noise has the configured level and each switch touches its own function only") {
  const Airfield f = stoland_airfield();
  MlsErrors e = MlsErrors::reconstructed();
  e.azimuth.bias.sigma = 0;
  Navmls all_on(f.mls, e, Seed{77});
  e.nois1 = false;  // DME noise off
  Navmls dme_off(f.mls, e, Seed{77});
  const double true_az = view_from(f.mls.azimuth, kOnApproach).azimuth_rad;
  std::vector<double> az_error;
  for (int i = 0; i < 40000; ++i) {
    const MlsSignals a = all_on.generate(kOnApproach, 0.05);
    const MlsSignals b = dme_off.generate(kOnApproach, 0.05);
    CHECK(a.azimuth_rad == b.azimuth_rad);
    CHECK(a.elevation_rad == b.elevation_rad);
    az_error.push_back((a.azimuth_rad - true_az) / kRadPerDeg);
  }
  // Gauss-Markov 0.05 deg plus white 0.03 deg: 0.0583 deg in all (2,000 s, 1,000 correlation times).
  CHECK(std::sqrt(sharp::test::variance(az_error)) == Approx(std::hypot(0.05, 0.03)).epsilon(0.06));
}

TEST_CASE("bad MLS inputs are clear errors") {
  using sharp::Error;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Airfield f = stoland_airfield();
  f.mls.elevation[kEl2].position_ft.x() = nan;
  CHECK_THROWS_WITH(f.validate(), Catch::Contains("EL2"));
  f = stoland_airfield();
  f.mls.azimuth.coverage.azimuth_min_rad = 0.5;
  f.mls.azimuth.coverage.azimuth_max_rad = -0.5;
  CHECK_THROWS_WITH(f.validate(), Catch::Contains("azimuth coverage"));
  f = stoland_airfield();
  f.mls.dme.coverage.range_max_ft = -1;
  CHECK_THROWS_AS(f.validate(), Error);

  MlsErrors e = MlsErrors::reconstructed();
  e.dme.white_sigma = -20;
  CHECK_THROWS_WITH(Navmls(stoland_airfield().mls, e, Seed{}), Catch::Contains("MLS DME white"));
  e = MlsErrors::reconstructed();
  e.azimuth.correlated.bandwidth_rps = 0;
  CHECK_THROWS_WITH(Navmls(stoland_airfield().mls, e, Seed{}), Catch::Contains("bandwidth"));
  e = MlsErrors::reconstructed();
  e.elevation[kEl3].bias.value = nan;
  CHECK_THROWS_WITH(Navmls(stoland_airfield().mls, e, Seed{}), Catch::Contains("EL3 bias"));
  Navmls ok(stoland_airfield().mls, MlsErrors::reconstructed(), Seed{});
  CHECK_THROWS_AS(ok.generate(kOnApproach, -0.05), Error);
}
