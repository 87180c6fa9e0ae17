#pragma once
// The routines the emulator attributes time to: those of the image's routine table, and any other
// address an RJP or IRJP enters (named by its symbol, else "R" and its octal address). Index 0 is
// the words outside every routine.

#include <cstdint>
#include <string>
#include <vector>

namespace sharp::emu {

struct RoutineStats {
  std::string name;
  std::uint32_t entry = 0;
  std::uint32_t last = 0;  // inclusive
  bool discovered = false;  // known from an RJP target rather than the image's routine table
  std::uint64_t calls = 0;
  std::uint64_t instructions = 0;
  std::uint64_t ref_us = 0;  // time on its own words (self time), in reference microseconds
};

inline constexpr std::uint16_t kNoRoutine = 0;
inline constexpr const char* kNoRoutineName = "(no routine)";

}  // namespace sharp::emu
