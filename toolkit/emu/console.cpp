#include "emu/console.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include "support/error.hpp"

namespace sharp::emu {
namespace {

constexpr int kMaxFileDepth = 8;
constexpr std::size_t kDefaultHistoryLines = 20;
constexpr std::array<std::string_view, 6> kRegisterNames = {"AU", "AL", "B", "P", "SR", "ICR"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool is_register(std::string_view name) {
  return std::find(kRegisterNames.begin(), kRegisterNames.end(), name) != kRegisterNames.end();
}

double micros_argument(std::string_view text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !(v >= 0) || std::isinf(v))
    throw Error(fmt::format("'{}' is not a time in microseconds", text));
  return v;
}

std::string signed_value(word::Word w) {
  return w.is_minus_zero() ? "-0" : std::to_string(w.value());
}

}  // namespace

struct Console::Command {
  std::string_view name;
  std::vector<std::string_view> aliases;
  std::string_view usage;
  std::string_view summary;
  void (Console::*handler)(const Args&);
};

const std::vector<Console::Command>& Console::commands() {
  static const std::vector<Command> table = {
      {"help", {"?"}, "help [COMMAND]", "list the commands, or explain one", &Console::help},
      {"step", {"s"}, "step [N]", "execute N instructions (default 1), even from a breakpoint",
       &Console::step},
      {"run", {"go", "g"}, "run [ADDRESS]",
       "run from ADDRESS (default P) until a stop, a fault or the run limit", &Console::go},
      {"break", {"b"}, "break [ADDRESS]", "set a breakpoint; without ADDRESS, list them",
       &Console::brk},
      {"unbreak", {"nobreak"}, "unbreak ADDRESS|all", "remove a breakpoint", &Console::unbreak},
      {"watch", {}, "watch [ADDRESS [r|w|rw]]",
       "stop after an instruction reads or writes the word (default w); without ADDRESS, list",
       &Console::watch},
      {"unwatch", {"nowatch"}, "unwatch ADDRESS|all", "remove a watchpoint", &Console::unwatch},
      {"examine", {"e"}, "examine REGISTER|ADDRESS [COUNT]",
       "show a register, or COUNT words as octal, decimal and instruction", &Console::examine},
      {"deposit", {"d"}, "deposit REGISTER|ADDRESS VALUE", "store a value", &Console::deposit},
      {"registers", {"regs"}, "registers", "show the registers and the machine state", &Console::registers},
      {"history", {"h"}, "history [N]", "show the last N instructions executed (default 20)",
       &Console::history},
      {"cycles", {}, "cycles", "show time, instruction count and the per-routine profile",
       &Console::cycles},
      {"overflows", {}, "overflows [N]", "show the arithmetic overflows recorded (default all)",
       &Console::overflows},
      {"call", {}, "call ROUTINE [NAME=VALUE]...",
       "set inputs, RJP to ROUTINE and run until it returns (within the call budget)",
       &Console::call},
      {"limit", {}, "limit [MICROS]", "show or set how long run may go on (0: no limit)",
       &Console::limit},
      {"budget", {}, "budget [MICROS]", "show or set the cycle budget of a call", &Console::budget},
      {"trace", {}, "trace FILE|off", "write one line per executed instruction to FILE",
       &Console::trace},
      {"input", {}, "input CHANNEL VALUE...", "queue words for IN on a channel", &Console::input},
      {"output", {}, "output CHANNEL", "show the words OUT and EXF sent on a channel",
       &Console::output},
      {"interrupt", {}, "interrupt VECTOR", "raise an external interrupt to VECTOR",
       &Console::interrupt},
      {"reset", {}, "reset", "reload the image: memory, registers and counters", &Console::reset},
      {"do", {}, "do FILE", "execute the commands in FILE", &Console::do_file},
      {"quit", {"exit", "q"}, "quit", "leave the debugger", &Console::quit_command},
  };
  return table;
}

Console::Console(Machine& machine, image::Image image, std::ostream& out)
    : m_(machine), image_(std::move(image)), out_(out) {
  m_.set_profiling(true);
  if (m_.history_capacity() == 0) m_.set_history(kDefaultHistory);
}

const Console::Command& Console::find(std::string_view name) const {
  for (const Command& c : commands())
    if (c.name == name || std::find(c.aliases.begin(), c.aliases.end(), name) != c.aliases.end())
      return c;
  std::vector<const Command*> matches;
  for (const Command& c : commands())
    if (c.name.starts_with(name)) matches.push_back(&c);
  if (matches.size() == 1) return *matches.front();
  if (matches.empty()) throw Error(fmt::format("unknown command '{}' (try help)", name));
  std::string names;
  for (const Command* c : matches) names += fmt::format(" {}", c->name);
  throw Error(fmt::format("'{}' is ambiguous:{}", name, names));
}

bool Console::execute(std::string_view line) {
  run_line(line, "");
  return !quit_;
}

void Console::run_line(std::string_view line, std::string_view location) {
  try {
    dispatch(line);
  } catch (const Error& e) {
    ++errors_;
    out_ << location << "error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    ++errors_;
    out_ << location << "internal error: " << e.what() << '\n';
  }
}

void Console::dispatch(std::string_view line) {
  const Args words = split(line);
  if (words.empty() || words.front().starts_with(';') || words.front().starts_with('#')) return;
  const Command& c = find(words.front());
  (this->*c.handler)(Args(words.begin() + 1, words.end()));
}

bool Console::run_script(std::istream& in, const std::string& source, bool prompt) {
  std::string line;
  int number = 0;
  for (;;) {
    if (prompt) out_ << "sharp> " << std::flush;
    if (!std::getline(in, line)) break;
    ++number;
    // Errors in a file name their line.
    run_line(line, prompt || source.empty() ? std::string() : fmt::format("{}:{}: ", source, number));
    if (quit_) return false;
  }
  return true;
}

bool Console::run_file(const std::string& path) {
  if (depth_ >= kMaxFileDepth)
    throw Error(fmt::format("command files nested more than {} deep at '{}'", kMaxFileDepth, path));
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("cannot read command file '{}'", path));
  ++depth_;
  const bool more = run_script(in, path);
  --depth_;
  return more;
}

