#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "deck/deck.hpp"

namespace sharp::deck {

namespace {

constexpr std::string_view kSpace = " \t\r";

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

std::vector<Token> tokens(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    i = line.find_first_not_of(kSpace, i);
    if (i == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(kSpace, i), line.size());
    out.push_back({line.substr(i, end - i), static_cast<int>(i) + 1});
    i = end;
  }
  return out;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(kSpace);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

// A FORTRAN list-directed number: 72.15, -6036, 15., .5, +1.0E-3.
std::optional<double> number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> positive_integer(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || v < 1) return std::nullopt;
  return v;
}

bool starts_number(std::string_view s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-' ||
                        s.front() == '+' || s.front() == '.');
}

constexpr std::string_view kJobCards[] = {"LOGON", "LOGOFF", "JBLB", "LOAD", "RUN", "MMSG", "ASG", "FREE"};
constexpr std::string_view kCommands[] = {"ICRN", "TRIM", "OPRN", "PRNT", "DYNC", "MESG", "END"};
// The Monte Carlo option's cards (deck.hpp).
constexpr std::string_view kMonteCarloCards[] = {"LOOP", "STAT", "DISP"};

bool is_monte_carlo_card(std::string_view word) {
  return std::find(std::begin(kMonteCarloCards), std::end(kMonteCarloCards), word) != std::end(kMonteCarloCards);
}

struct Distribution {
  std::string_view name;
  Spread spread;
  std::size_t least, most;  // how many numbers it takes
  std::string_view form;
};
constexpr Distribution kDistributions[] = {
    {"NORMAL", Spread::normal, 1, 3, "NORMAL sigma [min max]"},
    {"UNIFORM", Spread::uniform, 2, 2, "UNIFORM min max"},
    {"CHOICE", Spread::choice, 1, 16, "CHOICE v1 v2 ..."},
};

// A(241), IA(10), BT(49), IB(4), IST(1297): the cell as the input echo names it.
std::optional<std::pair<Common, int>> cell_reference(std::string_view s) {
  static constexpr std::pair<std::string_view, Common> kCommons[] = {
      {"A", Common::A}, {"IA", Common::IA}, {"BT", Common::BT}, {"IB", Common::IB}, {"IST", Common::IST}};
  const std::size_t open = s.find('(');
  if (open == std::string_view::npos || s.back() != ')') return std::nullopt;
  const std::string_view name = s.substr(0, open);
  const auto* c = std::find_if(std::begin(kCommons), std::end(kCommons), [&](const auto& k) { return k.first == name; });
  const auto index = positive_integer(s.substr(open + 1, s.size() - open - 2));
  if (c == std::end(kCommons) || !index) return std::nullopt;
  return std::pair{c->second, *index};
}

bool is_job_card(std::string_view word) {
  return word.substr(0, 2) == ".." || std::find(std::begin(kJobCards), std::end(kJobCards), word) != std::end(kJobCards);
}

std::optional<CommandKind> command_kind(std::string_view word) {
  const auto* it = std::find(std::begin(kCommands), std::end(kCommands), word);
  if (it == std::end(kCommands)) return std::nullopt;
  return static_cast<CommandKind>(it - std::begin(kCommands));
}

