#pragma once
// What every reader of a TOML input (scenarios, Monte Carlo campaigns, navaid error tables) reports
// the same way: a node's place in its file, an error there, and a key the table does not know. The
// file is the name the document was parsed under (toml::parse's source path).

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "support/error.hpp"

namespace sharp {

class TomlReader {
 public:
  static SourcePos pos(const toml::source_region& at) {
    return {at.path ? *at.path : std::string(), static_cast<int>(at.begin.line), static_cast<int>(at.begin.column)};
  }
  static SourcePos pos(const toml::node& n) { return pos(n.source()); }

  [[noreturn]] static void fail(const toml::source_region& at, const std::string& message) {
    throw SourceError(pos(at), message);
  }
  [[noreturn]] static void fail(const toml::node& at, const std::string& message) { fail(at.source(), message); }

  // Every key of `table` must be one of `known`: the first that is not is an error at that key.
  static void keys(const toml::table& table, std::initializer_list<std::string_view> known, std::string_view where) {
    for (const auto& entry : table) {
      const toml::key& key = entry.first;
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(key.source(), fmt::format("unknown key '{}' in {} (known: {})", key.str(), where, list));
    }
  }
};

}  // namespace sharp
