#pragma once
// The 1819A listings of avionics-1819/, embedded at build time (embed.cmake), so that a program can
// be assembled in memory (assembler::Options::memory_files) wherever the binary runs.
#include <span>

#include "harness/routine.hpp"

namespace sharp::avionics_1819 {

// Every .s file of avionics-1819/ with its text, named as in the folder ("latint.s"), in the order
// the build assembles them: by name.
std::span<const harness::Source> sources();

}  // namespace sharp::avionics_1819
