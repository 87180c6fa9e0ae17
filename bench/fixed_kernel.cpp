// The cost of the NEWFI types on a small control law: a PI pitch-attitude loop with limiters, run
// over an array of inputs (1) in raw int32_t, (2) as hand-written toolkit/word calls, (3) with the
// untraced policy, (4) with the recording policy (overflow records, ranges, op counts). The goal is
// (3) within 1.5x of (1); (3) against (2) is the cost of the types themselves. Every form keeps the
// routine's state in a local, raw int32_t in a struct, the others in a common block of 8 words, so
// the compiler may keep it in registers alike. Before timing, main() checks that all forms compute
// the same elevator commands.
#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <ratio>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include "fixed/fixed.hpp"

namespace {

namespace fx = sharp::fixed;
namespace unit = sharp::fixed::unit;
using namespace fx::literals;
using sharp::word::Word;

using Angle = fx::Scaled<std::ratio<360>, unit::deg>;   // Appendix B: degrees x 360
using Gain = fx::Scaled<std::ratio<1000>, unit::one>;
// IDELCS, Appendix B-1: the 8400 multiplies by 0.01654 to get degrees of elevator.
using ElevatorScale = std::ratio<50000, 827>;
using Elevator = fx::Scaled<ElevatorScale, unit::deg>;

constexpr fx::Cell<Angle> kITHCMD{"ITHCMD", 1};
constexpr fx::Cell<Angle> kITHETA{"ITHETA", 2};
constexpr fx::Cell<Angle> kIINTG{"IINTG", 3};
constexpr fx::Cell<Elevator> kIDELCS{"IDELCS", 4};
constexpr fx::Routine kPitch{"PITCH"};

constexpr std::int32_t kKp = 2500;        // deg of elevator per deg of error, x 1000
constexpr std::int32_t kKi = 150;         // per frame, x 1000
constexpr std::int32_t kIntLimit = 3600;  // 10 deg
constexpr std::int32_t kCmdLimit = 7200;  // 20 deg

template <fx::policy P>
struct PitchCells {
  explicit PitchCells(fx::CellBlock block)
      : ITHCMD(fx::bind<P>(kITHCMD, block)), ITHETA(fx::bind<P>(kITHETA, block)),
        IINTG(fx::bind<P>(kIINTG, block)), IDELCS(fx::bind<P>(kIDELCS, block)) {}
  fx::Variable<Angle::with_policy<P>> ITHCMD, ITHETA, IINTG;
  fx::Variable<Elevator::with_policy<P>> IDELCS;
};

template <fx::policy P>
void pitch(PitchCells<P>& v) {
  using A = Angle::with_policy<P>;
  constexpr auto KP = Gain::with_policy<P>::template from_counts<kKp>();
  constexpr auto KI = Gain::with_policy<P>::template from_counts<kKi>();
  constexpr auto INTLIM = A::template from_counts<kIntLimit>();
  constexpr auto CMDLIM = A::template from_counts<kCmdLimit>();
  const fx::RoutineScope<P> routine{kPitch};

  const A err = v.ITHCMD - v.ITHETA;
  v.IINTG = v.IINTG + (err * KI) / 1000_c;
  if (v.IINTG > INTLIM) v.IINTG = INTLIM;
  else if (v.IINTG < -INTLIM) v.IINTG = -INTLIM;
  A cmd = (err * KP) / 1000_c + v.IINTG;
  if (cmd > CMDLIM) cmd = CMDLIM;
  else if (cmd < -CMDLIM) cmd = -CMDLIM;
  v.IDELCS = fx::rescale<ElevatorScale>(cmd);
}

struct RawPitch {
  std::int32_t ithcmd, itheta, iintg, idelcs;
};

// The same law in host integers; C++ division truncates toward zero, as DIVA does.
void pitch_raw(RawPitch& s) {
  const std::int32_t err = s.ithcmd - s.itheta;
  s.iintg = s.iintg + err * kKi / 1000;
  if (s.iintg > kIntLimit) s.iintg = kIntLimit;
  else if (s.iintg < -kIntLimit) s.iintg = -kIntLimit;
  std::int32_t cmd = err * kKp / 1000 + s.iintg;
  if (cmd > kCmdLimit) cmd = kCmdLimit;
  else if (cmd < -kCmdLimit) cmd = -kCmdLimit;
  s.idelcs = cmd * 1250 / 7443;  // 50000/827 per deg from 360 per deg
}

// Attitude commands stepping every 200 frames within +-30 deg, the attitude following with lag.
struct Inputs {
  std::vector<std::int32_t> cmd, theta;
  std::vector<Word> cmd_words, theta_words;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    constexpr std::size_t kFrames = 4096;
    Inputs r;
    std::mt19937_64 rng(0x50'17C4'0000ull);
    std::int32_t cmd = 0, theta = 0;
    for (std::size_t i = 0; i < kFrames; ++i) {
      if (i % 200 == 0) cmd = static_cast<std::int32_t>(rng() % 21601) - 10800;
      theta += (cmd - theta) / 16 + static_cast<std::int32_t>(rng() % 61) - 30;
      r.cmd.push_back(cmd);
      r.theta.push_back(theta);
      r.cmd_words.push_back(*Word::from_int(cmd));
      r.theta_words.push_back(*Word::from_int(theta));
    }
    return r;
  }();
  return in;
}

