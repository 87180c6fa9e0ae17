#pragma once
// The report's legacy job deck (section 4.4, Tables 4.1-4.8) as a typed syntax tree: the BASIC
// DRIVER's command sets (DATA, UDAT, ICRN, TRIM, OPRN, PRNT, DYNC, MESG, END; the Monte Carlo
// option's LOOP, STAT and DISP), the TSS QUALIFY cards and the job-control cards around them. Parsing needs nothing but the text: it is the layer the
// fuzzer drives (tests/fuzz). What the cells mean is deck/cells.hpp; running a deck is deck/convert.hpp.
#include <cstdint>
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

// The Monte Carlo option (section 5.4 (6): "a looping capability has been added"). Table 4.8's card
// images are withheld from this copy, so the three cards are this reconstruction's (docs/decks.md).
// LOOP n: the flight the deck describes is flown n times, runs N = 1 .. n (STAT's N, IA(1298)).
struct Loop {
  SourcePos pos;
  std::uint64_t runs = 1;
};

// STAT t1 t2 ... (operate times, s) or STAT X x1 x2 ... (positions along x, ft): the points K where
// STAT (Table 4.9) keeps the mean and variance of its five errors.
struct StatPoints {
  SourcePos pos;
  bool along_x = false;
  std::vector<double> points;
};

// One card of a DISP block: `CELL DISTRIBUTION numbers [comment]`, CELL as the input echo names it
// (A(241), BT(49), IB(4), IST(1297)); the numbers are offsets from the cell's value in the deck:
// NORMAL sigma [min max], UNIFORM min max, CHOICE v1 v2 ... (values of the cell itself).
enum class Spread : unsigned char { normal, uniform, choice };
struct DispersionCard {
  SourcePos pos;
  Common common = Common::A;
  int index = 0;
  Spread spread = Spread::normal;
  std::vector<double> numbers;
  std::string comment;
};

// DISP ... /: what varies from run to run.
struct DispersionBlock {
  SourcePos pos;
  std::vector<DispersionCard> cards;
};

using Item = std::variant<DataBlock, Command, Qualify, JobCard, Loop, StatPoints, DispersionBlock>;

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
