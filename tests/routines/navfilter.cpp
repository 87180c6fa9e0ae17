// The navigation filters (docs/navigation.md, "The navigation filters"): DIRCOS against the rotation
// the aircraft side composes, INERAC removing gravity and resolving an acceleration, INERGM's ground
// speed and path angle, each in its three forms (the fixed form against the listing word for word);
// COMFIL in its float and fixed forms over many frames: the estimate converges onto a fixed fix, a step
// at a navaid switch is faded in, dead reckoning drifts only with the wind estimate's error, and the
// two forms agree within COMFIL's declared tolerances on random vectors.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "avionics-fixed/navfilter.hpp"
#include "avionics-fixed/program_navfilter.hpp"
#include "avionics-float/navfilter.hpp"
#include "harness/cells.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;
namespace fx = sharp::avionics_fixed;

namespace {

constexpr double kSet = -1;
constexpr double kDegPerRad = aircraft::kDegPerRad;
constexpr double kG = aircraft::kGravityFps2;

double element_at(const Ran& ran, int i, bool floating) {
  const int c = cell::IDCBR.first() + i - 1;
  return floating ? ran.float_at(c) : ran.at(c);
}

// The body -> runway matrix of 3-2-1 Euler angles, as Eigen composes it.
Eigen::Matrix3d rotation(double phi_deg, double theta_deg, double psi_deg) {
  return (Eigen::AngleAxisd(psi_deg / kDegPerRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta_deg / kDegPerRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi_deg / kDegPerRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST_CASE("DIRCOS gives the 3-2-1 rotation of the Euler angles", "[navfilter]") {
  Emulated emulated;
  double longest = 0;
  for (const auto& [phi, theta, psi] : std::vector<std::array<double, 3>>{
           {0, 0, 0}, {30, -5, 10}, {-25, 12, -170}, {5, 3, 95}, {-60, -30, 179}}) {
    Block b = block_data();
    set(b, cell::IPHI.number, phi);
    set(b, cell::ITHETA.number, theta);
    set(b, cell::IPSI.number, psi);
    const Ran ran = run(emulated, "DIRCOS", b);
    longest = std::max(longest, emulated.last().micros);
    const Eigen::Matrix3d m = rotation(phi, theta, psi);
    for (int i = 1; i <= 9; ++i) {
      const double truth = m((i - 1) / 3, (i - 1) % 3);
      INFO(fmt::format("phi {} theta {} psi {}: C{}{}", phi, theta, psi, (i - 1) / 3 + 1, (i - 1) % 3 + 1));
      CHECK(std::abs(element_at(ran, i, true) - truth) < 1e-9);
      CHECK(std::abs(element_at(ran, i, false) - truth) < 10.0 / 32768);  // SINCOS's 3 counts through the products
    }
  }
  WARN("DIRCOS: longest emulated call " << longest << " us");
  CHECK(longest < 3500);  // three SINCOS calls (about 1 ms each) and 14 products (docs/navigation.md)
}

TEST_CASE("INERAC removes gravity and resolves the body acceleration into runway axes", "[navfilter]") {
  Emulated emulated;
  // Steady flight at any attitude: the specific force is minus gravity in body axes; nothing is left.
  // Then 0.1 g along the runway x axis and 0.05 g up.
  for (const auto& [phi, theta, psi] :
       std::vector<std::array<double, 3>>{{0, 0, 0}, {20, -6, 15}, {-30, 8, -120}}) {
    for (const Eigen::Vector3d& inertial_g :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0, -0.05)}) {
      const Eigen::Matrix3d m = rotation(phi, theta, psi);
      const Eigen::Vector3d specific = m.transpose() * (inertial_g - Eigen::Vector3d(0, 0, 1));  // g, body
      Block b = block_data();
      set(b, cell::IPHI.number, phi);
      set(b, cell::ITHETA.number, theta);
      set(b, cell::IPSI.number, psi);
      const Block with_cosines = run(emulated, "DIRCOS", b).fixed;
      b = with_cosines;
      set(b, cell::IACCXB.number, specific.x());
      set(b, cell::IACCYB.number, specific.y());
      set(b, cell::IACCZB.number, specific.z());
      const Ran ran = run(emulated, "INERAC", b);
      const double expected[3] = {inertial_g.x() * kG, inertial_g.y() * kG, -inertial_g.z() * kG};
      const int cells[3] = {cell::IAXNAV.number, cell::IAYNAV.number, cell::IAZNAV.number};
      for (int i = 0; i < 3; ++i) {
        INFO(fmt::format("attitude {} {} {}, acceleration {} {} {} g, axis {}", phi, theta, psi, inertial_g.x(),
                         inertial_g.y(), inertial_g.z(), i));
        // The accelerometer words' 1 mg and 4 mg, the cosines' counts: within 0.25 ft/s**2.
        CHECK(std::abs(ran.at(cells[i]) - expected[i]) < 0.25);
        CHECK(std::abs(ran.float_at(cells[i]) - expected[i]) < 0.25);
      }
    }
  }
}

TEST_CASE("INERGM gives the ground speed and the inertial path angle", "[navfilter]") {
  Emulated emulated;
  for (const auto& [vx, vy, gamma] : std::vector<std::array<double, 3>>{
           {121.5, 0, -6}, {100, -30, -7.5}, {200, 40, 3}, {-80, 60, 0}, {5, 5, 10}}) {
    Block b = block_data();
    const double vg = std::hypot(vx, vy);
    set(b, cell::IXDNAV.number, vx);
    set(b, cell::IYDNAV.number, vy);
    set(b, cell::IHDNAV.number, vg * std::tan(gamma / kDegPerRad));
    const Ran ran = run(emulated, "INERGM", b);
    WARN("INERGM: emulated call " << emulated.last().micros << " us");
    CHECK(std::abs(ran.at(cell::IVGNAV.number) - vg) < 0.05);
    const double expected = vg < 16 ? 0 : gamma;
    INFO(fmt::format("v {} {}, gamma {}: fixed {} float {}", vx, vy, gamma, ran.at(cell::IGAMNV.number),
                     ran.float_at(cell::IGAMNV.number)));
    CHECK(std::abs(ran.at(cell::IGAMNV.number) - expected) < 0.02);  // h-dot's 1/64 ft/s over VG
    CHECK(std::abs(ran.float_at(cell::IGAMNV.number) - expected) < 0.02);
  }
}

namespace {

// COMFIL run frame after frame in both forms on one block: the fixed one on its words, the float one
// on its own doubles (no re-quantisation between frames).
class Filter {
 public:
  explicit Filter(const Block& start) : fixed_(start), floating_(start.size(), 0.0) {
    for (int c = 1; c <= static_cast<int>(start.size()); ++c)
      if (program().block->covering(c)) floating_[static_cast<std::size_t>(c) - 1] = physical(start, c);
  }
  // An input cell in both forms.
  void set_input(int c, double value) {
    set(fixed_, c, value);
    floating_[static_cast<std::size_t>(c) - 1] = value;
  }
  void frame() {
    routine_.fixed.untraced(fixed_);
    routine_.floating(floating_);
  }
  double fixed(int c) const { return physical(fixed_, c); }
  double floating(int c) const { return floating_[static_cast<std::size_t>(c) - 1]; }
  // The fixed estimate with its residue below a count (1024 per ft).
  double fixed_x() const { return fixed(cell::IXNAV.number) + fixed(cell::INAVR.first()); }

 private:
  harness::RoutineSpec routine_ = stoland::comfil_routine();
  Block fixed_;
  std::vector<double> floating_;
};

// A quiet block: level, at rest in the air mass, the filter initialised at `x, y, h` on its first frame.
Block at_rest(double x, double y, double h) {
  Block b = block_data();
  set(b, cell::IXCG.number, x);
  set(b, cell::IYCG.number, y);
  set(b, cell::IHCG.number, h);
  set(b, cell::IZCG.number, h);
  return b;
}

void select_mls(Filter& f, double x, double y, double h) {
  f.set_input(cell::INAVSL.number, fx::kMls);
  f.set_input(cell::IDS14.number, kSet);
  f.set_input(cell::IXMLS.number, x);
  f.set_input(cell::IYMLS.number, y);
  f.set_input(cell::IHMLS.number, h);
}

}  // namespace

TEST_CASE("COMFIL converges onto a fixed fix", "[navfilter]") {
  Filter f(at_rest(-20000, 150, 480));
  f.frame();  // the initial condition
  CHECK(f.fixed(cell::IXNAV.number) == -20000);
  CHECK(f.floating(cell::IXNAV.number) == -20000);
  select_mls(f, -20200, 100, 500);
  double peak_x_error = 0;
  for (int i = 0; i < 1200; ++i) {  // 60 s
    f.frame();
    peak_x_error = std::max(peak_x_error, std::abs(f.floating(cell::IXNAV.number) + 20200));
  }
  // A third-order filter at -0.25 rad/s (MLS) and -0.4 rad/s (elevation): settled after 60 s.
  CHECK(std::abs(f.floating(cell::IXNAV.number) + 20200) < 0.5);
  CHECK(std::abs(f.floating(cell::IYNAV.number) - 100) < 0.5);
  CHECK(std::abs(f.floating(cell::IHNAV.number) - 500) < 0.1);
  CHECK(std::abs(f.fixed_x() + 20200) < 4);
  CHECK(std::abs(f.fixed(cell::IYNAV.number) - 100) <= 4);
  CHECK(std::abs(f.fixed(cell::IHNAV.number) - 500) <= 0.5);
  CHECK(std::abs(f.fixed(cell::IXDNAV.number)) < 0.1);
  CHECK(std::abs(f.floating(cell::IXDNAV.number)) < 0.05);
  CHECK(peak_x_error < 260);  // the 200 ft step's overshoot stays moderate
  CHECK(f.fixed(cell::IHSRC.number) == fx::kHeightElevation);
}

TEST_CASE("COMFIL fades in a residual beyond the gate at a navaid switch", "[navfilter]") {
  // Settle on TACAN, then the MLS fix is 800 ft away (a TACAN bias): the estimate is held at the
  // switch and the residual fades in over INAVFD frames, against the same step without the gate.
  const auto largest_step = [](bool gated) {
    Filter f(at_rest(-30000, 0, 1000));
    if (!gated) f.set_input(cell::INAVGH.number, 4000);
    f.frame();
    f.set_input(cell::INAVSL.number, fx::kTacan);
    f.set_input(cell::IXTCN.number, -30000);
    f.set_input(cell::IYTCN.number, 0);
    for (int i = 0; i < 400; ++i) f.frame();
    select_mls(f, -30800, 0, 1000);
    double previous = f.floating(cell::IXNAV.number), largest = 0;
    f.frame();
    const double at_switch = f.floating(cell::IXNAV.number);
    if (gated) CHECK(std::abs(at_switch - previous) < 0.01);  // held: e faded to 0 on the switch frame
    CHECK(f.fixed(cell::INAVFH.number) == (gated ? kSet : 0));
    previous = at_switch;
    for (int i = 0; i < 1200; ++i) {
      f.frame();
      largest = std::max(largest, std::abs(f.floating(cell::IXNAV.number) - previous));
      previous = f.floating(cell::IXNAV.number);
    }
    CHECK(std::abs(f.floating(cell::IXNAV.number) + 30800) < 2);
    CHECK(std::abs(f.fixed_x() + 30800) < 6);
    CHECK(f.fixed(cell::INAVFH.number) == 0);
    return largest;
  };
  const double faded = largest_step(true), abrupt = largest_step(false);
  INFO(fmt::format("largest step per frame: faded {} ft, abrupt {} ft", faded, abrupt));
  CHECK(faded < 0.6 * abrupt);
}

TEST_CASE("COMFIL's dead reckoning drifts only with the wind estimate's error", "[navfilter]") {
  // Air velocity 120 ft/s along the runway; the true wind -15 ft/s, the estimate -10 ft/s: over 60 s
  // the estimate runs 300 ft ahead of the truth, the 5 ft/s error times the time, and nothing else.
  Filter f(at_rest(-40000, 200, 1500));
  f.frame();
  f.set_input(cell::INAVSL.number, fx::kDeadReckoning);
  f.set_input(cell::IVXAIR.number, 120);
  f.set_input(cell::IWNDX.number, -10);
  f.set_input(cell::IVYAIR.number, 0);
  f.set_input(cell::IWNDY.number, 2);
  double truth = -40000;
  for (int i = 0; i < 1200; ++i) {
    f.frame();
    truth += (120 - 15) * 0.05;
  }
  CHECK(std::abs(f.floating(cell::IXNAV.number) - truth - 300) < 0.01);
  CHECK(std::abs(f.fixed_x() - truth - 300) < 4);
  CHECK(std::abs(f.floating(cell::IYNAV.number) - 200 - 2 * 60) < 0.01);
  CHECK(f.fixed(cell::IXDNAV.number) == 110);
  CHECK(f.fixed(cell::IBNAV.first()) == 0);
}

TEST_CASE("COMFIL's float and fixed forms agree within its declared tolerances", "[navfilter]") {
  const harness::RoutineSpec r = stoland::comfil_routine();
  std::mt19937_64 rng(1975);
  for (int v = 0; v < 1500; ++v) {
    const Block in = random_vector(r, rng);
    const Block fixed = run_fixed(r, in);
    const std::vector<double> floating = run_float(r, in);
    for (int c : written_cells(r)) {
      double lsb_allowed = 0;
      for (const harness::Tolerance& t : r.tolerances)
        if (harness::find_cell(*program().block, t.cell) == c) lsb_allowed = t.lsb;
      const double lsb = program().block->covering(c)->lsb();
      const double difference = std::abs(floating[static_cast<std::size_t>(c) - 1] - physical(fixed, c));
      INFO(fmt::format("vector {} cell {}: float {} fixed {}", v, c, floating[static_cast<std::size_t>(c) - 1],
                       physical(fixed, c)));
      CHECK(difference <= (lsb_allowed + 1e-6) * lsb);
    }
  }
}
