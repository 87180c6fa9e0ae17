// `sharp emu IMAGE --call LABEL`: one host call of a routine on the 1819A emulator, printing its
// outputs, time and faults (docs/emulator.md, "sharp emu").
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "emu/machine.hpp"
#include "image/image_io.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

using nlohmann::json;

constexpr std::size_t kFaultHistory = 16;  // instructions shown before a fault

struct EmuArgs {
  std::string image;
  std::string routine;
  std::vector<std::string> sets;
  std::string trace;
  double max_us = emu::kFrameMicros;
  bool json = false;
};

struct ChangedWord {
  std::uint32_t address;
  word::Word before;
  word::Word after;
};

json word_json(word::Word w) {
  return {{"octal", fmt::format("{:06o}", w.bits())}, {"value", w.value()}};  // -0: value 0, octal 777777
}

json registers_json(const emu::Registers& r) {
  return {{"AU", word_json(r.au)}, {"AL", word_json(r.al)}, {"B", word_json(r.b)},
          {"P", fmt::format("{:06o}", r.p)}, {"SR", fmt::format("{:02o}", r.sr)},
          {"ICR", r.icr}};
}

std::string value_text(word::Word w) {
  return fmt::format("{:06o} {:>7}", w.bits(), w.is_minus_zero() ? "-0" : std::to_string(w.value()));
}

void set_inputs(emu::Machine& m, const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(fmt::format("--set '{}' is not SYMBOL=VALUE", s));
    m.write(std::string_view(s).substr(0, eq), m.value_of(std::string_view(s).substr(eq + 1)));
  }
}

std::vector<ChangedWord> changed_words(const std::vector<std::uint32_t>& before, const emu::Machine& m,
                                       std::uint32_t entry) {
  std::vector<ChangedWord> changed;
  const auto after = m.memory();
  for (std::uint32_t a = 0; a < after.size(); ++a)
    if (a != entry && before[a] != after[a])
      changed.push_back({a, word::Word::from_bits(before[a]), word::Word::from_bits(after[a])});
  return changed;
}

void print_text(const emu::Machine& m, const EmuArgs& args, const emu::CallResult& r,
                const std::vector<ChangedWord>& changed) {
  std::cout << fmt::format("{}: {} after {} us, {} instructions (budget {} us)\n", args.routine,
                           emu::stop_name(r.stop), r.micros, r.instructions, args.max_us);
  std::cout << "registers: " << emu::format_registers(m.registers()) << '\n';
  std::cout << (changed.empty() ? "no words changed\n" : "words changed:\n");
  for (const ChangedWord& c : changed)
    std::cout << fmt::format("  {:<14} {:06o}  {} -> {}\n", m.symbols().describe(c.address), c.address,
                             value_text(c.before), value_text(c.after));
  if (m.overflow_count() != 0) std::cout << fmt::format("overflows: {}\n", m.overflow_count());
  for (const emu::OverflowEvent& e : m.overflows()) std::cout << "  " << m.describe(e) << '\n';
  std::cout << "routines:\n";
  for (const emu::RoutineStats& s : m.routines())
    if (s.calls != 0 || s.instructions != 0)
      std::cout << fmt::format("  {:<12} calls {:>6}  instructions {:>8}  {:>10} us\n", s.name, s.calls,
                               s.instructions, m.to_micros(s.ref_us));
  if (m.fault()) {
    std::cout << "last instructions:\n";
    for (const emu::HistoryEntry& h : m.history(kFaultHistory)) std::cout << "  " << m.trace_line(h);
  }
}

void print_json(const emu::Machine& m, const EmuArgs& args, const emu::CallResult& r,
                const std::vector<ChangedWord>& changed) {
  json words = json::array();
  for (const ChangedWord& c : changed)
    words.push_back({{"address", fmt::format("{:06o}", c.address)},
                     {"name", m.symbols().describe(c.address)},
                     {"before", word_json(c.before)},
                     {"after", word_json(c.after)}});
  json overflows = json::array();
  for (const emu::OverflowEvent& e : m.overflows())
    overflows.push_back({{"address", fmt::format("{:06o}", e.address)},
                         {"routine", m.routines()[e.routine].name},
                         {"instruction", e.instruction ? std::string(e.instruction->mnemonic) : "?"},
                         {"text", m.describe(e)}});
  json routines = json::array();
  for (const emu::RoutineStats& s : m.routines())
    if (s.calls != 0 || s.instructions != 0)
      routines.push_back({{"name", s.name}, {"calls", s.calls}, {"instructions", s.instructions},
                          {"micros", m.to_micros(s.ref_us)}});
  json fault = nullptr;
  if (const auto& f = m.fault())
    fault = {{"kind", emu::fault_name(f->kind)}, {"address", fmt::format("{:06o}", f->address)},
             {"instruction", f->disassembly}, {"routine", f->routine}, {"detail", f->detail},
             {"message", f->message()}};
  const json out = {{"routine", args.routine},
                    {"stop", emu::stop_name(r.stop)},
                    {"micros", r.micros},
                    {"instructions", r.instructions},
                    {"budget_micros", args.max_us},
                    {"registers", registers_json(m.registers())},
                    {"changed", words},
                    {"overflow_count", m.overflow_count()},
                    {"overflows", overflows},
                    {"routines", routines},
                    {"fault", fault}};
  std::cout << out.dump(2) << '\n';
}

void run_emu(const EmuArgs& args) {
  const image::Image image = image::load(args.image);
  emu::Machine m;
  m.load(image);
  m.set_profiling(true);
  m.set_history(kFaultHistory);
  if (!args.trace.empty()) m.trace_to(args.trace);
  set_inputs(m, args.sets);
  const std::uint32_t entry = m.address_of(args.routine);
  const std::vector<std::uint32_t> before(m.memory().begin(), m.memory().end());
  const emu::CallResult r = m.call(entry, args.max_us);
  const auto changed = changed_words(before, m, entry);
  if (args.json) print_json(m, args, r, changed);
  else print_text(m, args, r, changed);
  if (m.fault()) throw Error(m.fault()->message());
  if (r.stop != emu::Stop::returned)
    throw Error(fmt::format("{} did not return: {}", args.routine, emu::stop_name(r.stop)));
}

}  // namespace

void add_emu_command(CLI::App& app) {
  auto args = std::make_shared<EmuArgs>();
  auto* cmd = app.add_subcommand("emu", "call a routine of an image on the 1819A emulator");
  cmd->add_option("IMAGE", args->image, "memory image (sharp asm -o)")->required();
  cmd->add_option("--call", args->routine, "the routine to call (a symbol or an address)")->required();
  cmd->add_option("--set", args->sets,
                  "before the call, SYMBOL=VALUE (or REGISTER=VALUE); decimal, 0-prefixed octal, -0");
  cmd->add_option("--trace", args->trace, "write one line per executed instruction to FILE");
  cmd->add_option("--max-us", args->max_us, "the call's cycle budget in microseconds (runaway fault)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", args->json, "machine-readable output");
  cmd->callback([args] { run_emu(*args); });
}

}  // namespace sharp::cli
