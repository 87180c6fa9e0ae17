// WINDC's mean wind: IWIND zero, fixed and altitude-variable profiles, and the report's directions.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "aircraft/environment/wind.hpp"
#include "support/error.hpp"

using sharp::aircraft::kFpsPerKt;
using sharp::aircraft::kFtPerNmi;
using sharp::aircraft::kRadPerDeg;
using namespace sharp::aircraft::environment;

namespace {
constexpr double kDeg = kRadPerDeg;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("zero wind is calm at every height") {
  const WindModel w(WindConfig::zero(), 0.3);
  for (double h : {0.0, 50.0, 5000.0}) {
    CHECK(w.at(h).wind_fps.isZero());
    CHECK(w.at(h).speed_fps == 0);
  }
}

TEST_CASE("a fixed wind has the report's three directions") {
  // Runway 09 (090 magnetic); wind from 090 at 20 ft/s: a pure headwind.
  const WindModel head(WindConfig::fixed(20, 90 * kDeg), 90 * kDeg);
  const MeanWind a = head.at(300);
  CHECK(a.wind_fps.x() == Approx(-20));
  CHECK(a.wind_fps.y() == Approx(0).margin(1e-12));
  CHECK(a.wind_fps.z() == 0);
  CHECK(a.speed_fps == 20);                          // VOS
  CHECK(a.to_mag_rad == Approx(270 * kDeg));         // PSIWND, blowing to
  CHECK(a.from_runway_rad == Approx(0).margin(1e-12));  // AMWP, coming from

  // Wind from 180 on runway 09 comes from the right and blows toward -y.
  const MeanWind b = WindModel(WindConfig::fixed(10, 180 * kDeg), 90 * kDeg).at(0);
  CHECK(b.wind_fps.x() == Approx(0).margin(1e-12));
  CHECK(b.wind_fps.y() == Approx(-10));
  CHECK(b.to_mag_rad == Approx(0).margin(1e-12));
  CHECK(b.from_runway_rad == Approx(90 * kDeg));
}

TEST_CASE("the MIL-F-8785C log profile") {
  const double w20 = 25;
  const WindProfile p = WindProfile::log_law(w20, 0.0, 0.15, 1000);
  CHECK(p.at(20).speed_fps == Approx(w20));
  CHECK(p.at(0.15).speed_fps == 0);
  CHECK(p.at(0).speed_fps == 0);
  CHECK(p.at(200).speed_fps == Approx(w20 * std::log(200 / 0.15) / std::log(20 / 0.15)));
  CHECK(p.at(1000).speed_fps == Approx(w20 * 1.7996).epsilon(1e-4));
  CHECK(p.at(3000).speed_fps == p.at(1000).speed_fps);
  // Category "other" (z0 = 2 ft) shears more near the ground.
  CHECK(WindProfile::log_law(w20, 0, 2.0).at(10).speed_fps < p.at(10).speed_fps);
}

TEST_CASE("a tabulated profile interpolates, wraps directions and steps at a knife edge") {
  const WindProfile p = WindProfile::table({{0, 10, 350 * kDeg, 0},
                                            {100, 20, 10 * kDeg, -4},
                                            {200, 20, 10 * kDeg, 0},
                                            {200, 35, 40 * kDeg, 0}});
  CHECK(p.at(-10).speed_fps == 10);  // held below the first level
  const WindLevel mid = p.at(50);
  CHECK(mid.speed_fps == Approx(15));
  CHECK(mid.from_rad == Approx(0).margin(1e-12));  // 350 -> 10 through north, not through 180
  CHECK(mid.updraft_fps == Approx(-2));
  CHECK(p.at(199.999).speed_fps == Approx(20));
  CHECK(p.at(200).speed_fps == 35);  // the upper level from the step height on
  CHECK(p.at(5000).from_rad == Approx(40 * kDeg));

  // A downdraft appears as +z (down) in runway axes.
  const WindModel m(WindConfig::altitude_variable(p), 0);
  CHECK(m.at(100).wind_fps.z() == Approx(4));
}

TEST_CASE("the reconstructed STOLAND wind is an editable altitude-variable table") {
  const double w20 = 15 * kFpsPerKt;
  const WindProfile p = stoland_wind(w20, 30 * kDeg, 20 * kDeg);
  CHECK(p.at(20).speed_fps == Approx(w20));
  CHECK(p.at(0).speed_fps == 0);
  CHECK(p.at(1000).speed_fps == Approx(1.7996 * w20).epsilon(1e-4));
  CHECK(p.at(5000).speed_fps == p.at(1000).speed_fps);
  CHECK(p.at(0).from_rad == Approx(30 * kDeg));
  CHECK(p.at(1000).from_rad == Approx(50 * kDeg));
  double previous = -1;
  for (double h = 0; h <= 1000; h += 25) {  // the speed never decreases with height
    CHECK(p.at(h).speed_fps >= previous);
    previous = p.at(h).speed_fps;
  }
  // Between the tabulated levels the table follows the log law closely.
  const WindProfile exact = WindProfile::log_law(w20, 30 * kDeg);
  CHECK(p.at(400).speed_fps == Approx(exact.at(400).speed_fps).epsilon(0.01));
}

TEST_CASE("bad wind inputs are clear errors") {
  using sharp::Error;
  CHECK_THROWS_AS(WindModel(WindConfig::fixed(-1, 0), 0), Error);
  CHECK_THROWS_AS(WindModel(WindConfig::fixed(kNaN, 0), 0), Error);
  CHECK_THROWS_AS(WindModel(WindConfig::fixed(10, kNaN), 0), Error);
  CHECK_THROWS_AS(WindModel(WindConfig::zero(), kNaN), Error);
  CHECK_THROWS_AS(WindProfile::log_law(-5, 0), Error);
  CHECK_THROWS_AS(WindProfile::log_law(5, 0, 20.0), Error);
  CHECK_THROWS_AS(WindProfile::log_law(5, 0, 0.0), Error);
  CHECK_THROWS_AS(WindProfile::table({}), Error);
  CHECK_THROWS_AS(WindProfile::table({{100, 5, 0, 0}, {50, 5, 0, 0}}), Error);
  CHECK_THROWS_AS(WindProfile::table({{kNaN, 5, 0, 0}}), Error);
  CHECK_THROWS_WITH(WindProfile::table({{0, -3, 0, 0}}),
                    Catch::Contains("wind level 0 speed") && Catch::Contains("-3"));
  WindConfig bad;
  bad.kind = static_cast<WindKind>(3);
  CHECK_THROWS_WITH(WindModel(bad, 0), Catch::Contains("IWIND = 3"));
}
