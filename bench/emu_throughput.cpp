// Emulated instructions per second on a long-running realistic mix (issue 3's performance goal:
// at least 200 million per second on one core with tracing off), and what history and per-routine
// profiling cost when turned on.
//
// The program is a control-law-like loop over a 64-word table: indexed loads, a multiply and a
// divide by a scale constant, adds, stores, sign tests with conditional jumps, a counted BJP loop
// and a return-jump call per pass; about 1 in 8 instructions multiplies or divides.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string_view>

#include "emu/machine.hpp"
#include "isa/isa.hpp"

namespace {

using sharp::word::Word;

constexpr std::uint32_t kCode = 01000;
constexpr std::uint32_t kSub = 01100;
constexpr std::uint32_t kTable = 02000;  // 64 inputs
constexpr std::uint32_t kOut = 02100;    // 64 outputs
constexpr std::uint32_t kGain = 02200;
constexpr std::uint32_t kScale = 02201;
constexpr std::uint32_t kSum = 02202;
constexpr std::uint32_t kBias = 02203;
constexpr std::uint64_t kInstructionsPerRun = 10'000'000;

class Program {
 public:
  Program() : next_(kCode) {}
  Program& at(std::uint32_t a) {
    next_ = a;
    return *this;
  }
  Program& emit(std::string_view mnemonic, unsigned field = 0) {
    image_.words[next_++] = sharp::isa::encode(*sharp::isa::find(mnemonic), field);
    return *this;
  }
  Program& data(std::int64_t v) {
    image_.words[next_++] = *Word::from_int(v);
    return *this;
  }
  std::uint32_t here() const { return next_; }
  sharp::image::Image& image() { return image_; }

 private:
  sharp::image::Image image_;
  std::uint32_t next_;
};

sharp::image::Image mix() {
  Program p;
  const std::uint32_t outer = kCode;
  p.emit("ENTBK", 63);
  const std::uint32_t inner = p.here();
  p.emit("ENTALB", kTable).emit("MULAL", kGain).emit("DIVAL", kScale).emit("ADDAL", kSum);
  p.emit("STRAL", kSum).emit("JPALP", p.here() + 2).emit("CPAL");
  p.emit("ADDALK", *sharp::word::constant_field(-1800)).emit("JPALNG", p.here() + 2).emit("STRZ", kSum);
  p.emit("ENTALB", kTable).emit("SUBAL", kBias).emit("STRALB", kOut).emit("BJP", inner);
  p.emit("RJP", kSub).emit("JP", outer);
  // The called routine: a rate limit on the sum.
  p.at(kSub).data(0).emit("ENTAL", kSum).emit("JPALP", kSub + 4).emit("CPAL");
  p.emit("ADDAL", kBias).emit("STRAL", kBias).emit("IJP", kSub);
  p.at(kTable);
  for (int i = 0; i < 64; ++i) p.data((i * 997) % 4001 - 2000);
  p.at(kGain).data(523).data(1000).data(0).data(17);
  p.image().routines.push_back({"MAIN", kCode, kSub - 1});
  p.image().routines.push_back({"LIMIT", kSub, kSub + 6});
  return p.image();
}

void run_mix(benchmark::State& state, bool history, bool profiling) {
  sharp::emu::Machine m;
  m.load(mix());
  m.set_p(kCode);
  if (history) m.set_history(1024);
  m.set_profiling(profiling);
  std::uint64_t executed = 0;
  for (auto _ : state) {
    const std::uint64_t before = m.instructions();
    if (m.run({.instructions = kInstructionsPerRun}) != sharp::emu::Stop::limit) {
      state.SkipWithError("the benchmark program stopped");
      break;
    }
    executed += m.instructions() - before;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(executed));
  state.counters["emulated_us_per_instruction"] =
      m.micros() / static_cast<double>(m.instructions());
}

void BM_Emulator(benchmark::State& state) { run_mix(state, false, false); }
void BM_EmulatorHistory(benchmark::State& state) { run_mix(state, true, false); }
void BM_EmulatorProfiling(benchmark::State& state) { run_mix(state, false, true); }
void BM_EmulatorHistoryAndProfiling(benchmark::State& state) { run_mix(state, true, true); }

}  // namespace

BENCHMARK(BM_Emulator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorHistory)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorProfiling)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmulatorHistoryAndProfiling)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
