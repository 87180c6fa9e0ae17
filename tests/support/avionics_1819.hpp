#pragma once
// Assembling avionics-1819/ as the build does: its listings INCLUDE'stl.inc, which the build
// generates from the one STL table (docs/stl.md). In memory the include is stl::assembler_include();
// for `sharp asm` run by a test it is written by `sharp stl --include` into the test's scratch folder.
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "asm/assembler.hpp"
#include "avionics-fixed/stl.hpp"
#include "tests/support/sharp_process.hpp"

namespace sharp::test {

inline assembler::Options avionics_1819_options() {
  assembler::Options options;
  options.memory_files["stl.inc"] = stl::assembler_include();
  return options;
}

// Writes stl.inc into `scratch` with `sharp stl --include` and gives the `-I` argument for it.
inline std::string stl_include_argument(const Scratch& scratch) {
  const Run r = scratch.sharp(fmt::format("stl --include '{}'", scratch.path("stl.inc").string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return fmt::format("-I '{}'", scratch.path("").string());
}

}  // namespace sharp::test
