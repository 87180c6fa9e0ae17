#include "random/random.hpp"

#include <cmath>

#include "random/portable_math.hpp"

namespace sharp::random {

namespace {

constexpr std::uint32_t kPhiloxM0 = 0xD2511F53u;
constexpr std::uint32_t kPhiloxM1 = 0xCD9E8D57u;
constexpr std::uint32_t kPhiloxW0 = 0x9E3779B9u;  // golden ratio
constexpr std::uint32_t kPhiloxW1 = 0xBB67AE85u;  // sqrt(3) - 1

constexpr PhiloxKey split(std::uint64_t v) {
  return {static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(v >> 32)};
}

constexpr std::uint64_t join(std::uint32_t lo, std::uint32_t hi) {
  return (std::uint64_t{hi} << 32) | lo;
}

// Ten Philox rounds on N independent blocks. The blocks are held lane-wise (word j of block i in
// lanes[j][i]) so that the compiler can run the N multiplications of a round in vector registers.
template <std::size_t N>
std::array<PhiloxBlock, N> philox_rounds(const std::array<PhiloxBlock, N>& blocks, PhiloxKey k) {
  std::array<std::array<std::uint32_t, N>, 4> lanes;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < 4; ++j) lanes[j][i] = blocks[i][j];
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kPhiloxW0;
      k[1] += kPhiloxW1;
    }
    std::array<std::array<std::uint32_t, N>, 4> next;
    for (std::size_t i = 0; i < N; ++i) {
      const std::uint64_t p0 = std::uint64_t{kPhiloxM0} * lanes[0][i];
      const std::uint64_t p1 = std::uint64_t{kPhiloxM1} * lanes[2][i];
      next[0][i] = static_cast<std::uint32_t>(p1 >> 32) ^ lanes[1][i] ^ k[0];
      next[1][i] = static_cast<std::uint32_t>(p1);
      next[2][i] = static_cast<std::uint32_t>(p0 >> 32) ^ lanes[3][i] ^ k[1];
      next[3][i] = static_cast<std::uint32_t>(p0);
    }
    lanes = next;
  }
  std::array<PhiloxBlock, N> out;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < 4; ++j) out[i][j] = lanes[j][i];
  return out;
}

// The 128-layer ziggurat for the standard normal: layer i lies between x[i + 1] and x[i] (x[0] is the
// base layer's equal-area width V / f(R), x[1] = R, x[128] = 0); ratio[i] = x[i + 1] / x[i].
constexpr int kLayers = 128;
constexpr double kZigR = 3.442619855899;         // Marsaglia & Tsang (2000)
constexpr double kZigV = 9.91256303526217e-3;    // area of each layer

struct Ziggurat {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};
};

constexpr Ziggurat build_ziggurat() {
  Ziggurat z;
  double f = portable_exp(-0.5 * kZigR * kZigR);
  z.x[0] = kZigV / f;
  z.x[1] = kZigR;
  z.x[kLayers] = 0;
  for (std::size_t i = 2; i < kLayers; ++i) {
    z.x[i] = portable_sqrt(-2 * portable_log(kZigV / z.x[i - 1] + f));
    f = portable_exp(-0.5 * z.x[i] * z.x[i]);
  }
  for (std::size_t i = 0; i < kLayers; ++i) z.ratio[i] = z.x[i + 1] / z.x[i];
  return z;
}

constexpr Ziggurat kZiggurat = build_ziggurat();

}  // namespace

PhiloxBlock philox4x32_10(PhiloxBlock counter, PhiloxKey key) {
  return philox_rounds<1>({counter}, key)[0];
}

Seed derive(Seed base, std::uint64_t run) {
  const PhiloxKey r = split(run);
  const PhiloxBlock b = philox4x32_10({r[0], r[1], 0x5EED5EEDu, 0x4D43u /* "MC" */}, split(base.value));
  return Seed{join(b[0], b[1])};
}

Stream::Stream(Seed seed, StreamId id)
    : key_(split(seed.value)),
      id_lo_(static_cast<std::uint32_t>(id.value)),
      id_hi_(static_cast<std::uint32_t>(id.value >> 32)) {}

void Stream::refill() {
  std::array<PhiloxBlock, kBlocks> counters;
  for (std::size_t i = 0; i < counters.size(); ++i) {
    const std::uint64_t block = next_block_ + i;
    counters[i] = {static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32), id_lo_,
                   id_hi_};
  }
  const auto blocks = philox_rounds(counters, key_);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    words_[2 * i] = join(blocks[i][0], blocks[i][1]);
    words_[2 * i + 1] = join(blocks[i][2], blocks[i][3]);
  }
  next_block_ += kBlocks;
  used_ = 0;
}

double Stream::normal() {
  for (;;) {
    // One word gives both the layer (its low 7 bits) and the abscissa (its top 53 bits).
    const std::uint64_t w = next_word();
    const std::size_t layer = w & (kLayers - 1);
    const double u = 2 * to_uniform(w) - 1;
    if (std::fabs(u) < kZiggurat.ratio[layer]) return u * kZiggurat.x[layer];  // in a rectangle
    if (layer == 0) return tail(u < 0);
    if (in_wedge(layer, u * kZiggurat.x[layer])) return u * kZiggurat.x[layer];
  }
}

double Stream::tail(bool negative) {  // beyond R, by Marsaglia's (1964) method
  double x = 0, y = 0;
  do {
    x = portable_log(uniform()) / kZigR;
    y = portable_log(uniform());
  } while (-2 * y < x * x);
  return negative ? x - kZigR : kZigR - x;
}

bool Stream::in_wedge(std::size_t layer, double x) {  // under the density, between two layers?
  const double outer = kZiggurat.x[layer], inner = kZiggurat.x[layer + 1];
  const double f0 = portable_exp(-0.5 * (outer * outer - x * x));
  const double f1 = portable_exp(-0.5 * (inner * inner - x * x));
  return f1 + uniform() * (f0 - f1) < 1.0;
}

}  // namespace sharp::random
