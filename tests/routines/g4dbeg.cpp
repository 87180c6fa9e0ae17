// G4DBEG, the 4D guidance (docs/guidance.md "G4DBEG"): the path following on the shipped terminal-area
// trajectory against a walk along it built independently (lines between the tangent points along the
// courses' cos and sin, arcs by rotating the entry radius about the centre, the along-path distance
// summed step by step), the sequencing at the segments' ends, the phantom against the schedule's
// kinematics, the speed command's gain, limits and rate, and the fixed form against the float form.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "aircraft/units.hpp"
#include "avionics-fixed/program_g4dbeg.hpp"
#include "avionics-fixed/program_guidance.hpp"
#include "fixed/fixed.hpp"
#include "harness/cells.hpp"
#include "harness/scenario.hpp"
#include "image/image.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kDegPerRad = aircraft::kDegPerRad;
constexpr double kFtPerSecondPerKt = 1.68781;
constexpr double kGravity = 32.174;

const harness::RoutineSpec& wpintz() {
  static const harness::RoutineSpec r = stoland::wpintz_routine();
  return r;
}

const harness::RoutineSpec& g4dbeg() {
  static const harness::RoutineSpec r = stoland::g4dbeg_routine();
  return r;
}

template <class Array>
int element(const Array& array, int i) {
  return array.first() + i - 1;
}

// The shipped trajectory's cells on BLOCK DATA, in operate, before WPINTZ.
Block shipped() {
  const harness::Scenario s =
      harness::load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/stol-terminal-area.toml");
  Block b = block_data();
  for (const harness::CellValue& v : s.cells) {
    const std::optional<int> n = harness::find_cell(*program().block, v.cell);
    REQUIRE(n);
    set(b, *n, v.value);
  }
  set(b, cell::IMODE.number, 1);
  return b;
}

// The float block after the float WPINTZ; the word block after the fixed one.
using Floats = std::vector<double>;
double& at(Floats& f, int number) { return f[static_cast<std::size_t>(number) - 1]; }
double at(const Floats& f, int number) { return f[static_cast<std::size_t>(number) - 1]; }

// WPINTZ computes a slice of the list a frame (docs/guidance.md): the frames until IWPVAL is set.
constexpr int kWpintzFrames = 10;  // 30 waypoints at 3 a frame

Block fixed_trajectory() {
  Block b = shipped();
  for (int frame = 0; frame < kWpintzFrames && counts(b, cell::IWPVAL.number) == 0; ++frame) b = run_fixed(wpintz(), b);
  REQUIRE(counts(b, cell::IWPVAL.number) != 0);
  return b;
}

Floats float_trajectory() {
  Floats f = run_float(wpintz(), shipped());
  for (int frame = 1; frame < kWpintzFrames && at(f, cell::IWPVAL.number) == 0; ++frame) wpintz().floating(f);
  REQUIRE(at(f, cell::IWPVAL.number) != 0);
  return f;
}

// One point of the walk along the trajectory, with the segment that holds it.
struct Sample {
  double x, y, s, course;  // course: the path's tangent, deg
  int waypoint;
  bool arc;
  double to_ends;  // distance along the path to the nearer end of its segment
};

double wrap(double deg) {
  while (deg > 180) deg -= 360;
  while (deg < -180) deg += 360;
  return deg;
}

