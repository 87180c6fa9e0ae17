#pragma once
// From a memory image back to the assembler's source and listing form, through the one
// instruction table. The source it writes assembles to the same words, kinds, symbols and
// routines (tests/asm checks this for every listing in the tree).

#include <cstdint>
#include <string>
#include <vector>

#include "asm/listing.hpp"
#include "image/image.hpp"
#include "isa/machine.hpp"

namespace sharp::assembler {

// One word as a statement, e.g. "STRAL'DZG5", "ADDALK'-1800", "CPAL" or "0'0": the instruction it
// encodes when it is at `address`, with memory operands named by `image`'s symbols where one
// matches (pass null for plain octal addresses). Words that no table entry can express are
// written as numeric F'Y words.
std::string statement_text(word::Word w, std::uint32_t address, const image::Image* image,
                           const isa::MachineConfig& machine);

// The whole image as listing lines: equates first, then BANK, ORG and ROUTINE directives and one
// line per word, labelled by the symbols, with constants and data as CON and DATA words.
std::vector<ListingLine> disassemble(const image::Image& image, const isa::MachineConfig& machine);

}  // namespace sharp::assembler
