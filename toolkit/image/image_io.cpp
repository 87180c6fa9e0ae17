#include "image/image_io.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>

namespace sharp::image {
namespace {

constexpr std::uint32_t kMax18 = word::kWordMask;

// ---- writing ----

bool is_token(std::string_view s) {
  if (s.empty() || s.front() == '#') return false;
  return s.find_first_of(" \t\r\n\"") == std::string_view::npos;
}

void require_token(std::string_view what, std::string_view name) {
  if (!is_token(name))
    throw Error(fmt::format("image: {} name '{}' cannot be written (empty, blanks or quotes)", what,
                            name));
}

void require_18_bits(std::string_view what, std::uint32_t v) {
  if (v > kMax18) throw Error(fmt::format("image: {} {:o} is beyond 18 bits", what, v));
}

std::string quote_string(std::string_view s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + '"';
}

void write_words(std::ostream& out, const Image& image) {
  for (const auto& [address, kind] : image.kinds)
    if (!image.words.contains(address))
      throw Error(fmt::format("image: address {:06o} has a kind but no word", address));
  for (const auto& [address, w] : image.words) {
    require_18_bits("address", address);
    out << fmt::format("word {:06o} {:06o}", address, w.bits());
    if (const auto k = image.kinds.find(address); k != image.kinds.end())
      out << ' ' << name_of(k->second);
    out << '\n';
  }
}

void write_symbols(std::ostream& out, const Image& image) {
  for (const Symbol& s : image.symbols) {
    require_token("symbol", s.name);
    require_18_bits("symbol value", s.value);
    out << fmt::format("symbol {} {:06o} {}\n", s.name, s.value, name_of(s.kind));
  }
}

void write_routines(std::ostream& out, const Image& image) {
  for (const Routine& r : image.routines) {
    require_token("routine", r.name);
    require_18_bits("routine entry", r.entry);
    require_18_bits("routine end", r.last);
    out << fmt::format("routine {} {:06o} {:06o} {} {} {}\n", r.name, r.entry, r.last, r.code_words,
                       r.constant_words, r.data_words);
  }
}

void write_source(std::ostream& out, const Image& image) {
  for (const auto& [address, pos] : image.source) {
    require_18_bits("source address", address);
    out << fmt::format("source {:06o} {} {} {}\n", address, pos.line, pos.column, quote_string(pos.file));
  }
}

// ---- reading ----

struct Token {
  std::string text;
  int column = 0;
  bool quoted = false;
};

class LineReader {
 public:
  LineReader(const std::string& file, int line) : file_(file), line_(line) {}

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw SourceError({file_, line_, column}, message);
  }

  std::vector<Token> tokenize(std::string_view text) const {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < text.size()) {
      if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r') {
        ++i;
        continue;
      }
      if (text[i] == '#') break;
      const int column = static_cast<int>(i) + 1;
      if (text[i] == '"') {
        tokens.push_back({read_quoted(text, i), column, true});
        continue;
      }
      const std::size_t end = text.find_first_of(" \t\r", i);
      tokens.push_back({std::string(text.substr(i, end - i)), column, false});
      i = end == std::string_view::npos ? text.size() : end;
    }
    return tokens;
  }

  std::uint32_t octal(const Token& t, std::string_view what) const {
    if (t.quoted || t.text.empty() || t.text.size() > 6 ||
        t.text.find_first_not_of("01234567") != std::string::npos)
      fail(t.column, fmt::format("{} must be an octal number of at most 6 digits, not '{}'", what,
                                 t.text));
    return static_cast<std::uint32_t>(std::stoul(t.text, nullptr, 8));
  }

  std::uint32_t decimal(const Token& t, std::string_view what) const {
    if (t.quoted || t.text.empty() || t.text.size() > 9 ||
        t.text.find_first_not_of("0123456789") != std::string::npos)
      fail(t.column, fmt::format("{} must be a decimal count, not '{}'", what, t.text));
    return static_cast<std::uint32_t>(std::stoul(t.text));
  }

  std::string name(const Token& t, std::string_view what) const {
    if (t.quoted) fail(t.column, fmt::format("{} must not be quoted", what));
    return t.text;
  }

  std::string file_name(const Token& t) const {
    if (!t.quoted) fail(t.column, "the source file name must be quoted");
    return t.text;
  }

  template <class Kind, std::size_t N>
  Kind kind(const std::array<std::pair<Kind, std::string_view>, N>& names, const Token& t) const {
    for (const auto& [kind, name] : names)
      if (name == t.text && !t.quoted) return kind;
    std::string expected;
    for (const auto& [kind, name] : names) expected += (expected.empty() ? "" : ", ") + std::string(name);
    fail(t.column, fmt::format("unknown kind '{}' (expected {})", t.text, expected));
  }

  void arity(const std::vector<Token>& tokens, std::size_t least, std::size_t most,
             std::string_view form) const {
    if (tokens.size() < least || tokens.size() > most) {
      const int column = tokens.size() > most ? tokens[most].column : tokens.front().column;
      fail(column, fmt::format("expected '{}'", form));
    }
  }

 private:
  std::string read_quoted(std::string_view text, std::size_t& i) const {
    const int column = static_cast<int>(i) + 1;
    std::string s;
    for (++i; i < text.size(); ++i) {
      const char c = text[i];
      if (c == '"') {
        ++i;
        return s;
      }
      if (c == '\\') {
        if (++i == text.size()) break;
        if (text[i] == 'n') s += '\n';
        else if (text[i] == '"' || text[i] == '\\') s += text[i];
        else fail(static_cast<int>(i), fmt::format("unknown escape '\\{}'", text[i]));
        continue;
      }
      s += c;
    }
    fail(column, "unterminated quoted string");
  }

  const std::string& file_;
  int line_;
};

