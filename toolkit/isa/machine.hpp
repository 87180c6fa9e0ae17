#pragma once
// The configurable facts of the 1819A that the report does not give (docs/isa.md): defaults are the
// UNIVAC 1219 values. The assembler's core-size summary, the emulator and the budget studies all take
// their memory layout and timing from one MachineConfig.

#include <cstdint>
#include <vector>

#include "isa/isa.hpp"

namespace sharp::isa {

// A read-only (NDRO) block of memory: writes to it fault in the emulator.
struct AddressRange {
  std::uint32_t first = 0;
  std::uint32_t last = 0;  // inclusive
  bool contains(std::uint32_t a) const { return a >= first && a <= last; }
  bool operator==(const AddressRange&) const = default;
};

struct MachineConfig {
  std::uint32_t bank_words = 4096;   // one 12-bit y window, as in the 1219
  std::uint32_t memory_words = 8 * 4096;  // banks 0..7, as the report numbers them
  std::vector<AddressRange> ndro;    // none by default; the report names blocks of 128, 1024, 2048
  double cycle_micros = kReferenceCycleMicros;  // memory cycle; instruction times scale with it
  bool adda_plus_one = false;        // the InfoAge 1219's ADDA +1 quirk (off for the 1819A)

  std::uint32_t banks() const { return (memory_words + bank_words - 1) / bank_words; }
  double micros(const Instruction& in, unsigned k) const {
    return reference_micros(in, k) * (cycle_micros / kReferenceCycleMicros);
  }
  bool operator==(const MachineConfig&) const = default;
};

}  // namespace sharp::isa
