#pragma once
// What `sharp new-routine` is asked for (docs/new-routine.md): the routine's name, its place in
// STLEXC's frame, the bank of its listing, and its cells as the command line spells them.
#include <string>
#include <string_view>
#include <vector>

namespace sharp::scaffold {

enum class Role { input, output, state };

// One --cell NAME:role[:scale:unit][:low:high], split but not yet resolved against the tree: an
// existing cell gives no scale and unit, a new one must.
struct CellText {
  std::string name;
  Role role = Role::input;
  std::vector<std::string> fields;  // what follows the role
  std::string text;                 // as given, for messages
};

struct Request {
  std::string name;   // NAME: the FORTRAN routine name, the listing's entry label
  std::string after;  // the routine STLEXC calls it after
  std::string description;
  int bank = 1;
  int first_cell = 0;  // 0: the first free number of the user range
  std::vector<CellText> cells;
};

// A FORTRAN IV name of 1-6 capitals and digits, starting with a capital, or a sharp::Error naming `what`.
void check_name(std::string_view name, std::string_view what);
// NAME:role[:field...]; a sharp::Error for an empty name or an unknown role.
CellText parse_cell(std::string_view text);
std::string_view role_name(Role role);

}  // namespace sharp::scaffold
