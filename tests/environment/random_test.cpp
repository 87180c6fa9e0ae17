// The counter-based random source: Philox known answers, the portable ziggurat normal, and the
// independence of streams.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "random/portable_math.hpp"
#include "random/random.hpp"
#include "statistics.hpp"

namespace r = sharp::random;

TEST_CASE("Philox4x32-10 reproduces the Random123 known-answer vectors") {
  CHECK(r::philox4x32_10({0, 0, 0, 0}, {0, 0}) ==
        r::PhiloxBlock{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u});
  CHECK(r::philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
                         {0xffffffffu, 0xffffffffu}) ==
        r::PhiloxBlock{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu});
  CHECK(r::philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
                         {0xa4093822u, 0x299f31d0u}) ==
        r::PhiloxBlock{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u});
}

TEST_CASE("the portable exp, log and sqrt agree with the C library to a few ulp") {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (double x : {2.2250738585072014e-308, 1e-300, 1.1102230246251565e-16, 1e-5, 0.1, 0.5, 0.7071,
                   0.75, 1.0000001, 1.4142, 1.4143, 2.0, 10.0, 1e10, 1e300}) {
    CHECK(std::abs(r::portable_log(x) - std::log(x)) <= 4 * eps * std::max(1.0, std::abs(std::log(x))));
    CHECK(std::abs(r::portable_sqrt(x) - std::sqrt(x)) <= 2 * eps * std::sqrt(x));
  }
  for (double x : {-700.0, -37.5, -6.9, -1.0, -0.3465, -1e-9, 0.0, 1e-9, 0.5, 1.0, 3.3, 88.0, 700.0})
    CHECK(std::abs(r::portable_exp(x) - std::exp(x)) <= 4 * eps * std::exp(x));
  STATIC_REQUIRE(r::portable_log(1.0) == 0.0);
  STATIC_REQUIRE(r::portable_exp(0.0) == 1.0);
  STATIC_REQUIRE(r::portable_sqrt(4.0) == 2.0);
}

TEST_CASE("a stream's draws are the Philox blocks of (block index, identity) under the run seed") {
  const r::Seed seed{0x0123456789abcdefull};
  const r::StreamId id = r::stream_id("layout");
  r::Stream s(seed, id);
  for (std::uint32_t block = 0; block < 9; ++block) {  // across two four-block refills
    const r::PhiloxBlock b = r::philox4x32_10(
        {block, 0, static_cast<std::uint32_t>(id.value), static_cast<std::uint32_t>(id.value >> 32)},
        {static_cast<std::uint32_t>(seed.value), static_cast<std::uint32_t>(seed.value >> 32)});
    for (int half = 0; half < 2; ++half) {
      const std::uint64_t word =
          (std::uint64_t{b[static_cast<std::size_t>(2 * half + 1)]} << 32) | b[static_cast<std::size_t>(2 * half)];
      CHECK(s.uniform() == (static_cast<double>(word >> 11) + 0.5) / 9007199254740992.0);
    }
  }
  CHECK(s.draws() == 18);
}

TEST_CASE("a stream is a pure function of (seed, identity)") {
  r::Stream a(r::Seed{42}, r::stream_id("turbulence.u"));
  r::Stream b(r::Seed{42}, r::stream_id("turbulence.u"));
  r::Stream other_id(r::Seed{42}, r::stream_id("turbulence.v"));
  r::Stream other_seed(r::Seed{43}, r::stream_id("turbulence.u"));
  int same_as_other_id = 0, same_as_other_seed = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    CHECK(x == b.normal());
    same_as_other_id += x == other_id.normal();
    same_as_other_seed += x == other_seed.normal();
  }
  CHECK(same_as_other_id == 0);
  CHECK(same_as_other_seed == 0);
  CHECK(a.draws() == b.draws());
  CHECK(a.draws() >= 1000);  // one draw per normal, a few more in the ziggurat's wedges and tail
}

TEST_CASE("a stream's draws do not depend on other streams' draws or their order") {
  const r::Seed seed{7};
  std::vector<double> alone;
  r::Stream s(seed, r::stream_id("mls.azimuth"));
  for (int i = 0; i < 101; ++i) alone.push_back(s.normal());

  r::Stream s1(seed, r::stream_id("mls.azimuth"));
  r::Stream noisy(seed, r::stream_id("mls.dme"));
  for (int i = 0; i < 101; ++i) {
    for (int j = 0; j < i % 3; ++j) noisy.uniform();
    CHECK(s1.normal() == alone[static_cast<std::size_t>(i)]);
  }
}

TEST_CASE("stream identities separate instances and Monte Carlo runs get unrelated seeds") {
  STATIC_REQUIRE(r::stream_id("mls.elevation", 2) != r::stream_id("mls.elevation", 3));
  STATIC_REQUIRE(r::stream_id("a") != r::stream_id("b"));
  CHECK(r::derive(r::Seed{1}, 0) == r::derive(r::Seed{1}, 0));
  CHECK(r::derive(r::Seed{1}, 0) != r::derive(r::Seed{1}, 1));
  CHECK(r::derive(r::Seed{1}, 0) != r::derive(r::Seed{2}, 0));
}

TEST_CASE("uniforms lie in the open unit interval and normals have the N(0,1) distribution") {
  r::Stream s(r::Seed{2024}, r::stream_id("moments"));
  constexpr int n = 1000000;
  std::vector<double> z(n);
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    z[static_cast<std::size_t>(i)] = s.normal();
  }
  CHECK(umin > 0.0);
  CHECK(umax < 1.0);
  // Standard errors: mean 0.001, variance 0.0014, kurtosis 0.005.
  const double m = sharp::test::mean(z);
  const double v = sharp::test::variance(z);
  double k4 = 0;
  for (const double x : z) k4 += std::pow(x - m, 4);
  CHECK(std::abs(m) < 0.0045);
  CHECK(std::abs(v - 1) < 0.006);
  CHECK(std::abs(k4 / n / (v * v) - 3) < 0.025);

  // Probability integral transform into 200 equiprobable bins: chi-square with 199 degrees of freedom
  // (mean 199, sd 20; 280 is exceeded with probability 1e-4). This sees wrong layers or wedges.
  std::vector<int> bins(200);
  int beyond_r = 0, beyond_4 = 0;
  for (const double x : z) {
    const double u = 0.5 * std::erfc(-x / std::sqrt(2.0));
    ++bins[std::min<std::size_t>(199, static_cast<std::size_t>(u * 200))];
    beyond_r += std::abs(x) > 3.442619855899;
    beyond_4 += std::abs(x) > 4.0;
  }
  double chi2 = 0;
  for (const int count : bins) chi2 += (count - n / 200.0) * (count - n / 200.0) / (n / 200.0);
  CHECK(chi2 < 280);
  // The ziggurat's tail beyond R: expected 576 (sd 24); beyond 4: expected 63 (sd 8).
  CHECK(std::abs(beyond_r - 576) < 90);
  CHECK(std::abs(beyond_4 - 63) < 30);
}
