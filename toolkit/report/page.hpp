#pragma once
// The frame every report page shares (docs/reports.md): the inline style, the script that marks a
// script error and counts the plots that drew (the headless-browser test reads it), the title and
// the navigation; and the tables. The comparison page and the campaign page are both built on it.

#include <string>
#include <utility>
#include <vector>

#include "report/table.hpp"

namespace sharp::report {

// Everything up to <main>; `nav` is (section id, title) in order.
std::string page_open(const std::string& title, const std::vector<std::pair<std::string, std::string>>& nav);
// From </main> to the end, with the self-check.
std::string page_close();

// Rows [first, last) of the table (all by default).
std::string html_table(const Table& t, std::size_t first = 0, std::size_t last = std::string::npos);

}  // namespace sharp::report