// ---------------------------------------------------------------- output helpers

std::string Console::where(std::uint32_t address) const {
  const std::string name = m_.symbols().describe(address);
  const std::string octal = fmt::format("{:06o}", address);
  return name == octal ? octal : fmt::format("{} ({})", octal, name);
}

void Console::show_word(std::uint32_t address) {
  const word::Word w = m_.read(address);
  out_ << fmt::format("{:<22} {:06o}  {:>7}  {}\n", where(address), w.bits(), signed_value(w),
                      m_.disassemble(w, address));
}

void Console::report(Stop stop) {
  const Registers r = m_.registers();
  const auto at_p = [&] {
    return r.p < m_.memory_words()
               ? fmt::format("P: {}  {}", where(r.p), m_.disassemble(r.p))
               : fmt::format("P: {:06o}", r.p);
  };
  switch (stop) {
    case Stop::limit: out_ << "Limit reached, " << at_p() << '\n'; break;
    case Stop::breakpoint: out_ << "Breakpoint, " << at_p() << '\n'; break;
    case Stop::watchpoint: {
      const WatchHit& h = *m_.watch_hit();
      out_ << fmt::format("Watchpoint: {} {} by {}: {:06o} -> {:06o}, {}\n", where(h.address),
                          h.access == Access::read ? "read" : "written", where(h.instruction_address),
                          h.before.bits(), h.after.bits(), at_p());
      break;
    }
    case Stop::returned: {
      const CallResult c = m_.call_progress();
      out_ << fmt::format("Returned: {} us, {} instructions; {}\n", c.micros, c.instructions,
                          format_registers(r));
      break;
    }
    case Stop::halted: out_ << "STOP, " << at_p() << '\n'; break;
    case Stop::waiting: out_ << "Waiting for an interrupt that cannot arrive, " << at_p() << '\n'; break;
    case Stop::fault: out_ << "Fault: " << m_.fault()->message() << '\n'; break;
  }
}

std::uint64_t Console::count_argument(const Args& a, std::size_t i, std::uint64_t fallback) const {
  if (a.size() <= i) return fallback;
  std::uint64_t v = 0;
  const std::string_view t = a[i];
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size() || v == 0)
    throw Error(fmt::format("'{}' is not a positive count", t));
  return v;
}

// ---------------------------------------------------------------- commands

