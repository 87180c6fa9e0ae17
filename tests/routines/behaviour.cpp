// What each routine is for, in its three forms: the limiter's edges, the integrators' limits and the
// 1/10 gain's truncation, the commands following the attitude when not engaged, the engagement
// logic, the touchdown cut-off, the Monte Carlo mode switches and the executive's flags.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "avionics-fixed/limit.hpp"
#include "tests/routines/fixture.hpp"

using namespace sharp;
using namespace sharp::routines_test;
namespace cell = sharp::stl;

namespace {

// Frames of one routine, each starting from the last one's fixed block.
std::vector<Ran> frames(Emulated& emulated, std::string_view routine, Block block, int n) {
  std::vector<Ran> all;
  for (int i = 0; i < n; ++i) {
    all.push_back(run(emulated, routine, block));
    block = all.back().fixed;
  }
  return all;
}

constexpr double kSet = -1;

}  // namespace

TEST_CASE("LIMIT: the value, or the limit it reaches; a value at -limit is kept") {
  using A = stl::quantity_t<cell::IAL>;
  const auto w = [](int n) { return A::from_word(*word::Word::from_int(n)); };
  const auto limited = [&](int value, int limit) {
    return avionics_fixed::limited(w(value), w(limit)).word();
  };
  CHECK(limited(5, 10) == *word::Word::from_int(5));
  CHECK(limited(10, 10) == *word::Word::from_int(10));
  CHECK(limited(11, 10) == *word::Word::from_int(10));
  CHECK(limited(-10, 10) == *word::Word::from_int(-10));
  CHECK(limited(-11, 10) == *word::Word::from_int(-10));
  CHECK(limited(131071, 0) == word::Word::plus_zero());
  CHECK(avionics_fixed::limited(A::from_word(word::Word::minus_zero()), w(0)).word() ==
        word::Word::plus_zero());

  Emulated emulated;
  Block in = block_data();
  for (const auto& [value, limit, expected] : std::vector<std::tuple<double, double, double>>{
           {3, 5, 3}, {5, 5, 5}, {7, 5, 5}, {-5, 5, -5}, {-7, 5, -5}, {2, 0, 0}}) {
    set(in, cell::IAL.number, value);
    set(in, cell::IAU.number, limit);
    const Ran r = run(emulated, "LIMIT", in);
    CHECK(r.at(cell::IAL.number) == expected);
    CHECK(r.float_at(cell::IAL.number) == expected);
  }
}

TEST_CASE("INTEGG: unity gain; a zero limit leaves an integrator unlimited, a limit clamps both ways") {
  Emulated emulated;
  Block in{};
  const int z = cell::IZG.first(), dz = cell::IDZG.first(), y = cell::IYG.first();
  set(in, z, 30), set(in, dz, 5), set(in, y, 0);                // ZG(1): unlimited
  set(in, z + 1, 9), set(in, dz + 1, 3), set(in, y + 1, 10);    // ZG(2): reaches +10
  set(in, z + 2, -9), set(in, dz + 2, -3), set(in, y + 2, 10);  // ZG(3): reaches -10
  set(in, z + 3, 1), set(in, dz + 3, 2), set(in, y + 3, 10);    // ZG(4): inside
  const Ran r = run(emulated, "INTEGG", in);
  CHECK(r.at(z) == 35);
  CHECK(r.at(z + 1) == 10);
  CHECK(r.at(z + 2) == -10);
  CHECK(r.at(z + 3) == 3);
  for (int i = 0; i < 4; ++i) CHECK(r.float_at(z + i) == r.at(z + i));
}

TEST_CASE("INTEGC: 1/10 gain, the quotient truncated toward zero as DIVAL does") {
  Emulated emulated;
  Block in{};
  const int z = cell::IZC.first(), dz = cell::IDZC.first();
  const std::vector<std::pair<int, int>> increments{{19, 1}, {-19, -1}, {9, 0},
                                                    {-9, 0}, {20, 2},   {131071, 13107}};
  for (std::size_t i = 0; i < increments.size(); ++i) {
    set_counts(in, z + static_cast<int>(i), 100);
    set_counts(in, dz + static_cast<int>(i), increments[i].first);
  }
  const Ran r = run(emulated, "INTEGC", in);
  for (std::size_t i = 0; i < increments.size(); ++i) {
    const int c = z + static_cast<int>(i);
    CHECK(counts(r.fixed, c) == 100 + increments[i].second);
    CHECK(r.float_at(c) == Approx(100 + increments[i].first / 10.0));
  }
}

