#pragma once
// Report documents for the tests, built the way the harness builds them (docs/reports.md).

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tests/support/sharp_process.hpp"

namespace sharp::test {

// A passing three-way comparison of the attitude-hold scenario (float, fixed, 1819) over `frames`
// frames of 0.05 s: 2 banks, 3 routines, 3 trajectory variables, 4 cell and 2 trajectory comparisons
// (one excused by an exception), 3 overflow sites (one unexplained), cycles measured (1819) and
// estimated (fixed).
nlohmann::json sample_document(std::size_t frames = 600);

// The awkward case: names that need escaping, no overflows, null wherever the schema allows it, a
// failing verdict, no core, a configuration without routine timings, a gap in a time history.
nlohmann::json awkward_document();

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The index of the first line containing every one of the needles (lines.size() when none does).
inline std::size_t line_with(const std::vector<std::string>& all, std::initializer_list<std::string> needles) {
  for (std::size_t i = 0; i < all.size(); ++i)
    if (std::all_of(needles.begin(), needles.end(),
                    [&](const std::string& n) { return all[i].find(n) != std::string::npos; }))
      return i;
  return all.size();
}

// The text between `open` and the next `close` after position `from`; empty when there is none.
inline std::string between(const std::string& text, const std::string& open, const std::string& close,
                           std::size_t from = 0) {
  const auto begin = text.find(open, from);
  if (begin == std::string::npos) return "";
  const auto end = text.find(close, begin + open.size());
  return end == std::string::npos ? "" : text.substr(begin + open.size(), end - begin - open.size());
}

inline std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace sharp::test
