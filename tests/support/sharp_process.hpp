#pragma once
// Running the built `sharp` as a user does, in a scratch folder of the test's own, and finding the
// source tree. SHARP_SOURCE_DIR and SHARP_BINARY are compiled in by sharp_cli_test() in
// tests/CMakeLists.txt.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

namespace sharp::test {

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(SHARP_SOURCE_DIR) / relative;
}
inline std::filesystem::path sharp_binary() { return SHARP_BINARY; }

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What one run of the command printed, and how it ended.
struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A folder of the test's own (CTest runs test cases in parallel), removed afterwards.
class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / fmt::format("sharp-{}-{}", name, getpid())) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~Scratch() { std::filesystem::remove_all(dir_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  // `sharp ARGS`, with `input` on its standard input.
  Run sharp(const std::string& args, const std::string& input = "") const {
    const auto in = write("stdin", input);
    const std::string command =
        fmt::format("'{}' {} <'{}' >'{}' 2>'{}'", sharp_binary().string(), args, in.string(),
                    path("stdout").string(), path("stderr").string());
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(path("stdout")),
            read_file(path("stderr"))};
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace sharp::test
