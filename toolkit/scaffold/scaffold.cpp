#include "scaffold/scaffold.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "asm/assembler.hpp"
#include "common/common_block.hpp"
#include "fixed/units.hpp"
#include "image/image.hpp"
#include "isa/machine.hpp"
#include "scaffold/forms.hpp"
#include "support/error.hpp"

namespace sharp::scaffold {
namespace {

namespace fs = std::filesystem;

// The units a new cell may take: the fixed::unit types, by type name or by symbol.
struct UnitName {
  std::string_view name, symbol;
};
template <class U>
constexpr UnitName unit(std::string_view name) {
  return {name, U::symbol};
}
namespace u = fixed::unit;
constexpr std::array kUnits{unit<u::one>("one"),           unit<u::discrete>("discrete"), unit<u::counts>("counts"),
                            unit<u::deg>("deg"),           unit<u::rad>("rad"),           unit<u::ft>("ft"),
                            unit<u::s>("s"),               unit<u::g>("g"),               unit<u::deg_per_s>("deg_per_s"),
                            unit<u::rad_per_s>("rad_per_s"), unit<u::ft_per_s>("ft_per_s"), unit<u::ft_per_s2>("ft_per_s2"),
                            unit<u::kt>("kt")};

// The bank of the STL common's cells.
constexpr int kStlBank = static_cast<int>(common::AddressPlan{}.bank);
// A new input's default test interval: 100000 counts either side, inside the 18-bit word.
constexpr double kDefaultCounts = 100000;

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

std::string unit_name(std::string_view given, std::string_view cell) {
  for (const UnitName& n : kUnits)
    if (given == n.name || given == n.symbol) return std::string(n.name);
  std::string known;
  for (const UnitName& n : kUnits) known += fmt::format("{}{}", known.empty() ? "" : ", ", n.name);
  throw Error(fmt::format("--cell '{}': unknown unit '{}' (one of {})", cell, given, known));
}

// A scale's numerator or denominator.
long positive(std::string_view text, std::string_view scale, std::string_view cell) {
  long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || value <= 0)
    throw Error(fmt::format("--cell '{}': the scale '{}' is not N or N/D counts per unit, N and D positive integers",
                            cell, scale));
  return value;
}

std::optional<double> parse_real(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

double real(const std::string& text, std::string_view cell) {
  const auto value = parse_real(text);
  if (!value) throw Error(fmt::format("--cell '{}': '{}' is not a number", cell, text));
  return *value;
}

std::pair<double, double> interval(const std::string& low, const std::string& high, std::string_view cell) {
  const double lo = real(low, cell), hi = real(high, cell);
  if (!(lo <= hi)) throw Error(fmt::format("--cell '{}': the interval {} .. {} is empty", cell, low, high));
  return {lo, hi};
}

// One count's physical value.
double lsb(const PlannedCell& c) { return std::stod(c.den) / std::stod(c.num); }

void check_free(const std::string& name, const SourceTree& tree, std::string_view what) {
  if (const auto owner = tree.label_owner(name))
    throw Error(fmt::format("{} '{}' is taken: a label of {}", what, name, *owner));
  if (const TreeCell* c = tree.cell(name)) throw Error(fmt::format("{} '{}' is taken: an STL cell of {}", what, name, c->file));
}

PlannedCell existing_cell(const CellText& text, const TreeCell& c) {
  if (text.role != Role::input)
    throw Error(fmt::format("--cell '{}': {} exists ({}); an existing cell can be named only as an input", text.text,
                            c.name, c.file));
  if (c.array)
    throw Error(fmt::format("--cell '{}': {} is an array ({}); name one element by an alias", text.text, c.name, c.file));
  const bool interval_only =
      text.fields.empty() || (text.fields.size() == 2 && parse_real(text.fields[0]) && parse_real(text.fields[1]));
  if (!interval_only)
    throw Error(fmt::format("--cell '{}': {} exists, so it takes no scale or unit: {}:input[:low:high]", text.text,
                            c.name, c.name));
  PlannedCell p;
  p.name = c.name, p.label = c.label, p.role = Role::input, p.number = c.first;
  p.num = c.num, p.den = c.den, p.unit = c.unit;
  if (text.fields.size() == 2) p.interval = interval(text.fields[0], text.fields[1], text.text);
  return p;
}

PlannedCell new_cell(const CellText& text, const SourceTree& tree) {
  if (text.fields.size() != 2 && text.fields.size() != 4)
    throw Error(fmt::format("--cell '{}': a new cell needs NAME:{}:scale:unit[:low:high]", text.text,
                            role_name(text.role)));
  if (text.name.size() < 2 || text.name.front() != 'I')
    throw Error(fmt::format("--cell '{}': an STL cell is a FORTRAN integer, named I... (IX: 1819A label X)", text.text));
  PlannedCell p;
  p.name = text.name, p.label = text.name.substr(1), p.role = text.role, p.added = true;
  check_free(p.label, tree, fmt::format("--cell '{}': the 1819A label", text.text));
  const std::string& scale = text.fields[0];
  const std::size_t slash = scale.find('/');
  const std::string_view view(scale);
  p.num = std::to_string(positive(view.substr(0, slash), scale, text.text));
  p.den = slash == std::string::npos ? "1" : std::to_string(positive(view.substr(slash + 1), scale, text.text));
  p.unit = unit_name(text.fields[1], text.text);
  if (text.fields.size() == 4) p.interval = interval(text.fields[2], text.fields[3], text.text);
  return p;
}

// The new cells' numbers, consecutive: from --first-cell, which must be free, else the highest run
// of free cells that ends at or below the end of the block.
void number_new_cells(std::vector<PlannedCell>& cells, int first, const SourceTree& tree) {
  const int count = static_cast<int>(std::count_if(cells.begin(), cells.end(), [](const PlannedCell& c) { return c.added; }));
  if (count == 0) return;
  const auto free_from = [&](int n) {
    for (int k = n; k < n + count; ++k)
      if (tree.covering(k)) return false;
    return true;
  };
  if (first != 0) {
    if (first < 1 || first + count - 1 > kLastCell)
      throw Error(fmt::format("--first-cell {}: {} new cells from there pass the block's cells 1..{}", first, count, kLastCell));
    for (int k = first; k < first + count; ++k)
      if (const TreeCell* owner = tree.covering(k))
        throw Error(fmt::format("--first-cell {}: cell {} collides with {} ({})", first, k, owner->name, owner->file));
  } else {
    first = kLastCell - count + 1;
    while (first >= 1 && !free_from(first)) --first;
    if (first < 1) throw Error(fmt::format("the STL common has no {} consecutive free cells", count));
  }
  for (PlannedCell& c : cells)
    if (c.added) c.number = first++;
}

void default_intervals(std::vector<PlannedCell>& cells) {
  for (PlannedCell& c : cells) {
    if (c.interval || c.role == Role::output) continue;
    if (c.unit == "discrete") c.interval = {-1, 0};
    else c.interval = {-kDefaultCounts * lsb(c), kDefaultCounts * lsb(c)};
  }
}

// Every word the tree's listings place, assembled as the build does them (STL labels as equates).
std::set<std::uint32_t> occupied(const SourceTree& tree) {
  assembler::Options options;
  options.memory_files["stl.inc"] = tree.stl_equates();
  std::vector<fs::path> files;
  for (const std::string& listing : tree.listings()) files.push_back(tree.root() / listing);
  image::Image image;
  try {
    image = assembler::assemble(files, options).image;
  } catch (const assembler::AssemblyError& e) {
    throw Error(fmt::format("the listings of {} do not assemble, so the new one's place is unknown: {}",
                            tree.root().string(), e.diagnostics().front().what()));
  }
  std::set<std::uint32_t> words;
  for (const auto& [address, word] : image.words) words.insert(address);
  for (const image::Routine& r : image.routines)
    for (std::uint32_t a = r.entry; a <= r.last; ++a) words.insert(a);
  return words;
}

int free_slot(const SourceTree& tree, int bank) {
  const common::AddressPlan stl;
  const auto bank_words = static_cast<int>(stl.bank_words);
  const std::set<std::uint32_t> words = occupied(tree);
  const bool stl_bank = bank == static_cast<int>(stl.bank);
  const auto in_stl = [&](int offset) {
    return stl_bank && std::any_of(stl.windows.begin(), stl.windows.end(), [&](const common::Window& w) {
             return w.first < static_cast<std::uint32_t>(offset + kSlotWords) && static_cast<std::uint32_t>(offset) <= w.last;
           });
  };
  const auto used = [&](int offset) {
    const auto first = static_cast<std::uint32_t>(bank * bank_words + offset);
    const auto it = words.lower_bound(first);
    return in_stl(offset) || (it != words.end() && *it < first + kSlotWords);
  };
  const int floor = stl_bank ? static_cast<int>(stl.windows.front().last) + 1 : 0;
  for (int slot = bank_words - kSlotWords; slot >= floor; slot -= kSlotWords)
    if (!used(slot)) return slot;
  throw Error(fmt::format("bank {} has no free {}-word slot above {:05o} (docs/new-routine.md, \"The listing's place\")",
                          bank, kSlotWords, floor));
}

std::string camel(const std::string& stem) {
  std::string s = "k" + stem;
  s[1] = static_cast<char>(s[1] - 'a' + 'A');
  return s;
}

// The files a routine adds, relative to the root.
std::vector<std::string> new_files(const std::string& stem) {
  return {"avionics-float/" + stem + ".hpp", "avionics-float/" + stem + ".cpp", "avionics-fixed/" + stem + ".hpp",
          "avionics-fixed/" + stem + ".cpp", "avionics-1819/" + stem + ".s",    "tests/routines/" + stem + ".cpp",
          "docs/routines/" + stem + ".md"};
}

// TEXT with INSERT before the one line holding MARKER.
std::string before_marker(const std::string& text, std::string_view marker, const std::string& insert,
                          std::string_view file) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos || text.find(marker, at + 1) != std::string::npos)
    throw Error(fmt::format("{} has not exactly one marker '{}' (docs/new-routine.md)", file, marker));
  const std::size_t line = text.rfind('\n', at);
  const std::size_t start = line == std::string::npos ? 0 : line + 1;
  return text.substr(0, start) + insert + text.substr(start);
}

