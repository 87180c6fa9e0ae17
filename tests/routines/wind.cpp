// AIRACC, WIND and ILSWND (docs/navigation.md, "AIRACC, WIND, ILSWND") in their three forms: the air
// velocity against the geometry, the wind estimate of a steady STOLAND wind (the aircraft side's wind
// model) with its time constant, its freeze through a loss of the navaids, the lag's lack of a dead
// band, and the approach components. Every run checks the fixed form against the 1819A listing word for
// word (fixture.cpp's run).
#include <cmath>

#include <catch2/catch.hpp>

#include "aircraft/environment/wind.hpp"
#include "aircraft/units.hpp"
#include "avionics-fixed/navigation.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;
constexpr double kFrame = 0.05;
constexpr double kLsb = 1.0 / 64;  // a count of the velocities and winds, ft/s

// The STOLAND wind (15 kt at 20 ft, from 30 deg magnetic; the runway heads north) at 2160 ft, in
// runway axes: what WIND must find.
Eigen::Vector2d stoland_wind() {
  const env::WindModel model(env::WindConfig::altitude_variable(env::stoland_wind(15 * aircraft::kFpsPerKt,
                                                                                  30 / kDegPerRad)),
                             0);
  return model.at(2160).wind_fps.head<2>();
}

// COMFIL running and settled: initialised, its last switch long past.
void filtering(Block& b) {
  set(b, cell::INAVIN.number, kSet);
  set(b, cell::INAVSW.number, 32767);
}

// A block flying at `tas_kt`, climbing at `climb_fps`, heading `psi_deg` from the runway axis, with the
// navigation velocity of that air velocity plus `wind` (a perfect filter) and `navaid` selected.
Block flying(double tas_kt, double climb_fps, double psi_deg, const Eigen::Vector2d& wind, int navaid) {
  Block b = block_data();
  set(b, cell::ITAS.number, tas_kt);
  set(b, cell::IHDTCM.number, climb_fps);
  set(b, cell::IPSI.number, psi_deg);
  const double tas = tas_kt * aircraft::kFpsPerKt;
  const double horizontal = std::sqrt(tas * tas - climb_fps * climb_fps);
  set(b, cell::IXDNAV.number, horizontal * std::cos(psi_deg / kDegPerRad) + wind.x());
  set(b, cell::IYDNAV.number, horizontal * std::sin(psi_deg / kDegPerRad) + wind.y());
  set(b, cell::INAVSL.number, navaid);
  filtering(b);
  return b;
}

// One frame of the air data and the wind: AIRACC, WIND, ILSWND, each in its three forms.
Block frame(Emulated& emulated, Block b) {
  for (const char* routine : {"AIRACC", "WIND", "ILSWND"}) b = run(emulated, routine, b).fixed;
  return b;
}

Eigen::Vector2d estimate(const Block& b) {
  return {physical(b, cell::IWNDX.number), physical(b, cell::IWNDY.number)};
}

}  // namespace

TEST_CASE("AIRACC resolves the horizontal air speed on the heading, in every form") {
  Emulated emulated;
  for (double psi : {-170.0, -95.0, -30.0, 0.0, 12.5, 80.0, 135.0, 179.0}) {
    for (double climb : {-12.0, 0.0, 8.0}) {
      INFO("psi " << psi << " deg, climb " << climb << " ft/s");
      const Block in = flying(74.4, climb, psi, Eigen::Vector2d::Zero(), 2);
      const Ran r = run(emulated, "AIRACC", in);
      const double tas = physical(in, cell::ITAS.number) * aircraft::kFpsPerKt;
      const double hd = physical(in, cell::IHDTCM.number);
      const double horizontal = std::sqrt(tas * tas - hd * hd);
      const double psi_rad = physical(in, cell::IPSI.number) / kDegPerRad;
      CHECK(r.at(cell::IVHAIR.number) == Approx(horizontal).margin(2 * kLsb));
      CHECK(r.at(cell::IVXAIR.number) == Approx(horizontal * std::cos(psi_rad)).margin(0.1));
      CHECK(r.at(cell::IVYAIR.number) == Approx(horizontal * std::sin(psi_rad)).margin(0.1));
      CHECK(r.float_at(cell::IVXAIR.number) == Approx(horizontal * std::cos(psi_rad)).margin(1e-9));
    }
  }
}

TEST_CASE("WIND estimates a steady STOLAND wind with its 40 s lag, in every form") {
  Emulated emulated;
  const Eigen::Vector2d wind = stoland_wind();
  INFO("the STOLAND wind at 2160 ft: x " << wind.x() << ", y " << wind.y() << " ft/s");
  REQUIRE(wind.norm() > 40);  // 27 kt: the log law's 1000 ft value, blowing toward -x and -y
  REQUIRE(wind.x() < -30);
  REQUIRE(wind.y() < -15);
  Block b = flying(74.4, 0, -4, wind, 2);
  const int lag = static_cast<int>(physical(b, cell::IWNDTC.number));
  REQUIRE(lag == 800);
  for (int k = 1; k <= 4000; ++k) {
    b = frame(emulated, b);
    if (k == 800) {
      // One time constant: 1/e of the wind is left, to a few per cent.
      const double left = (wind - estimate(b)).norm() / wind.norm();
      CHECK(left == Approx(std::exp(-1.0)).margin(0.01));
      CHECK(physical(b, cell::IWNDVL.number) == 0);
    }
    if (k == 1600) CHECK(physical(b, cell::IWNDVL.number) == kSet);
  }
  // 200 s, five time constants: within 0.5 ft/s (the air velocity's counts and e**-5 of 49 ft/s).
  const Eigen::Vector2d error = estimate(b) - wind;
  INFO("error after 200 s: x " << error.x() << ", y " << error.y() << " ft/s");
  CHECK(error.norm() < 0.5);
  CHECK(physical(b, cell::IHDWND.number) == Approx(-wind.x()).margin(0.5));
  CHECK(physical(b, cell::ICRWND.number) == Approx(wind.y()).margin(0.5));
}

