#include "scaffold/tree.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "support/error.hpp"

namespace sharp::scaffold {
namespace {

namespace fs = std::filesystem;

// What marks a SHARP tree: the executive's listing and the table new cells go in.
constexpr std::string_view kExecutive = "avionics-1819/stlexc.s";
constexpr std::string_view kUserCells = "avionics-fixed/stl_user_cells.def";

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot read {}", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return std::string(s.substr(begin, end - begin + 1));
}

// The first `n` comma-separated fields after "MACRO(": names and numbers, before any quoted text.
std::vector<std::string> macro_fields(std::string_view line, std::size_t n) {
  std::vector<std::string> fields;
  std::size_t at = line.find('(') + 1;
  while (fields.size() < n) {
    const std::size_t comma = line.find(',', at);
    if (comma == std::string_view::npos) break;
    fields.push_back(trim(line.substr(at, comma - at)));
    at = comma + 1;
  }
  return fields;
}

int number(const std::string& text, const std::string& where) {
  try {
    return std::stoi(text, nullptr, 0);
  } catch (const std::exception&) {
    throw Error(fmt::format("{}: '{}' is not a cell number", where, text));
  }
}

// A listing line's label (column 1 a letter) and its statement (the first token after the label field).
struct ListingLine {
  std::string label, statement;
};
ListingLine listing_line(const std::string& line) {
  ListingLine out;
  if (line.empty() || line[0] == '3' || line[0] == '*') return out;
  std::istringstream in(line);
  if (line[0] != ' ' && line[0] != '\t') in >> out.label;
  in >> out.statement;
  return out;
}

// The operand of OPERATION'OPERAND when the statement is that operation, else empty.
std::string operand(const std::string& statement, std::string_view operation) {
  if (statement.size() <= operation.size() || statement.compare(0, operation.size(), operation) != 0 ||
      statement[operation.size()] != '\'')
    return {};
  return statement.substr(operation.size() + 1);
}

}  // namespace

std::optional<fs::path> find_root(const fs::path& start) {
  std::error_code ec;
  for (fs::path dir = fs::weakly_canonical(start, ec); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / kExecutive) && fs::exists(dir / kUserCells)) return dir;
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

SourceTree::SourceTree(fs::path root) : root_(std::move(root)) {
  if (!exists(kExecutive) || !exists(kUserCells))
    throw Error(fmt::format("{} is not a SHARP source tree (no {} or {})", root_.string(), kExecutive, kUserCells));
  std::vector<fs::path> defs, listings;
  for (const auto& entry : fs::directory_iterator(root_ / "avionics-fixed"))
    if (entry.path().extension() == ".def" && entry.path().filename().string().rfind("stl", 0) == 0)
      defs.push_back(entry.path());
  for (const auto& entry : fs::directory_iterator(root_ / "avionics-1819"))
    if (entry.path().extension() == ".s") listings.push_back(entry.path());
  std::sort(defs.begin(), defs.end());
  std::sort(listings.begin(), listings.end());

  std::vector<std::pair<TreeCell, std::string>> aliases;  // the alias, its target
  for (const fs::path& def : defs) {
    const std::string file = "avionics-fixed/" + def.filename().string();
    for (const std::string& line : lines_of(read_file(def))) {
      TreeCell c;
      c.file = file;
      if (line.rfind("STL_CELL(", 0) == 0) {
        const auto f = macro_fields(line, 6);
        if (f.size() < 6) throw Error(fmt::format("{}: cannot read '{}'", file, line));
        c.name = f[0], c.label = f[1], c.first = number(f[2], file), c.num = f[3], c.den = f[4], c.unit = f[5];
      } else if (line.rfind("STL_ARRAY(", 0) == 0) {
        const auto f = macro_fields(line, 7);
        if (f.size() < 7) throw Error(fmt::format("{}: cannot read '{}'", file, line));
        c.name = f[0], c.label = f[1], c.first = number(f[2], file), c.count = number(f[3], file);
        c.num = f[4], c.den = f[5], c.unit = f[6], c.array = true;
      } else if (line.rfind("STL_ALIAS(", 0) == 0) {
        const auto f = macro_fields(line, 4);
        if (f.size() < 4) throw Error(fmt::format("{}: cannot read '{}'", file, line));
        c.name = f[0], c.label = f[1], c.first = number(f[3], file);  // the index, resolved below
        aliases.emplace_back(c, f[2]);
        continue;
      } else {
        continue;
      }
      labels_.emplace(c.label, file);
      cells_.push_back(std::move(c));
    }
  }
  for (auto& [alias, target_name] : aliases) {
    const TreeCell* target = cell(target_name);
    if (!target) throw Error(fmt::format("{}: {} aliases the unknown {}", alias.file, alias.name, target_name));
    const int index = alias.first;
    alias.first = target->array ? target->first + index - 1 : target->first;
    alias.num = target->num, alias.den = target->den, alias.unit = target->unit;
    alias.count = -1;  // marks an alias: it takes no number of its own
    labels_.emplace(alias.label, alias.file);
    cells_.push_back(std::move(alias));
  }

  for (const fs::path& listing : listings) {
    const std::string file = "avionics-1819/" + listing.filename().string();
    listings_.push_back(file);
    for (const std::string& line : lines_of(read_file(listing))) {
      const ListingLine l = listing_line(line);
      if (!l.label.empty()) labels_.emplace(l.label, file);
      if (const std::string called = operand(l.statement, "RJP"); !called.empty() && file == kExecutive)
        frame_.push_back(called);
    }
  }
}

std::string SourceTree::read(std::string_view relative) const { return read_file(root_ / relative); }
bool SourceTree::exists(std::string_view relative) const { return fs::exists(root_ / relative); }

const TreeCell* SourceTree::cell(std::string_view name) const {
  const auto it = std::find_if(cells_.begin(), cells_.end(), [&](const TreeCell& c) { return c.name == name; });
  return it == cells_.end() ? nullptr : &*it;
}

const TreeCell* SourceTree::covering(int n) const {
  const auto it = std::find_if(cells_.begin(), cells_.end(),
                               [&](const TreeCell& c) { return c.count > 0 && n >= c.first && n < c.first + c.count; });
  return it == cells_.end() ? nullptr : &*it;
}

std::optional<std::string> SourceTree::label_owner(std::string_view label) const {
  const auto it = labels_.find(label);
  if (it == labels_.end()) return std::nullopt;
  return it->second;
}

std::string SourceTree::stl_equates() const {
  std::string text;
  for (const TreeCell& c : cells_) text += fmt::format("{:<9}EQU'{}\n", c.label, c.first);
  return text;
}

}  // namespace sharp::scaffold
