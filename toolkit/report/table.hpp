#pragma once
// A report table as text cells, built once and drawn by each renderer (fixed-width text, HTML).

#include <string>
#include <string_view>
#include <vector>

namespace sharp::report {

struct Column {
  std::string header;
  bool numeric = false;  // right-aligned
};

struct Row {
  std::vector<std::string> cells;
  bool alert = false;  // a failure or an unexplained overflow
};

struct Table {
  explicit Table(std::vector<Column> heads) : columns(std::move(heads)) {}

  std::vector<Column> columns;
  std::vector<Row> rows;
  std::vector<std::string> notes;  // footnotes, each distinct text once, numbered from 1

  void add(std::vector<std::string> cells, bool alert = false) { rows.push_back({std::move(cells), alert}); }
  std::string note(const std::string& text);  // its mark, "[n]"
};

// Text as a terminal shows it safely: control characters (a newline or an escape sequence in a
// user's name) become '?', so they can neither break a table nor drive the terminal.
std::string printable(std::string_view text);

// Fixed-width columns (widths in code points) two spaces apart, a rule under the headers, then the
// notes; each line starting with `indent`; all text passes through printable().
std::string render_text(const Table& table, std::string_view indent);

}  // namespace sharp::report
