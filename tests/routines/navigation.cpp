// The navigation routines (SBLGSN, VLDNAV) in their three forms on MLS signals the aircraft side
// computes from the one Airfield: the position solution along a straight-in approach against the true
// position, the historical scaling of section 5.2 (3) against the corrected one (the audit: C's
// headroom and the position error), the section 5.2 (1) regression over the first elevation antenna,
// and the navaid selection. Every run checks the fixed form against the 1819A listing word for word.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "aircraft/environment/airfield.hpp"
#include "aircraft/environment/mls.hpp"
#include "aircraft/environment/tacan.hpp"
#include "aircraft/units.hpp"
#include "avionics-fixed/navigation.hpp"
#include "fixed/fixed.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace env = sharp::aircraft::environment;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;

// A receiver position in runway axes (x along the runway, y right, h up).
struct Point {
  double x, y, h;
  Eigen::Vector3d runway() const { return {x, y, -h}; }
};

// The noise-free MLS signals at `p`, as UTIL2 would hand them to the 1819A, written into `b`.
void receive(Block& b, const env::Airfield& field, const Point& p) {
  const env::AntennaView az = env::view_from(field.mls.azimuth, p.runway());
  const env::AntennaView el = env::view_from(field.mls.elevation[env::kEl2], p.runway());
  const env::AntennaView dme = env::view_from(field.mls.dme, p.runway());
  set(b, cell::IAZMLS.number, az.azimuth_rad * kDegPerRad);
  set(b, cell::IELMLS.number, el.elevation_rad * kDegPerRad);
  set(b, cell::IDMMLS.number, dme.range_ft);
  set(b, cell::IAZVAL.number, az.in_coverage ? kSet : 0);
  set(b, cell::IELVAL.number, el.in_coverage ? kSet : 0);
  set(b, cell::IDMVAL.number, dme.in_coverage ? kSet : 0);
  // tesxan: SBLGSN takes the function TESXAN selected; here EL2, whose site BLOCK DATA gives it.
  set(b, cell::IELSEL.number, physical(b, cell::IELMLS.number));
  set(b, cell::IELSVL.number, physical(b, cell::IELVAL.number));
}

// A -6 deg straight-in approach to the threshold, `lateral` ft right of the centreline.
std::vector<Point> approach(double from_x, double to_x, double lateral) {
  std::vector<Point> points;
  for (double x = from_x; x <= to_x; x += 250) points.push_back({x, lateral, 20 - x * std::tan(6 / kDegPerRad)});
  return points;
}

struct Errors {
  double x = 0, y = 0, h = 0;
  void add(double ex, double ey, double eh) {
    x = std::max(x, std::abs(ex));
    y = std::max(y, std::abs(ey));
    h = std::max(h, std::abs(eh));
  }
  void add(const Block& b, const Point& p) {
    add(physical(b, cell::IXMLS.number) - p.x, physical(b, cell::IYMLS.number) - p.y,
        physical(b, cell::IHMLS.number) - p.h);
  }
};

}  // namespace

