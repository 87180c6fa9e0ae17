#include "common/common_block.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "asm/syntax.hpp"
#include "fixed/convert.hpp"
#include "fixed/units.hpp"
#include "support/error.hpp"

namespace sharp::common {

namespace {

// FORTRAN IV names: a letter, then letters and digits, six characters at most.
constexpr std::size_t kFortranNameLength = 6;
// Names the 1819A tools read as registers before symbols (the emulator's console, `sharp emu --set`),
// so a cell labelled so could not be reached by name.
constexpr std::array<std::string_view, 7> kRegisterNames = {"A", "AU", "AL", "B", "P", "SR", "ICR"};

bool is_fortran_name(std::string_view s) {
  return s.size() <= kFortranNameLength && assembler::is_symbol_name(s);
}

std::string cells_text(const CellSpec& c) {
  return c.is_array() ? fmt::format("cells {}..{}", c.cell, c.cell + c.count - 1) : fmt::format("cell {}", c.cell);
}

// The description's faults and its resolution into cells, aliases and addresses, in that order.
class Builder {
 public:
  Builder(std::string_view block, std::size_t size, const AddressPlan& plan)
      : block_(block), size_(size), plan_(plan) {}

  void run(std::vector<CellSpec> specs, std::vector<CellSpec>& cells, std::vector<CellSpec>& aliases) {
    check_plan();
    for (CellSpec& s : specs) {
      check_spec(s);
      (s.is_alias() ? aliases : cells).push_back(s);
    }
    std::sort(cells.begin(), cells.end(), [](const CellSpec& a, const CellSpec& b) { return a.cell < b.cell; });
    check_cells(cells);
    for (CellSpec& a : aliases) resolve_alias(a, cells);
    check_names_and_labels(cells, aliases);
    allocate(cells);
    for (CellSpec& a : aliases) a.address = target_of(a, cells).address + offset_in_target(a);
    std::sort(aliases.begin(), aliases.end(), [](const CellSpec& a, const CellSpec& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.name < b.name;
    });
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(fmt::format("{} common: {}", block_, message));
  }

  std::uint32_t absolute(std::uint32_t offset) const { return plan_.bank * plan_.bank_words + offset; }

  void check_plan() const {
    for (std::size_t i = 0; i < plan_.windows.size(); ++i) {
      const Window& w = plan_.windows[i];
      if (w.first > w.last || w.last >= plan_.bank_words)
        fail(fmt::format("the allocation window {:o}..{:o} is not inside a bank of {} words", w.first, w.last,
                         plan_.bank_words));
      if (absolute(w.last) >= plan_.memory_words)
        fail(fmt::format("the allocation window of bank {} is beyond the memory of {} words", plan_.bank,
                         plan_.memory_words));
      for (std::size_t j = 0; j < i; ++j)
        if (w.first <= plan_.windows[j].last && plan_.windows[j].first <= w.last)
          fail(fmt::format("the allocation windows {:o}..{:o} and {:o}..{:o} overlap", plan_.windows[j].first,
                           plan_.windows[j].last, w.first, w.last));
    }
  }

  void check_spec(CellSpec& s) const {
    if (!is_fortran_name(s.name))
      fail(fmt::format("'{}' is not a FORTRAN name (a letter, then letters and digits, at most {})", s.name,
                       kFortranNameLength));
    if (s.label.empty()) s.label = default_label(s.name);
    if (!assembler::is_symbol_name(s.label) || s.label == assembler::kLocationSymbol)
      fail(fmt::format("the label '{}' of {} is not an 1819A symbol (a letter, then letters and digits; not {})",
                       s.label, s.name, assembler::kLocationSymbol));
    if (std::find(kRegisterNames.begin(), kRegisterNames.end(), s.label) != kRegisterNames.end())
      fail(fmt::format("the label '{}' of {} names a register; give the cell another label", s.label, s.name));
    if (s.address != 0) s.address_from_report = true;
    if (s.is_alias()) return;
    if (s.count < 1) fail(fmt::format("{} has {} elements", s.name, s.count));
    if (s.unit.empty()) fail(fmt::format("{} has no unit", s.name));
    if (s.scale_num <= 0 || s.scale_den <= 0)
      fail(fmt::format("{} has the scale {}/{}; a scale is positive counts per unit", s.name, s.scale_num,
                       s.scale_den));
    // A cell whose scale the sources do not give holds counts, and only such a cell does.
    const bool counts = s.unit == fixed::unit::counts::symbol;
    if (counts == s.scale_known)
      fail(fmt::format("{} is marked {}, but its unit is {}: a cell without a scale holds counts, and only it",
                       s.name, s.scale_known ? "scaled" : "without a scale", s.unit));
    if (counts && (s.scale_num != 1 || s.scale_den != 1))
      fail(fmt::format("{} holds counts, but the scale {}/{} is given", s.name, s.scale_num, s.scale_den));
    if (s.cell < 1 || s.cell > static_cast<long long>(size_) - s.count + 1)
      fail(fmt::format("{} is {}, outside the block's cells 1..{}", s.name, cells_text(s), size_));
  }

