#pragma once
// The report's legacy job deck (section 4.4, Tables 4.1-4.6) as a typed syntax tree: the BASIC
// DRIVER's command sets (DATA, UDAT, ICRN, TRIM, OPRN, PRNT, DYNC, MESG, END), the TSS QUALIFY cards
// and the job-control cards around them. Parsing needs nothing but the text: it is the layer the
// fuzzer drives (tests/fuzz). What the cells mean is deck/cells.hpp; running a deck is deck/convert.hpp.
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "support/error.hpp"

namespace sharp::deck {

// The common a data card addresses: DATA type 1 / 2, UDAT type 1 / 2 / 3.
enum class Common : unsigned char { A, IA, BT, IB, IST };
std::string_view common_name(Common c);

// `type index value [comment]`: one cell of a DATA or UDAT block.
struct DataCard {
  SourcePos pos;
  Common common = Common::A;
  int index = 0;
  double value = 0;
  std::string comment;  // the card's columns after the value, as punched
};

// DATA (BASIC commons) or UDAT (the user's: C-8 and 1819A commons), ended by `/`.
struct DataBlock {
  SourcePos pos;
  bool user = false;  // UDAT
  std::vector<DataCard> cards;
};

// ICRN n, TRIM [n], OPRN t, PRNT n, DYNC, MESG text, END.
enum class CommandKind : unsigned char { icrn, trim, oprn, prnt, dync, mesg, end };
std::string_view command_name(CommandKind k);

struct Command {
  SourcePos pos;
  CommandKind kind = CommandKind::end;
  double argument = 0;     // ICRN cycles, TRIM cycles, OPRN seconds, PRNT print-out number
  bool has_argument = false;
  std::string text;        // MESG: the message
};

struct Assignment {
  SourcePos pos;
  std::string cell;  // NAME or NAME(i), as the STL common block spells it
  double value = 0;
};

// QUALIFY ROUTINE$$; AT s; IF %=N; SET name=value[, name=value ...]
struct Qualify {
  SourcePos pos;
  std::string routine;
  SourcePos routine_pos;
  std::string label;  // the AT statement label, kept for the print-outs (docs/decks.md)
  int count = 1;      // IF %=N: the Nth execution
  std::vector<Assignment> set;
};

// LOGON, JBLB, LOAD, RUN, MMSG (with its message card), LOGOFF, ..RSTART: recognised and skipped.
struct JobCard {
  SourcePos pos;
  std::string name;
  std::string text;
};

using Item = std::variant<DataBlock, Command, Qualify, JobCard>;

struct Deck {
  std::filesystem::path file;
  std::vector<Item> items;
};

// sharp::SourceError at the first fault, saying what was expected there.
Deck parse_deck(std::string_view text, const std::filesystem::path& name);
Deck load_deck(const std::filesystem::path& file);

// True when the text looks like a deck rather than a TOML scenario: its first significant card is a
// deck command, a job-control card or a QUALIFY card.
bool looks_like_deck(std::string_view text);

}  // namespace sharp::deck