TEST_CASE("SBLGSN solves the approach to a few feet in every form, the listing to the bit") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  Errors fixed_errors, float_errors;
  std::vector<Point> points;
  for (const Point& p0 : approach(-30000, -600, 0)) points.push_back(p0);
  for (double lateral : {-300.0, 500.0})
    for (const Point& p0 : approach(-30000, -1500, lateral)) points.push_back(p0);
  {
    for (const Point& p : points) {
      Block in = block_data();
      receive(in, field, p);
      REQUIRE(physical(in, cell::IAZVAL.number) == kSet);
      REQUIRE(physical(in, cell::IELVAL.number) == kSet);
      const Ran r = run(emulated, "SBLGSN", in);
      fixed_errors.add(r.fixed, p);
      float_errors.add(r.float_at(cell::IXMLS.number) - p.x, r.float_at(cell::IYMLS.number) - p.y,
                       r.float_at(cell::IHMLS.number) - p.h);
      CHECK(r.at(cell::IDS14.number) == kSet);
    }
  }
  INFO("float: x " << float_errors.x << ", y " << float_errors.y << ", h " << float_errors.h << " ft; fixed: x "
                     << fixed_errors.x << ", y " << fixed_errors.y << ", h " << fixed_errors.h << " ft");
  // The float form solves the geometry on the words' values: the DME's 4 ft count and the angles'
  // 1/360 deg, and D's neglect of the EL2 antenna's lateral offset.
  CHECK(float_errors.x < 3);
  CHECK(float_errors.y < 3);
  CHECK(float_errors.h < 2);
  // The corrected scaling adds its own counts (4 ft in x and y, 1/4 ft in h) and truncations.
  CHECK(fixed_errors.x < 12);
  CHECK(fixed_errors.y < 12);
  CHECK(fixed_errors.h < 4);
  CHECK(fixed_errors.x > 0);  // (the bounds are not vacuous: the fixed form does differ)
}

TEST_CASE("SBLGSN's historical scaling loses the position where the corrected one keeps it") {
  const env::Airfield field = env::stoland_airfield();
  Errors corrected, old;
  fixed::Context context;
  {
    const fixed::Scope scope(context);
    for (const Point& p : approach(-12000, -600, 0)) {
      Block in = block_data();
      receive(in, field, p);
      Block out = in;
      avionics_fixed::sblgsn<fixed::recording>(out);
      corrected.add(out, p);
      Block h = in;
      avionics_fixed::sblgsn_historical<fixed::recording>(h);
      old.add(h, p);
    }
  }
  INFO("historical: x " << old.x << " ft, y " << old.y << " ft; corrected: x " << corrected.x << " ft, y "
                        << corrected.y << " ft");
  // The root's 64 counts (256 ft) and C's 2**15 counts**2 near the runway: errors of tens of feet.
  CHECK(old.x > 50);
  CHECK(corrected.x < 10);
  CHECK(corrected.y < 10);
  // The audit's view: over the last 2 nmi the historical C and root use few of the word's bits.
  const fixed::Range* c = context.range("ISBC");
  const fixed::Range* root = context.range("ISBS6");
  REQUIRE(c);
  REQUIRE(root);
  CHECK(c->headroom_bits() >= 6);
  CHECK(root->headroom_bits() >= 8);
  CHECK(context.overflow_count() == 0);
}

TEST_CASE("SBLGSN: over the first elevation antenna the azimuth stays valid and the fix MLS (section 5.2 (1))") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  Block b = block_data();
  set(b, cell::IHMLS.number, 40);
  bool passed_antenna = false;
  for (double x = -1500; x <= 1500; x += 50) {
    const Point p{x, 0, std::max(30.0, 30 - (x - 300) * 0.05)};
    receive(b, field, p);
    INFO("x " << x);
    CHECK(physical(b, cell::IAZVAL.number) == kSet);
    b = run(emulated, "SBLGSN", b).fixed;
    b = run(emulated, "VLDNAV", b).fixed;
    const bool el2 = physical(b, cell::IELVAL.number) == kSet;
    CHECK(physical(b, cell::IDS14.number) == (el2 ? kSet : 0));
    CHECK(physical(b, cell::IMLSOK.number) == kSet);
    CHECK(std::abs(physical(b, cell::IXMLS.number) - p.x) < 10);
    CHECK(std::abs(physical(b, cell::IYMLS.number) - p.y) < 10);
    if (!el2) passed_antenna = true;
  }
  CHECK(passed_antenna);  // beyond the EL2 antenna its flag dropped, the azimuth's did not
}

