// docs/cli.md is the reference of every command: each subcommand and each option that `--help`
// lists must be on it, so a new command or option cannot land undocumented.
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/sharp_process.hpp"

namespace {

using sharp::test::Scratch;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The names under "Subcommands:" in CLI11's help.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  bool in_list = false;
  const std::regex entry(R"(^  ([a-z][a-z0-9-]*)\s)");
  for (const auto& line : lines_of(help)) {
    if (line.rfind("Subcommands:", 0) == 0) in_list = true;
    else if (std::smatch m; in_list && std::regex_search(line, m, entry)) names.push_back(m[1]);
  }
  return names;
}

// The long options a help text lists, but --help itself.
std::set<std::string> long_options(const std::string& help) {
  std::set<std::string> names;
  const std::regex option(R"(^  (?:-[A-Za-z],)?(--[a-z][a-z0-9-]*))");
  for (const auto& line : lines_of(help))
    if (std::smatch m; std::regex_search(line, m, option) && m[1] != "--help") names.insert(m[1]);
  return names;
}

// Whether a section names an option: the whole name, not the start of a longer one.
bool names_option(const std::string& text, const std::string& option) {
  const std::regex whole(option + R"((?![a-z0-9-]))");
  return std::regex_search(text, whole);
}

// The text of one command's section of the reference: from its heading to the next.
std::string section(const std::string& doc, const std::string& command) {
  const auto heading = doc.find("### `sharp " + command);
  if (heading == std::string::npos) return {};
  const auto next = doc.find("\n### ", heading + 1);
  return doc.substr(heading, next == std::string::npos ? std::string::npos : next - heading);
}

}  // namespace

TEST_CASE("every subcommand and option of sharp is in docs/cli.md", "[docs]") {
  const Scratch scratch("cli-reference");
  const auto doc = sharp::test::read_file(sharp::test::source_path("docs/cli.md"));
  const auto top = scratch.sharp("--help");
  REQUIRE(top.exit_code == 0);
  const auto commands = subcommands(top.out);
  REQUIRE(commands.size() >= 10);
  for (const auto& command : commands) {
    INFO("sharp " << command);
    const auto text = section(doc, command);
    CHECK_FALSE(text.empty());
    const auto help = scratch.sharp(command + " --help");
    REQUIRE(help.exit_code == 0);
    for (const auto& option : long_options(help.out)) {
      INFO(option);
      CHECK(names_option(text, option));
    }
  }
}