// STLEXC's text with the call after the one line that calls `after`.
std::string after_call(const std::string& text, const Plan& p, std::string_view file) {
  std::istringstream in(text);
  std::string out;
  int found = 0;
  for (std::string line; std::getline(in, line);) {
    out += line + "\n";
    std::istringstream words(line);
    std::string statement;
    if (!line.empty() && (line[0] == ' ' || line[0] == '\t') && words >> statement && statement == "RJP'" + p.after) {
      out += forms::call(p);
      ++found;
    }
  }
  if (found != 1) throw Error(fmt::format("{} calls {} {} times; expected once", file, p.after, found));
  return out;
}

const std::string& write_file(const fs::path& root, const std::string& file, const std::string& text) {
  const fs::path path = root / file;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error(fmt::format("cannot write {}", path.string()));
  return file;
}

}  // namespace

Plan plan(const Request& request, const SourceTree& tree) {
  check_name(request.name, "the routine name");
  Plan p;
  p.name = request.name;
  p.stem = lower(p.name);
  p.constant = camel(p.stem);
  p.after = request.after;
  p.description = request.description.empty() ? std::string("New routine, its law not yet written") : request.description;
  if (p.description.find_first_of("\"\\\n") != std::string::npos)
    throw Error("--description: no quotes, backslashes or line breaks (it becomes a C++ string and a listing comment)");
  check_free(p.name, tree, "the routine name");
  if (std::find(tree.frame().begin(), tree.frame().end(), p.name) != tree.frame().end())
    throw Error(fmt::format("the routine name '{}' is taken: STLEXC calls it", p.name));
  for (const std::string& file : new_files(p.stem))
    if (tree.exists(file)) throw Error(fmt::format("the routine name '{}' is taken: {} exists", p.name, file));
  if (std::find(tree.frame().begin(), tree.frame().end(), p.after) == tree.frame().end()) {
    std::string frame;
    for (const std::string& r : tree.frame()) frame += " " + r;
    throw Error(fmt::format("--after {}: STLEXC (avionics-1819/stlexc.s) does not call it; it calls{}", p.after, frame));
  }
  const auto banks = static_cast<int>(isa::MachineConfig{}.banks());
  if (request.bank < 0 || request.bank >= banks)
    throw Error(fmt::format("--bank {}: the machine has banks 0..{}", request.bank, banks - 1));
  if (request.bank != kStlBank)
    throw Error(fmt::format("--bank {}: the routine reads and writes STL cells, which are in bank {}; the assembler "
                            "assumes SR off, so an instruction addresses its own bank (docs/assembler.md)",
                            request.bank, kStlBank));
  p.bank = request.bank;
  p.origin = free_slot(tree, p.bank);

  for (const CellText& text : request.cells) {
    const auto twice = std::count_if(request.cells.begin(), request.cells.end(),
                                     [&](const CellText& c) { return c.name == text.name; });
    if (twice > 1) throw Error(fmt::format("--cell {}: named {} times", text.name, twice));
    const TreeCell* existing = tree.cell(text.name);
    p.cells.push_back(existing ? existing_cell(text, *existing) : new_cell(text, tree));
  }
  for (std::size_t i = 0; i < p.cells.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (p.cells[i].added && p.cells[i].label == p.cells[j].label)
        throw Error(fmt::format("--cell {} and {}: the same 1819A label {}", p.cells[j].name, p.cells[i].name, p.cells[i].label));
  if (std::none_of(p.cells.begin(), p.cells.end(), [](const PlannedCell& c) { return c.role != Role::input; }))
    throw Error(fmt::format("{}: give at least one output or state cell (--cell NAME:output:scale:unit)", p.name));
  number_new_cells(p.cells, request.first_cell, tree);
  default_intervals(p.cells);

  for (std::size_t o = 0; o < p.cells.size(); ++o) {
    if (p.cells[o].role != Role::output) continue;
    std::optional<std::size_t> source;
    for (std::size_t i = 0; i < p.cells.size() && !source; ++i) {
      const PlannedCell& in = p.cells[i];
      if (in.role == Role::input && in.num == p.cells[o].num && in.den == p.cells[o].den && in.unit == p.cells[o].unit)
        source = i;
    }
    p.copies.emplace_back(o, source);
  }
  return p;
}

Written write(const Plan& p, const SourceTree& tree) {
  std::map<std::string, std::string> created{
      {"avionics-float/" + p.stem + ".hpp", forms::float_header(p)},
      {"avionics-float/" + p.stem + ".cpp", forms::float_source(p)},
      {"avionics-fixed/" + p.stem + ".hpp", forms::fixed_header(p)},
      {"avionics-fixed/" + p.stem + ".cpp", forms::fixed_source(p)},
      {"avionics-1819/" + p.stem + ".s", forms::listing(p)},
      {"tests/routines/" + p.stem + ".cpp", forms::test(p)},
      {"docs/routines/" + p.stem + ".md", forms::docs_page(p)}};

  std::map<std::string, std::string> changed;
  const auto edit = [&](const std::string& file, std::string_view marker, const std::string& insert) {
    auto it = changed.find(file);
    if (it == changed.end()) it = changed.emplace(file, tree.read(file)).first;
    it->second = before_marker(it->second, marker, insert, file);
  };
  if (const std::string cells = forms::cell_lines(p); !cells.empty())
    edit("avionics-fixed/stl_user_cells.def", "// sharp new-routine: cells above this line", cells);
  edit("avionics-fixed/program_user.cpp", "// sharp new-routine: includes above this line", forms::includes(p));
  edit("avionics-fixed/program_user.cpp", "// sharp new-routine: registrations above this line", forms::registration(p));
  edit("avionics-fixed/program_user.cpp", "// sharp new-routine: places above this line", forms::place(p));
  edit("avionics-float/CMakeLists.txt", "# sharp new-routine: NEWFL sources above this line", "  " + p.stem + ".cpp\n");
  edit("avionics-fixed/CMakeLists.txt", "# sharp new-routine: NEWFI sources above this line", "  " + p.stem + ".cpp\n");
  edit("tests/routines/CMakeLists.txt", "# sharp new-routine: tests above this line", "           " + p.stem + ".cpp\n");
  const std::string executive = "avionics-1819/stlexc.s";
  changed[executive] = after_call(tree.read(executive), p, executive);

  Written written;
  for (const auto& [file, text] : created) written.created.push_back(write_file(tree.root(), file, text));
  for (const auto& [file, text] : changed) written.changed.push_back(write_file(tree.root(), file, text));
  return written;
}

}  // namespace sharp::scaffold