void Console::help(const Args& a) {
  if (!a.empty()) {
    const Command& c = find(a[0]);
    out_ << fmt::format("{}\n  {}\n", c.usage, c.summary);
    if (!c.aliases.empty()) {
      std::string names;
      for (std::string_view n : c.aliases) names += fmt::format(" {}", n);
      out_ << "  also:" << names << '\n';
    }
    return;
  }
  for (const Command& c : commands()) out_ << fmt::format("  {:<34} {}\n", c.usage, c.summary);
  out_ << "Addresses and values: decimal, octal with a leading 0, -0, SYMBOL[+-n], LOK (= P).\n"
          "Registers: AU AL B P SR ICR (examine also A). Commands abbreviate to any unique prefix.\n";
}

void Console::step(const Args& a) {
  const Stop s = m_.step(count_argument(a, 0, 1));
  if (s == Stop::limit) {
    out_ << "Step expired, P: " << where(m_.registers().p) << "  "
         << (m_.registers().p < m_.memory_words() ? m_.disassemble(m_.registers().p) : "") << '\n';
    return;
  }
  report(s);
}

void Console::go(const Args& a) {
  if (!a.empty()) m_.set_p(m_.address_of(a[0]));
  RunLimits limits;
  if (run_micros_ > 0) limits.micros = run_micros_;
  report(m_.run(limits));
}

void Console::brk(const Args& a) {
  if (a.empty()) {
    if (m_.breakpoints().empty()) out_ << "no breakpoints\n";
    for (const std::uint32_t b : m_.breakpoints()) out_ << "  " << where(b) << '\n';
    return;
  }
  for (std::string_view t : a) m_.set_breakpoint(m_.address_of(t));
}

void Console::unbreak(const Args& a) {
  if (a.empty()) throw Error("unbreak needs an address or 'all'");
  if (a[0] == "all") {
    const std::set<std::uint32_t> all = m_.breakpoints();
    for (const std::uint32_t b : all) m_.clear_breakpoint(b);
    return;
  }
  const std::uint32_t address = m_.address_of(a[0]);
  if (!m_.clear_breakpoint(address)) throw Error(fmt::format("no breakpoint at {}", where(address)));
}

void Console::watch(const Args& a) {
  if (a.empty()) {
    if (m_.watchpoints().empty()) out_ << "no watchpoints\n";
    for (const auto& [address, access] : m_.watchpoints())
      out_ << fmt::format("  {} ({})\n", where(address), access_name(access));
    return;
  }
  Access access = Access::write;
  if (a.size() > 1) {
    if (a[1] == "r") access = Access::read;
    else if (a[1] == "w") access = Access::write;
    else if (a[1] == "rw") access = Access::read_write;
    else throw Error(fmt::format("watch: '{}' is not r, w or rw", a[1]));
  }
  m_.set_watchpoint(m_.address_of(a[0]), access);
}

void Console::unwatch(const Args& a) {
  if (a.empty()) throw Error("unwatch needs an address or 'all'");
  if (a[0] == "all") {
    const auto all = m_.watchpoints();
    for (const auto& entry : all) m_.clear_watchpoint(entry.first);
    return;
  }
  const std::uint32_t address = m_.address_of(a[0]);
  if (!m_.clear_watchpoint(address)) throw Error(fmt::format("no watchpoint at {}", where(address)));
}

void Console::examine(const Args& a) {
  if (a.empty()) throw Error("examine needs a register or an address");
  if (a[0] == "A") {
    const word::Accumulator acc = m_.accumulator();
    out_ << fmt::format("A: {:012o}  {}\n", acc.bits(), acc.value());
    return;
  }
  if (is_register(a[0])) {
    const word::Word w = m_.read(a[0]);
    out_ << fmt::format("{}: {:06o}  {}\n", a[0], w.bits(), signed_value(w));
    return;
  }
  const std::uint32_t first = m_.address_of(a[0]);
  const std::uint64_t count = count_argument(a, 1, 1);
  for (std::uint64_t i = 0; i < count; ++i) {
    if (i > 0 && first + i >= m_.memory_words()) {
      out_ << fmt::format("{:06o}: end of memory\n", first + i);
      break;
    }
    show_word(static_cast<std::uint32_t>(first + i));
  }
}

void Console::deposit(const Args& a) {
  if (a.size() != 2) throw Error("deposit needs a register or an address, and a value");
  if (a[0] == "A") throw Error("deposit AU and AL separately");
  m_.write(a[0], m_.value_of(a[1]));
}

