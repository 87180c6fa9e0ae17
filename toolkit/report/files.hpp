#pragma once
// Writing the report's files: every failure is a sharp::Error that names the path.

#include <filesystem>
#include <string>
#include <vector>

namespace sharp::report {

struct File {
  std::string name;  // in the report folder
  std::string content;
};

void write_files(const std::filesystem::path& dir, const std::vector<File>& files);

}  // namespace sharp::report
