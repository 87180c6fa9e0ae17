// `sharp compare SCENARIO`: runs the scenario's configurations in the closed loop and writes the
// comparison report (docs/harness.md, docs/reports.md). Exit 0 when the verdict passes, 2 when it
// does not, 1 for an error.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "avionics-fixed/program.hpp"
#include "cli/commands.hpp"
#include "harness/compare.hpp"
#include "harness/run.hpp"
#include "harness/scenario.hpp"
#include "report/report.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

struct CompareOptions {
  std::string scenario;
  std::string configs;  // comma-separated: scenario configuration names or forms
  std::string out;
  std::string mode;
  double duration_s = 0;
  bool json = false;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// --configs picks the scenario's configurations by name, or a uniform one by form.
void select_configs(harness::Scenario& s, const std::string& list) {
  std::vector<harness::Configuration> chosen;
  for (const std::string& name : split(list)) {
    const auto it = std::find_if(s.configs.begin(), s.configs.end(),
                                 [&](const harness::Configuration& c) { return c.name == name; });
    if (it != s.configs.end()) chosen.push_back(*it);
    else chosen.push_back(harness::Configuration::uniform(harness::parse_form(name)));
  }
  if (chosen.empty()) throw Error("--configs names no configuration");
  s.configs = std::move(chosen);
  if (!s.flying.empty() && std::none_of(s.configs.begin(), s.configs.end(),
                                        [&](const harness::Configuration& c) { return c.name == s.flying; }))
    s.flying.clear();
}

int run_compare(const CompareOptions& o) {
  harness::Scenario s = harness::load_scenario(o.scenario);
  if (!o.configs.empty()) select_configs(s, o.configs);
  if (o.mode == "lockstep") s.mode = harness::CompareMode::lockstep;
  else if (o.mode == "independent") s.mode = harness::CompareMode::independent;
  else if (o.mode == "both") s.mode = harness::CompareMode::both;
  if (o.duration_s > 0) s.duration_s = o.duration_s;
  const harness::RunResult result = harness::run(stoland::program(), s);
  const nlohmann::json doc = harness::comparison_document(result);
  if (!o.out.empty()) report::write_report(doc, o.out);
  if (o.json) std::cout << doc.dump(1) << '\n';
  else std::cout << report::terminal_summary(doc);
  if (!o.out.empty() && !o.json) std::cout << fmt::format("report written to {}/report.html\n", o.out);
  return doc["verdict"]["pass"].get<bool>() ? 0 : 2;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand("compare", "run a scenario's configurations in the closed loop and compare them");
  cmd->add_option("scenario", options->scenario, "scenario file (TOML, docs/scenarios.md)")->required();
  cmd->add_option("--configs", options->configs,
                  "comma-separated configurations: the scenario's names, or float, fixed, 1819");
  cmd->add_option("--out", options->out, "write report.html, report.json and the CSV files here");
  cmd->add_option("--mode", options->mode, "independent, lockstep or both (default: the scenario's)")
      ->check(CLI::IsMember({"independent", "lockstep", "both"}));
  cmd->add_option("--duration", options->duration_s, "operate time in seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", options->json, "print the comparison document as JSON");
  cmd->callback([options] {
    const int status = run_compare(*options);
    if (status != 0) throw ExitStatus{status};
  });
}

}  // namespace sharp::cli