void Console::registers(const Args&) {
  const Registers r = m_.registers();
  out_ << format_registers(r) << fmt::format("  A={:012o} ({})\n", m_.accumulator().bits(),
                                             m_.accumulator().value());
  std::string state;
  if (m_.interrupt_lockout()) state += " interrupt-lockout";
  if (m_.waiting()) state += " waiting";
  if (m_.in_call()) state += " in-call";
  if (!state.empty()) out_ << "state:" << state << '\n';
}

void Console::history(const Args& a) {
  const auto entries = m_.history(count_argument(a, 0, kDefaultHistoryLines));
  if (entries.empty()) out_ << "no history\n";
  for (const HistoryEntry& e : entries) out_ << m_.trace_line(e);
}

void Console::cycles(const Args&) {
  out_ << fmt::format("time {} us, {} instructions, {} overflows\n", m_.micros(), m_.instructions(),
                      m_.overflow_count());
  out_ << fmt::format("  {:<12} {:>8} {:>13} {:>12}\n", "routine", "calls", "instructions", "us");
  for (const RoutineStats& r : m_.routines())
    if (r.calls != 0 || r.instructions != 0)
      out_ << fmt::format("  {:<12} {:>8} {:>13} {:>12}\n", r.name, r.calls, r.instructions,
                          m_.to_micros(r.ref_us));
}

void Console::overflows(const Args& a) {
  const auto& all = m_.overflows();
  const std::uint64_t n = count_argument(a, 0, all.size() == 0 ? 1 : all.size());
  if (all.empty()) out_ << "no overflows\n";
  for (std::size_t i = all.size() - std::min<std::size_t>(n, all.size()); i < all.size(); ++i)
    out_ << m_.describe(all[i]) << '\n';
}

void Console::call(const Args& a) {
  if (a.empty()) throw Error("call needs a routine");
  const std::uint32_t entry = m_.address_of(a[0]);
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::size_t eq = a[i].find('=');
    if (eq == std::string_view::npos) throw Error(fmt::format("'{}' is not NAME=VALUE", a[i]));
    m_.write(a[i].substr(0, eq), m_.value_of(a[i].substr(eq + 1)));
  }
  m_.begin_call(entry, call_micros_);
  RunLimits limits;
  if (run_micros_ > 0) limits.micros = run_micros_;
  report(m_.run(limits));
}

void Console::limit(const Args& a) {
  if (!a.empty()) run_micros_ = micros_argument(a[0]);
  if (run_micros_ == 0) out_ << "run limit: none\n";
  else out_ << fmt::format("run limit: {} us\n", run_micros_);
}

void Console::budget(const Args& a) {
  if (!a.empty()) {
    const double v = micros_argument(a[0]);
    if (v == 0) throw Error("a call budget must be positive");
    call_micros_ = v;
  }
  out_ << fmt::format("call budget: {} us\n", call_micros_);
}

void Console::trace(const Args& a) {
  if (a.empty()) throw Error("trace needs a file or 'off'");
  if (a[0] == "off") return m_.stop_trace();
  m_.trace_to(std::string(a[0]));
}

void Console::input(const Args& a) {
  if (a.size() < 2) throw Error("input needs a channel and at least one value");
  std::vector<word::Word> words;
  for (std::size_t i = 1; i < a.size(); ++i) words.push_back(m_.value_of(a[i]));
  m_.push_input(m_.value_of(a[0]).bits(), words);
}

void Console::output(const Args& a) {
  if (a.size() != 1) throw Error("output needs a channel");
  const Channel& c = m_.channel(m_.value_of(a[0]).bits());
  const auto show = [&](std::string_view what, const std::vector<word::Word>& words) {
    out_ << what << ':';
    for (const word::Word w : words) out_ << fmt::format(" {:06o}", w.bits());
    out_ << '\n';
  };
  show("output", c.output);
  show("functions", c.functions);
}

void Console::interrupt(const Args& a) {
  if (a.size() != 1) throw Error("interrupt needs a vector address");
  m_.raise_interrupt(m_.address_of(a[0]));
}

void Console::reset(const Args&) { m_.load(image_); }

void Console::do_file(const Args& a) {
  if (a.size() != 1) throw Error("do needs a file");
  run_file(std::string(a[0]));
}

void Console::quit_command(const Args&) { quit_ = true; }

}  // namespace sharp::emu