// The walk: lines from T2(i-1) to T1(i) along the course's unit vector, arcs at i rotating T1 about
// the centre by the turn; s summed from the points (chords of 1 ft steps on the arcs).
std::vector<Sample> walk(const Floats& f, double step) {
  const int n = static_cast<int>(at(f, cell::INWP.number));
  const auto wp = [&](const auto& array, int i) { return at(f, element(array, i)); };
  std::vector<Sample> out;
  double s = 0, px = wp(cell::IWPXI, 1), py = wp(cell::IWPYI, 1);
  const auto add = [&](double x, double y, double course, int i, bool arc, double from_start, double length) {
    s += std::hypot(x - px, y - py);
    px = x;
    py = y;
    out.push_back({x, y, s, course, i, arc, std::min(from_start, length - from_start)});
  };
  for (int i = 2; i <= n; ++i) {
    const double c = wp(cell::IWPCI, i - 1) / kDegPerRad, ux = std::cos(c), uy = std::sin(c);
    const double x0 = wp(cell::IWPXI, i - 1) + wp(cell::IWPDI, i - 1) * ux, y0 = wp(cell::IWPYI, i - 1) + wp(cell::IWPDI, i - 1) * uy;
    const double x1 = wp(cell::IWPXI, i) - wp(cell::IWPDI, i) * ux, y1 = wp(cell::IWPYI, i) - wp(cell::IWPDI, i) * uy;
    const double length = std::hypot(x1 - x0, y1 - y0);
    for (double a = step / 2; a < length; a += step) add(x0 + a * ux, y0 + a * uy, wp(cell::IWPCI, i - 1), i, false, a, length);
    if (i == n) break;
    const double turn = wrap(wp(cell::IWPCI, i) - wp(cell::IWPCI, i - 1)), radius = wp(cell::IWPRI, i);
    const double cx = wp(cell::IWPXRI, i), cy = wp(cell::IWPYRI, i), arc = radius * std::abs(turn) / kDegPerRad;
    for (double a = 0.5; a < arc; a += 1) {
      const double phi = (turn < 0 ? -a : a) / radius;
      const double rx = x1 - cx, ry = y1 - cy;
      add(cx + rx * std::cos(phi) - ry * std::sin(phi), cy + rx * std::sin(phi) + ry * std::cos(phi),
          wrap(wp(cell::IWPCI, i - 1) + phi * kDegPerRad), i, true, a, arc);
    }
  }
  return out;
}

// h_ref: linear in s between the stations IWPLI, IWPZI.
double height_at(const Floats& f, double s) {
  const int n = static_cast<int>(at(f, cell::INWP.number));
  for (int k = 2; k <= n; ++k) {
    const double l0 = at(f, element(cell::IWPLI, k - 1)), l1 = at(f, element(cell::IWPLI, k));
    if (s < l1 || k == n) {
      const double z0 = at(f, element(cell::IWPZI, k - 1)), z1 = at(f, element(cell::IWPZI, k));
      return z0 + (z1 - z0) * std::clamp((s - l0) / (l1 - l0), 0.0, 1.0);
    }
  }
  return at(f, element(cell::IWPZI, 1));
}

void place(Floats& f, double x, double y, double h) {
  at(f, cell::IXNAV.number) = x;
  at(f, cell::IYNAV.number) = y;
  at(f, cell::IHNAV.number) = h;
}

double tolerance_lsb(int cell_number) {
  const common::CellSpec* spec = program().block->covering(cell_number);
  for (const harness::Tolerance& t : g4dbeg().tolerances)
    if (spec && spec->name == t.cell) return t.lsb;
  return 0;
}

// The largest float-against-fixed difference seen per written cell, in LSBs.
struct Worst {
  std::vector<double> lsbs = std::vector<double>(2000, 0.0);
  void report() const {
    for (int n : written_cells(g4dbeg()))
      if (lsbs[static_cast<std::size_t>(n)] > 0)
        std::printf("G4DBEG float-fixed %s: %.2f LSB\n", std::string(program().block->covering(n)->name).c_str(),
                    lsbs[static_cast<std::size_t>(n)]);
  }
};

void check_fixed_against_float(const Block& in, Worst& worst) {
  const Block fixed = run_fixed(g4dbeg(), in);
  {
    fixed::Context context;
    const fixed::Scope scope(context);
    Block recorded = in;
    g4dbeg().fixed.recording(recorded);
    INFO((context.overflows().empty() ? std::string() : context.overflows().front().describe()));
    CHECK(context.overflow_count() == 0);
    CHECK(recorded == fixed);
  }
  const Floats floating = run_float(g4dbeg(), in);
  for (int n : written_cells(g4dbeg())) {
    const double lsb = program().block->covering(n)->lsb();
    const double difference = std::abs(at(floating, n) - physical(fixed, n));
    worst.lsbs[static_cast<std::size_t>(n)] = std::max(worst.lsbs[static_cast<std::size_t>(n)], difference / lsb);
    INFO("cell " << n << " (" << program().block->covering(n)->name << ") float " << at(floating, n) << " fixed "
                 << physical(fixed, n));
    CHECK(difference <= (tolerance_lsb(n) + 1e-6) * lsb);
  }
}

}  // namespace

