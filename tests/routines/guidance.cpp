// WPINTZ, the reference trajectory's precomputation (docs/guidance.md): the geometry of the shipped
// terminal-area trajectory against an independent construction (each turn's circle from the bisector
// of its legs, tangent points as the centre's projections onto the legs, arcs from the angle the
// centre sees), the fixed form against the float form within the declared tolerances on it and on
// random lists, the listing to the bit, each frame by frame over the slices a list takes, its faults,
// and the scenario's [[waypoint]] list with its errors.
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "aircraft/units.hpp"
#include "avionics-fixed/guidance.hpp"
#include "avionics-fixed/program_guidance.hpp"
#include "fixed/fixed.hpp"
#include "harness/cells.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;

const harness::RoutineSpec& wpintz() {
  static const harness::RoutineSpec r = stoland::wpintz_routine();
  return r;
}

// The fault-heavy draws: the whole arrays within 3000 ft of the origin, radii 50..150 ft, random
// courses, so that most lists turn beyond 170 deg somewhere and the faults run as much as the
// geometry, and a list taken up at any waypoint (IWPNXT) from whatever the cells hold.
const harness::RoutineSpec& faulty() {
  static const harness::RoutineSpec r = [] {
    harness::RoutineSpec spec = stoland::wpintz_routine();
    spec.inputs = {harness::cells(cell::IMODE, -1, 1),       harness::cells(cell::INWP, 0, 30),
                   harness::cells(cell::IWPXI, -3000, 3000), harness::cells(cell::IWPYI, -3000, 3000),
                   harness::cells(cell::IWPZI, 0, 300),      harness::cells(cell::IWPRI, 50, 150),
                   harness::cells(cell::IWPVMX, 0, 150),     harness::cells(cell::IWPVMN, 50, 80)};
    spec.state = {harness::cells(cell::IWPVAL, -1, 0), harness::cells(cell::IWPNXT, 0, 30),
                  harness::cells(cell::IWPVI, 60, 150), harness::cells(cell::IWPTI, 0, 100)};
    return spec;
  }();
  return r;
}

constexpr int kPerFrame = avionics_fixed::kWaypointsPerFrame;
constexpr int kMostFrames = (30 + kPerFrame - 1) / kPerFrame;  // a list of 30 waypoints

bool valid(const Block& b) { return counts(b, cell::IWPVAL.number) != 0; }

// The fixed form frame after frame from `in` until it sets IWPVAL, at most the frames of 30 waypoints
// and one more (a list of fewer than 2 never sets it); `frames` counts the calls.
Block fixed_list(const Block& in, int* frames = nullptr) {
  Block b = in;
  int k = 0;
  while (k <= kMostFrames && !(k > 0 && valid(b))) {
    b = run_fixed(wpintz(), b);
    ++k;
  }
  if (frames) *frames = k;
  return b;
}

// The float form the same way, on its own values from frame to frame.
std::vector<double> float_list(const Block& in) {
  std::vector<double> c = run_float(wpintz(), in);
  for (int k = 1; k <= kMostFrames && c[static_cast<std::size_t>(cell::IWPVAL.number) - 1] == 0; ++k) wpintz().floating(c);
  return c;
}

template <class Array>
int element(const Array& array, int i) {
  return array.first() + i - 1;
}

harness::Scenario shipped() {
  return harness::load_scenario(std::string(SHARP_SOURCE_DIR) + "/examples/guidance/stol-terminal-area.toml");
}

// The scenario's cells on BLOCK DATA, in operate, the trajectory not yet computed.
Block block_of(const harness::Scenario& s) {
  Block b = block_data();
  for (const harness::CellValue& v : s.cells) {
    const std::optional<int> n = harness::find_cell(*program().block, v.cell);
    REQUIRE(n);
    set(b, *n, v.value);
  }
  set(b, cell::IMODE.number, 1);
  return b;
}

struct Point {
  Eigen::Vector2d p;
  double h, radius;
};

std::vector<Point> waypoints(const Block& b) {
  std::vector<Point> w;
  for (int i = 1; i <= counts(b, cell::INWP.number); ++i)
    w.push_back({{physical(b, element(cell::IWPXI, i)), physical(b, element(cell::IWPYI, i))},
                 physical(b, element(cell::IWPZI, i)), physical(b, element(cell::IWPRI, i))});
  return w;
}

double distance_from_line(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = (b - a).normalized();
  const Eigen::Vector2d r = q - a;
  return std::abs(u.x() * r.y() - u.y() * r.x());
}

