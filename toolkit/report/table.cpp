#include "report/table.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace sharp::report {
namespace {

// Display width of UTF-8 text: its code points (continuation bytes take no column).
std::size_t width(std::string_view s) {
  return std::size_t(std::count_if(s.begin(), s.end(),
                                   [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string padded(const std::string& s, std::size_t to, bool right) {
  const std::string pad(to - std::min(to, width(s)), ' ');
  return right ? pad + s : s + pad;
}

void trim_right(std::string& line) { line.erase(line.find_last_not_of(' ') + 1); }

}  // namespace

std::string Table::note(const std::string& text) {
  auto it = std::find(notes.begin(), notes.end(), text);
  if (it == notes.end()) it = notes.insert(notes.end(), text);
  return fmt::format("[{}]", it - notes.begin() + 1);
}

std::string printable(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  return out;
}

std::string render_text(const Table& table, std::string_view indent) {
  std::vector<std::string> headers;
  for (const auto& c : table.columns) headers.push_back(printable(c.header));
  std::vector<std::vector<std::string>> cells;
  for (const auto& row : table.rows) {
    auto& texts = cells.emplace_back();
    for (std::size_t i = 0; i < headers.size(); ++i)
      texts.push_back(i < row.cells.size() ? printable(row.cells[i]) : "");
  }
  std::vector<std::size_t> widths;
  for (const auto& h : headers) widths.push_back(width(h));
  for (const auto& texts : cells)
    for (std::size_t i = 0; i < widths.size(); ++i) widths[i] = std::max(widths[i], width(texts[i]));

  const auto line = [&](auto cell_text) {
    std::string out(indent);
    for (std::size_t i = 0; i < widths.size(); ++i) {
      if (i > 0) out += "  ";
      out += padded(cell_text(i), widths[i], table.columns[i].numeric);
    }
    trim_right(out);
    return out + "\n";
  };
  std::string text = line([&](std::size_t i) { return headers[i]; });
  text += line([&](std::size_t i) { return std::string(widths[i], '-'); });
  for (const auto& texts : cells) text += line([&](std::size_t i) { return texts[i]; });
  for (std::size_t i = 0; i < table.notes.size(); ++i)
    text += fmt::format("{}[{}] {}\n", indent, i + 1, printable(table.notes[i]));
  return text;
}

}  // namespace sharp::report