TEST_CASE("G4DBEG on the shipped path: no cross-track or altitude error, the walk's distance, its segments", "[g4dbeg]") {
  Floats f = float_trajectory();
  REQUIRE(at(f, cell::IWPERR.number) == 0);
  at(f, cell::IVGNAV.number) = 72 * kFtPerSecondPerKt;
  const std::vector<Sample> path = walk(f, 5);
  REQUIRE(path.size() > 6000);
  int sequenced = 0, prior_waypoint = 2;
  bool prior_arc = false;
  for (const Sample& p : path) {
    place(f, p.x, p.y, height_at(f, p.s));
    const Floats before = f;
    g4dbeg().floating(f);
    INFO("s " << p.s << " waypoint " << p.waypoint << (p.arc ? " arc" : " line"));
    REQUIRE(at(f, cell::IG4WP.number) == p.waypoint);
    REQUIRE((at(f, cell::IG4ARC.number) != 0) == p.arc);
    if (p.waypoint != prior_waypoint || p.arc != prior_arc) ++sequenced;
    prior_waypoint = p.waypoint;
    prior_arc = p.arc;
    CHECK(std::abs(at(f, cell::IG4EY.number)) < 1e-6);
    CHECK(std::abs(at(f, cell::IG4EH.number)) < 0.01);  // the walk's chords against the arcs: under 0.05 ft of s
    CHECK(std::abs(at(f, cell::IG4SAC.number) - p.s) < 0.05);
    CHECK(std::abs(wrap(at(f, cell::IG4PSR.number) - p.course)) < 1e-6);
    const double bank = std::atan(std::pow(72 * kFtPerSecondPerKt, 2) / (kGravity * 1500)) * kDegPerRad;
    const double turn = wrap(at(f, element(cell::IWPCI, p.waypoint)) - at(f, element(cell::IWPCI, p.waypoint - 1)));
    CHECK(at(f, cell::IG4PHR.number) == Approx(p.arc ? std::copysign(bank, turn) : 0.0).margin(1e-9));
    // The same point offset to the right of the path: the offset, at the same distance along it.
    for (const double offset : {-300.0, -40.0, 25.0, 300.0}) {
      Floats moved = before;
      const double right = (p.course + 90) / kDegPerRad;
      place(moved, p.x + offset * std::cos(right), p.y + offset * std::sin(right), height_at(f, p.s) + 10);
      g4dbeg().floating(moved);
      CHECK(at(moved, cell::IG4EY.number) == Approx(offset).margin(1e-6));
      CHECK(at(moved, cell::IG4SAC.number) == Approx(at(f, cell::IG4SAC.number)).margin(1e-6));
      CHECK(at(moved, cell::IG4EH.number) == Approx(10).margin(1e-6));
    }
  }
  // line 2, arc 2, line 3, arc 3, line 4 (waypoint 4's turn of 0 has no arc), line 5
  CHECK(sequenced == 5);
  CHECK(path.back().s == Approx(at(f, element(cell::IWPLI, 5))).margin(5));  // the last step's 5 ft
}

TEST_CASE("G4DBEG's along-path position is each waypoint's station at the midpoint of its turn", "[g4dbeg]") {
  Floats f = float_trajectory();
  for (int i = 2; i <= 3; ++i) {
    const double turn = wrap(at(f, element(cell::IWPCI, i)) - at(f, element(cell::IWPCI, i - 1)));
    const double half = (at(f, element(cell::IWPCI, i - 1)) + turn / 2 + (turn < 0 ? 90 : -90)) / kDegPerRad;
    const double r = at(f, element(cell::IWPRI, i));
    Floats g = f;
    at(g, cell::IG4WP.number) = i;
    at(g, cell::IG4ARC.number) = -1;
    place(g, at(f, element(cell::IWPXRI, i)) + r * std::cos(half), at(f, element(cell::IWPYRI, i)) + r * std::sin(half),
          at(f, element(cell::IWPZI, i)));
    g4dbeg().floating(g);
    INFO("waypoint " << i);
    CHECK(at(g, cell::IG4SAC.number) == Approx(at(f, element(cell::IWPLI, i))).margin(1e-6));
    CHECK(at(g, cell::IG4EH.number) == Approx(0).margin(1e-6));
    CHECK(at(g, cell::IG4EY.number) == Approx(0).margin(1e-6));
  }
}

constexpr double kFrame = 0.05;  // s
constexpr double kFlag = -1;     // a set discrete

