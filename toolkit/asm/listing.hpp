#pragma once
// The one listing printer, shared by the assembler and the disassembler, in the columns of the
// report's Fig. 2.2:
//   1 2340 00 0000 LATINT   0'0        LATERAL INTEGRATOR LOAD
//   bank, octal address in the bank, function code, operand field, then the source line
// followed by the symbol table and the core-size summary (per routine and per bank).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"
#include "isa/machine.hpp"

namespace sharp::assembler {

struct ListingLine {
  std::optional<std::uint32_t> address;  // absolute; absent for lines that place no word
  std::optional<word::Word> word;        // absent for blank, comment and directive lines, and RES
  std::string text;                      // the source line printed after the columns
};

// Source text in the assembler's columns: label in column 1, statement in column 10, comment in
// column 30 (each at least one blank after the previous field).
std::string source_text(std::string_view label, std::string_view statement, std::string_view comment);

// The columns before the source text; blank where the line has no address or word.
std::string listing_columns(const ListingLine& line, const isa::MachineConfig& machine);

void print_lines(std::ostream& out, std::span<const ListingLine> lines,
                 const isa::MachineConfig& machine);
void print_source(std::ostream& out, std::span<const ListingLine> lines);  // text only
void print_symbols(std::ostream& out, const image::Image& image);

struct CoreSize {
  struct Bank {
    std::uint32_t bank = 0;
    image::WordCounts words;
    std::uint32_t capacity = 0;
  };
  std::vector<image::Routine> routines;
  image::WordCounts outside;  // words in no routine (constant pools, common data)
  std::vector<Bank> banks;    // the banks that hold words
  std::uint32_t memory_words = 0;
};

CoreSize core_size(const image::Image& image, const isa::MachineConfig& machine);
void print_core_size(std::ostream& out, const CoreSize& size);

// Lines, symbol table and core-size summary.
void print_listing(std::ostream& out, std::span<const ListingLine> lines, const image::Image& image,
                   const isa::MachineConfig& machine);

}  // namespace sharp::assembler