// The turn at an interior waypoint built another way: the circle of radius R tangent to both legs has
// its centre on the bisector of the interior angle, R / sin(half of it) from the waypoint.
struct Turn {
  Eigen::Vector2d centre, entry, exit;
  double arc;
};

Turn independent_turn(const Point& before, const Point& at, const Point& after) {
  const Eigen::Vector2d back = (before.p - at.p).normalized(), on = (after.p - at.p).normalized();
  if (std::abs(back.x() * on.y() - back.y() * on.x()) < 1e-12 && back.dot(on) < 0) return {at.p, at.p, at.p, 0};  // straight on
  const double interior = std::acos(std::clamp(back.dot(on), -1.0, 1.0));
  const Eigen::Vector2d bisector = (back + on).normalized();
  Turn t;
  t.centre = at.p + bisector * (at.radius / std::sin(interior / 2));
  t.entry = at.p + back * back.dot(t.centre - at.p);
  t.exit = at.p + on * on.dot(t.centre - at.p);
  const Eigen::Vector2d a = (t.entry - t.centre).normalized(), c = (t.exit - t.centre).normalized();
  t.arc = at.radius * std::acos(std::clamp(a.dot(c), -1.0, 1.0));
  return t;
}

// A flyable list: a random walk of 2..30 legs of 1500..4000 ft turning up to 150 deg either way, radii
// 200..1200 ft cut so that each leg holds its two tangent distances, climbs and descents within 8 deg,
// speeds 60..150 kt in windows around them.
Block flyable(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  const int n = 2 + static_cast<int>(unit(rng) * 29);
  set(b, cell::INWP.number, n);
  Eigen::Vector2d p{between(-2000, 2000), between(-2000, 2000)};
  double course = between(-180, 180), h = between(500, 3000), prior_d = 0;
  std::vector<double> legs(static_cast<std::size_t>(n), 0), turns(static_cast<std::size_t>(n), 0);
  for (int i = 1; i < n; ++i) legs[static_cast<std::size_t>(i)] = between(1500, 4000);
  for (int i = 2; i < n; ++i) turns[static_cast<std::size_t>(i)] = between(-150, 150);
  for (int i = 1; i <= n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (i > 1) {
      const double leg = legs[k - 1];
      p += leg * Eigen::Vector2d{std::cos(course / kDegPerRad), std::sin(course / kDegPerRad)};
      h = std::max(0.0, h + between(-1, 1) * std::tan(8 / kDegPerRad) * leg / 2);
    }
    double radius = 0;
    if (i > 1 && i < n) {
      const double half = std::tan(std::abs(turns[k]) / kDegPerRad / 2);
      const double room = std::min(legs[k - 1] - prior_d, legs[k] / 2) * 0.9;  // this leg and half the next
      radius = std::min(between(200, 1200), half > 1e-9 ? room / half : 1200.0);
      prior_d = radius * half;
      course += turns[k];
      if (course > 180) course -= 360;
      if (course < -180) course += 360;
    }
    const double v = between(60, 150);
    set(b, element(cell::IWPXI, i), p.x());
    set(b, element(cell::IWPYI, i), p.y());
    set(b, element(cell::IWPZI, i), h);
    set(b, element(cell::IWPRI, i), radius);
    set(b, element(cell::IWPVI, i), v);
    set(b, element(cell::IWPVMN, i), v - between(0, 20));
    set(b, element(cell::IWPVMX, i), v + between(0, 20));
  }
  set(b, element(cell::IWPTI, 1), between(0, 100));
  return b;
}

// The float form's block (physical values) once the whole list is computed.
std::vector<double> computed(const Block& in) { return float_list(in); }

double tolerance_lsb(int cell_number) {
  for (const harness::Tolerance& t : wpintz().tolerances)
    if (harness::find_cell(*program().block, t.cell) == cell_number) return t.lsb;
  return 0;
}

// Fixed against float on one list, each form frame by frame on its own results: after every frame
// every written cell within its declared LSBs.
void check_fixed_against_float(const Block& in) {
  Block fixed = run_fixed(wpintz(), in);
  std::vector<double> floating = run_float(wpintz(), in);
  for (int frame = 1; frame <= kMostFrames; ++frame) {
    for (int n : written_cells(wpintz())) {
      const double lsb = program().block->covering(n)->lsb();
      const double difference = std::abs(floating[static_cast<std::size_t>(n) - 1] - physical(fixed, n));
      if (difference <= (tolerance_lsb(n) + 1e-6) * lsb) continue;
      INFO("frame " << frame << " cell " << n << " (" << program().block->covering(n)->name << ") float "
                    << floating[static_cast<std::size_t>(n) - 1] << " fixed " << physical(fixed, n));
      CHECK(difference <= (tolerance_lsb(n) + 1e-6) * lsb);
    }
    if (valid(fixed)) break;
    fixed = run_fixed(wpintz(), fixed);
    wpintz().floating(floating);
  }
  CHECK(valid(fixed));
}

