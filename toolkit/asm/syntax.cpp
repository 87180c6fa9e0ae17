#include "asm/syntax.hpp"

#include <cctype>

#include <fmt/format.h>

namespace sharp::assembler {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

[[noreturn]] void fail(const SourcePos& where, int column, const std::string& message) {
  throw SourceError({where.file, where.line, column}, message);
}

// The next blank-delimited field starting at or after `i`.
Field next_field(std::string_view text, std::size_t& i) {
  while (i < text.size() && is_blank(text[i])) ++i;
  if (i == text.size()) return {};
  const std::size_t start = i;
  while (i < text.size() && !is_blank(text[i])) ++i;
  return {std::string(text.substr(start, i - start)), static_cast<int>(start) + 1};
}

Field rest_of_line(std::string_view text, std::size_t i) {
  while (i < text.size() && is_blank(text[i])) ++i;
  std::size_t end = text.size();
  while (end > i && is_blank(text[end - 1])) --end;
  if (i == end) return {};
  return {std::string(text.substr(i, end - i)), static_cast<int>(i) + 1};
}

void split_statement(SplitLine& line, const Field& statement, const SourcePos& where) {
  const std::size_t quote = statement.text.find('\'');
  line.operation = {statement.text.substr(0, quote), statement.column};
  if (line.operation.text.empty()) fail(where, statement.column, "the statement has no operation before '''");
  if (quote == std::string::npos) return;
  line.operand = {statement.text.substr(quote + 1), statement.column + static_cast<int>(quote) + 1};
  if (line.operand.text.empty())
    fail(where, line.operand.column, fmt::format("'{}' has an empty operand after '''", line.operation.text));
}

// A number from its digits: a leading 0 means octal.
std::int64_t parse_number(std::string_view digits, int column, const SourcePos& where, bool& octal) {
  octal = digits.size() > 1 && digits.front() == '0';
  const int base = octal ? 8 : 10;
  if (digits.size() > (octal ? 13u : 12u))
    fail(where, column, fmt::format("the number '{}' is too large", digits));
  std::int64_t v = 0;
  for (char c : digits) {
    const int d = c - '0';
    if (d >= base)
      fail(where, column,
           fmt::format("'{}' is not an octal number (a leading 0 means octal)", digits));
    v = v * base + d;
  }
  return v;
}

Term parse_term(std::string_view text, std::size_t& i, int base_column, const SourcePos& where) {
  Term t;
  t.column = base_column + static_cast<int>(i);
  const std::size_t start = i;
  if (i < text.size() && is_digit(text[i])) {
    while (i < text.size() && (is_digit(text[i]) || is_letter(text[i]))) ++i;
    const std::string_view digits = text.substr(start, i - start);
    for (char c : digits)
      if (!is_digit(c)) fail(where, t.column, fmt::format("'{}' is not a number", digits));
    t.kind = Term::Kind::number;
    t.number = parse_number(digits, t.column, where, t.octal);
    return t;
  }
  if (i < text.size() && is_letter(text[i])) {
    while (i < text.size() && (is_digit(text[i]) || is_letter(text[i]))) ++i;
    t.name = std::string(text.substr(start, i - start));
    t.kind = t.name == kLocationSymbol ? Term::Kind::location : Term::Kind::symbol;
    return t;
  }
  if (i == text.size()) fail(where, t.column, "expected a number or a symbol at the end of the operand");
  fail(where, t.column, fmt::format("expected a number or a symbol, not '{}'", text[i]));
}

Value term_value(const Term& t, std::uint32_t location, const SymbolLookup& symbols,
                 const SourcePos& where) {
  switch (t.kind) {
    case Term::Kind::number: return {t.number, false, t.octal, false};
    case Term::Kind::location: return {location, true, false, false};
    case Term::Kind::symbol: break;
  }
  const Value* v = symbols.find(t.name);
  if (!v) fail(where, t.column, symbols.undefined(t.name));
  return *v;
}

}  // namespace

std::string SymbolLookup::undefined(std::string_view name) const {
  return fmt::format("undefined symbol '{}'", name);
}

bool is_symbol_name(std::string_view s) {
  if (s.empty() || !is_letter(s.front())) return false;
  for (char c : s)
    if (!is_letter(c) && !is_digit(c)) return false;
  return true;
}

SplitLine split_line(std::string_view text, const SourcePos& where) {
  SplitLine line;
  if (text.empty() || text.front() == '3' || text.front() == '*') return line;
  std::size_t i = 0;
  if (!is_blank(text.front())) {
    line.label = next_field(text, i);
    const std::size_t quote = line.label.text.find('\'');
    if (quote != std::string::npos)
      fail(where, 1,
           fmt::format("'{}' starts in column 1, where only a label may; indent the statement",
                       line.label.text));
    if (!is_symbol_name(line.label.text))
      fail(where, 1, fmt::format("bad label '{}': a label is a letter followed by letters and digits",
                                 line.label.text));
    if (line.label.text == kLocationSymbol)
      fail(where, 1, fmt::format("'{}' is the location counter and cannot be a label", kLocationSymbol));
  }
  const Field statement = next_field(text, i);
  if (!statement.present()) {
    if (line.label.present())
      fail(where, 1, fmt::format("the label '{}' has no statement on its line", line.label.text));
    return line;
  }
  line.statement = true;
  split_statement(line, statement, where);
  line.comment = rest_of_line(text, i);
  return line;
}

Expression parse_expression(const Field& field, const SourcePos& where) {
  Expression e{{}, field.column, field.text};
  const std::string_view text = field.text;
  std::size_t i = 0;
  bool negated = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negated = text[i++] == '-';
  for (;;) {
    Term t = parse_term(text, i, field.column, where);
    t.negated = negated;
    e.terms.push_back(std::move(t));
    if (i == text.size()) return e;
    if (text[i] != '+' && text[i] != '-')
      fail(where, field.column + static_cast<int>(i),
           fmt::format("expected '+' or '-' in the operand, not '{}'", text[i]));
    negated = text[i++] == '-';
  }
}

std::vector<Expression> parse_expression_list(const Field& field, const SourcePos& where) {
  std::vector<Expression> list;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = field.text.find(',', start);
    const std::size_t end = comma == std::string::npos ? field.text.size() : comma;
    const Field item{field.text.substr(start, end - start), field.column + static_cast<int>(start)};
    if (item.text.empty()) fail(where, item.column, "empty item in the list");
    list.push_back(parse_expression(item, where));
    if (comma == std::string::npos) return list;
    start = comma + 1;
  }
}

Value evaluate(const Expression& e, std::uint32_t location, const SymbolLookup& symbols,
               const SourcePos& where) {
  if (e.terms.size() == 1) {
    const Term& t = e.terms.front();
    Value v = term_value(t, location, symbols, where);
    if (!t.negated) return v;
    if (v.address) fail(where, t.column, fmt::format("cannot negate the address '{}'", t.name));
    return {-v.number, false, false, v.number == 0};
  }
  Value sum;
  for (const Term& t : e.terms) {
    const Value v = term_value(t, location, symbols, where);
    if (v.address && t.negated) {
      if (!sum.address)
        fail(where, t.column, fmt::format("cannot subtract the address '{}' from a number", t.name));
      sum.address = false;  // address - address: a distance
    } else if (v.address) {
      if (sum.address) fail(where, t.column, "cannot add two addresses");
      sum.address = true;
    }
    sum.number += t.negated ? -v.number : v.number;
  }
  return sum;
}

}  // namespace sharp::assembler
