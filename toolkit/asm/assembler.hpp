#pragma once
// The two-pass 1819A assembler (docs/assembler.md). Pass 1 places every statement and defines the
// symbols; pass 2 encodes the words through the one instruction table (isa::find / isa::encode).
// Every fault is collected with its file:line:column, so one bad line does not hide the others;
// assembly fails with all of them at the end.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "asm/listing.hpp"
#include "image/image.hpp"
#include "isa/machine.hpp"
#include "support/error.hpp"

namespace sharp::assembler {

struct Options {
  isa::MachineConfig machine;
  std::vector<std::filesystem::path> include_dirs;  // searched after the including file's folder
  // Sources by path that are read from here instead of the disk (tests, generated includes).
  std::map<std::filesystem::path, std::string> memory_files;
};

struct Assembly {
  image::Image image;
  std::vector<ListingLine> listing;  // every source line, in order, includes expanded
};

// All the faults of one assembly, in source order.
class AssemblyError : public Error {
 public:
  explicit AssemblyError(std::vector<SourceError> diagnostics);
  const std::vector<SourceError>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<SourceError> diagnostics_;
};

// Assembles the files, in order, as one program with one symbol table.
// Throws AssemblyError if any line is wrong, sharp::Error for an unusable machine configuration.
Assembly assemble(const std::vector<std::filesystem::path>& files, const Options& options = {});

}  // namespace sharp::assembler