TEST_CASE("INTEGN integrates its 12 elements and leaves the other arrays alone") {
  Emulated emulated;
  Block in{};
  for (int i = 0; i < 12; ++i)
    set_counts(in, cell::IZN.first() + i, i), set_counts(in, cell::IDZN.first() + i, 100);
  set_counts(in, cell::IZG.first(), 7);
  set_counts(in, cell::IDZG.first(), 1);
  const Ran r = run(emulated, "INTEGN", in);
  for (int i = 0; i < 12; ++i) CHECK(counts(r.fixed, cell::IZN.first() + i) == i + 100);
  CHECK(counts(r.fixed, cell::IZG.first()) == 7);
}

TEST_CASE("ENGAGE: the SAS in operate with the SAS switch, the attitude holds with the auto switch too") {
  Emulated emulated;
  for (const double mode : {-1.0, 0.0, 1.0})
    for (const double sas : {0.0, kSet})
      for (const double autopilot : {0.0, kSet}) {
        Block in{};
        set(in, cell::IMODE.number, mode);
        set(in, cell::IDS07.number, sas);
        set(in, cell::IDS06.number, autopilot);
        const Ran r = run(emulated, "ENGAGE", in);
        const bool sas_engaged = mode > 0 && sas != 0;
        INFO(mode << " " << sas << " " << autopilot);
        CHECK(r.at(cell::ISASEN.number) == (sas_engaged ? kSet : 0));
        CHECK(r.at(cell::IAPEN.number) == (sas_engaged && autopilot != 0 ? kSet : 0));
        CHECK(r.float_at(cell::IAPEN.number) == r.at(cell::IAPEN.number));
      }
}

TEST_CASE("not engaged, the attitude commands follow the attitude and the integrals are reset") {
  Emulated emulated;
  Block in = block_data();
  set(in, cell::IAPEN.number, 0);
  set(in, cell::ITHETA.number, -8.25);
  set(in, cell::IPHI.number, 3.5);
  for (int c : {cell::ITHCOM.number, cell::ITHCMR.number, cell::IPHCOM.number, cell::IPHCMR.number})
    set(in, c, 12);
  for (int c : {cell::IZTHI.number, cell::IDZTHI.number, cell::IZPHI.number, cell::IDZPHI.number,
                cell::IDELAP.number, cell::IDLAAP.number})
    set(in, c, 2);
  const Ran pitch = run(emulated, "PITATT", in);
  CHECK(pitch.at(cell::ITHCOM.number) == -8.25);
  CHECK(pitch.at(cell::ITHCMR.number) == -8.25);
  CHECK(pitch.float_at(cell::ITHCOM.number) == -8.25);
  for (int c : {cell::IZTHI.number, cell::IDZTHI.number, cell::IDTHCM.number, cell::IDELAP.number}) {
    CHECK(pitch.at(c) == 0);
    CHECK(pitch.float_at(c) == 0);
  }
  const Ran roll = run(emulated, "ROLATT", in);
  CHECK(roll.at(cell::IPHCOM.number) == 3.5);
  CHECK(roll.at(cell::IPHCMR.number) == 3.5);
  for (int c : {cell::IZPHI.number, cell::IDZPHI.number, cell::IDPHCM.number, cell::IDLAAP.number})
    CHECK(roll.at(c) == 0);

  set(in, cell::ISASEN.number, 0);
  set(in, cell::IPSDOT.number, 0.05);
  set(in, cell::IWASHR.number, -0.3);
  const Ran sas = run(emulated, "RYSAS", in);
  CHECK(counts(sas.fixed, cell::IWASHR.number) == 4 * counts(in, cell::IPSDOT.number));
  CHECK(sas.at(cell::IDLACS.number) == 0);
  CHECK(sas.at(cell::IDLRCS.number) == 0);
  CHECK(run(emulated, "PITSAS", in).at(cell::IDELCS.number) == 0);
}

TEST_CASE("engaging is transient-free: the first engaged frame commands nothing at a steady attitude") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::ITHETA.number, -8.25);
  set(b, cell::IPHI.number, 2.0);
  set(b, cell::IPSDOT.number, 0.01);
  for (const std::string_view routine : {"ENGAGE", "PITATT", "ROLATT", "PITSAS", "RYSAS"})
    b = run(emulated, routine, b).fixed;
  set(b, cell::IDS07.number, kSet);
  set(b, cell::IDS06.number, kSet);
  for (const std::string_view routine : {"ENGAGE", "PITATT", "ROLATT", "PITSAS", "RYSAS"})
    b = run(emulated, routine, b).fixed;
  CHECK(physical(b, cell::IAPEN.number) == kSet);
  CHECK(counts(b, cell::IDELCS.number) == 0);
  CHECK(counts(b, cell::IDLACS.number) == 0);
  CHECK(counts(b, cell::IDLRCS.number) == 0);
  CHECK(counts(b, cell::IDTHCM.number) == 0);
  CHECK(counts(b, cell::IDPHCM.number) == 0);
}

