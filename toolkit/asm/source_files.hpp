#pragma once
// Reads the source files of one assembly into one sequence of lines, with every INCLUDE'PATH
// replaced by the lines of the file it names (searched next to the including file, then in the
// include directories). Each file read gets its own instance number, so the assembler can end a
// routine where the source moves to another file.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "asm/syntax.hpp"
#include "support/error.hpp"

namespace sharp::assembler {

struct SourceLine {
  SourcePos pos;                    // column 0
  std::string text;                 // without the line terminator
  int file_instance = 0;
  std::optional<SplitLine> fields;  // absent when the line could not be split (a diagnostic says why)
};

// A fault, and the index of the line it belongs to (diagnostics are reported in line order).
struct Diagnostic {
  std::size_t line = 0;
  SourceError error;
};

struct SourceSet {
  std::vector<SourceLine> lines;
  std::vector<Diagnostic> diagnostics;
};

struct SourceOptions {
  std::vector<std::filesystem::path> include_dirs;
  const std::map<std::filesystem::path, std::string>* memory_files = nullptr;
};

SourceSet read_sources(const std::vector<std::filesystem::path>& files, const SourceOptions& options);

}  // namespace sharp::assembler