TEST_CASE("WIND holds its estimate, and its validity, through a loss of every navaid") {
  Emulated emulated;
  const Eigen::Vector2d wind = stoland_wind();
  Block b = flying(74.4, 0, 0, wind, 2);
  for (int k = 0; k < 2000; ++k) b = frame(emulated, b);
  REQUIRE(physical(b, cell::IWNDVL.number) == kSet);
  const Block before = b;
  // 60 s of dead reckoning: INAVSL 0, and a navigation velocity that no longer means anything.
  set(b, cell::INAVSL.number, 0);
  for (int k = 0; k < 1200; ++k) {
    set(b, cell::IXDNAV.number, 300.0 * ((k % 7) - 3) / 3);
    b = frame(emulated, b);
  }
  for (const int c : {cell::IWNDX.number, cell::IWNDY.number, cell::IWNDXR.number, cell::IWNDYR.number,
                      cell::IWNDTM.number, cell::IWNDVL.number})
    CHECK(word_of(b, c) == word_of(before, c));
}

TEST_CASE("WIND waits for COMFIL: not before it starts, nor while it settles after a switch") {
  Emulated emulated;
  const Block moving = flying(74.4, 0, 0, stoland_wind(), 2);
  const int settle = static_cast<int>(physical(moving, cell::INAVFD.number));
  REQUIRE(settle == 100);
  Block b = moving;
  set(b, cell::INAVIN.number, 0);
  CHECK(counts(run(emulated, "WIND", b).fixed, cell::IWNDX.number) == 0);
  b = moving;
  set(b, cell::INAVSW.number, settle - 1);
  CHECK(counts(run(emulated, "WIND", b).fixed, cell::IWNDX.number) == 0);
  set(b, cell::INAVSW.number, settle);
  CHECK(counts(run(emulated, "WIND", b).fixed, cell::IWNDX.number) != 0);
}

TEST_CASE("WIND's carried remainder leaves no dead band: a residual of one count still moves it") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::INAVSL.number, 1);
  filtering(b);
  set_counts(b, cell::IXDNAV.number, 1);   // 1/64 ft/s against a still air mass
  set_counts(b, cell::IYDNAV.number, -5);  // and -5/64
  for (int k = 0; k < 1600; ++k) b = run(emulated, "WIND", b).fixed;
  // Without the remainder each step, 1/800 of a count, would truncate to nothing.
  CHECK(counts(b, cell::IWNDX.number) == 1);
  CHECK(counts(b, cell::IWNDY.number) == -4);  // -5 (1 - e**-2) = -4.3, truncated
}

TEST_CASE("ILSWND: headwind, crosswind and the crab angle, and nothing while the estimate is not valid") {
  Emulated emulated;
  Block in = block_data();
  set(in, cell::IWNDVL.number, kSet);
  set(in, cell::IWNDX.number, -30);
  set(in, cell::IWNDY.number, 12);
  set(in, cell::IVHAIR.number, 120);
  const Ran r = run(emulated, "ILSWND", in);
  CHECK(r.at(cell::IHDWND.number) == 30);
  CHECK(r.at(cell::ICRWND.number) == 12);
  // Blown toward +y, the aircraft heads left of the course by asin(12/120) ~ 12/120 rad.
  CHECK(r.at(cell::IWCRAB.number) == Approx(-12.0 / 120 * kDegPerRad).margin(0.01));
  CHECK(r.float_at(cell::IWCRAB.number) == Approx(-12.0 / 120 * kDegPerRad).margin(1e-9));
  set(in, cell::IVHAIR.number, 40);
  CHECK(run(emulated, "ILSWND", in).at(cell::IWCRAB.number) == 0);  // too slow for the small angle
  set(in, cell::IWNDVL.number, 0);
  set(in, cell::IHDWND.number, 5);
  const Ran none = run(emulated, "ILSWND", in);
  CHECK(none.at(cell::IHDWND.number) == 0);
  CHECK(none.at(cell::ICRWND.number) == 0);
  CHECK(none.at(cell::IWCRAB.number) == 0);
}

TEST_CASE("the air data and wind routines: their emulated time on the worst path") {
  Emulated emulated;
  Block b = flying(74.4, -12, 135, stoland_wind(), 2);
  set(b, cell::IWNDVL.number, kSet);
  set(b, cell::IVHAIR.number, 120);
  double total = 0;
  for (const char* routine : {"AIRACC", "WIND", "ILSWND"}) {
    b = run(emulated, routine, b).fixed;
    UNSCOPED_INFO(routine << ": " << emulated.last().micros << " us");
    total += emulated.last().micros;
  }
  // SQRT's Newton steps from 65535 and SINCOS's nine factors are most of it.
  CHECK(total < 2500);
}