  void check_cells(const std::vector<CellSpec>& cells) const {
    for (std::size_t i = 1; i < cells.size(); ++i) {
      const CellSpec& a = cells[i - 1];
      const CellSpec& b = cells[i];
      if (b.cell < a.cell + a.count)
        fail(fmt::format("{} ({}) overlaps {} ({})", b.name, cells_text(b), a.name, cells_text(a)));
    }
  }

  CellSpec& target_of(const CellSpec& alias, std::vector<CellSpec>& cells) const {
    const auto it =
        std::find_if(cells.begin(), cells.end(), [&](const CellSpec& c) { return c.name == alias.alias_of; });
    if (it == cells.end())
      fail(fmt::format("{} is an alias of {}, which is not a cell or array", alias.name, alias.alias_of));
    return *it;
  }
  static std::uint32_t offset_in_target(const CellSpec& alias) {
    return alias.alias_index == 0 ? 0u : static_cast<std::uint32_t>(alias.alias_index - 1);
  }

  void resolve_alias(CellSpec& a, std::vector<CellSpec>& cells) const {
    CellSpec& t = target_of(a, cells);
    if (t.is_array() ? (a.alias_index < 1 || a.alias_index > t.count) : a.alias_index != 0)
      fail(t.is_array() ? fmt::format("{} is {}({}), outside {}(1..{})", a.name, t.name, a.alias_index, t.name, t.count)
                        : fmt::format("{} is another name of the scalar {}: its index is 0, not {}", a.name, t.name,
                                      a.alias_index));
    const int cell = t.cell + static_cast<int>(offset_in_target(a));
    if (a.cell != 0 && a.cell != cell)
      fail(fmt::format("{} is given as cell {}, but {}({}) is cell {}", a.name, a.cell, t.name, a.alias_index, cell));
    if (a.info != nullptr && (a.info->scale_num != t.scale_num || a.info->scale_den != t.scale_den ||
                              a.info->unit != t.unit))
      fail(fmt::format("{} is typed {}/{} {}, but {} is {}/{} {}", a.name, a.info->scale_num, a.info->scale_den,
                       a.info->unit, t.name, t.scale_num, t.scale_den, t.unit));
    a.cell = cell;
    a.count = 1;
    a.scale_num = t.scale_num;
    a.scale_den = t.scale_den;
    a.unit = t.unit;
    a.scale_known = t.scale_known;
    if (a.description.empty()) a.description = t.description;
    if (a.address == 0) return;
    // The sources give the alias's word: that fixes the target's.
    const std::uint32_t base = a.address - offset_in_target(a);
    if (a.address < offset_in_target(a) || (t.address != 0 && t.address != base))
      fail(fmt::format("{} at {:06o} puts {} at {:06o}, but {} is given at {:06o}", a.name, a.address, t.name, base,
                       t.name, t.address));
    t.address = base;
    t.address_from_report = true;
  }

  void check_names_and_labels(const std::vector<CellSpec>& cells, const std::vector<CellSpec>& aliases) const {
    std::map<std::string_view, const CellSpec*> names;
    std::map<std::string_view, const CellSpec*> labels;
    for (const auto* group : {&cells, &aliases})
      for (const CellSpec& s : *group) {
        if (const auto [it, fresh] = names.emplace(s.name, &s); !fresh)
          fail(fmt::format("{} is named twice ({} and {})", s.name, cells_text(*it->second), cells_text(s)));
        if (const auto [it, fresh] = labels.emplace(s.label, &s); !fresh)
          fail(fmt::format("the label {} is given to {} and {}", s.label, it->second->name, s.name));
      }
    for (const auto& [label, spec] : labels)
      if (const auto it = names.find(label); it != names.end() && it->second != spec)
        fail(fmt::format("the label {} of {} is the name of {}", label, spec->name, it->second->name));
  }