void run_raw(std::span<std::int32_t> out) {
  const Inputs& in = inputs();
  RawPitch s{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    s.ithcmd = in.cmd[i];
    s.itheta = in.theta[i];
    pitch_raw(s);
    out[i] = s.idelcs;
  }
}

// The same law as hand-written toolkit/word calls on machine words (a product kept as sign and
// magnitude for its divide, as NEWFI's Wide keeps it): the floor for anything that computes with the
// machine's arithmetic. The untraced NEWFI matching it shows the types are free.
void run_word_calls(std::span<Word> out) {
  namespace w = sharp::word;
  const Inputs& in = inputs();
  const Word ki = *Word::from_int(kKi), kp = *Word::from_int(kKp), k1000 = *Word::from_int(1000);
  const Word int_limit = *Word::from_int(kIntLimit), cmd_limit = *Word::from_int(kCmdLimit);
  const Word k1250 = *Word::from_int(1250), k7443 = *Word::from_int(7443);
  std::array<Word, 8> ia{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    ia[0] = in.cmd_words[i];
    ia[1] = in.theta_words[i];
    const Word err = w::subtract(ia[0], ia[1]).value;
    ia[2] = w::add(ia[2], w::divide(w::product(err, ki), k1000).quotient()).value;
    if (ia[2].value() > int_limit.value()) ia[2] = int_limit;
    else if (ia[2].value() < -int_limit.value()) ia[2] = w::complement(int_limit);
    Word cmd = w::add(w::divide(w::product(err, kp), k1000).quotient(), ia[2]).value;
    if (cmd.value() > cmd_limit.value()) cmd = cmd_limit;
    else if (cmd.value() < -cmd_limit.value()) cmd = w::complement(cmd_limit);
    ia[3] = w::divide(w::product(cmd, k1250), k7443).quotient();
    out[i] = ia[3];
  }
}

template <fx::policy P>
void run_newfi(std::span<Word> out) {
  const Inputs& in = inputs();
  std::array<Word, 8> block{};
  PitchCells<P> v(block);
  for (std::size_t i = 0; i < out.size(); ++i) {
    v.ITHCMD.set_word(in.cmd_words[i]);
    v.ITHETA.set_word(in.theta_words[i]);
    pitch(v);
    out[i] = v.IDELCS.word();
  }
}

bool forms_agree() {
  const std::size_t n = inputs().cmd.size();
  std::vector<std::int32_t> raw(n);
  std::vector<Word> calls(n), plain(n), recorded(n);
  run_raw(raw);
  run_word_calls(calls);
  run_newfi<fx::untraced>(plain);
  fx::Context ctx;
  const fx::Scope scope(ctx);
  run_newfi<fx::recording>(recorded);
  for (std::size_t i = 0; i < n; ++i) {
    if (calls[i].value() != raw[i] || plain[i].value() != raw[i] || recorded[i].value() != raw[i]) {
      std::fprintf(stderr, "fixed_kernel: frame %zu: raw %d, word calls %d, untraced %d, recording %d\n", i,
                   raw[i], calls[i].value(), plain[i].value(), recorded[i].value());
      return false;
    }
  }
  if (ctx.overflow_count() != 0) {
    std::fprintf(stderr, "fixed_kernel: the kernel overflowed:\n%s", ctx.overflow_report().c_str());
    return false;
  }
  std::printf("fixed_kernel: the four forms agree on %zu frames\n%s%s", n,
              ctx.range_report().c_str(), ctx.count_report().c_str());
  return true;
}

void BM_raw_int32(benchmark::State& state) {
  std::vector<std::int32_t> out(inputs().cmd.size());
  for (auto _ : state) {
    run_raw(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

void BM_word_calls(benchmark::State& state) {
  std::vector<Word> out(inputs().cmd.size());
  for (auto _ : state) {
    run_word_calls(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

void BM_newfi_untraced(benchmark::State& state) {
  std::vector<Word> out(inputs().cmd.size());
  for (auto _ : state) {
    run_newfi<fx::untraced>(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

void BM_newfi_recording(benchmark::State& state) {
  std::vector<Word> out(inputs().cmd.size());
  fx::Context ctx;
  const fx::Scope scope(ctx);
  for (auto _ : state) {
    run_newfi<fx::recording>(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

}  // namespace

BENCHMARK(BM_raw_int32);
BENCHMARK(BM_word_calls);
BENCHMARK(BM_newfi_untraced);
BENCHMARK(BM_newfi_recording);

int main(int argc, char** argv) {
  if (!forms_agree()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