std::string scenario_error(const std::string& waypoints) {
  const std::string text = "[trim]\nveq_kt = 72.0\nheight_ft = 2100\n" + waypoints;
  try {
    (void)harness::parse_scenario(text, "w.toml");
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kTwo = "[[waypoint]]\nx_ft = 0\ny_ft = 0\nh_ft = 1000\nspeed_kt = 72\n";

}  // namespace

TEST_CASE("the shipped trajectory's turns lie on both legs, and its length is the sum of its parts", "[guidance]") {
  const Block in = block_of(shipped());
  const std::vector<double> out = computed(in);
  const auto at = [&](int n) { return out[static_cast<std::size_t>(n) - 1]; };
  const std::vector<Point> w = waypoints(in);
  REQUIRE(w.size() == 5);
  CHECK(at(cell::IWPERR.number) == 0);
  CHECK(at(cell::IWPVAL.number) == kSet);
  double length = 0;
  for (std::size_t k = 1; k < w.size(); ++k) length += (w[k].p - w[k - 1].p).norm();
  for (int i = 2; i < static_cast<int>(w.size()); ++i) {
    INFO("waypoint " << i);
    const Point &before = w[static_cast<std::size_t>(i - 2)], &here = w[static_cast<std::size_t>(i - 1)],
                &after = w[static_cast<std::size_t>(i)];
    const double d = at(element(cell::IWPDI, i));
    const Eigen::Vector2d u_in = (here.p - before.p).normalized(), u_out = (after.p - here.p).normalized();
    const Eigen::Vector2d entry = here.p - d * u_in, exit = here.p + d * u_out;
    const Eigen::Vector2d centre{at(element(cell::IWPXRI, i)), at(element(cell::IWPYRI, i))};
    // The tangent points lie on both legs and on the circle, whose radius is normal to the legs there.
    CHECK(distance_from_line(entry, before.p, here.p) < 1e-9);
    CHECK(distance_from_line(exit, here.p, after.p) < 1e-9);
    CHECK((entry - centre).norm() == Approx(here.radius).epsilon(1e-12));
    CHECK((exit - centre).norm() == Approx(here.radius).epsilon(1e-12));
    CHECK(std::abs((entry - centre).dot(u_in)) < 1e-6);
    const Turn t = independent_turn(before, here, after);
    // Straight on (a turn of 0) the circle of radius R tangent at the waypoint: WPINTZ's centre, R to the
    // right, and no construction from the bisector.
    if (t.arc > 0) CHECK((t.centre - centre).norm() < 1e-6);
    CHECK((t.entry - entry).norm() < 1e-6);
    CHECK((t.exit - exit).norm() < 1e-6);
    length += t.arc - 2 * d;  // the arc replaces the two tangent distances
    // The along-path distance between stations: the straight part and the halves of the two arcs.
    const double arc_before = i == 2 ? 0 : independent_turn(w[static_cast<std::size_t>(i - 3)], before, here).arc;
    const double straight = (here.p - before.p).norm() - (i == 2 ? 0 : at(element(cell::IWPDI, i - 1))) - d;
    CHECK(at(element(cell::IWPLI, i)) - at(element(cell::IWPLI, i - 1)) ==
          Approx(straight + (arc_before + t.arc) / 2).epsilon(1e-12));
  }
  // From the first waypoint to the last: the whole path (the end waypoints have no turn, no half-arc).
  CHECK(at(element(cell::IWPLI, 5)) == Approx(length).epsilon(1e-12));
  // The first leg is flown on the Example 4 heading; the turns are right, then left.
  CHECK(at(element(cell::IWPCI, 1)) == Approx(62.7).margin(0.01));
  CHECK(at(element(cell::IWPCI, 2)) == Approx(90));
  CHECK(at(element(cell::IWPCI, 3)) == Approx(0).margin(1e-12));
  // The centre of the right turn lies right of its inbound leg, the left turn's left (y is right).
  const auto side = [&](int i) {
    const Eigen::Vector2d u = (w[static_cast<std::size_t>(i - 1)].p - w[static_cast<std::size_t>(i - 2)].p).normalized();
    const Eigen::Vector2d c = Eigen::Vector2d{at(element(cell::IWPXRI, i)), at(element(cell::IWPYRI, i))} -
                              w[static_cast<std::size_t>(i - 1)].p;
    return u.x() * c.y() - u.y() * c.x();
  };
  CHECK(side(2) > 0);
  CHECK(side(3) < 0);
  // The final segment is the -6 deg glide path, the one before it level.
  CHECK(at(element(cell::IWPGI, 5)) == Approx(-6).margin(1e-3));  // 943.5 ft for (-23 - x) tan 6 deg = 943.52
  CHECK(at(element(cell::IWPGI, 4)) == Approx(0).margin(1e-12));
  // The schedule: each segment at the mean of its end speeds.
  for (int i = 2; i <= 5; ++i) {
    const double run = at(element(cell::IWPLI, i)) - at(element(cell::IWPLI, i - 1));
    const double mean = (at(element(cell::IWPVI, i - 1)) + at(element(cell::IWPVI, i))) / 2 * aircraft::kFpsPerKt;
    CHECK(at(element(cell::IWPTI, i)) - at(element(cell::IWPTI, i - 1)) == Approx(run / mean).epsilon(1e-12));
  }
}

TEST_CASE("WPINTZ's fixed form is within its declared LSBs of the float form", "[guidance]") {
  SECTION("the shipped trajectory") { check_fixed_against_float(block_of(shipped())); }
  SECTION("random flyable lists") {
    std::mt19937_64 rng(1975);
    for (int k = 0; k < 2000; ++k) {
      const Block in = flyable(rng);
      INFO("list " << k << ", " << counts(in, cell::INWP.number) << " waypoints");
      REQUIRE(float_list(in)[cell::IWPERR.number - 1] == 0);
      check_fixed_against_float(in);
    }
  }
}

TEST_CASE("WPINTZ's fixed form overflows nowhere on fault-heavy draws, taken up at any waypoint", "[guidance]") {
  std::mt19937_64 rng(1975);
  int computed = 0, faulty_lists = 0;
  for (int k = 0; k < 3000; ++k) {
    const Block in = random_vector(faulty(), rng);
    fixed::Context context;
    const fixed::Scope scope(context);
    Block out = in;
    for (int frame = 0; frame <= kMostFrames && !(frame > 0 && valid(out)); ++frame) faulty().fixed.recording(out);
    INFO((context.overflows().empty() ? std::string() : context.overflows().front().describe()));
    CHECK(context.overflow_count() == 0);
    if (out != in) ++computed;
    if (counts(out, cell::IWPERR.number) != 0) ++faulty_lists;
  }
  // Both kinds are exercised: a fifth of the draws compute (operate, IWPVAL clear, 2 or more
  // waypoints), most of them fault.
  CHECK(computed > 600);
  CHECK(faulty_lists > 300);
  CHECK(computed - faulty_lists > 100);
}

TEST_CASE("the equivalence draws are lists WPINTZ accepts, and a call computes their first slice", "[guidance]") {
  std::mt19937_64 rng(1975);
  int started = 0;
  for (int k = 0; k < 500; ++k) {
    Block in = random_vector(wpintz(), rng);
    set(in, cell::IMODE.number, 1);
    set(in, cell::IWPVAL.number, 0);
    const int n = counts(in, cell::INWP.number);
    INFO("draw " << k << ", " << n << " waypoints");
    const Block once = run_fixed(wpintz(), in);
    if (n < 2) {
      CHECK(once == in);
      continue;
    }
    ++started;
    CHECK(counts(once, cell::IWPNXT.number) == (n <= kPerFrame ? 0 : kPerFrame));
    CHECK(valid(once) == (n <= kPerFrame));
    const Block all = fixed_list(in);
    CHECK(valid(all));
    CHECK(counts(all, cell::IWPERR.number) == 0);
    CHECK(float_list(in)[cell::IWPERR.number - 1] == 0);
  }
  CHECK(started > 400);
}

namespace {

// The listing along the fixed form's frames: each frame from the fixed block the frame before left,
// every covered cell to the bit; the longest call seen is kept.
void check_listing(Emulated& emulated, const Block& in, double& worst_micros) {
  Block b = in;
  for (int frame = 0; frame <= kMostFrames && !(frame > 0 && valid(b)); ++frame) {
    const Block fixed = run_fixed(wpintz(), b);
    const Block listing = emulated.run(wpintz(), b);
    worst_micros = std::max(worst_micros, static_cast<double>(emulated.last().micros));
    for (int c = 1; c <= static_cast<int>(b.size()); ++c) {
      if (!program().block->covering(c) || word_of(fixed, c) == word_of(listing, c)) continue;
      INFO("frame " << frame << " cell " << c << " (" << program().block->covering(c)->name << ")");
      CHECK(word_of(fixed, c).bits() == word_of(listing, c).bits());
    }
    b = fixed;
  }
}

// WPINTZ's share of the listing's frame (docs/guidance.md, "In the frame").
constexpr double kSliceMicros = 8000;

}  // namespace

TEST_CASE("WPINTZ's listing agrees to the bit with the fixed form, frame by frame", "[guidance]") {
  Emulated emulated;
  double worst = 0;
  SECTION("the shipped trajectory") {
    check_listing(emulated, block_of(shipped()), worst);
    CHECK(worst < kSliceMicros);
  }
  SECTION("the equivalence draws") {
    std::mt19937_64 rng(1975);
    for (int k = 0; k < 300; ++k) check_listing(emulated, random_vector(wpintz(), rng), worst);
    CHECK(worst < kSliceMicros);
  }
  SECTION("fault-heavy draws, taken up at any waypoint") {
    std::mt19937_64 rng(1975);
    for (int k = 0; k < 1000; ++k) check_listing(emulated, random_vector(faulty(), rng), worst);
    CHECK(worst < kSliceMicros);
  }
  SECTION("random flyable lists of up to 30 waypoints") {
    std::mt19937_64 rng(1975);
    for (int k = 0; k < 300; ++k) check_listing(emulated, flyable(rng), worst);
    CHECK(worst < kSliceMicros);
  }
}

TEST_CASE("WPINTZ computes a list a slice a frame, 30 waypoints in 10 frames", "[guidance]") {
  std::mt19937_64 rng(1975);
  Block in = flyable(rng);
  while (counts(in, cell::INWP.number) != 30) in = flyable(rng);
  Block b = in;
  for (int frame = 1; frame < kMostFrames; ++frame) {
    b = run_fixed(wpintz(), b);
    INFO("frame " << frame);
    CHECK(counts(b, cell::IWPNXT.number) == frame * kPerFrame);
    CHECK(!valid(b));
    // Each frame writes its own waypoints only: the next one's along-path distance is still the block's.
    const int next = element(cell::IWPLI, frame * kPerFrame + 1);
    CHECK(word_of(b, next) == word_of(in, next));
  }
  b = run_fixed(wpintz(), b);
  CHECK(valid(b));
  CHECK(counts(b, cell::IWPNXT.number) == 0);
  CHECK(kMostFrames == 10);
  int frames = 0;
  CHECK(fixed_list(in, &frames) == b);
  CHECK(frames == kMostFrames);
  // A list shortened under way (IWPNXT at or beyond INWP) starts again, from a cleared IWPERR.
  Block shortened = in;
  set_counts(shortened, cell::INWP.number, 12);
  set_counts(shortened, cell::IWPERR.number, 7);
  const Block restarted = shortened;
  set_counts(shortened, cell::IWPNXT.number, 12);
  const Block again = run_fixed(wpintz(), shortened);
  CHECK(counts(again, cell::IWPERR.number) == 0);
  CHECK(counts(again, cell::IWPNXT.number) == kPerFrame);
  CHECK(again == run_fixed(wpintz(), restarted));
}

TEST_CASE("without waypoints WPINTZ sets nothing", "[guidance]") {
  Block in = block_data();
  set(in, cell::IMODE.number, 1);
  CHECK(run_fixed(wpintz(), in) == in);
  Emulated emulated;
  CHECK(emulated.run(wpintz(), in) == in);
  CHECK(emulated.last().micros < 100);
  const std::vector<double> floating = run_float(wpintz(), in);
  for (int n : written_cells(wpintz())) {
    INFO("cell " << n);
    CHECK(floating[static_cast<std::size_t>(n) - 1] == physical(in, n));
  }
}

TEST_CASE("WPINTZ runs once, in operate", "[guidance]") {
  Block in = block_of(shipped());
  const Block once = fixed_list(in);
  CHECK(counts(once, cell::IWPVAL.number) == -1);
  CHECK(counts(once, element(cell::IWPLI, 5)) > 30000);
  // Set: nothing changes, even with other waypoints.
  Block again = once;
  set(again, element(cell::IWPXI, 3), -20000);
  CHECK(run_fixed(wpintz(), again) == again);
  // The I.C. mode: nothing is computed.
  set(in, cell::IMODE.number, -1);
  CHECK(run_fixed(wpintz(), in) == in);
}

TEST_CASE("WPINTZ names the first waypoint whose geometry fails, in both forms", "[guidance]") {
  Block in = block_of(shipped());
  SECTION("legs too short for their turns") {
    set(in, element(cell::IWPRI, 3), 30000);  // tangent distance 30000 ft on a 3000 ft leg
  }
  SECTION("a reversal") {
    set(in, element(cell::IWPXI, 4), -11998);
    set(in, element(cell::IWPYI, 4), -9000);  // back down the base leg: a 180 deg turn at 3
  }
  CHECK(counts(fixed_list(in), cell::IWPERR.number) == 3);
  CHECK(computed(in)[cell::IWPERR.number - 1] == 3);
}

TEST_CASE("a [[waypoint]] list sets INWP and the waypoint arrays", "[guidance][scenario]") {
  const harness::Scenario s = shipped();
  const Block b = block_of(s);
  CHECK(counts(b, cell::INWP.number) == 5);
  CHECK(physical(b, element(cell::IWPXI, 1)) == -13970);
  CHECK(physical(b, element(cell::IWPZI, 4)) == 943.5);
  CHECK(physical(b, element(cell::IWPVI, 5)) == 65);
  CHECK(physical(b, element(cell::IWPRI, 2)) == 1500);
}

TEST_CASE("a [[waypoint]] list is refused at the line of its fault", "[guidance][scenario]") {
  const std::string last = "[[waypoint]]\nx_ft = 9000\ny_ft = 0\nh_ft = 0\nspeed_kt = 65\n";
  std::string many;
  for (int i = 0; i < 31; ++i)
    many += "[[waypoint]]\nx_ft = " + std::to_string(i * 1000) + "\ny_ft = 0\nh_ft = 100\nspeed_kt = 72\n" +
            (i > 0 && i < 30 ? "radius_ft = 900\n" : "");
  CHECK(scenario_error(many) == "w.toml:183:1: at most 30 waypoints (Appendix B-3's IWPXI(30))");
  CHECK(scenario_error(kTwo) == "w.toml:4:1: a reference trajectory has at least 2 waypoints");
  const std::string turn = "[[waypoint]]\nx_ft = 4000\ny_ft = 4000\nh_ft = 800\nspeed_kt = 72\nradius_ft = 500\n";
  CHECK(scenario_error(kTwo + turn + last) ==
        "w.toml:14:13: radius_ft 500 is too small for 72 kt: a turn at 30 deg of bank needs 795 ft");
  const std::string wide = "[[waypoint]]\nx_ft = 4000\ny_ft = 4000\nh_ft = 800\nspeed_kt = 72\nradius_ft = 9000\n";
  CHECK(scenario_error(kTwo + wide + last) ==
        "w.toml:9:1: waypoint 2: the leg arriving at it is shorter than the tangent distances of its two turns "
        "(reduce a radius or move a waypoint)");
  const std::string late = "[[waypoint]]\nx_ft = 9000\ny_ft = 0\nh_ft = 0\nspeed_kt = 65\ntime_s = 100\n";
  CHECK(scenario_error(kTwo + late) ==
        "w.toml:14:10: time_s belongs to the first waypoint (the start); the others are scheduled from the speed "
        "profile");
  const std::string bare = "[[waypoint]]\nx_ft = 4000\ny_ft = 4000\nh_ft = 800\nspeed_kt = 72\n";
  CHECK(scenario_error(kTwo + bare + last) ==
        "w.toml:9:1: a waypoint between the first and the last needs radius_ft (its turn)");
  const std::string slow = "[[waypoint]]\nx_ft = 9000\ny_ft = 0\nh_ft = 0\nspeed_kt = 55\nvmin_kt = 60\n";
  CHECK(scenario_error(kTwo + slow) == "w.toml:13:12: speed_kt is below vmin_kt (60 kt)");
  const std::string unknown = "[[waypoint]]\nx_ft = 9000\ny_ft = 0\nh_ft = 0\nspeed_kt = 65\nz_ft = 3\n";
  INFO(scenario_error(kTwo + unknown));
  CHECK(scenario_error(kTwo + unknown).find("w.toml:14:1: unknown key 'z_ft' in [[waypoint]]") == 0);
}
