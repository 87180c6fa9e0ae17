// `sharp equiv [ROUTINE...|all]` and `sharp audit [ROUTINE...|all]`: the equivalence test report and
// the overflow and scaling audit of the avionics routines (docs/harness.md).
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "avionics-fixed/program.hpp"
#include "cli/commands.hpp"
#include "harness/audit.hpp"
#include "harness/equiv.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

struct Options {
  std::vector<std::string> routines;
  std::vector<std::string> scenarios;
  std::string out;
  std::string replay;
  std::size_t vectors = 500;
  std::uint64_t seed = 1975;
  double tolerance_lsb = 4.0;
  bool json = false;
};

std::vector<std::string> routine_names(const std::vector<std::string>& given) {
  if (given.size() == 1 && given.front() == "all") return {};
  return given;
}

std::vector<harness::Scenario> scenarios(const std::vector<std::string>& files) {
  std::vector<harness::Scenario> out;
  for (const std::string& f : files) out.push_back(harness::load_scenario(f));
  return out;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error(fmt::format("cannot write {}", path.string()));
}

nlohmann::json read_json(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not a JSON document: {}", file, e.what()));
  }
}

// Writes NAME.json and NAME.md into --out, prints the Markdown (or the JSON) and returns the verdict.
int finish(const Options& o, const std::string& name, const nlohmann::json& doc, const std::string& markdown, bool pass) {
  if (!o.out.empty()) {
    write_file(std::filesystem::path(o.out) / (name + ".json"), doc.dump(1) + "\n");
    write_file(std::filesystem::path(o.out) / (name + ".md"), markdown);
  }
  std::cout << (o.json ? doc.dump(1) + "\n" : markdown);
  return pass ? 0 : 2;
}

int run_equiv(const Options& o) {
  harness::EquivOptions e;
  e.random_vectors = o.vectors;
  e.seed = o.seed;
  e.float_tolerance_lsb = o.tolerance_lsb;
  e.recorded = scenarios(o.scenarios);
  const nlohmann::json doc = o.replay.empty() ? harness::equivalence(stoland::program(), routine_names(o.routines), e)
                                              : harness::replay(stoland::program(), read_json(o.replay), e);
  return finish(o, "equivalence", doc, harness::equivalence_markdown(doc), doc.at("pass").get<bool>());
}

int run_audit(const Options& o) {
  harness::AuditOptions a;
  a.scenarios = scenarios(o.scenarios);
  const nlohmann::json doc = harness::audit(stoland::program(), routine_names(o.routines), a);
  bool overflowed = false;
  for (const auto& c : doc.at("cells")) overflowed = overflowed || c.at("overflows").get<std::uint64_t>() > 0;
  return finish(o, "audit", doc, harness::audit_markdown(doc), !overflowed);
}

void common_options(CLI::App* cmd, Options& o) {
  cmd->add_option("routines", o.routines, "routines by the report's names, or all (the default)");
  cmd->add_option("--out", o.out, "write the report (JSON and Markdown) into this folder");
  cmd->add_flag("--json", o.json, "print the JSON document instead of the Markdown report");
}

}  // namespace

void add_equiv_commands(CLI::App& app) {
  auto eo = std::make_shared<Options>();
  auto* equiv = app.add_subcommand("equiv", "test each routine's three forms for equivalence in isolation");
  common_options(equiv, *eo);
  equiv->add_option("--scenario", eo->scenarios, "also take input vectors recorded from this closed-loop scenario");
  equiv->add_option("--vectors", eo->vectors, "random input vectors per routine")->check(CLI::NonNegativeNumber);
  equiv->add_option("--seed", eo->seed, "seed of the random vectors");
  equiv->add_option("--tolerance-lsb", eo->tolerance_lsb, "float against fixed, in LSBs of each output")
      ->check(CLI::NonNegativeNumber);
  equiv->add_option("--replay", eo->replay, "run again the worst vectors an earlier equivalence.json keeps");
  equiv->callback([eo] {
    if (const int status = run_equiv(*eo)) throw ExitStatus{status};
  });

  auto ao = std::make_shared<Options>();
  auto* audit = app.add_subcommand("audit", "overflow and scaling audit over recorded closed-loop runs");
  common_options(audit, *ao);
  audit->add_option("--scenario", ao->scenarios, "closed-loop scenario to record ranges from (one or more)")->required();
  audit->callback([ao] {
    if (const int status = run_audit(*ao)) throw ExitStatus{status};
  });
}

}  // namespace sharp::cli
