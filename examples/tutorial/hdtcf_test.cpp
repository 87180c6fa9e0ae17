// HDTCF, the tutorial's complementary altitude-rate filter (docs/tutorial.md): its three forms on
// random vectors of its cells and at the ends of their intervals (the fixed form and the listing to
// the bit on the whole STL block, the float form within a few counts of one frame's rounding), its
// law (the vertical acceleration, a steady climb, the I.C. start) and its place in STLEXC.
#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "avionics-float/block.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

const harness::RoutineSpec& hdtcf() { return program().routine("HDTCF"); }

// One frame's RND and truncations: at most 3 counts of any cell the routine writes.
constexpr double kOneFrameCounts = 3;

template <const auto& Cell>
void check_close(const Ran& r) {
  CHECK(std::abs(r.float_at(Cell.number) - r.at(Cell.number)) <= kOneFrameCounts * avionics_float::lsb<Cell>());
}

void check_forms(Emulated& emulated, const Block& in) {
  const Ran r = run(emulated, "HDTCF", in);
  check_close<cell::IHDTF>(r);
  check_close<cell::IHDTFS>(r);
  check_close<cell::IHFP>(r);
  CHECK(r.float_at(cell::IZCGP.number) == r.at(cell::IZCGP.number));
}

// Every input and state cell at the low (or high) end of its interval.
Block at_ends(bool high) {
  Block b = block_data();
  for (const auto* list : {&hdtcf().inputs, &hdtcf().state})
    for (const harness::CellRange& range : *list)
      for (int i = 0; i < range.count; ++i) set(b, range.first + i, high ? range.high : range.low);
  return b;
}

// Level, wings level, 1 g: no vertical acceleration; operate mode.
Block level(double height_ft) {
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IACCZB.number, -1);
  set(b, cell::IZCG.number, height_ft);
  set(b, cell::IZCGP.number, height_ft);
  return b;
}

}  // namespace

TEST_CASE("HDTCF: the three forms agree on random vectors and at the ends of the intervals") {
  Emulated emulated;
  std::mt19937_64 rng(1975);
  for (int k = 0; k < 200; ++k) check_forms(emulated, random_vector(hdtcf(), rng));
  check_forms(emulated, at_ends(false));
  check_forms(emulated, at_ends(true));
}

TEST_CASE("HDTCF: a tenth of a g up adds 50 ms of it to the rate") {
  Block b = level(600);
  set(b, cell::IACCZB.number, -1.1);
  const Block out = run_fixed(hdtcf(), b);
  CHECK(physical(out, cell::IHDTFS.number) == Approx(0.05 * 32.174 * 0.1).margin(0.002));
  // In a 20 deg bank at 1/cos(20 deg) g the lift's vertical part is 1 g: no vertical acceleration.
  Block turn = level(600);
  set(turn, cell::IPHI.number, 20);
  set(turn, cell::IACCZB.number, -1 / std::cos(20 / avionics_float::kDegPerRad));
  CHECK(std::abs(physical(run_fixed(hdtcf(), turn), cell::IHDTFS.number)) < 0.002);
}

TEST_CASE("HDTCF: in a steady 10 ft/s climb seen only by the altimeter, the estimate converges") {
  Block b = level(600);
  for (int frame = 1; frame <= 1200; ++frame) {  // 60 s, twenty time constants of 1/(zeta omega)
    set_counts(b, cell::IZCG.number, counts(b, cell::IZCG.number) + 2);  // 0.5 ft a frame
    b = run_fixed(hdtcf(), b);
  }
  CHECK(physical(b, cell::IHDTF.number) == Approx(10).margin(0.05));
}

TEST_CASE("HDTCF: in the I.C. mode the filter starts from BASIC's altitude rate") {
  Block b = level(600);
  set(b, cell::IMODE.number, -1);
  set(b, cell::IHDTCM.number, -12.5);
  set(b, cell::IZCG.number, 632);
  const Block out = run_fixed(hdtcf(), b);
  CHECK(physical(out, cell::IHDTFS.number) == Approx(-12.5));
  CHECK(physical(out, cell::IHDTF.number) == Approx(-12.5));
  CHECK(physical(out, cell::IZCGP.number) == Approx(632));
  CHECK(physical(out, cell::IHFP.number) == Approx(0.05 * -12.5).margin(1.0 / 256));
}

TEST_CASE("HDTCF: STLEXC calls it after INPUT") {
  const auto& frame = program().frame;
  const auto self = std::find(frame.begin(), frame.end(), "HDTCF");
  const auto after = std::find(frame.begin(), frame.end(), "INPUT");
  REQUIRE(self != frame.end());
  REQUIRE(after != frame.end());
  CHECK(after < self);
}
