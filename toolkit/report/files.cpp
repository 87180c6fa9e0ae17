#include "report/files.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "support/error.hpp"

namespace sharp::report {

void write_files(const std::filesystem::path& dir, const std::vector<File>& files) {
  for (const auto& [name, content] : files) {
    const auto path = dir / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (out) out.write(content.data(), std::streamsize(content.size()));
    if (out) out.close();
    if (!out) throw Error(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  }
}

}  // namespace sharp::report