// Section 4.2's rule on the shipped path: the aircraft on the line arriving at waypoint 3 (the base
// leg, 72 kt from waypoint 1 to 3), `behind` ft before its start at waypoint 2.
Floats capturing(int waypoint, double behind) {
  Floats f = float_trajectory();
  const double c = at(f, element(cell::IWPCI, 2)) / kDegPerRad;
  place(f, at(f, element(cell::IWPXI, 2)) - behind * std::cos(c), at(f, element(cell::IWPYI, 2)) - behind * std::sin(c), 1800);
  at(f, cell::ICP.number) = waypoint;
  g4dbeg().floating(f);
  return f;
}

TEST_CASE("G4DBEG captures ICP's waypoint with the phantom at the aircraft, and flags a start against the rule", "[g4dbeg]") {
  const Floats met = capturing(3, 1500);
  CHECK(at(met, cell::IG4WP.number) == 3);
  CHECK(at(met, cell::IG4ARC.number) == 0);
  CHECK(at(met, cell::IG4CPF.number) == 0);
  CHECK(at(met, cell::IG4EY.number) == Approx(0).margin(1e-6));
  // 72 kt from waypoint 1 to 3: the schedule's time puts the phantom where the aircraft is.
  CHECK(at(met, cell::IG4DS.number) == Approx(0).margin(1e-3));
  CHECK(at(met, cell::IG4SPH.number) == Approx(at(met, cell::IG4SAC.number)).margin(1e-3));
  // The clock after the frame: when a 72-kt phantom from waypoint 1 reaches the aircraft's station.
  const double reach = (at(met, cell::IG4SAC.number) - at(met, element(cell::IWPLI, 1))) / (72 * kFtPerSecondPerKt);
  CHECK(at(met, cell::IG4TIM.number) == Approx(at(met, element(cell::IWPTI, 1)) + reach + kFrame).margin(1e-6));
  // 1000 ft behind is the rule's least; 999 ft is short of it; the rule is not asked for with ICP 0.
  CHECK(at(capturing(3, 1000.5), cell::IG4CPF.number) == 0);
  CHECK(at(capturing(3, 999), cell::IG4CPF.number) == kFlag);
  CHECK(at(capturing(3, 999), cell::IG4WP.number) == 3);  // flagged, and flown
  // On the line arriving at waypoint 2, 2970 ft past its start: the rule not met.
  CHECK(at(capturing(2, 1500), cell::IG4WP.number) == 2);
  CHECK(at(capturing(2, 1500), cell::IG4CPF.number) == kFlag);
  // Beyond the end of the line arriving at 3 the first frame sequences on: not the capture asked for.
  CHECK(at(capturing(3, -19000), cell::IG4ARC.number) == kFlag);  // waypoint 3's arc
  CHECK(at(capturing(3, -19000), cell::IG4CPF.number) == kFlag);
  const Floats none = capturing(0, 1500);
  CHECK(at(none, cell::IG4WP.number) == 2);
  CHECK(at(none, cell::IG4CPF.number) == 0);
  CHECK(at(none, cell::IG4TIM.number) == Approx(at(none, element(cell::IWPTI, 1)) + kFrame));
  const Floats beyond = capturing(6, 1500);  // 5 waypoints
  CHECK(at(beyond, cell::IG4WP.number) == 2);
  CHECK(at(beyond, cell::IG4CPF.number) == kFlag);
}

