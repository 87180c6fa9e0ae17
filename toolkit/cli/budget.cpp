// `sharp budget [SCENARIO]`: core by bank and the worst frame against the machine's capacity, at one or
// more memory-cycle times; `sharp budget --routines`: the NEWFI estimate against every listing
// (docs/budget.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "avionics-fixed/program.hpp"
#include "cli/commands.hpp"
#include "harness/budget.hpp"
#include "harness/equiv.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

constexpr const char* kDefaultScenario = "examples/attitude-hold.toml";

struct Options {
  std::string scenario = kDefaultScenario;
  std::vector<double> cycles_us;
  std::uint32_t memory_words = isa::MachineConfig{}.memory_words;
  std::uint32_t bank_words = isa::MachineConfig{}.bank_words;
  bool routines = false;
  std::size_t vectors = 200;
  std::uint64_t seed = 1975;
  bool json = false;
};

int run_routines(const Options& o) {
  harness::EquivOptions e;
  e.random_vectors = o.vectors;
  e.seed = o.seed;
  const nlohmann::json doc = harness::routine_budget(harness::equivalence(stoland::program(), {}, e));
  std::cout << (o.json ? doc.dump(1) + "\n" : harness::routine_budget_markdown(doc));
  return 0;
}

harness::Scenario scenario(const std::string& file) {
  if (file == kDefaultScenario && !std::filesystem::exists(file))
    throw Error(fmt::format("no scenario given and {} is not under the working directory: name one "
                            "(sharp budget SCENARIO) or run from the repository's root", file));
  return harness::load_scenario(file);
}

int run_budget(const Options& o) {
  harness::BudgetOptions b;
  b.machine.memory_words = o.memory_words;
  b.machine.bank_words = o.bank_words;
  b.cycles_us = o.cycles_us;
  const nlohmann::json doc = harness::program_budget(stoland::program(), scenario(o.scenario), b);
  std::cout << (o.json ? doc.dump(1) + "\n" : harness::program_budget_markdown(doc));
  return doc.at("fits").get<bool>() ? 0 : 2;
}

}  // namespace

void add_budget_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("budget", "core by bank and worst frame against the 1819A's capacity; the NEWFI estimates");
  cmd->add_option("scenario", o->scenario, "closed-loop scenario to fly the 1819A program in")->capture_default_str();
  cmd->add_option("--cycle-us", o->cycles_us, "memory-cycle times in µs, one run each (default: the 1219's 2)")
      ->check(CLI::Range(0.001, 1000.0))
      ->delimiter(',');
  cmd->add_option("--memory-words", o->memory_words, "memory size in words")->capture_default_str();
  cmd->add_option("--bank-words", o->bank_words, "bank size in words (the y window)")->capture_default_str();
  cmd->add_flag("--routines", o->routines, "the NEWFI estimate against the listing for every routine with one");
  cmd->add_option("--vectors", o->vectors, "--routines: random input vectors per routine")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "--routines: seed of the random vectors");
  cmd->add_flag("--json", o->json, "print the JSON document instead of the Markdown report");
  cmd->callback([o] {
    if (const int status = o->routines ? run_routines(*o) : run_budget(*o)) throw ExitStatus{status};
  });
}

}  // namespace sharp::cli