TEST_CASE("SBLGSN: with EL2 not valid the height is held and D comes from it") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  Block in = block_data();
  receive(in, field, {-3000, 0, 335});
  set(in, cell::IELVAL.number, 0);
  set(in, cell::IELSVL.number, 0);  // tesxan: as TESXAN hands it on
  set(in, cell::IHMLS.number, 335);
  const Ran r = run(emulated, "SBLGSN", in);
  CHECK(r.at(cell::IHMLS.number) == 335);
  CHECK(r.at(cell::ITANEL.number) == 0);
  CHECK(r.at(cell::IDS14.number) == 0);
  CHECK(r.at(cell::IXMLS.number) == Approx(-3000).margin(10));
}

TEST_CASE("SBLGSN without the azimuth or the DME leaves the fix as it was") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  for (int missing : {cell::IAZVAL.number, cell::IDMVAL.number}) {
    Block in = block_data();
    receive(in, field, {-6000, 0, 650});
    set(in, missing, 0);
    set(in, cell::IXMLS.number, -5000);
    const Ran r = run(emulated, "SBLGSN", in);
    CHECK(r.at(cell::IXMLS.number) == -5000);
    CHECK(r.float_at(cell::IXMLS.number) == -5000);
  }
}

TEST_CASE("VLDNAV selects MLS after IMLSDL usable frames, else TACAN, else dead reckoning") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAZVAL.number, kSet);
  set(b, cell::IDMVAL.number, kSet);
  const int delay = static_cast<int>(physical(b, cell::IMLSDL.number));
  REQUIRE(delay == 40);
  for (int frame = 1; frame < delay; ++frame) {
    b = run(emulated, "VLDNAV", b).fixed;
    REQUIRE(physical(b, cell::INAVSL.number) == avionics_fixed::kTacan);
  }
  b = run(emulated, "VLDNAV", b).fixed;
  CHECK(physical(b, cell::INAVSL.number) == avionics_fixed::kMls);
  CHECK(physical(b, cell::IMLSTM.number) == delay);
  b = run(emulated, "VLDNAV", b).fixed;
  CHECK(physical(b, cell::IMLSTM.number) == delay);  // held at the delay
  // A frame without DME: TACAN at once, the count restarts.
  set(b, cell::IDMVAL.number, 0);
  b = run(emulated, "VLDNAV", b).fixed;
  CHECK(physical(b, cell::INAVSL.number) == avionics_fixed::kTacan);
  CHECK(physical(b, cell::IMLSTM.number) == 0);
  CHECK(physical(b, cell::IDRFLG.number) == 0);
  // TACAN bearing or range not valid (IDS12, IDS13): dead reckoning.
  for (int flag : {cell::IDS12.number, cell::IDS13.number}) {
    Block lost = b;
    set(lost, flag, kSet);
    const Ran r = run(emulated, "VLDNAV", lost);
    CHECK(r.at(cell::INAVSL.number) == avionics_fixed::kDeadReckoning);
    CHECK(r.at(cell::IDRFLG.number) == kSet);
    CHECK(r.at(cell::ITACOK.number) == 0);
    CHECK(r.float_at(cell::IDRFLG.number) == kSet);
  }
}

TEST_CASE("The MLS sites in BLOCK DATA are the aircraft side's antennas") {
  const env::Airfield field = env::stoland_airfield();
  const Block b = block_data();
  const auto& az = field.mls.azimuth.position_ft;
  const auto& el = field.mls.elevation[env::kEl2].position_ft;
  CHECK(physical(b, cell::IXMAZ.number) == Approx(az.x()).margin(4));
  CHECK(physical(b, cell::IYMAZ.number) == Approx(az.y()).margin(4));
  CHECK(physical(b, cell::IHMAZ.number) == Approx(-az.z()).margin(0.25));
  CHECK(physical(b, cell::IXMEL.number) == Approx(el.x()).margin(4));
  CHECK(physical(b, cell::IYMEL.number) == Approx(el.y()).margin(4));
  CHECK(physical(b, cell::IHMEL.number) == Approx(-el.z()).margin(0.25));
}