TEST_CASE("G4DBEG's phantom follows the schedule's constant acceleration every 10 s", "[g4dbeg]") {
  Floats f = float_trajectory();
  place(f, at(f, element(cell::IWPXI, 1)), at(f, element(cell::IWPYI, 1)), 2100);
  g4dbeg().floating(f);  // the first frame: IG4TIM from IWPTI(1), the phantom at waypoint 1
  CHECK(at(f, cell::IG4SPH.number) == Approx(0).margin(1e-9));
  CHECK(at(f, cell::IG4VR.number) == Approx(72));
  // On the final segment the schedule slows from 70 to 65 kt: s = L + 1.68781 (V1 t + (V2 - V1) t**2 / (2 T)).
  const double t4 = at(f, element(cell::IWPTI, 4)), t5 = at(f, element(cell::IWPTI, 5));
  for (const double fraction : {0.0, 0.3, 0.75}) {
    Floats g = f;
    const double tau = fraction * (t5 - t4);
    at(g, cell::IG4TIM.number) = t4 + tau;
    at(g, cell::IG4CNT.number) = 0;
    g4dbeg().floating(g);
    const double v1 = at(f, element(cell::IWPVI, 4)), v2 = at(f, element(cell::IWPVI, 5));
    CHECK(v1 == Approx(70));
    CHECK(v2 == Approx(65));
    CHECK(at(g, cell::IG4SPH.number) ==
          Approx(at(f, element(cell::IWPLI, 4)) + kFtPerSecondPerKt * (v1 * tau + (v2 - v1) * tau * tau / (2 * (t5 - t4)))).margin(1e-6));
    CHECK(at(g, cell::IG4VR.number) == Approx(v1 + (v2 - v1) * fraction));
  }
  // Held still for 400 frames: the phantom is recomputed at frames 0 and 200, the speed law runs on every
  // 4th frame (IG4SRF moves then only), and the phantom advances at V_ref in between.
  int updates = 0, speed_frames = 0;
  for (int frame = 0; frame < 400; ++frame) {
    const double sph = at(f, cell::IG4SPH.number), srf = at(f, cell::IG4SRF.number);
    const int count = static_cast<int>(at(f, cell::IG4CNT.number));
    g4dbeg().floating(f);
    if (at(f, cell::IG4SPH.number) != sph) ++updates;
    if (at(f, cell::IG4SRF.number) != srf) {
      ++speed_frames;
      CHECK(count % 4 == 0);
      CHECK(at(f, cell::IG4SRF.number) ==
            Approx(at(f, cell::IG4SPH.number) + at(f, cell::IG4VR.number) * kFtPerSecondPerKt * count * 0.05));
    }
  }
  CHECK(updates == 2);
  CHECK(speed_frames >= 99);  // 100, less the first if the phantom stood still there
  CHECK(at(f, cell::IG4TIM.number) == Approx(401 * 0.05));
}

TEST_CASE("G4DBEG's speed command is V_ref - delta s / 60 s within the waypoint's window", "[g4dbeg]") {
  Floats f = float_trajectory();
  at(f, cell::IG4WP.number) = 2;
  at(f, cell::IG4CNT.number) = 4;
  at(f, cell::IG4SPH.number) = 1000;
  at(f, cell::IG4VR.number) = 72;
  const double c = at(f, element(cell::IWPCI, 1)) / kDegPerRad;
  const auto command = [&](double s, double vmin, double vmax) {
    Floats g = f;
    at(g, element(cell::IWPVMN, 2)) = vmin;
    at(g, element(cell::IWPVMX, 2)) = vmax;
    place(g, at(f, element(cell::IWPXI, 1)) + s * std::cos(c), at(f, element(cell::IWPYI, 1)) + s * std::sin(c), 2000);
    g4dbeg().floating(g);
    CHECK(at(g, cell::IG4SRF.number) == Approx(1000 + 72 * kFtPerSecondPerKt * 4 * 0.05));
    CHECK(at(g, cell::IG4DS.number) == Approx(s - at(g, cell::IG4SRF.number)));
    return at(g, cell::IG4VC.number);
  };
  const double srf = 1000 + 72 * kFtPerSecondPerKt * 0.2;
  CHECK(command(1500, 60, 80) == Approx(72 - (1500 - srf) / 60 / kFtPerSecondPerKt));  // ahead: slower
  CHECK(command(500, 60, 80) == Approx(72 + (srf - 500) / 60 / kFtPerSecondPerKt));    // behind: faster
  CHECK(command(3500, 65, 75) == Approx(65));
  CHECK(command(10, 65, 75) == Approx(75));
  CHECK(command(10, 65, 0) == Approx(72 + (srf - 10) / 60 / kFtPerSecondPerKt));  // no upper limit
  // Not a 4th frame: the command stands.
  Floats g = f;
  at(g, cell::IG4CNT.number) = 5;
  at(g, cell::IG4VC.number) = 99;
  g4dbeg().floating(g);
  CHECK(at(g, cell::IG4VC.number) == 99);
  // The time error and the arrivals at the phantom's update: delta s over V_ref.
  Floats h = f;
  at(h, cell::IG4CNT.number) = 0;
  at(h, cell::IG4TIM.number) = 20;
  place(h, at(f, element(cell::IWPXI, 1)) + 2000 * std::cos(c), at(f, element(cell::IWPYI, 1)) + 2000 * std::sin(c), 2000);
  g4dbeg().floating(h);
  const double ds = at(h, cell::IG4DS.number);
  CHECK(ds == Approx(2000 - 20 * 72 * kFtPerSecondPerKt));
  CHECK(at(h, cell::IG4DT.number) == Approx(ds / (72 * kFtPerSecondPerKt)));
  CHECK(at(h, cell::IG4ETA.number) == Approx(at(f, element(cell::IWPTI, 2)) - at(h, cell::IG4DT.number)));
  CHECK(at(h, cell::IG4ETL.number) == Approx(at(f, element(cell::IWPTI, 5)) - at(h, cell::IG4DT.number)));
}

