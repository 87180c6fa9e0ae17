#pragma once
// The debugger console of `sharp debug`, in the manner of SIMH's: one command per line, commands
// abbreviated to any unambiguous prefix, command files with `do`. It reads and writes streams only,
// so tests drive it with a script. A bad command prints a message and the console carries on.

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emu/machine.hpp"
#include "image/image.hpp"

namespace sharp::emu {

class Console {
 public:
  // The console keeps `image` to reset the machine to it; it turns profiling and history on.
  Console(Machine& machine, image::Image image, std::ostream& out);

  // Executes one command line; false once `quit` has been given.
  bool execute(std::string_view line);
  // Executes lines until the end of `in` or `quit`; `source` names the stream in messages. When
  // `prompt` is set it is printed before each line (interactive use). False if `quit` was given.
  bool run_script(std::istream& in, const std::string& source, bool prompt = false);
  // Executes the command file at `path` (what `do FILE` and `sharp debug -f FILE` do).
  bool run_file(const std::string& path);

  std::size_t errors() const { return errors_; }  // commands that failed
  bool quit() const { return quit_; }

  // Defaults: how long `run` may go on, and the budget of a `call`.
  static constexpr double kDefaultRunMicros = 1e8;
  static constexpr std::size_t kDefaultHistory = 1024;

 private:
  struct Command;
  using Args = std::vector<std::string_view>;
  static const std::vector<Command>& commands();
  const Command& find(std::string_view name) const;
  void dispatch(std::string_view line);
  void run_line(std::string_view line, std::string_view location);

  void help(const Args& a);
  void step(const Args& a);
  void go(const Args& a);
  void brk(const Args& a);
  void unbreak(const Args& a);
  void watch(const Args& a);
  void unwatch(const Args& a);
  void examine(const Args& a);
  void deposit(const Args& a);
  void registers(const Args& a);
  void history(const Args& a);
  void cycles(const Args& a);
  void overflows(const Args& a);
  void call(const Args& a);
  void limit(const Args& a);
  void budget(const Args& a);
  void trace(const Args& a);
  void input(const Args& a);
  void output(const Args& a);
  void interrupt(const Args& a);
  void reset(const Args& a);
  void do_file(const Args& a);
  void quit_command(const Args& a);

  void report(Stop stop);
  void show_word(std::uint32_t address);
  std::string where(std::uint32_t address) const;
  std::uint64_t count_argument(const Args& a, std::size_t i, std::uint64_t fallback) const;

  Machine& m_;
  image::Image image_;
  std::ostream& out_;
  std::size_t errors_ = 0;
  bool quit_ = false;
  int depth_ = 0;  // nesting of command files
  double run_micros_ = kDefaultRunMicros;
  double call_micros_ = kFrameMicros;
};

}  // namespace sharp::emu
