#include "harness/audit.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "common/common_block.hpp"
#include "harness/budget.hpp"
#include "harness/cells.hpp"
#include "harness/equiv.hpp"
#include "harness/run.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

using nlohmann::json;

// The value an overflowing operation should have given, where the record says it.
double true_magnitude(const fixed::Overflow& o) {
  const auto lhs = static_cast<double>(o.lhs.value);
  const auto rhs = static_cast<double>(o.rhs.value);
  switch (o.operation) {
    case fixed::Operation::add: return std::fabs(lhs + rhs);
    case fixed::Operation::subtract: return std::fabs(lhs - rhs);
    case fixed::Operation::divide: return rhs != 0 ? std::fabs(lhs / rhs) : 0;
    case fixed::Operation::narrow:
    case fixed::Operation::round: return std::fabs(lhs);
    case fixed::Operation::shift_left:
    case fixed::Operation::divide_by_zero: return 0;
  }
  return 0;
}

// Doublings a magnitude needs beyond the 18-bit word (at least one for any overflow).
int bits_beyond(double magnitude) {
  const auto max = static_cast<double>(word::kWordMax);
  return magnitude > max ? static_cast<int>(std::ceil(std::log2(magnitude / max))) : 1;
}

struct Observed {
  const fixed::CellInfo* info = nullptr;
  std::string name;
  int cell = 0;
  std::int32_t min = 0, max = 0;
  std::uint64_t reads = 0, writes = 0, overflows = 0;
  int extra_bits = 0;  // what the overflows it was given need
  std::set<std::string> routines;
  std::set<std::string> where;
};

std::string ratio(std::intmax_t num, std::intmax_t den) {
  const std::intmax_t g = std::gcd(num, den);
  num /= g;
  den /= g;
  return den == 1 ? fmt::format("{}", num) : fmt::format("{}/{}", num, den);
}

// A scale of `shift` doublings more (negative: fewer) than num/den.
std::string shifted(std::intmax_t num, std::intmax_t den, int shift) {
  if (shift >= 0) return ratio(num << shift, den);
  return ratio(num, den << (-shift));
}

std::set<int> cells_of(const RoutineSpec& r) {
  std::set<int> out;
  for (const auto* list : {&r.inputs, &r.outputs, &r.state})
    for (const CellRange& c : *list)
      for (int i = 0; i < c.count; ++i) out.insert(c.first + i);
  return out;
}

// The NEWFI estimate against the listing on the routines' calls in the recorded runs (docs/budget.md).
json stage_reports(const Program& program, const std::vector<std::string>& routines, const AuditOptions& options) {
  EquivOptions recorded;
  recorded.random_vectors = 0;
  recorded.recorded = options.scenarios;
  const json doc = equivalence(program, routines, recorded);
  json out = json::array();
  for (const json& r : doc.at("routines"))
    if (!r.at("budget").is_null()) out.push_back({{"name", r.at("name")}, {"budget", r.at("budget")}});
  return out;
}

}  // namespace

