#include "bench/workloads/emulator.hpp"

#include <string_view>

#include <fmt/format.h>

#include "isa/isa.hpp"
#include "support/error.hpp"

namespace sharp::bench {

namespace {

using word::Word;

constexpr std::uint32_t kCode = 01000;
constexpr std::uint32_t kSub = 01100;
constexpr std::uint32_t kTable = 02000;  // 64 inputs
constexpr std::uint32_t kOut = 02100;    // 64 outputs
constexpr std::uint32_t kGain = 02200;
constexpr std::uint32_t kScale = 02201;
constexpr std::uint32_t kSum = 02202;
constexpr std::uint32_t kBias = 02203;

// Builds an image word by word, by mnemonic.
class ImageWriter {
 public:
  ImageWriter& at(std::uint32_t a) {
    next_ = a;
    return *this;
  }
  ImageWriter& emit(std::string_view mnemonic, unsigned field = 0) {
    image_.words[next_++] = isa::encode(*isa::find(mnemonic), field);
    return *this;
  }
  ImageWriter& data(std::int64_t v) {
    image_.words[next_++] = *Word::from_int(v);
    return *this;
  }
  std::uint32_t here() const { return next_; }
  image::Image& image() { return image_; }

 private:
  image::Image image_;
  std::uint32_t next_ = kCode;
};

}  // namespace

image::Image emulator_mix() {
  ImageWriter p;
  const std::uint32_t outer = kCode;
  p.emit("ENTBK", 63);
  const std::uint32_t inner = p.here();
  p.emit("ENTALB", kTable).emit("MULAL", kGain).emit("DIVAL", kScale).emit("ADDAL", kSum);
  p.emit("STRAL", kSum).emit("JPALP", p.here() + 2).emit("CPAL");
  p.emit("ADDALK", *word::constant_field(-1800)).emit("JPALNG", p.here() + 2).emit("STRZ", kSum);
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

EmulatorMix::EmulatorMix(EmulatorInstrumentation instrumentation) {
  machine_.load(emulator_mix());
  machine_.set_p(kCode);
  if (instrumentation.history) machine_.set_history(1024);
  machine_.set_profiling(instrumentation.profiling);
}

std::uint64_t EmulatorMix::run(std::uint64_t instructions) {
  const std::uint64_t before = machine_.instructions();
  const emu::Stop stop = machine_.run({.instructions = instructions});
  if (stop != emu::Stop::limit)
    throw Error(fmt::format("the benchmark's 1819A program stopped: {}", emu::stop_name(stop)));
  return machine_.instructions() - before;
}

}  // namespace sharp::bench