class Parser {
 public:
  Parser(std::string_view text, const std::filesystem::path& name) : file_(name.string()) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t nl = text.find('\n', start);
      lines_.push_back(text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
      if (nl == std::string_view::npos) break;
      start = nl + 1;
    }
    deck_.file = name;
    has_run_ = std::any_of(lines_.begin(), lines_.end(), [](std::string_view l) {
      const auto t = tokens(l);
      return !t.empty() && upper(t[0].text) == "RUN";
    });
  }

  Deck parse() {
    while (next_ < lines_.size()) card();
    if (block_) fail(block_->pos, expected_slash());
    if (disp_) fail(disp_->pos, expected_disp_slash());
    return std::move(deck_);
  }

 private:
  [[noreturn]] void fail(SourcePos pos, const std::string& message) const { throw SourceError(std::move(pos), message); }
  SourcePos at(int column) const { return {file_, static_cast<int>(line_) + 1, column}; }

  std::string expected_slash() const {
    return "expected '/' to end the " + std::string(block_->user ? "UDAT" : "DATA") + " block begun at line " +
           std::to_string(block_->pos.line);
  }
  std::string expected_disp_slash() const {
    return "expected '/' to end the DISP block begun at line " + std::to_string(disp_->pos.line);
  }

  void card() {
    line_ = next_++;
    const std::string_view line = lines_[line_];
    const std::vector<Token> t = tokens(line);
    if (t.empty() || t[0].text.front() == '*') return;  // blank, or a comment card
    const std::string word = upper(t[0].text);
    if (block_) return block_card(t, word, line);
    if (disp_) return disp_card(t, word, line);
    if (ended_ && word != "LOGOFF")
      fail(at(t[0].column), "a card after END: only LOGOFF may follow the DRIVER's END");
    if (word == "QUALIFY") return qualify(t[0], line);
    if (is_job_card(word)) return job_card(t, word, line);
    if (word == "DATA" || word == "UDAT") return open_block(t, word);
    if (const auto kind = command_kind(word)) return command(t, *kind, line);
    if (word == "LOOP") return loop(t, line);
    if (word == "STAT") return stat(t, line);
    if (word == "DISP") return open_disp(t);
    if (starts_number(word)) fail(at(t[0].column), "a data card outside a DATA or UDAT block (expected a command)");
    if (word == "/") fail(at(t[0].column), "'/' with no DATA or UDAT block open (card out of place)");
    fail(at(t[0].column), "unknown command '" + std::string(t[0].text) +
                              "' (expected DATA, UDAT, ICRN, TRIM, OPRN, PRNT, DYNC, MESG, END, LOOP, STAT, DISP, "
                              "QUALIFY or a job-control card)");
  }

  void driver_command(const Token& t) {
    if (has_run_ && !running_)
      fail(at(t.column), "the DRIVER command " + upper(t.text) + " comes before RUN DRIVER (card out of place)");
  }

  void job_card(const std::vector<Token>& t, const std::string& word, std::string_view line) {
    if (word == "RUN") running_ = true;
    JobCard j{at(t[0].column), word, std::string(trim(line))};
    if (word == "MMSG" && next_ < lines_.size()) j.text = std::string(trim(lines_[next_++]));  // the operator's message
    deck_.items.emplace_back(std::move(j));
  }

  void open_block(const std::vector<Token>& t, const std::string& word) {
    driver_command(t[0]);
    if (t.size() > 1) fail(at(t[1].column), word + " takes no argument: its data cards follow, ended by '/'");
    block_ = DataBlock{at(t[0].column), word == "UDAT", {}};
  }

  void block_card(const std::vector<Token>& t, const std::string& word, std::string_view line) {
    if (word == "/") {
      if (t.size() > 1) fail(at(t[1].column), "'/' ends the block and stands alone on its card");
      deck_.items.emplace_back(std::move(*block_));
      block_.reset();
      return;
    }
    if (!starts_number(word)) fail(at(t[0].column), expected_slash() + " (or a data card: type index value)");
    block_->cards.push_back(data_card(t, line));
  }

  DataCard data_card(const std::vector<Token>& t, std::string_view line) const {
    DataCard c;
    c.pos = at(t[0].column);
    const auto type = positive_integer(t[0].text);
    const int types = block_->user ? 3 : 2;
    if (!type || *type > types)
      fail(c.pos, block_->user ? "a UDAT type is 1 (BT), 2 (IB) or 3 (IST)" : "a DATA type is 1 (A) or 2 (IA)");
    c.common = block_->user ? std::array{Common::BT, Common::IB, Common::IST}[static_cast<std::size_t>(*type - 1)]
                            : std::array{Common::A, Common::IA}[static_cast<std::size_t>(*type - 1)];
    if (t.size() < 2) fail(at(static_cast<int>(line.size()) + 1), "expected the cell number after the type");
    const auto index = positive_integer(t[1].text);
    if (!index) fail(at(t[1].column), fmt::format("'{}' is not a cell number (a positive integer)", t[1].text));
    c.index = *index;
    if (t.size() < 3) fail(at(static_cast<int>(line.size()) + 1), "expected the value after the cell number");
    const auto value = number(t[2].text);
    if (!value) fail(at(t[2].column), fmt::format("'{}' is not a number", t[2].text));
    c.value = *value;
    if (t.size() > 3) c.comment = std::string(trim(line.substr(static_cast<std::size_t>(t[3].column - 1))));
    return c;
  }

  void command(const std::vector<Token>& t, CommandKind kind, std::string_view line) {
    driver_command(t[0]);
    Command c{at(t[0].column), kind, 0, false, {}};
    if (kind == CommandKind::mesg) {
      c.text = t.size() > 1 ? std::string(trim(line.substr(static_cast<std::size_t>(t[1].column - 1)))) : "";
      deck_.items.emplace_back(std::move(c));
      return;
    }
    const bool takes = kind != CommandKind::end && kind != CommandKind::dync;
    const bool needs = kind == CommandKind::icrn || kind == CommandKind::oprn || kind == CommandKind::prnt;
    if (t.size() > 2 || (!takes && t.size() > 1))
      fail(at(t[takes ? 2 : 1].column), "unexpected '" + std::string(t[takes ? 2 : 1].text) + "' after " +
                                            std::string(command_name(kind)));
    if (t.size() == 2) {
      c.has_argument = true;
      argument(kind, t[1], c.argument);
    } else if (needs) {
      fail(at(static_cast<int>(trim(line).size()) + t[0].column), "expected " + std::string(argument_meaning(kind)) +
                                                                    " after " + std::string(command_name(kind)));
    }
    if (kind == CommandKind::end) ended_ = true;
    deck_.items.emplace_back(std::move(c));
  }

  // LOOP n
  void loop(const std::vector<Token>& t, std::string_view line) {
    driver_command(t[0]);
    if (t.size() < 2) fail(end_of(line), "expected the number of runs after LOOP (LOOP n)");
    if (t.size() > 2) fail(at(t[2].column), "unexpected '" + std::string(t[2].text) + "' after LOOP n");
    const auto n = positive_integer(t[1].text);
    if (!n) fail(at(t[1].column), fmt::format("'{}' is not a loop count (the number of runs, a positive integer)", t[1].text));
    deck_.items.emplace_back(Loop{at(t[0].column), static_cast<std::uint64_t>(*n)});
  }

  // STAT t1 t2 ... or STAT X x1 x2 ...
  void stat(const std::vector<Token>& t, std::string_view line) {
    driver_command(t[0]);
    StatPoints s{at(t[0].column), t.size() > 1 && upper(t[1].text) == "X", {}};
    const std::size_t first = s.along_x ? 2 : 1;
    if (t.size() <= first)
      fail(end_of(line), s.along_x ? "expected the positions along x (ft) after STAT X" : "expected the operate times (s) of the statistics points after STAT (or STAT X positions)");
    for (std::size_t i = first; i < t.size(); ++i) {
      const auto v = number(t[i].text);
      if (!v) fail(at(t[i].column), fmt::format("'{}' is not a point ({})", t[i].text, s.along_x ? "a position along x in feet" : "an operate time in seconds"));
      s.points.push_back(*v);
    }
    deck_.items.emplace_back(std::move(s));
  }

  void open_disp(const std::vector<Token>& t) {
    driver_command(t[0]);
    if (t.size() > 1) fail(at(t[1].column), "DISP takes no argument: its cards follow, ended by '/'");
    disp_ = DispersionBlock{at(t[0].column), {}};
  }

  void disp_card(const std::vector<Token>& t, const std::string& word, std::string_view line) {
    if (word == "/") {
      if (t.size() > 1) fail(at(t[1].column), "'/' ends the block and stands alone on its card");
      deck_.items.emplace_back(std::move(*disp_));
      disp_.reset();
      return;
    }
    DispersionCard c;
    c.pos = at(t[0].column);
    const auto cell = cell_reference(word);
    if (!cell)
      fail(c.pos, fmt::format("'{}' is not a cell (A(n), IA(n), BT(n), IB(n) or IST(n)); {}", t[0].text,
                              expected_disp_slash()));
    c.common = cell->first;
    c.index = cell->second;
    if (t.size() < 2) fail(end_of(line), "expected the distribution after the cell (NORMAL, UNIFORM or CHOICE)");
    const std::string kind = upper(t[1].text);
    const auto* d = std::find_if(std::begin(kDistributions), std::end(kDistributions),
                                 [&](const Distribution& k) { return k.name == kind; });
    if (d == std::end(kDistributions))
      fail(at(t[1].column), fmt::format("'{}' is not a distribution (NORMAL, UNIFORM or CHOICE)", t[1].text));
    c.spread = d->spread;
    std::size_t i = 2;
    for (; i < t.size() && c.numbers.size() < d->most; ++i) {
      const auto v = number(t[i].text);
      if (!v) break;  // the card's comment begins
      c.numbers.push_back(*v);
    }
    const bool normal_pair = c.spread == Spread::normal && c.numbers.size() == 2;
    if (c.numbers.size() < d->least || normal_pair)
      fail(i < t.size() ? at(t[i].column) : end_of(line), fmt::format("expected {} (the numbers are offsets from the "
                                                                     "cell's value in the deck)", d->form));
    if (i < t.size()) c.comment = std::string(trim(line.substr(static_cast<std::size_t>(t[i].column - 1))));
    disp_->cards.push_back(std::move(c));
  }

  SourcePos end_of(std::string_view line) const {
    return at(static_cast<int>(line.find_last_not_of(kSpace) == std::string_view::npos ? 0 : line.find_last_not_of(kSpace)) + 2);
  }

  static std::string_view argument_meaning(CommandKind k) {
    switch (k) {
      case CommandKind::icrn: return "the number of I.C. cycles";
      case CommandKind::trim: return "the maximum number of trim cycles";
      case CommandKind::oprn: return "the operate time in seconds";
      case CommandKind::prnt: return "the print-out number (2, 3 or 4)";
      default: return "nothing";
    }
  }

  void argument(CommandKind kind, const Token& t, double& out) const {
    if (kind == CommandKind::oprn) {
      const auto v = number(t.text);
      if (!v || *v <= 0) fail(at(t.column), fmt::format("'{}' is not an operate time (seconds, > 0)", t.text));
      out = *v;
      return;
    }
    const auto n = positive_integer(t.text);
    if (!n) fail(at(t.column), fmt::format("'{}' is not ", t.text) + std::string(argument_meaning(kind)));
    if (kind == CommandKind::prnt && (*n < 2 || *n > 4))
      fail(at(t.column), "PRNT " + std::to_string(*n) +
                             " is not a print-out: 2 (BASIC commons), 3 (initial condition), 4 (avionics variables)");
    out = *n;
  }

  // QUALIFY ROUTINE$$; AT s; IF %=N; SET name=value[, name=value]
  void qualify(const Token& q, std::string_view line) {
    if (running_) fail(at(q.column), "QUALIFY is a TSS card: it comes before RUN DRIVER (card out of place)");
    Qualify out;
    out.pos = at(q.column);
    std::vector<std::pair<std::string_view, int>> parts;  // text, column
    std::size_t start = static_cast<std::size_t>(q.column - 1) + q.text.size();
    while (start <= line.size()) {
      const std::size_t semi = std::min(line.find(';', start), line.size());
      const std::string_view raw = line.substr(start, semi - start);
      const std::size_t lead = raw.find_first_not_of(kSpace);
      parts.emplace_back(trim(raw), static_cast<int>(start + (lead == std::string_view::npos ? 0 : lead)) + 1);
      start = semi + 1;
    }
    const auto part = [&](std::size_t i, std::string_view what) -> std::pair<std::string_view, int> {
      if (i >= parts.size() || parts[i].first.empty())
        fail(at(i < parts.size() ? parts[i].second : static_cast<int>(line.size()) + 1),
             "expected " + std::string(what) + " (QUALIFY ROUTINE$$; AT s; IF %=N; SET name=value)");
      return parts[i];
    };
    qualify_routine(part(0, "the routine name"), out);
    qualify_at(part(1, "AT s"), out);
    qualify_if(part(2, "IF %=N"), out);
    qualify_set(part(3, "SET name=value"), out);
    if (parts.size() > 4) fail(at(parts[4].second), "unexpected text after the SET clause");
    deck_.items.emplace_back(std::move(out));
  }

  void qualify_routine(std::pair<std::string_view, int> p, Qualify& out) const {
    std::string_view name = p.first;
    if (name.size() > 2 && name.substr(name.size() - 2) == "$$") name.remove_suffix(2);
    const bool ok = !name.empty() && std::isalpha(static_cast<unsigned char>(name.front())) &&
                    std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
    if (!ok) fail(at(p.second), fmt::format("'{}' is not a routine name (ROUTINE$$)", p.first));
    out.routine = upper(name);
    out.routine_pos = at(p.second);
  }

  void qualify_at(std::pair<std::string_view, int> p, Qualify& out) const {
    const std::string s = upper(p.first);
    if (s.substr(0, 2) != "AT" || trim(std::string_view(s).substr(2)).empty())
      fail(at(p.second), "expected AT s, the statement label");
    out.label = std::string(trim(std::string_view(s).substr(2)));
  }

  void qualify_if(std::pair<std::string_view, int> p, Qualify& out) const {
    std::string s;
    for (char c : upper(p.first))
      if (c != ' ' && c != '\t') s += c;
    if (s.substr(0, 4) != "IF%=") fail(at(p.second), "expected IF %=N, the execution count");
    const auto n = positive_integer(std::string_view(s).substr(4));
    if (!n) fail(at(p.second), fmt::format("'{}' is not an execution count (a positive integer)", s.substr(4)));
    out.count = *n;
  }

  void qualify_set(std::pair<std::string_view, int> p, Qualify& out) const {
    const std::string s = upper(p.first);
    if (s.substr(0, 3) != "SET" || trim(std::string_view(s).substr(3)).empty())
      fail(at(p.second), "expected SET name=value");
    std::size_t start = 3;
    while (start <= s.size()) {
      const std::size_t comma = std::min(s.find(',', start), s.size());
      const std::string_view item = std::string_view(s).substr(start, comma - start);
      const std::size_t lead = item.find_first_not_of(kSpace);
      const int column = p.second + static_cast<int>(start + (lead == std::string_view::npos ? 0 : lead));
      const std::size_t eq = item.find('=');
      if (eq == std::string_view::npos) fail(at(column), "expected name=value in the SET clause");
      std::string name;
      for (char c : item.substr(0, eq))
        if (c != ' ' && c != '\t') name += c;
      const auto v = number(trim(item.substr(eq + 1)));
      if (name.empty()) fail(at(column), "expected a cell name before '='");
      if (!v) fail(at(column), fmt::format("'{}' is not a number", trim(item.substr(eq + 1))));
      out.set.push_back({at(column), name, *v});
      start = comma + 1;
    }
  }

  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0, line_ = 0;
  Deck deck_;
  std::optional<DataBlock> block_;
  std::optional<DispersionBlock> disp_;
  bool has_run_ = false, running_ = false, ended_ = false;
};

}  // namespace

std::string_view common_name(Common c) {
  switch (c) {
    case Common::A: return "A";
    case Common::IA: return "IA";
    case Common::BT: return "BT";
    case Common::IB: return "IB";
    case Common::IST: return "IST";
  }
  return "?";
}

std::string_view command_name(CommandKind k) { return kCommands[static_cast<std::size_t>(k)]; }

Deck parse_deck(std::string_view text, const std::filesystem::path& name) { return Parser(text, name).parse(); }

Deck load_deck(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read the deck " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_deck(text.str(), file);
}

bool looks_like_deck(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = std::min(text.find('\n', start), text.size());
    const auto t = tokens(text.substr(start, nl - start));
    start = nl + 1;
    if (t.empty() || t[0].text.front() == '*' || t[0].text.front() == '#') continue;
    const std::string word = upper(t[0].text);
    return word == "QUALIFY" || word == "DATA" || word == "UDAT" || is_job_card(word) || command_kind(word) ||
           is_monte_carlo_card(word);
  }
  return false;
}

}  // namespace sharp::deck