  // Words taken in the allocation window, and the report's addresses checked against each other.
  void allocate(std::vector<CellSpec>& cells) const {
    std::vector<const CellSpec*> fixed;
    for (const CellSpec& c : cells)
      if (c.address != 0) fixed.push_back(&c);
    std::sort(fixed.begin(), fixed.end(), [](auto* a, auto* b) { return a->address < b->address; });
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const CellSpec& c = *fixed[i];
      if (c.address + static_cast<std::uint32_t>(c.count) > plan_.memory_words)
        fail(fmt::format("{} at {:06o} runs beyond the memory of {} words", c.name, c.address, plan_.memory_words));
      if (i > 0 && fixed[i - 1]->address + static_cast<std::uint32_t>(fixed[i - 1]->count) > c.address)
        fail(fmt::format("{} at {:06o} and {} at {:06o} share a word", fixed[i - 1]->name, fixed[i - 1]->address,
                         c.name, c.address));
    }
    std::vector<std::vector<bool>> taken;
    for (const Window& w : plan_.windows) {
      const std::uint32_t lo = absolute(w.first);
      std::vector<bool>& t = taken.emplace_back(w.last - w.first + 1, false);
      for (const CellSpec* c : fixed)
        for (std::uint32_t a = c->address; a < c->address + static_cast<std::uint32_t>(c->count); ++a)
          if (a >= lo && a - lo < t.size()) t[a - lo] = true;
    }
    // Cells numbered one after another stay one after another in memory, as IA(n) and IA(n+1) are:
    // a listing may index a run of them from its first (COMFIL's x, y and h), so a run takes one window
    // when one has room for it.
    for (std::size_t i = 0; i < cells.size();) {
      if (cells[i].address != 0) {
        ++i;
        continue;
      }
      std::size_t end = i + 1;
      int words = cells[i].count;
      while (end < cells.size() && cells[end].address == 0 && cells[end].cell == cells[end - 1].cell + cells[end - 1].count)
        words += cells[end++].count;
      if (std::optional<std::uint32_t> address = fit(static_cast<std::size_t>(words), taken)) {
        for (std::size_t k = i; k < end; ++k) {
          cells[k].address = *address;
          *address += static_cast<std::uint32_t>(cells[k].count);
        }
      } else {  // a run longer than any window's room (the B-3 arrays): its cells one by one
        for (std::size_t k = i; k < end; ++k) cells[k].address = first_fit(cells[k], taken);
      }
      i = end;
    }
  }

  // An array takes consecutive words of one window.
  std::uint32_t first_fit(const CellSpec& c, std::vector<std::vector<bool>>& taken) const {
    if (std::optional<std::uint32_t> address = fit(static_cast<std::size_t>(c.count), taken)) return *address;
    std::string windows;
    for (const Window& w : plan_.windows)
      windows += fmt::format("{}{:04o}..{:04o}", windows.empty() ? "" : ", ", w.first, w.last);
    fail(fmt::format("no room for {} ({} words) in offsets {} of bank {}", c.name, c.count, windows, plan_.bank));
  }

  // The first n free consecutive words of a window, taken; none when no window has them.
  std::optional<std::uint32_t> fit(std::size_t n, std::vector<std::vector<bool>>& taken) const {
    for (std::size_t w = 0; w < taken.size(); ++w) {
      std::size_t run = 0;
      for (std::size_t i = 0; i < taken[w].size(); ++i) {
        run = taken[w][i] ? 0 : run + 1;
        if (run < n) continue;
        const std::size_t start = i + 1 - n;
        std::fill(taken[w].begin() + static_cast<std::ptrdiff_t>(start),
                  taken[w].begin() + static_cast<std::ptrdiff_t>(i + 1), true);
        return absolute(plan_.windows[w].first) + static_cast<std::uint32_t>(start);
      }
    }
    return std::nullopt;
  }

  std::string_view block_;
  std::size_t size_;
  const AddressPlan& plan_;
};

// "IDZG(5)" -> {"IDZG", 5}; index 0 when `text` is not an element reference.
std::pair<std::string_view, int> element_reference(std::string_view text) {
  const std::size_t open = text.find('(');
  if (open == std::string_view::npos || text.size() < open + 3 || text.back() != ')') return {text, 0};
  int index = 0;
  const char* first = text.data() + open + 1;
  const char* last = text.data() + text.size() - 1;
  const auto [end, ec] = std::from_chars(first, last, index);
  if (ec != std::errc{} || end != last || index < 1) return {text, 0};
  return {text.substr(0, open), index};
}

}  // namespace

