#pragma once
// The renderers, on a document already read and checked (report.hpp's functions read it first, once).

#include <string>
#include <vector>

#include "report/document.hpp"
#include "report/files.hpp"

namespace sharp::report {

std::string render_terminal(const Document& d);
std::vector<File> render_csv(const Document& d);
std::string render_html(const Document& d);

}  // namespace sharp::report
