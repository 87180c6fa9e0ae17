#pragma once
// Where the tests find the source tree and the built `sharp` (compiled in by tests/asm/CMakeLists.txt).
#include <filesystem>
#include <string>

namespace sharp::test {

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(SHARP_SOURCE_DIR) / relative;
}
inline std::filesystem::path sharp_binary() { return SHARP_BINARY; }

}  // namespace sharp::test
