#pragma once
// The listing syntax of the report's Fig. 2.2 (docs/assembler.md, "Source syntax"): a line is
//   LABEL OPERATION'OPERAND COMMENT
// with the label in column 1, the statement one blank-free token, and everything after it a
// comment. A line with 3 or * in column 1 is a comment line. This header splits lines into fields
// and parses operand expressions; it knows nothing about addresses or the instruction table.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "support/error.hpp"

namespace sharp::assembler {

// A piece of a source line and the 1-based column where it starts (0: absent).
struct Field {
  std::string text;
  int column = 0;
  bool present() const { return column > 0; }
};

struct SplitLine {
  bool statement = false;  // false: a blank or comment line
  Field label;
  Field operation;
  Field operand;  // after the apostrophe; present() only when the statement has one
  Field comment;
};

// Splits one line (no line terminator). Throws SourceError at `where` with the column of the fault.
SplitLine split_line(std::string_view text, const SourcePos& where);

bool is_symbol_name(std::string_view s);  // a letter, then letters and digits
inline constexpr std::string_view kLocationSymbol = "LOK";  // the location counter, as in the listing

// ---- expressions: [+|-] term {(+|-) term}, term = number | symbol | LOK ----

struct Term {
  enum class Kind : std::uint8_t { number, symbol, location } kind = Kind::number;
  std::int64_t number = 0;
  bool octal = false;  // written with a leading 0
  std::string name;
  int column = 0;
  bool negated = false;  // preceded by '-'
};

struct Expression {
  std::vector<Term> terms;
  int column = 0;
  std::string text;
};

// Parses a field as an expression; a number with a leading 0 is octal, otherwise decimal.
Expression parse_expression(const Field& field, const SourcePos& where);
// Parses a comma-separated list of expressions (the DATA and CON operands).
std::vector<Expression> parse_expression_list(const Field& field, const SourcePos& where);

// What an expression is worth. An address is absolute (bank * bank size + offset); a pattern is a
// lone unsigned octal literal, whose bits are taken as written; -0 is the lone negated zero.
struct Value {
  std::int64_t number = 0;
  bool address = false;
  bool pattern = false;
  bool minus_zero = false;
};

// The symbols an expression may use; null for an undefined name.
class SymbolLookup {
 public:
  virtual const Value* find(std::string_view name) const = 0;
  // The message for a name that find() does not know.
  virtual std::string undefined(std::string_view name) const;

 protected:
  ~SymbolLookup() = default;
};

// Evaluates with LOK = `location`. Throws SourceError for an undefined symbol or a sum of addresses.
Value evaluate(const Expression& e, std::uint32_t location, const SymbolLookup& symbols,
               const SourcePos& where);

}  // namespace sharp::assembler
