#include "scaffold/request.hpp"

#include <fmt/format.h>

#include "support/error.hpp"

namespace sharp::scaffold {
namespace {

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at = text.find(separator); at != std::string_view::npos; at = text.find(separator, start)) {
    parts.emplace_back(text.substr(start, at - start));
    start = at + 1;
  }
  parts.emplace_back(text.substr(start));
  return parts;
}

bool capital(char c) { return c >= 'A' && c <= 'Z'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

void check_name(std::string_view name, std::string_view what) {
  bool ok = !name.empty() && name.size() <= 6 && capital(name.front());
  for (char c : name) ok = ok && (capital(c) || digit(c));
  if (!ok)
    throw Error(fmt::format("{} '{}' is not a FORTRAN name: 1 to 6 capitals and digits, starting with a capital",
                            what, name));
}

std::string_view role_name(Role role) {
  switch (role) {
    case Role::input: return "input";
    case Role::output: return "output";
    case Role::state: return "state";
  }
  return "input";
}

CellText parse_cell(std::string_view text) {
  std::vector<std::string> parts = split(text, ':');
  if (parts.size() < 2)
    throw Error(fmt::format("--cell '{}': expected NAME:role[:scale:unit][:low:high]", text));
  CellText cell;
  cell.text = text;
  cell.name = parts[0];
  check_name(cell.name, fmt::format("--cell '{}': the cell name", text));
  if (parts[1] == "input") cell.role = Role::input;
  else if (parts[1] == "output") cell.role = Role::output;
  else if (parts[1] == "state") cell.role = Role::state;
  else throw Error(fmt::format("--cell '{}': the role '{}' is not input, output or state", text, parts[1]));
  cell.fields.assign(parts.begin() + 2, parts.end());
  return cell;
}

}  // namespace sharp::scaffold
