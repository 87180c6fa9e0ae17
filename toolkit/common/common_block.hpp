#pragma once
// The one description of a FORTRAN common block that the three forms of a routine share
// (docs/stl.md): every named cell with its FORTRAN index, its scale (counts per physical unit), its
// 1819A symbol and absolute address. From it come the typed NEWFI cells, the float form's physical
// values (to_physical / to_word), and the 1819A include of EQUs the listings assemble with, so the
// three cannot disagree about where a variable lives or what its counts mean.
//
// A block is validated when it is built: a description that names a cell twice, overlaps cells,
// leaves the block, or puts two cells at one address is a sharp::Error, never a silent choice.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fixed/trace.hpp"
#include "isa/machine.hpp"
#include "word/word.hpp"

namespace sharp::common {

// One named cell, array or alias. The string views must outlive the block (the .def tables'
// literals do).
struct CellSpec {
  std::string_view name;   // the FORTRAN name (IPHCOM)
  std::string_view label;  // the 1819A symbol (PHICOM); empty: the name without its leading I
  int cell = 0;            // FORTRAN index, 1-based; an array's first element
  int count = 1;           // an array when > 1
  std::intmax_t scale_num = 1, scale_den = 1;  // counts per unit
  std::string_view unit;
  bool scale_known = true;     // false: the sources list the cell but give no scale (unit "counts")
  std::uint32_t address = 0;   // absolute 1819A address of the first word; 0 in a description: allocate
  bool address_from_report = false;
  std::string_view description, evidence;
  const fixed::CellInfo* info = nullptr;  // the typed NEWFI descriptor
  // An alias is EQUIVALENCE (NAME, TARGET(index)), or with index 0 another name of the scalar
  // TARGET. The block gives an alias the cell, scale and description of what it names.
  std::string_view alias_of;
  int alias_index = 0;

  bool is_array() const { return count > 1; }
  bool is_alias() const { return !alias_of.empty(); }
  double lsb() const;  // the physical value of one count
};

// Offsets first..last of a bank, both included.
struct Window {
  std::uint32_t first = 0, last = 0;
  bool holds(std::uint32_t offset) const { return offset >= first && offset <= last; }
};

// Where cells without an address from the sources are placed: first fit, in cell-number order, in
// the windows of one bank, in their order. The second window of the STL block was taken from free
// code space in bank 1 when the navigation cells outgrew the first (docs/stl.md).
struct AddressPlan {
  std::uint32_t bank = 1;
  std::vector<Window> windows{{0100, 02337}, {06200, 06377}};
  std::uint32_t bank_words = isa::MachineConfig{}.bank_words;
  std::uint32_t memory_words = isa::MachineConfig{}.memory_words;
};

// How the block is declared and where its description comes from, for the generated include.
struct Declaration {
  std::string array = "IA";  // COMMON /STL/ IA(1600): the FORTRAN array that indexes the cells
  std::string origin;        // what generated the include and from what: header lines ('\n' apart)
};

class CommonBlock {
 public:
  CommonBlock(std::string name, std::size_t size, std::vector<CellSpec> cells, AddressPlan plan = {},
              Declaration declaration = {});

  std::string_view name() const { return name_; }
  std::size_t size() const { return size_; }
  const AddressPlan& plan() const { return plan_; }
  const Declaration& declaration() const { return declaration_; }

  std::span<const CellSpec> cells() const { return cells_; }      // sorted by cell number
  std::span<const CellSpec> aliases() const { return aliases_; }  // sorted by cell number, then name
  // Everything, as the tables list it: in cell order, each alias after the cell or array it names.
  std::vector<const CellSpec*> listing_order() const;

  // By FORTRAN name ("IPHCOM"), alias ("IDZG5"), element ("IDZG(5)": the array's spec) or 1819A
  // label ("PHICOM"); null when there is none.
  const CellSpec* find(std::string_view name) const;
  // The cell or array whose cells include `cell`, or null.
  const CellSpec* covering(int cell) const;

  // The absolute address of any covered cell number; sharp::Error for a cell no spec covers.
  std::uint32_t address(int cell) const;
  // A word of `cell` in physical units, by its covering spec's scale (unknown scales read counts).
  double to_physical(int cell, word::Word w) const;
  // The word for a physical value: rounded to the nearest count (halves away from zero), saturated
  // at +-kWordMax (and *saturated set, when given). A NaN is a sharp::Error.
  word::Word to_word(int cell, double physical, bool* saturated = nullptr) const;

  // The 1819A include: a comment header, then one EQU per cell, array (its first word) and alias.
  std::string assembler_include() const;

 private:
  const CellSpec& covering_or_throw(int cell) const;
  // Lookups hold positions, not pointers, so that a copy of the block is whole: the cells, then
  // the aliases.
  const CellSpec* at(std::size_t position) const;
  const CellSpec* lookup(const std::unordered_map<std::string_view, std::size_t>& index, std::string_view key) const;

  std::string name_;
  std::size_t size_;
  AddressPlan plan_;
  Declaration declaration_;
  std::vector<CellSpec> cells_;
  std::vector<CellSpec> aliases_;
  std::unordered_map<std::string_view, std::size_t> by_name_;  // names and aliases
  std::unordered_map<std::string_view, std::size_t> by_label_;
  // cell number -> index into cells_ of the spec covering it, or -1: covering() is on every
  // scaling of the closed loop's hot path.
  std::vector<std::int32_t> covering_;
};

// How the tables print a spec: IPHCOM, IDZG(14) for an array, IDZG5=IDZG(5) or IDELSC=IDLACS for an
// alias; and its scale as a ratio, 360 or 41253/2.
std::string display_name(const CellSpec& spec);
std::string scale_ratio(const CellSpec& spec);

// The 1819A symbol of a FORTRAN name by the report's rule (§3: "labels in SHARP differ from those in
// STOLAND in that they begin with I"): the name without its leading I.
std::string_view default_label(std::string_view fortran_name);

}  // namespace sharp::common
