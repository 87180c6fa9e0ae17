#pragma once
// Reproducible random numbers for the simulation's stochastic sources (turbulence, navaid noise,
// sensor errors). Every source owns a Stream identified by (run seed, stream identity); its draws are a
// pure function of that pair, so a source's numbers never depend on how many numbers other sources
// drew, or in what order (docs/environment.md, "Random sources").
//
// The generator is Philox4x32-10 (Salmon et al., SC'11), a counter-based bijection block = f(counter,
// key) with key = run seed and counter = (block index, stream identity). Normal deviates come from a
// 128-layer ziggurat (Marsaglia & Tsang 2000, in Doornik's 2005 form) whose tables the compiler builds
// from IEEE basic operations (portable_math.hpp): the numbers are the same on any IEEE-754 platform
// that does not contract a*b+c (the library is built with -ffp-contract=off).

#include <array>
#include <cstdint>
#include <string_view>

namespace sharp::random {

// The seed of one run. Monte Carlo runs derive theirs from a base seed and the run number.
struct Seed {
  std::uint64_t value = 0;
  friend constexpr bool operator==(Seed, Seed) = default;
};

// Seed of run `run` of a Monte Carlo set started from `base`: a Philox block of (run, base), so
// neighbouring run numbers give unrelated seeds.
Seed derive(Seed base, std::uint64_t run);

// The identity of one random source, e.g. stream_id("turbulence.u"). FNV-1a of the name and an
// instance index, so an identity is stable across builds and code reorderings, and known at compile
// time.
struct StreamId {
  std::uint64_t value = 0;
  friend constexpr bool operator==(StreamId, StreamId) = default;
};

constexpr StreamId stream_id(std::string_view name, std::uint64_t index = 0) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  const auto mix = [&h](unsigned char byte) {
    h ^= byte;
    h *= 1099511628211ull;  // FNV-1a 64 prime
  };
  for (const char c : name) mix(static_cast<unsigned char>(c));
  for (int byte = 0; byte < 8; ++byte) mix(static_cast<unsigned char>(index >> (8 * byte)));
  return StreamId{h};
}

using PhiloxBlock = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

// One Philox4x32-10 block (Random123 conventions; checked against its known-answer vectors).
PhiloxBlock philox4x32_10(PhiloxBlock counter, PhiloxKey key);

// The draws of one source in one run. Draw n is 64-bit word n % 2 of Philox block n / 2 of counter
// (n / 2, identity); blocks are made four at a time.
class Stream {
 public:
  Stream() = default;
  Stream(Seed seed, StreamId id);

  // Uniform on the open interval (0, 1), 53-bit resolution: one draw.
  double uniform() { return to_uniform(next_word()); }
  // Standard normal N(0, 1): one draw, rarely more (the ziggurat's wedges and tail).
  double normal();

  // Number of 64-bit draws taken so far.
  std::uint64_t draws() const { return next_block_ * 2 - (kWords - used_); }

 private:
  static constexpr int kBlocks = 4;
  static constexpr int kWords = 2 * kBlocks;

  static double to_uniform(std::uint64_t w) {
    return (static_cast<double>(w >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  std::uint64_t next_word() {
    if (used_ == kWords) refill();
    return words_[static_cast<std::size_t>(used_++)];
  }
  void refill();
  double tail(bool negative);
  bool in_wedge(std::size_t layer, double x);

  PhiloxKey key_{};
  std::uint32_t id_lo_ = 0, id_hi_ = 0;
  std::uint64_t next_block_ = 0;
  std::array<std::uint64_t, kWords> words_{};
  int used_ = kWords;
};

}  // namespace sharp::random