void read_word(const LineReader& r, const std::vector<Token>& t, Image& image) {
  r.arity(t, 3, 4, "word ADDRESS CONTENTS [constant|data]");
  const std::uint32_t address = r.octal(t[1], "the address");
  const std::uint32_t bits = r.octal(t[2], "the word");
  if (!image.words.emplace(address, word::Word::from_bits(bits)).second)
    r.fail(t[1].column, fmt::format("address {:06o} is given twice", address));
  if (t.size() == 4) image.kinds.emplace(address, r.kind(kWordKindNames, t[3]));
}

void read_symbol(const LineReader& r, const std::vector<Token>& t, Image& image) {
  r.arity(t, 4, 4, "symbol NAME VALUE KIND");
  Symbol s{r.name(t[1], "a symbol name"), r.octal(t[2], "the symbol value"),
           r.kind(kSymbolKindNames, t[3])};
  if (image.find_symbol(s.name))
    r.fail(t[1].column, fmt::format("symbol '{}' is defined twice", s.name));
  image.symbols.push_back(std::move(s));
}

void read_routine(const LineReader& r, const std::vector<Token>& t, Image& image) {
  r.arity(t, 7, 7, "routine NAME ENTRY LAST CODE CONSTANTS DATA");
  Routine routine{r.name(t[1], "a routine name"), r.octal(t[2], "the entry address"),
                  r.octal(t[3], "the last address"), r.decimal(t[4], "the code word count"),
                  r.decimal(t[5], "the constant word count"), r.decimal(t[6], "the data word count")};
  if (routine.last < routine.entry)
    r.fail(t[3].column, "the routine's last address is before its entry");
  image.routines.push_back(std::move(routine));
}

void read_source(const LineReader& r, const std::vector<Token>& t, Image& image) {
  r.arity(t, 5, 5, "source ADDRESS LINE COLUMN \"FILE\"");
  const std::uint32_t address = r.octal(t[1], "the address");
  SourcePos pos{r.file_name(t[4]), static_cast<int>(r.decimal(t[2], "the line")),
                static_cast<int>(r.decimal(t[3], "the column"))};
  if (!image.source.emplace(address, std::move(pos)).second)
    r.fail(t[1].column, fmt::format("address {:06o} has two source positions", address));
}

void read_record(const LineReader& r, const std::vector<Token>& t, Image& image) {
  const std::string& keyword = t.front().text;
  if (keyword == "word" && !t.front().quoted) return read_word(r, t, image);
  if (keyword == "symbol" && !t.front().quoted) return read_symbol(r, t, image);
  if (keyword == "routine" && !t.front().quoted) return read_routine(r, t, image);
  if (keyword == "source" && !t.front().quoted) return read_source(r, t, image);
  r.fail(t.front().column,
         fmt::format("unknown record '{}' (expected word, symbol, routine or source)", keyword));
}

}  // namespace

void write(std::ostream& out, const Image& image) {
  out << kFormatHeader << '\n';
  write_words(out, image);
  write_symbols(out, image);
  write_routines(out, image);
  write_source(out, image);
}

std::string to_text(const Image& image) {
  std::ostringstream out;
  write(out, image);
  return out.str();
}

void save(const Image& image, const std::filesystem::path& path) {
  const std::string text = to_text(image);  // validate before touching the file
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(fmt::format("cannot write image '{}'", path.string()));
  out << text;
  if (!out.flush()) throw Error(fmt::format("cannot write image '{}'", path.string()));
}

Image parse(std::string_view text, const std::string& file_name) {
  Image image;
  bool header_seen = false;
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    const LineReader reader(file_name, line_number);
    const std::vector<Token> tokens = reader.tokenize(line);
    if (tokens.empty()) continue;
    if (!header_seen) {
      const std::size_t first = line.find_first_not_of(" \t");
      const std::size_t last = line.find_last_not_of(" \t\r");
      if (line.substr(first, last - first + 1) != kFormatHeader)
        reader.fail(tokens.front().column,
                    fmt::format("not a SHARP image: expected the header '{}'", kFormatHeader));
      header_seen = true;
      continue;
    }
    read_record(reader, tokens, image);
  }
  if (!header_seen)
    throw SourceError({file_name, line_number > 0 ? line_number : 1, 1},
                      fmt::format("not a SHARP image: expected the header '{}'", kFormatHeader));
  return image;
}

Image load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot read image '{}'", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

}  // namespace sharp::image
