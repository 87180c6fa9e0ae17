#include "montecarlo/results.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "montecarlo/database.hpp"
#include "support/error.hpp"

namespace sharp::montecarlo {

namespace {

std::string_view point_unit(PointAxis axis) { return axis == PointAxis::time ? "s" : "ft"; }

std::string point_text(const Cell& c, PointAxis axis) {
  return c.point ? fmt::format("{:.{}f} {}", *c.point, axis == PointAxis::time ? 2 : 0, point_unit(axis)) : "per run";
}

}  // namespace

std::string statistics_table(const Statistics& s) {
  std::string out = fmt::format("{} runs. Errors are each configuration's values minus its nominal (undispersed) run;\n"
                                "A-B rows are configuration A minus configuration B on the same run.\n",
                                s.runs());
  std::string group;
  for (const Cell& c : s.cells()) {
    if (c.config != group) {
      group = c.config;
      out += fmt::format("\n{}{}\n{:<20} {:>9} {:>6} | {:>12} {:>12} | {:>12} {:>12} {:>12} {:>12}\n", group,
                         c.difference ? " (difference)" : "", "quantity", "point", "n", "STAT mean", "STAT sigma",
                         "exact mean", "exact sigma", "min", "max");
    }
    const Streaming e = c.exact();
    const std::string name = c.unit.empty() ? c.quantity : fmt::format("{} {}", c.quantity, c.unit);
    if (e.count() == 0) {
      out += fmt::format("{:<20} {:>9} {:>6} | (no samples)\n", name, point_text(c, s.axis()), 0);
      continue;
    }
    out += fmt::format("{:<20} {:>9} {:>6} | {:>12.5g} {:>12.5g} | {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g}\n", name,
                       point_text(c, s.axis()), e.count(), c.report.mean(), std::sqrt(c.report.variance()), e.mean(),
                       std::sqrt(e.variance()), e.min(), e.max());
  }
  return out;
}

std::string statistics_csv(const Statistics& s) {
  std::string out = "config,quantity,unit,point,point_unit,n,stat_mean,stat_variance,mean,variance,min,max\n";
  const std::string_view axis = point_unit(s.axis());
  for (const Cell& c : s.cells()) {
    const Streaming e = c.exact();
    // {} prints the shortest text that reads back to the same double.
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", c.config, c.quantity, c.unit,
                       c.point ? fmt::format("{}", *c.point) : std::string(), c.point ? axis : "", e.count(), c.report.mean(),
                       c.report.variance(), e.mean(), e.variance(), e.min(), e.max());
  }
  return out;
}

nlohmann::json statistics_json(const Campaign& c, const Statistics& s) {
  nlohmann::json doc;
  doc["scenario"] = c.scenario.name;
  doc["file"] = c.scenario.file.string();
  doc["seed"] = c.spec.seed;
  doc["runs"] = c.spec.runs;
  doc["folded"] = s.runs();
  doc["points"] = c.spec.points;
  doc["point_unit"] = point_unit(c.spec.axis);
  nlohmann::json dispersions = nlohmann::json::array();
  for (const Dispersion& d : c.spec.dispersions) dispersions.push_back(d.target);
  doc["dispersions"] = dispersions;
  nlohmann::json cells = nlohmann::json::array();
  for (const Cell& cell : s.cells()) {
    const Streaming e = cell.exact();
    nlohmann::json j{{"config", cell.config},      {"quantity", cell.quantity},
                     {"unit", cell.unit},          {"n", e.count()},
                     {"stat", {{"mean", cell.report.mean()}, {"variance", cell.report.variance()}}},
                     {"exact", {{"mean", e.mean()}, {"variance", e.variance()}, {"min", e.min()}, {"max", e.max()}}}};
    if (cell.point) j["point"] = *cell.point;
    cells.push_back(std::move(j));
  }
  doc["statistics"] = cells;
  return doc;
}

Merged merge(const std::vector<std::filesystem::path>& shards, const harness::Program& program) {
  if (shards.empty()) throw Error("merge needs at least one campaign database");
  std::vector<std::unique_ptr<Database>> dbs;
  for (const auto& f : shards) dbs.push_back(std::make_unique<Database>(f));
  const Database& head = *dbs.front();
  for (const auto& db : dbs)
    if (db->scenario_text() != head.scenario_text() || db->seed() != head.seed() || db->runs() != head.runs())
      throw Error(fmt::format("{} and {} hold different campaigns", head.file().string(), db->file().string()));
  Merged m{campaign_of(head, program), Statistics(campaign_of(head, program), head.nominal())};
  for (std::uint64_t run = 0; run < head.runs(); ++run) {
    std::optional<RunRecord> r;
    for (const auto& db : dbs)
      if ((r = db->run(run))) break;
    if (!r) throw Error(fmt::format("no shard holds run {} of {}: finish that shard first (--resume)", run, head.runs()));
    m.statistics.add(*r);
  }
  return m;
}

}  // namespace sharp::montecarlo