double CellSpec::lsb() const { return static_cast<double>(scale_den) / static_cast<double>(scale_num); }

std::string_view default_label(std::string_view fortran_name) {
  return fortran_name.size() > 1 && fortran_name.front() == 'I' ? fortran_name.substr(1) : fortran_name;
}

CommonBlock::CommonBlock(std::string name, std::size_t size, std::vector<CellSpec> cells, AddressPlan plan,
                         Declaration declaration)
    : name_(std::move(name)), size_(size), plan_(plan), declaration_(std::move(declaration)) {
  Builder(name_, size_, plan_).run(std::move(cells), cells_, aliases_);
  for (std::size_t i = 0; const CellSpec* s = at(i); ++i) {
    by_name_.emplace(s->name, i);
    by_label_.emplace(s->label, i);
  }
  covering_.assign(size_ + 1, -1);
  for (std::size_t i = 0; i < cells_.size(); ++i)
    for (int n = cells_[i].cell; n < cells_[i].cell + cells_[i].count; ++n)
      covering_[static_cast<std::size_t>(n)] = static_cast<std::int32_t>(i);
}

const CellSpec* CommonBlock::at(std::size_t position) const {
  if (position < cells_.size()) return &cells_[position];
  position -= cells_.size();
  return position < aliases_.size() ? &aliases_[position] : nullptr;
}

const CellSpec* CommonBlock::lookup(const std::unordered_map<std::string_view, std::size_t>& index,
                                    std::string_view key) const {
  const auto it = index.find(key);
  return it == index.end() ? nullptr : at(it->second);
}

const CellSpec* CommonBlock::find(std::string_view name) const {
  if (const CellSpec* s = lookup(by_name_, name)) return s;
  if (const auto [array, index] = element_reference(name); index > 0) {
    const CellSpec* s = lookup(by_name_, array);
    return s != nullptr && s->is_array() && index <= s->count ? s : nullptr;
  }
  return lookup(by_label_, name);
}

std::vector<const CellSpec*> CommonBlock::listing_order() const {
  std::vector<const CellSpec*> order;
  order.reserve(cells_.size() + aliases_.size());
  auto alias = aliases_.begin();
  for (const CellSpec& c : cells_) {
    order.push_back(&c);
    for (; alias != aliases_.end() && alias->cell < c.cell + c.count; ++alias) order.push_back(&*alias);
  }
  return order;
}

const CellSpec* CommonBlock::covering(int cell) const {
  if (cell < 0 || static_cast<std::size_t>(cell) >= covering_.size()) return nullptr;
  const std::int32_t i = covering_[static_cast<std::size_t>(cell)];
  return i < 0 ? nullptr : &cells_[static_cast<std::size_t>(i)];
}

const CellSpec& CommonBlock::covering_or_throw(int cell) const {
  const CellSpec* c = covering(cell);
  if (c == nullptr) throw Error(fmt::format("{} common: no named cell covers {}({})", name_, declaration_.array, cell));
  return *c;
}

std::uint32_t CommonBlock::address(int cell) const {
  const CellSpec& c = covering_or_throw(cell);
  return c.address + static_cast<std::uint32_t>(cell - c.cell);
}

double CommonBlock::to_physical(int cell, word::Word w) const {
  const CellSpec& c = covering_or_throw(cell);
  return fixed::detail::word_to_physical(w, c.scale_num, c.scale_den);
}

word::Word CommonBlock::to_word(int cell, double physical, bool* saturated) const {
  const CellSpec& c = covering_or_throw(cell);
  if (std::isnan(physical))
    throw Error(fmt::format("{} common: {} ({}({})): the value is not a number", name_, c.name, declaration_.array,
                            cell));
  const double counts = std::round(physical * static_cast<double>(c.scale_num) / static_cast<double>(c.scale_den));
  const double limit = word::kWordMax;
  const bool beyond = !(std::fabs(counts) <= limit);
  if (saturated != nullptr) *saturated = beyond;
  return *word::Word::from_int(static_cast<std::int64_t>(beyond ? std::copysign(limit, counts) : counts));
}

}  // namespace sharp::common
