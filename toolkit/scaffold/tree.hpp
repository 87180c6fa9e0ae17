#pragma once
// The SHARP source tree as `sharp new-routine` reads it: the STL cells of every stl*.def table, the
// labels of the 1819A listings, STLEXC's calls and the ORGs of each bank. Read from the files, not
// from the binary's tables, so that routines added since the last build are seen.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sharp::scaffold {

// One STL_CELL, STL_ARRAY or STL_ALIAS line (an alias takes its target's scale and unit).
struct TreeCell {
  std::string name, label;
  int first = 0, count = 1;
  std::string num, den, unit;  // as the .def spells them
  bool array = false;
  std::string file;  // which .def, for messages
};

class SourceTree {
 public:
  // Reads ROOT; a sharp::Error when ROOT is not a SHARP tree.
  explicit SourceTree(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  std::string read(std::string_view relative) const;
  bool exists(std::string_view relative) const;

  const TreeCell* cell(std::string_view name) const;
  const TreeCell* covering(int number) const;
  // An STL label, or a label of any listing: the 1819A symbols a new one must not repeat.
  std::optional<std::string> label_owner(std::string_view label) const;
  // The routines avionics-1819/stlexc.s calls, in order.
  const std::vector<std::string>& frame() const { return frame_; }
  // The listings of avionics-1819/, relative to the root, in the order the build assembles them.
  const std::vector<std::string>& listings() const { return listings_; }
  // The STL common's 1819A labels, each equated to its cell number: an include the listings
  // assemble with wherever the words land, without the binary's (possibly older) table.
  std::string stl_equates() const;

 private:
  std::filesystem::path root_;
  std::vector<TreeCell> cells_;
  std::map<std::string, std::string, std::less<>> labels_;  // label -> file
  std::vector<std::string> frame_;
  std::vector<std::string> listings_;
};

// The SHARP tree holding `start` (start itself or a parent), if any.
std::optional<std::filesystem::path> find_root(const std::filesystem::path& start);

}  // namespace sharp::scaffold
