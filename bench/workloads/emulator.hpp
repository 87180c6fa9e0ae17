#pragma once
// Benchmark workloads (docs/benchmarks.md) shared by the Google Benchmark programs in bench/ and by
// `sharp bench` (toolkit/cli/bench.cpp), so that both time exactly the same work: the emulator.
#include <cstdint>

#include "emu/machine.hpp"
#include "image/image.hpp"

namespace sharp::bench {

// A control-law-like 1819A program that never stops: a counted BJP loop over a 64-word table of
// indexed loads, a multiply and a divide by a scale constant, adds, stores, sign tests with
// conditional jumps, and a return-jump call to a rate limiter per pass; about 1 in 8 instructions
// multiplies or divides.
image::Image emulator_mix();

struct EmulatorInstrumentation {
  bool history = false;    // the last 1024 instructions kept
  bool profiling = false;  // per-routine statistics
};

class EmulatorMix {
 public:
  explicit EmulatorMix(EmulatorInstrumentation instrumentation = {});
  // Executes `instructions` more of the mix and gives the number executed (sharp::Error if the
  // program stopped, which would mean the emulator is broken).
  std::uint64_t run(std::uint64_t instructions);
  const emu::Machine& machine() const { return machine_; }

 private:
  emu::Machine machine_;
};

}  // namespace sharp::bench