nlohmann::json audit(const Program& program, const std::vector<std::string>& routines, const AuditOptions& options) {
  if (options.scenarios.empty()) throw Error("the audit needs at least one scenario to record ranges from");
  std::map<int, std::set<std::string>> users;  // cell -> routines naming it
  for (const RoutineSpec& r : program.routines)
    if (routines.empty() || std::find(routines.begin(), routines.end(), r.name) != routines.end())
      for (int c : cells_of(r)) users[c].insert(std::string(r.name));
  for (const std::string& n : routines) program.routine(n);

  std::map<std::string, Observed> observed;  // by NEWFI variable name
  json scenarios = json::array();
  for (const Scenario& s : options.scenarios) {
    Scenario fixed = s;
    fixed.configs = {Configuration::uniform(Form::fixed)};
    fixed.mode = CompareMode::independent;
    fixed.tracing = Tracing::record;
    RunOptions run_options;
    run_options.record = false;
    const RunResult result = run(program, fixed, run_options);
    const Avionics& a = *result.configs.front().avionics;
    scenarios.push_back({{"name", s.name}, {"file", s.file.generic_string()}, {"frames", a.frames()}});
    for (const fixed::Range& r : a.newfi_context().ranges()) {
      Observed& o = observed[r.name];
      if (o.reads + o.writes == 0) {
        o.name = r.name;
        o.cell = r.cell;
        o.min = r.min;
        o.max = r.max;
      } else {
        o.min = std::min(o.min, r.min);
        o.max = std::max(o.max, r.max);
      }
      o.reads += r.reads;
      o.writes += r.writes;
    }
    for (const fixed::Overflow& ov : a.newfi_context().overflows()) {
      if (ov.variable.empty()) continue;
      Observed& o = observed[ov.variable];
      ++o.overflows;
      o.extra_bits = std::max(o.extra_bits, bits_beyond(true_magnitude(ov)));
      o.routines.insert(ov.routine);
      o.where.insert(fmt::format("{}:{}", ov.where.file_name(), ov.where.line()));
    }
  }

  const common::CommonBlock& block = *program.block;
  json cells = json::array();
  std::size_t suggestions = 0;
  for (const auto& [name, o] : observed) {
    const auto cell = find_cell(block, name);
    if (!cell) continue;
    const common::CellSpec* spec = block.covering(*cell);
    bool used = false;
    for (int c = spec->cell; c < spec->cell + spec->count; ++c) used = used || users.count(c);
    if (!used) continue;
    fixed::Range range;
    range.min = o.min;
    range.max = o.max;
    const int headroom = o.overflows ? -o.extra_bits : range.headroom_bits();
    json suggestion = nullptr;
    const bool scalable = spec->scale_known && spec->unit != "discrete";
    if (scalable && o.overflows) {
      suggestion = {{"scale", shifted(spec->scale_num, spec->scale_den, -o.extra_bits)},
                    {"why", fmt::format("overflowed {} times: {} more bit{} needed", o.overflows, o.extra_bits,
                                        o.extra_bits == 1 ? "" : "s")}};
    } else if (scalable && o.writes > 0 && headroom >= options.wasteful_bits) {
      const int shift = headroom - options.margin_bits;
      suggestion = {{"scale", shifted(spec->scale_num, spec->scale_den, shift)},
                    {"why", fmt::format("{} bits of headroom never used: {} more bits of resolution, {} kept", headroom,
                                        shift, options.margin_bits)}};
    }
    if (!suggestion.is_null()) ++suggestions;
    json routines_using = json::array();
    for (int c = spec->cell; c < spec->cell + spec->count; ++c)
      if (users.count(c))
        for (const std::string& r : users.at(c)) routines_using.push_back(r);
    json where = json::array();
    for (const std::string& w : o.where) where.push_back(w);
    cells.push_back({{"name", name},
                     {"cell", *cell},
                     {"unit", spec->unit},
                     {"scale", ratio(spec->scale_num, spec->scale_den)},
                     {"scale_known", spec->scale_known},
                     {"min_counts", o.min},
                     {"max_counts", o.max},
                     {"min", o.min * spec->lsb()},
                     {"max", o.max * spec->lsb()},
                     {"reads", o.reads},
                     {"writes", o.writes},
                     {"headroom_bits", headroom},
                     {"overflows", o.overflows},
                     {"overflow_at", where},
                     {"routines", routines_using},
                     {"suggestion", suggestion}});
  }
  json names = json::array();
  for (const std::string& r : routines) names.push_back(r);
  return {{"tool", "sharp"},
          {"report", "audit"},
          {"program", program.name},
          {"routines", names},
          {"scenarios", scenarios},
          {"cells", cells},
          {"suggestions", suggestions},
          {"budget", stage_reports(program, routines, options)}};
}

std::string audit_markdown(const nlohmann::json& doc) {
  std::string md = fmt::format("# Overflow and scaling audit: {}\n\nRecorded runs:", doc.at("program").get<std::string>());
  for (const json& s : doc.at("scenarios"))
    md += fmt::format(" {} ({} frames);", s.at("name").get<std::string>(), s.at("frames").get<std::uint64_t>());
  md += fmt::format("\n\n{} suggested scale change{}.\n\n", doc.at("suggestions").get<std::size_t>(),
                    doc.at("suggestions").get<std::size_t>() == 1 ? "" : "s");
  if (!doc.at("budget").empty())
    md += "## NEWFI estimate against the 1819A listing, on the recorded calls (docs/budget.md)\n\n" +
          stage_markdown(doc.at("budget")) + "\n## Cells\n\n";
  md += "| cell | unit | scale | observed min .. max | counts | headroom bits | overflows | suggested scale | why |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& c : doc.at("cells")) {
    const json& s = c.at("suggestion");
    md += fmt::format("| {} ({}) | {} | {}{} | {:.6g} .. {:.6g} | {} .. {} | {} | {} | {} | {} |\n",
                      c.at("name").get<std::string>(), c.at("cell").get<int>(), c.at("unit").get<std::string>(),
                      c.at("scale").get<std::string>(), c.at("scale_known").get<bool>() ? "" : " (unknown)",
                      c.at("min").get<double>(), c.at("max").get<double>(), c.at("min_counts").get<std::int32_t>(),
                      c.at("max_counts").get<std::int32_t>(), c.at("headroom_bits").get<int>(),
                      c.at("overflows").get<std::uint64_t>(), s.is_null() ? "-" : s.at("scale").get<std::string>(),
                      s.is_null() ? "" : s.at("why").get<std::string>());
  }
  return md;
}

}  // namespace sharp::harness