TEST_CASE("a step of the pitch command moves the rate-limited command by ITHRTL a frame") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IAPEN.number, kSet);
  set(b, cell::ITHETA.number, 0);
  set(b, cell::ITHCMR.number, 0);
  set(b, cell::ITHCOM.number, 5);
  const Ran r = run(emulated, "PITATT", b);
  CHECK(r.at(cell::IDTHCM.number) == Approx(physical(b, cell::ITHRTL.number) * 0.05));  // over 50 ms
  CHECK(r.at(cell::IDELAP.number) == 0);
  set(b, cell::ITHETA.number, 1);  // nose high: trailing edge down, and the integral grows
  const Ran high = run(emulated, "PITATT", b);
  CHECK(high.at(cell::IDELAP.number) == Approx(physical(b, cell::IKTHT.number)).margin(1.0 / 360));
  CHECK(high.at(cell::IDZTHI.number) == Approx(physical(b, cell::IKTHTI.number)).margin(1.0 / 360));
}

TEST_CASE("INPUT: the touchdown cut-off at IHCG + IZ <= 0 in operate, latched; nothing in I.C.") {
  Emulated emulated;
  Block b = block_data();  // IZ: the CG 8 ft above the runway
  set(b, cell::IMODE.number, 1);
  set(b, cell::IHCG.number, 8.25);
  CHECK(run(emulated, "INPUT", b).at(cell::IDS44.number) == 0);
  set(b, cell::IHCG.number, 8.0);
  const Ran touched = run(emulated, "INPUT", b);
  CHECK(touched.at(cell::IDS44.number) == kSet);
  CHECK(touched.float_at(cell::IDS44.number) == kSet);
  Block after = touched.fixed;
  set(after, cell::IHCG.number, 20);
  CHECK(run(emulated, "INPUT", after).at(cell::IDS44.number) == kSet);
  set(b, cell::IMODE.number, -1);
  set(b, cell::IHCG.number, 0);
  CHECK(run(emulated, "INPUT", b).at(cell::IDS44.number) == 0);
}

TEST_CASE("INPUT: IMDSWT presses the mode button at the iteration; I.C. counts nothing") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IHCG.number, 600);
  set(b, 1307, 0);  // BLOCK DATA presses altitude hold (section 4.3 (8)): released here
  set(b, 1310, 0);
  const int switches = cell::IMDSWT.first();
  set(b, switches, 6), set(b, switches + 1, 10);  // mode 6, altitude hold, ID(7) cell 1307, at iteration 10
  set(b, switches + 2, 14), set(b, switches + 3, 3);  // mode 14, MLS, ID(15), at iteration 3
  set(b, switches + 4, 16), set(b, switches + 5, 2);  // no mode 16: nothing
  set(b, switches + 6, -1), set(b, switches + 7, 2);  // nor -1
  const std::vector<Ran> run12 = frames(emulated, "INPUT", b, 12);
  for (int frame = 1; frame <= 12; ++frame) {
    const Ran& r = run12[static_cast<std::size_t>(frame) - 1];
    INFO("iteration " << frame);
    CHECK(r.at(cell::ICOUNT.number) == frame);
    CHECK(r.at(1307) == (frame >= 10 ? kSet : 0));
    CHECK(r.at(1315) == (frame >= 3 ? kSet : 0));
    CHECK(r.float_at(1315) == r.at(1315));
    for (int id = 1301; id <= 1316; ++id)
      if (id != 1307 && id != 1315) CHECK(r.at(id) == 0);
  }
  Block ic = run12.back().fixed;
  set(ic, cell::IMODE.number, -1);
  CHECK(run(emulated, "INPUT", ic).at(cell::ICOUNT.number) == 0);
}

TEST_CASE("INPUT: the iteration number stops at the largest word") {
  Emulated emulated;
  Block b = block_data();
  set(b, cell::IMODE.number, 1);
  set(b, cell::IHCG.number, 600);
  set_counts(b, cell::ICOUNT.number, word::kWordMax - 1);
  const std::vector<Ran> r = frames(emulated, "INPUT", b, 3);
  CHECK(counts(r[0].fixed, cell::ICOUNT.number) == word::kWordMax);
  CHECK(counts(r[2].fixed, cell::ICOUNT.number) == word::kWordMax);
}

TEST_CASE("CLOCK: the 100 ms flag one frame in 2, the one second flag one frame in 20, from the first") {
  Emulated emulated;
  const std::vector<Ran> r = frames(emulated, "CLOCK", Block{}, 41);
  for (int frame = 1; frame <= 41; ++frame) {
    const Ran& f = r[static_cast<std::size_t>(frame) - 1];
    INFO("frame " << frame);
    CHECK(f.at(cell::IFLAG.number) == ((frame - 1) % 2 == 0 ? kSet : 0));
    CHECK(f.at(cell::IFLAG1.number) == ((frame - 1) % 20 == 0 ? kSet : 0));
    CHECK(f.float_at(cell::IFLAG1.number) == f.at(cell::IFLAG1.number));
  }
}