TEST_CASE("TACAN's station is the aircraft side's, and its fix lands on the aircraft (section 5.2 (2))") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  Block b = block_data();
  const Eigen::Vector3d& station = field.tacan.position_ft;
  CHECK(physical(b, cell::IXTAC.number) == Approx(station.x()).margin(4));
  CHECK(physical(b, cell::IYTAC.number) == Approx(station.y()).margin(4));
  CHECK(physical(b, cell::IHTAC.number) == Approx(-station.z()).margin(0.25));
  CHECK(physical(b, cell::IRWHDG.number) == Approx(field.runway_heading_mag_rad * kDegPerRad).margin(1.0 / 360));
  double worst = 0;
  // Around the station on every side, out to 15 nmi, the bearing through all four quadrants.
  for (double x : {-90000.0, -30000.0, -6000.0, 0.0, 5000.0, 40000.0})
    for (double y : {-60000.0, -8000.0, -2000.0, 3000.0, 50000.0}) {
      const Point p{x, y, 1500};
      const env::TacanView view = env::view_from(field.tacan, field.runway_heading_mag_rad, p.runway());
      if (!view.bearing_valid) continue;
      set(b, cell::ITCBRG.number, view.bearing_rad * kDegPerRad);
      set(b, cell::ITCRNG.number, view.range_ft);
      set(b, cell::IHCG.number, p.h);
      const Ran r = run(emulated, "TACAN", b);
      const double ex = r.at(cell::IXTCN.number) - p.x, ey = r.at(cell::IYTCN.number) - p.y;
      INFO("at " << x << ", " << y << ": " << ex << ", " << ey);
      // The words' resolution (1/360 deg of bearing, 4 ft of range) and the 16 ft counts of the squares.
      CHECK(std::hypot(ex, ey) < 30 + view.range_ft * (0.5 / 360 / kDegPerRad));
      worst = std::max(worst, std::hypot(ex, ey));
      CHECK(std::hypot(r.float_at(cell::IXTCN.number) - p.x, r.float_at(cell::IYTCN.number) - p.y) <
            5 + view.range_ft * (0.5 / 360 / kDegPerRad));
    }
  CHECK(worst > 0);
}

TEST_CASE("TACAN without a valid bearing or range keeps its fix") {
  Emulated emulated;
  for (int flag : {cell::IDS12.number, cell::IDS13.number}) {
    Block b = block_data();
    set(b, cell::ITCBRG.number, 45);
    set(b, cell::ITCRNG.number, 20000);
    set(b, cell::IXTCN.number, -1000);
    set(b, flag, kSet);
    const Ran r = run(emulated, "TACAN", b);
    CHECK(r.at(cell::IXTCN.number) == -1000);
    CHECK(r.float_at(cell::IXTCN.number) == -1000);
  }
}

TEST_CASE("The navigation's worst 1819A time leaves the 50 ms frame to the autopilot") {
  Emulated emulated;
  const env::Airfield field = env::stoland_airfield();
  double worst = 0;
  for (const Point& p : approach(-60000, -1500, 300)) {
    Block b = block_data();
    receive(b, field, p);
    const env::TacanView view = env::view_from(field.tacan, field.runway_heading_mag_rad, p.runway());
    set(b, cell::ITCBRG.number, view.bearing_rad * kDegPerRad);
    set(b, cell::ITCRNG.number, view.range_ft);
    set(b, cell::IHCG.number, p.h);
    double micros = 0;
    for (std::string_view routine : {"SBLGSN", "TACAN", "VLDNAV"}) {
      b = emulated.call(routine, b);
      micros += emulated.last().micros;
    }
    worst = std::max(worst, micros);
  }
  INFO("worst navigation time " << worst << " us");
  // Three square roots of up to 17 Newton steps and three series: a few ms (docs/navigation.md).
  CHECK(worst > 500);
  CHECK(worst < 5000);
}
