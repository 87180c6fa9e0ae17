// The terminal summary `sharp compare` prints: fixed-width tables, no colour, deterministic.

#include <algorithm>

#include <fmt/format.h>

#include "report/document.hpp"
#include "report/numbers.hpp"
#include "report/render.hpp"
#include "report/sections.hpp"

namespace sharp::report {
namespace {

constexpr const char* indent = "  ";
// Cells listed in the terminal besides the failures, which are always all listed.
constexpr std::size_t terminal_cell_rows = 20;

std::string heading(const std::string& title) { return "\n" + title + "\n"; }

std::string summary(const Document& d) {
  std::string out = fmt::format("SHARP comparison report: {}\n", printable(d.scenario.name));
  const auto facts = scenario_facts(d);
  std::size_t width = 0;
  for (const auto& [label, value] : facts) width = std::max(width, label.size());
  for (const auto& [label, value] : facts)
    out += fmt::format("{}{:<{}}  {}\n", indent, label, width, printable(value));
  out += heading("Configurations") + render_text(configs_table(d), indent);
  out += heading(d.verdict.pass ? "VERDICT: PASS"
                                : fmt::format("VERDICT: FAIL ({} failure{})", d.verdict.failures.size(),
                                              d.verdict.failures.size() == 1 ? "" : "s"));
  for (const auto& f : d.verdict.failures) out += fmt::format("{}- {}\n", indent, printable(f));
  return out;
}

std::string cell_divergence(const Document& d) {
  const auto failing = failing_cells(d);
  if (d.divergence.empty()) return heading("Divergence per STL cell: none compared");
  std::string out = heading(
      fmt::format("Divergence per STL cell: {} comparisons, {} failing", d.divergence.size(), failing));
  out += render_text(pair_summary_table(d), indent);
  auto rows = worst_cells_first(d);
  const auto shown = std::min(rows.size(), std::max(terminal_cell_rows, failing));
  out += shown == rows.size()
             ? fmt::format("\n{}All cells, worst first\n", indent)
             : fmt::format("\n{}Worst {} of {} cells (all in divergence.csv)\n", indent, shown, rows.size());
  rows.resize(shown);
  return out + render_text(cell_divergence_table(d, rows), indent);
}

std::string trajectory_divergence(const Document& d) {
  if (d.trajectory_divergence.empty()) return heading("Trajectory divergence: none compared");
  const auto failing = std::count_if(d.trajectory_divergence.begin(), d.trajectory_divergence.end(),
                                     [](const TrajectoryDivergence& t) { return !t.pass; });
  return heading(fmt::format("Trajectory divergence: {} comparisons, {} failing",
                             d.trajectory_divergence.size(), failing)) +
         render_text(trajectory_divergence_table(d), indent);
}

std::string navigation_error(const Document& d) {
  if (!d.navigation) return "";  // the program has no navigation estimate
  std::string out = heading(fmt::format("Navigation error (estimate - truth), from {} s",
                                        Clock(d.scenario.frame_s)(d.navigation->from_s))) +
                    render_text(navigation_error_table(d, *d.navigation), indent);
  if (const auto switches = navaid_switch_table(d, *d.navigation))
    out += heading("Navaid switch-overs: the horizontal estimate's transient") + render_text(*switches, indent);
  return out;
}

std::string overflows(const Document& d) {
  if (d.overflows.empty()) return heading("Overflows: none traced");
  std::int64_t total = 0;
  for (const auto& o : d.overflows) total += o.count;
  const auto groups = overflow_groups(d);
  return heading(fmt::format("Overflows: {} at {} sites in {} groups, {} unexplained", total,
                             d.overflows.size(), groups.size(), unexplained_overflows(d))) +
         render_text(overflow_group_table(d, groups), indent);
}

std::string core(const Document& d) {
  if (!d.core) return heading("Core size: no configuration assembled for the 1819A");
  return heading(fmt::format("Core size: {} bank{} of {} words", d.core->banks.size(),
                             d.core->banks.size() == 1 ? "" : "s", d.core->bank_words)) +
         render_text(core_bank_table(*d.core), indent) + "\n" +
         render_text(core_routine_table(*d.core), indent);
}

std::string cycles(const Document& d) {
  const auto& c = d.cycles;
  if (c.configs.empty()) return heading("Cycles: no configuration timed");
  std::string out = heading(fmt::format("Cycles: frame budget {}", frame_budget(c)));
  out += render_text(frame_cycles_table(d), indent);
  for (const auto& config : c.configs) {
    if (config.routines.empty()) continue;
    out += fmt::format("\n{}Routines, configuration {}: {}\n", indent, printable(config.config),
                       timing_basis(config));
    out += render_text(routine_cycles_table(c, config), indent);
  }
  return out;
}

}  // namespace

std::string render_terminal(const Document& d) {
  return summary(d) + cell_divergence(d) + trajectory_divergence(d) + navigation_error(d) + overflows(d) + core(d) + cycles(d);
}

}  // namespace sharp::report