TEST_CASE("G4DBEG's fixed form follows the shipped path as the float form does", "[g4dbeg]") {
  Block b = fixed_trajectory();
  const Floats f = float_trajectory();
  set(b, cell::IVGNAV.number, 72 * kFtPerSecondPerKt);
  Worst worst;
  for (const Sample& p : walk(f, 10)) {
    set(b, cell::IXNAV.number, p.x);
    set(b, cell::IYNAV.number, p.y);
    set(b, cell::IHNAV.number, height_at(f, p.s));
    check_fixed_against_float(b, worst);
    b = run_fixed(g4dbeg(), b);
    INFO("s " << p.s);
    if (p.to_ends > 20) {
      CHECK(counts(b, cell::IG4WP.number) == p.waypoint);
      CHECK((counts(b, cell::IG4ARC.number) != 0) == p.arc);
    }
    CHECK(std::abs(physical(b, cell::IG4EY.number)) <= 6);   // IXNAV's 4 ft counts, and the trajectory's
    CHECK(std::abs(physical(b, cell::IG4SAC.number) - p.s) <= 8);
  }
  worst.report();
}

namespace {

// A random state about the shipped path: a point of the walk (40 ft or more from its segment's ends)
// moved up to 500 ft either side, on that segment, any height, speed, time, frame count and phantom.
Block random_state(const Block& trajectory, const std::vector<Sample>& path, std::mt19937_64& rng, const Sample** drawn) {
  std::uniform_real_distribution<double> unit(0, 1);
  const auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const Sample* p = nullptr;
  do p = &path[static_cast<std::size_t>(unit(rng) * static_cast<double>(path.size()))];
  while (p->to_ends < 40);
  *drawn = p;
  Block b = trajectory;
  const double offset = between(-500, 500), right = (p->course + 90) / kDegPerRad;
  set(b, cell::IXNAV.number, p->x + offset * std::cos(right));
  set(b, cell::IYNAV.number, p->y + offset * std::sin(right));
  set(b, cell::IHNAV.number, between(0, 2500));
  set(b, cell::IVGNAV.number, between(50, 250));
  set(b, cell::IG4WP.number, p->waypoint);
  set(b, cell::IG4ARC.number, p->arc ? -1 : 0);
  set(b, cell::IG4TIM.number, between(0, 320));
  set_counts(b, cell::IG4CNT.number, static_cast<int>(unit(rng) * 200));
  set(b, cell::IG4SPH.number, between(0, 34000));
  set(b, cell::IG4VR.number, between(50, 200));
  return b;
}

}  // namespace

TEST_CASE("G4DBEG's fixed form is within its declared LSBs of the float form, and overflows nowhere, on random states", "[g4dbeg]") {
  const Block trajectory = fixed_trajectory();
  const Floats f = float_trajectory();
  const std::vector<Sample> path = walk(f, 5);
  std::mt19937_64 rng(1975);
  Worst worst;
  for (int drawn = 0; drawn < 3000; ++drawn) {
    const Sample* p = nullptr;
    check_fixed_against_float(random_state(trajectory, path, rng, &p), worst);
  }
  worst.report();
}

namespace {

// The listing's time per call, in the two kinds of frame: the phantom's update (IG4CNT was 0: the
// schedule's search, the fraction's and the arrivals' quotients) and the others.
struct Timing {
  double update = 0, ordinary = 0;
  int updates = 0, frames = 0;
  void add(const Block& after, double micros) {
    ++frames;
    if (counts(after, cell::IG4CNT.number) == 1) {
      ++updates;
      update = std::max(update, micros);
    } else {
      ordinary = std::max(ordinary, micros);
    }
  }
};

// Fixed against the listing on one frame: every covered cell of the block to the bit. Returns the
// fixed form's block.
Block check_listing(Emulated& emulated, const Block& in, Timing& timing) {
  const Block fixed = run_fixed(g4dbeg(), in);
  const Block listing = emulated.run(g4dbeg(), in);
  for (int c = 1; c <= static_cast<int>(in.size()); ++c) {
    if (!program().block->covering(c) || word_of(fixed, c) == word_of(listing, c)) continue;
    INFO("cell " << c << " (" << program().block->covering(c)->name << ") fixed " << word_of(fixed, c).bits()
                 << " listing " << word_of(listing, c).bits());
    CHECK(word_of(fixed, c).bits() == word_of(listing, c).bits());
  }
  timing.add(fixed, emulated.last().micros);
  return fixed;
}

}  // namespace

