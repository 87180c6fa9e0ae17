#pragma once
// The content of the report's sections, decided once: which rows, in which order, with which
// figures. The terminal summary and the HTML page draw the same tables.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/document.hpp"
#include "report/table.hpp"

namespace sharp::report {

// Times printed with the decimals the frame period needs (0.05 s frames: 2 decimals).
class Clock {
 public:
  explicit Clock(double frame_s);
  std::string operator()(double t_s) const;
  std::string operator()(const std::optional<double>& t_s) const;  // "-" for none

 private:
  int decimals_ = 0;
};

std::string pair_name(const std::string& a, const std::string& b);  // "float vs fixed"

// Scenario, configurations and verdict as (label, text) lines.
std::vector<std::pair<std::string, std::string>> scenario_facts(const Document& d);
Table configs_table(const Document& d);

// Cell divergence: one row per configuration pair, then the cells worst first (failures first, then
// by the largest difference in LSB).
Table pair_summary_table(const Document& d);
std::vector<const CellDivergence*> worst_cells_first(const Document& d);
Table cell_divergence_table(const Document& d, const std::vector<const CellDivergence*>& rows);
std::size_t failing_cells(const Document& d);

// Trajectory divergence, worst first (failures first, then by the largest fraction of tolerance).
Table trajectory_divergence_table(const Document& d);

// Navigation error (estimate minus truth): one row per configuration and axis, in document order.
Table navigation_error_table(const Document& d, const NavigationError& n);
// The navaid switch-overs and their transients; none when the selection never changed.
std::optional<Table> navaid_switch_table(const Document& d, const NavigationError& n);

// Overflows grouped by configuration, source, routine and cell: unexplained first, then by count.
struct OverflowGroup {
  const Overflow* first = nullptr;  // the group's earliest site
  std::int64_t count = 0;
  std::vector<std::string> operations;    // distinct, in order of appearance
  std::vector<std::string> explanations;  // distinct
  bool explained = true;                  // every site explained
};
std::vector<OverflowGroup> overflow_groups(const Document& d);
Table overflow_group_table(const Document& d, const std::vector<OverflowGroup>& groups);
Table overflow_site_table(const Document& d);
std::int64_t unexplained_overflows(const Document& d);

// Core size against the bank capacity.
Table core_bank_table(const Core& core);
Table core_routine_table(const Core& core);

// Cycles against the frame budget.
std::string timing_basis(const ConfigCycles& c);  // measured or estimated
std::string frame_budget(const Cycles& cycles);   // "50000 us (50 ms)"
Table frame_cycles_table(const Document& d);
Table routine_cycles_table(const Cycles& cycles, const ConfigCycles& config);

}  // namespace sharp::report
