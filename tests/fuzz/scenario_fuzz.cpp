// Any text is a scenario or a SourceError with a position inside the text, never a crash; and a
// scenario read is written back (sharp convert) to text that reads again to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "harness/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sharp::harness::Scenario scenario;
  try {
    scenario = sharp::harness::parse_scenario(text, "fuzz.toml");
  } catch (const sharp::SourceError& e) {
    if (e.pos().line < 1 || e.pos().column < 1) std::abort();  // every fault has its place
    return 0;
  }
  const std::string written = sharp::harness::write_scenario(scenario);
  try {
    const std::string again = sharp::harness::write_scenario(sharp::harness::parse_scenario(written, "written.toml"));
    if (again != written) {
      std::fprintf(stderr, "written:\n%s\nread and written again:\n%s\n", written.c_str(), again.c_str());
      std::abort();
    }
  } catch (const sharp::SourceError& e) {
    std::fprintf(stderr, "written:\n%s\ndoes not read: %s\n", written.c_str(), e.what());
    std::abort();  // what the writer writes, the reader reads
  }
  return 0;
}