TEST_CASE("G4DBEG's listing lies in its part of bank 5, with its 36-bit work word at an even address", "[g4dbeg]") {
  // ADDA and SUBA read the pair at the even address below an odd one: an odd GDQ would add the wrong
  // words without a fault.
  const image::Symbol* pair = assembled().find_symbol("GDQ");
  REQUIRE(pair);
  CHECK(pair->value % 2 == 0);
  int routines = 0;
  for (const image::Routine& r : assembled().routines) {
    if (r.name != "G4DBEG" && r.name.rfind("GD", 0) != 0) continue;
    ++routines;
    INFO(r.name);
    CHECK(r.entry >= 050000);
    CHECK(r.last <= 053777);
  }
  CHECK(routines == 10);
}

TEST_CASE("G4DBEG's listing agrees to the bit with the fixed form", "[g4dbeg]") {
  Emulated emulated;
  const Block trajectory = fixed_trajectory();
  const Floats f = float_trajectory();
  Timing timing;
  SECTION("along the shipped path, frame after frame from the first") {
    // Each step of the walk a frame, the state carried: the first frame, every phantom update (every
    // 200 frames), the speed law on every 4th and the sequencing at each segment's end.
    Block b = trajectory;
    set(b, cell::IVGNAV.number, 72 * kFtPerSecondPerKt);
    int sequenced = 0;
    for (const Sample& p : walk(f, 10)) {
      set(b, cell::IXNAV.number, p.x);
      set(b, cell::IYNAV.number, p.y);
      set(b, cell::IHNAV.number, height_at(f, p.s) + 20);
      const int prior = counts(b, cell::IG4WP.number) * 2 + (counts(b, cell::IG4ARC.number) != 0);
      b = check_listing(emulated, b, timing);
      if (counts(b, cell::IG4WP.number) * 2 + (counts(b, cell::IG4ARC.number) != 0) != prior) ++sequenced;
    }
    CHECK(sequenced == 6);  // the first frame's, then the five of the path
    CHECK(timing.updates == (timing.frames + 199) / 200);
  }
  SECTION("first frames capturing each waypoint from behind, about and past the rule's 1000 ft") {
    Block b = trajectory;
    set(b, cell::IVGNAV.number, 72 * kFtPerSecondPerKt);
    set(b, cell::IHNAV.number, 1800);
    int flagged = 0, met = 0;
    for (int w = 0; w <= 6; ++w)
      for (const double behind : {-3000.0, 0.0, 998.0, 999.0, 1000.0, 1001.0, 1500.0, 9000.0}) {
        const int from = std::clamp(w - 1, 1, 4);
        const double c = at(f, element(cell::IWPCI, from)) / kDegPerRad;
        set(b, cell::IXNAV.number, at(f, element(cell::IWPXI, from)) - behind * std::cos(c));
        set(b, cell::IYNAV.number, at(f, element(cell::IWPYI, from)) - behind * std::sin(c));
        set_counts(b, cell::ICP.number, w);
        set_counts(b, cell::IG4WP.number, 0);
        const Block out = check_listing(emulated, b, timing);
        (counts(out, cell::IG4CPF.number) != 0 ? flagged : met) += 1;
      }
    CHECK(flagged > 0);
    CHECK(met > 8);
  }
  SECTION("random states about the path, behind their segment so that one frame sequences through several") {
    const std::vector<Sample> path = walk(f, 5);
    std::mt19937_64 rng(1819);
    std::uniform_int_distribution<int> behind(0, 4), frames(0, 7);
    int several = 0;
    for (int k = 0; k < 2000; ++k) {
      const Sample* p = nullptr;
      Block b = random_state(trajectory, path, rng, &p);
      // Up to four segments behind the point (waypoint 2's line at the least), and IG4CNT 0 in one
      // frame of eight so that the phantom's phase is drawn as often as the speed law's.
      const int segment = std::max(2 * p->waypoint + (p->arc ? 1 : 0) - behind(rng), 4);
      set_counts(b, cell::IG4WP.number, segment / 2);
      set_counts(b, cell::IG4ARC.number, segment % 2 == 1 ? -1 : 0);
      if (frames(rng) == 0) set_counts(b, cell::IG4CNT.number, 0);
      if (frames(rng) == 0) set(b, cell::IG4TIM.number, -5);  // before the schedule
      if (frames(rng) == 0) set_counts(b, cell::IG4WP.number, 40);  // beyond the list: its last line
      const Block out = check_listing(emulated, b, timing);
      if (counts(out, cell::IG4WP.number) * 2 + (counts(out, cell::IG4ARC.number) != 0) > segment + 1) ++several;
    }
    CHECK(several > 300);
    CHECK(timing.updates > 200);
  }
  SECTION("the registration's own draws, as tests/routines/equivalence.cpp draws a routine's vectors") {
    // The spec's intervals, with BLOCK DATA's empty trajectory: degenerate legs of no length.
    std::mt19937_64 rng(1975);
    int active = 0;
    for (int k = 0; k < 2000; ++k) {
      const Block in = random_vector(g4dbeg(), rng);
      if (check_listing(emulated, in, timing) != in) ++active;
    }
    CHECK(active > 300);
  }
  SECTION("minus zero in the inputs and the state: the fixed form's compares are of values") {
    std::mt19937_64 rng(1819);
    const std::vector<Sample> path = walk(f, 5);
    for (const int c : {cell::IXNAV.number, cell::IYNAV.number, cell::IHNAV.number, cell::IVGNAV.number,
                        cell::IG4WP.number, cell::IG4ARC.number, cell::IG4TIM.number, cell::IG4CNT.number,
                        cell::IG4SPH.number, cell::IG4VR.number, cell::INWP.number})
      for (int k = 0; k < 20; ++k) {
        const Sample* p = nullptr;
        Block b = random_state(trajectory, path, rng, &p);
        word_of(b, c) = word::Word::minus_zero();
        INFO("cell " << c);
        check_listing(emulated, b, timing);
      }
    // P - C of -0 in y, left of the centre: the fixed form's ATAN2 gives 180 deg for it (a value's
    // compare), WPINTZ's WZCRS -180 deg (a sign bit's), which the listing avoids by adding +0 first.
    // The two differ by a turn, which the half-turn reduction removes except on the reduction's edge:
    // a turn right from course 90 deg to 180 deg (the entry radius along x) swept through 180 deg.
    Block b = trajectory;
    set(b, element(cell::IWPCI, 3), 180);
    set(b, element(cell::IWPYRI, 3), 0);
    set(b, cell::IXNAV.number, at(f, element(cell::IWPXRI, 3)) - 1500);
    word_of(b, cell::IYNAV.number) = word::Word::minus_zero();
    set_counts(b, cell::IG4WP.number, 3);
    set_counts(b, cell::IG4ARC.number, -1);
    set_counts(b, cell::IG4CNT.number, 1);
    const Block out = check_listing(emulated, b, timing);
    CHECK(counts(out, cell::IG4WP.number) == 4);  // 180 deg swept of the 90 deg turn: past its end
  }
  SECTION("the longest frame: the update with the schedule searched to its end, sequenced from the first line to the last") {
    Block b = trajectory;
    const int n = counts(b, cell::INWP.number);
    set(b, cell::IXNAV.number, at(f, element(cell::IWPXI, n)) - 100);
    set(b, cell::IYNAV.number, at(f, element(cell::IWPYI, n)));
    set(b, cell::IHNAV.number, 30);
    set(b, cell::IVGNAV.number, 65 * kFtPerSecondPerKt);
    set_counts(b, cell::IG4WP.number, 2);
    set(b, cell::IG4TIM.number, at(f, element(cell::IWPTI, n)) - 1);
    set_counts(b, cell::IG4CNT.number, 0);
    set(b, cell::IG4VR.number, 65);
    const Block out = check_listing(emulated, b, timing);
    CHECK(counts(out, cell::IG4WP.number) == n);
    CHECK(counts(out, cell::IG4ARC.number) == 0);
  }
  std::printf("G4DBEG listing: %d frames, worst %.0f us at the phantom's update (%d), %.0f us otherwise\n",
              timing.frames, timing.update, timing.updates, timing.ordinary);
  CHECK(timing.update < 10000);  // a fifth of the 50 ms frame
  CHECK(timing.ordinary < 10000);
}
